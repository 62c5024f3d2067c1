"""The numbers in fxc/back/spirv_module.py's tables (and the completed ones of spirv_text) are
SPIR-V's: hand-encoded instructions that use each number go through `spirv-dis`, which must
print the name we have for it.  Our own disassembly of the same words must equal spirv-dis's
text, which checks spirv_text's operand tables too."""

from __future__ import annotations

import re
import struct
import subprocess

import pytest

from conftest import require_tool
from fxc.back import spirv_module as sm
from fxc.back import spirv_text as st

# GLSL.std.450 instructions taking other than one operand
GLSL450_ARITY = {
    "Atan2": 2, "Pow": 2, "Modf": 2, "FMin": 2, "UMin": 2, "SMin": 2, "FMax": 2, "UMax": 2, "SMax": 2,
    "FClamp": 3, "UClamp": 3, "SClamp": 3, "FMix": 3, "IMix": 3, "Step": 2, "SmoothStep": 3, "Fma": 3,
    "Frexp": 2, "Ldexp": 2, "Distance": 2, "Cross": 2, "FaceForward": 3, "Reflect": 2, "Refract": 3,
    "InterpolateAtSample": 2, "InterpolateAtOffset": 2, "NMin": 2, "NMax": 2, "NClamp": 3,
}  # fmt: skip

# ids every instruction may use: %1 the GLSL.std.450 import, %2 a 32-bit int type, %3 an int constant
PRELUDE = [
    *sm.Module.inst("OpExtInstImport", 1, "GLSL.std.450"),
    *sm.Module.inst("OpTypeInt", 2, 32, 1),
    *sm.Module.inst("OpConstant", 2, 3, 7),
]
FIRST_ID = 10
DEC = {name: v for v, name in st.DECORATION.items()}


def module(body: list[int]) -> bytes:
    words = [sm.MAGIC, sm.VERSION, sm.GENERATOR, 1000, 0, *PRELUDE, *body]
    return struct.pack(f"<{len(words)}I", *words)


def spirv_dis(binary: bytes) -> str:
    r = subprocess.run([require_tool("spirv-dis"), "-"], input=binary, capture_output=True, timeout=60)
    assert r.returncode == 0, r.stderr.decode()
    return r.stdout.decode()


def instructions(text: str) -> list[str]:
    """The instruction lines of a disassembly, after the prelude's three."""
    return [ln for ln in text.splitlines() if not ln.startswith(";")][3:]


def op_names(text: str) -> list[str]:
    return [re.match(r"\s*(?:%\S+ = )?(Op\w+)", ln).group(1) for ln in instructions(text)]  # type: ignore[union-attr]


def check(body: list[int], expected: list[str], pattern: str = r"\s*(?:%\S+ = )?(Op\w+)") -> None:
    """spirv-dis prints `expected` (one per instruction, the first group of `pattern`) for the
    instructions `body`, and our text equals spirv-dis's."""
    binary = module(body)
    ref = spirv_dis(binary)
    got = []
    for ln in instructions(ref):
        m = re.match(pattern, ln)
        got.append(m.group(1) if m else ln)
    assert got == expected
    assert st.disassemble(binary) == ref


def fill(grammar: str) -> list[int]:
    """Operand words for an operand grammar of spirv_text (one of each, two of a repetition)."""
    words: list[int] = []
    for kind in grammar.split():
        kind = kind.lstrip("?")
        for _ in range(2 if kind.endswith("*") else 1):
            words += fill_one(kind.rstrip("*"))
    return words


def fill_one(kind: str) -> list[int]:
    if kind in ("i", "c"):
        return [3]
    if kind == "n":
        return [1]
    if kind == "s":
        return sm.string_words("x")
    if kind == "w":
        return [5, 3]
    if kind == "d":
        return [sm.DECORATION["Location"], 0]
    if kind == "m":
        return [sm.EXECUTION_MODE["OriginUpperLeft"]]
    if kind in st._MASKS:
        return [0]
    return [min(st._ENUMS[kind])]


# spirv-dis knows only the instruction sets it has
SPECIAL = {"OpExtInst": [1, sm.GLSL450["Sqrt"], 3], "OpExtInstImport": sm.string_words("GLSL.std.450")}


def inst(op: str, operands: list[int], rid: int) -> list[int]:
    has_type, has_id = sm.result_shape(op)
    head = ([2] if has_type else []) + ([rid] if has_id else [])
    return sm.Module.inst(op, head + operands)


def test_opcodes():
    body: list[int] = []
    for n, op in enumerate(sm.OPCODES):
        operands = SPECIAL[op] if op in SPECIAL else fill(st.OPERANDS[op])
        body += inst(op, operands, FIRST_ID + n)
    check(body, list(sm.OPCODES))


def test_result_shape():
    # spirv-dis puts `%id =` before exactly the instructions that have a result id
    body: list[int] = []
    for n, op in enumerate(sm.OPCODES):
        operands = SPECIAL[op] if op in SPECIAL else fill(st.OPERANDS[op])
        body += inst(op, operands, FIRST_ID + n)
    lines = instructions(spirv_dis(module(body)))
    assert [" = " in ln for ln in lines] == [sm.result_shape(op)[1] for op in sm.OPCODES]


def test_glsl450():
    body: list[int] = []
    for n, (name, number) in enumerate(sm.GLSL450.items()):
        body += sm.Module.inst("OpExtInst", 2, FIRST_ID + n, 1, number, [3] * GLSL450_ARITY.get(name, 1))
    check(body, list(sm.GLSL450), r".* = OpExtInst %int %1 (\w+)")
    assert sm.GLSL450_NAMES == {v: k for k, v in sm.GLSL450.items()}


@pytest.mark.parametrize(
    "table, encode, pattern",
    [
        (st.CAPABILITY, lambda v: sm.Module.inst("OpCapability", v), r"\s*OpCapability (\w+)$"),
        (st.EXECUTION_MODEL, lambda v: sm.Module.inst("OpEntryPoint", v, 3, "m"), r"\s*OpEntryPoint (\w+) "),
        (st.STORAGE, lambda v: sm.Module.inst("OpTypePointer", FIRST_ID + v, v, 2), r".* = OpTypePointer (\w+) %int$"),
        (st.DIM, lambda v: sm.Module.inst("OpTypeImage", FIRST_ID + v, 2, v, 0, 0, 0, 1, 0), r".* OpTypeImage %int (\w+) "),
        (st.IMAGE_FORMAT, lambda v: sm.Module.inst("OpTypeImage", FIRST_ID + v, 2, 1, 0, 0, 0, 2, v), r".* 2D 0 0 0 2 (\w+)$"),
        (st.ACCESS_QUALIFIER, lambda v: sm.Module.inst("OpTypeImage", FIRST_ID + v, 2, 1, 0, 0, 0, 2, 0, v),
         r".* 2D 0 0 0 2 Unknown (\w+)$"),
        (st.SOURCE_LANGUAGE, lambda v: sm.Module.inst("OpSource", v, 100), r"\s*OpSource (\w+) 100$"),
        (st.ADDRESSING_MODEL, lambda v: sm.Module.inst("OpMemoryModel", v, 1), r"\s*OpMemoryModel (\w+) GLSL450$"),
        (st.MEMORY_MODEL, lambda v: sm.Module.inst("OpMemoryModel", 0, v), r"\s*OpMemoryModel Logical (\w+)$"),
        (st.BUILTIN, lambda v: sm.Module.inst("OpDecorate", FIRST_ID + v, sm.DECORATION["BuiltIn"], v),
         r".* BuiltIn (\w+)$"),
        (st.FUNC_PARAM_ATTR, lambda v: sm.Module.inst("OpDecorate", 3, DEC["FuncParamAttr"], v),
         r".* FuncParamAttr (\w+)$"),
        (st.FP_ROUNDING_MODE, lambda v: sm.Module.inst("OpDecorate", 3, DEC["FPRoundingMode"], v),
         r".* FPRoundingMode (\w+)$"),
        (st.LINKAGE_TYPE, lambda v: sm.Module.inst("OpDecorate", 3, DEC["LinkageAttributes"], "f", v),
         r'.* LinkageAttributes "f" (\w+)$'),
    ],
    ids=["Capability", "ExecutionModel", "StorageClass", "Dim", "ImageFormat", "AccessQualifier", "SourceLanguage",
         "AddressingModel", "MemoryModel", "BuiltIn", "FuncParamAttr", "FPRoundingMode", "LinkageType"],
)  # fmt: skip
def test_enumerants(table, encode, pattern):
    body: list[int] = []
    for v in table:
        body += encode(v)
    check(body, list(table.values()), pattern)


def test_builder_enumerants_are_in_the_disassemblers():
    # the builder's tables are the disassembler's, checked above; so every builder number is checked
    for builder, ours in [
        (sm.CAPABILITY, st.CAPABILITY), (sm.EXECUTION_MODEL, st.EXECUTION_MODEL),
        (sm.EXECUTION_MODE, st.EXECUTION_MODE), (sm.STORAGE, st.STORAGE), (sm.DECORATION, st.DECORATION),
        (sm.BUILTIN, st.BUILTIN), (sm.DIM, st.DIM),
    ]:  # fmt: skip
        assert {v: k for k, v in builder.items()}.items() <= ours.items()
    for builder, masks in [
        (sm.IMAGE_OPERANDS, st.IMAGE_OPERANDS), (sm.SELECTION_CONTROL, st.SELECTION_CONTROL),
        (sm.LOOP_CONTROL, st.LOOP_CONTROL), (sm.FUNCTION_CONTROL, st.FUNCTION_CONTROL),
    ]:  # fmt: skip
        assert {v: k for k, v in builder.items() if v} == {
            v: name for v, (name, _) in masks.items() if v in builder.values()
        }


def test_decorations():
    body: list[int] = []
    for v, name in st.DECORATION.items():
        body += sm.Module.inst("OpDecorate", 3, v, fill(st.DECORATION_OPERANDS.get(name, "")))
    check(body, list(st.DECORATION.values()), r"\s*OpDecorate %int_7 (\w+)")
    body = []
    for v, name in st.DECORATION.items():
        body += sm.Module.inst("OpMemberDecorate", 2, 1, v, fill(st.DECORATION_OPERANDS.get(name, "")))
    check(body, list(st.DECORATION.values()), r"\s*OpMemberDecorate %int 1 (\w+)")


def test_execution_modes():
    body: list[int] = []
    for v, name in st.EXECUTION_MODE.items():
        body += sm.Module.inst("OpExecutionMode", 3, v, fill(st.MODE_OPERANDS.get(name, "")))
    check(body, list(st.EXECUTION_MODE.values()), r"\s*OpExecutionMode %int_7 (\w+)")


@pytest.mark.parametrize(
    "masks, encode, pattern",
    [
        (st.IMAGE_OPERANDS, lambda v, args: sm.Module.inst("OpImageSampleImplicitLod", 2, FIRST_ID + v, 3, 3, v, args),
         r".* %int_7 %int_7 (\w+)"),
        (st.MEMORY_ACCESS, lambda v, args: sm.Module.inst("OpStore", 3, 3, v, args), r".* %int_7 %int_7 (\w+)"),
        (st.LOOP_CONTROL, lambda v, args: sm.Module.inst("OpLoopMerge", 3, 3, v, args), r".* %int_7 %int_7 (\w+)"),
        (st.SELECTION_CONTROL, lambda v, args: sm.Module.inst("OpSelectionMerge", 3, v), r".* %int_7 (\w+)"),
        (st.FUNCTION_CONTROL, lambda v, args: sm.Module.inst("OpFunction", 2, FIRST_ID + v, v, 3), r".* %int (\w+) %int_7"),
        (st.FP_FAST_MATH, lambda v, args: sm.Module.inst("OpDecorate", 3, 40, v), r".* FPFastMathMode (\w+)"),
    ],
    ids=["ImageOperands", "MemoryAccess", "LoopControl", "SelectionControl", "FunctionControl", "FPFastMathMode"],
)  # fmt: skip
def test_masks(masks, encode, pattern):
    body: list[int] = []
    for bit, (_, kinds) in masks.items():
        body += encode(bit, fill(" ".join(kinds)))
    check(body, [name for name, _ in masks.values()], pattern)
    # all the bits at once: the names joined by "|", the operands in bit order
    both = list(masks)[:2]
    binary = module(encode(both[0] | both[1], fill(" ".join(masks[both[0]][1] + masks[both[1]][1]))))
    assert st.disassemble(binary) == spirv_dis(binary)
