"""fxc.back.spirv_text.disassemble: the same text as `spirv-dis` on glslang-made modules (vertex
and fragment, OpenGL and Vulkan: loops, switch, textures, matrices, structs, calls), on the
effects' modules of both SPIR-V routes, on builder-made and hand-made modules (numbers, names);
what it does where spirv-dis refuses; ValueError for a bad module; determinism."""

from __future__ import annotations

import re
import struct
import subprocess
import sys

import pytest

from conftest import ROOT, require_tool
from fxc.back import spirv as S
from fxc.back import spirv_module as sm
from fxc.back.spirv_text import disassemble

# `VID` is the vertex index builtin of the flavour
VERTEX = """#version 450
#ifdef VULKAN
#define VID gl_VertexIndex
#else
#define VID gl_VertexID
#endif
layout(location=0) in vec3 pos;
layout(location=1) in vec3 nrm;
layout(location=2) in vec2 uv;
layout(location=0) out vec3 vN;
layout(location=1) out vec2 vUV;
layout(location=2) flat out int vId;
layout(std140, binding=0) uniform Xf { mat4 mvp; mat3 nm; mat4 bones[3]; uvec4 flags; } xf;
mat4 pick(int k) {
  mat4 m = mat4(1.0);
  for (int j = 0; j < 3; ++j) { if (j == k) { m = xf.bones[j]; continue; } }
  return m;
}
void main() {
  int k = VID % 3;
  mat4 m = pick(k) * transpose(xf.mvp);
  vec4 p = m * vec4(pos, 1.0);
  vN = normalize(xf.nm * nrm) * inverse(xf.nm);
  vUV = uv * vec2(0.5, -0.5) + 0.5;
  uint f = xf.flags.x;
  if ((f & 1u) != 0u && k > 0 || f >> 2 == 3u) p.xy = -p.yx;
  vId = int(f ^ 7u) << 1 | k;
  bool b = any(greaterThan(p.xyz, vec3(2.0)));
  p.z = b ? clamp(p.z, -1.0, 1.0) : mix(p.z, 0.0, 0.25);
  gl_Position = p;
  gl_PointSize = determinant(m);
}
"""

FRAGMENT = """#version 450
layout(location=0) in vec3 vN;
layout(location=1) in vec2 vUV;
layout(location=2) flat in int vId;
layout(location=0) out vec4 o;
layout(binding=1) uniform sampler2D albedo;
layout(binding=2) uniform samplerCube env;
layout(binding=3) uniform sampler2DShadow sh;
layout(binding=4) uniform sampler3D vol;
struct Light { vec3 dir; vec3 color; };
const Light lights[2] = Light[2](Light(vec3(0,1,0), vec3(1)), Light(vec3(1,0,0), vec3(0.5,0.25,0.125)));
vec3 shade(vec3 n, Light l) { return max(dot(n, l.dir), 0.0) * l.color; }
void main() {
  vec3 n = normalize(vN);
  vec3 c = vec3(0.0);
  int i = 0;
  while (i < 2) { c += shade(n, lights[i]); i++; }
  do { c *= 0.9; } while (c.r > 1.0);
  vec4 t = texture(albedo, vUV, 0.5) + textureGrad(albedo, vUV, dFdx(vUV), dFdy(vUV))
         + texelFetch(albedo, ivec2(vUV * 8.0), 0);
  t += textureGather(albedo, vUV, 1) + texture(env, n) + textureProj(albedo, vec3(vUV, 2.0));
  t.x += texture(sh, vec3(vUV, 0.5)) + textureLod(vol, n, 1.0).y + float(textureSize(albedo, 0).x);
  t.y += fwidth(t.x) + textureOffset(albedo, vUV, ivec2(1, -1)).z;
  switch (vId) { case 0: t *= 2.0; break; case 1: case 2: t += 1.0; break; default: break; }
  if (t.a < 0.01) discard;
  float s = pow(abs(t.x), 2.2) + exp2(t.y) + fract(t.z) + step(0.5, t.w) + smoothstep(0.0, 1.0, t.x)
          + atan(t.y, t.x);
  bvec2 bb = lessThan(vUV, vec2(0.5));
  if (all(bb) || !bb.x) s = -s;
  o = vec4(c * s, t.a) + vec4(isnan(s) ? 1.0 : 0.0, float(bitCount(uint(vId))), intBitsToFloat(vId), 1.0);
}
"""

# odd constants (-0, a subnormal, 1e+30, 1/0), an inout parameter, a fall-through switch with a
# negative case, a uniform block of a struct with a matrix, gl_FragCoord
FRAGMENT_NUMBERS = """#version 450
layout(location=0) in vec4 col;
layout(location=1) in vec2 uv;
layout(location=0) out vec4 o;
layout(binding=1) uniform sampler2D tex;
struct S { vec3 a; float b; mat4 m; };
layout(std140, binding=0) uniform U { S s; vec4 arr[4]; int n; } u;
float f(float x, inout vec2 y) { y += x; return sqrt(x) * 0.5; }
void main() {
  vec4 c = col;
  vec2 q = uv;
  for (int i = 0; i < u.n; i++) { c += u.arr[i] * f(float(i), q); if (c.x > 1e30) break; }
  switch (u.n) { case 1: c *= 2.0; break; case -3: c.y = -0.0; default: c.z = 1.0/0.0; }
  c += texture(tex, q) + textureLod(tex, q, 2.0) * u.s.m;
  c.w = u.s.b + dot(u.s.a, vec3(0.1, 3e-40, 1e10)) + gl_FragCoord.x;
  bool t = true;
  if (t && c.x == 0.0) c = vec4(0.0);
  o = c;
}
"""

SHADERS = {"vertex": ("vertex", VERTEX), "fragment": ("pixel", FRAGMENT), "numbers": ("pixel", FRAGMENT_NUMBERS)}


def spirv_dis(module: bytes) -> str:
    r = subprocess.run([require_tool("spirv-dis"), "-"], input=module, capture_output=True, timeout=60)
    assert r.returncode == 0, r.stderr.decode()
    return r.stdout.decode()


def same_as_spirv_dis(module: bytes) -> None:
    ref = spirv_dis(module)
    ours = disassemble(module)
    if ours != ref:
        import difflib

        diff = "".join(difflib.unified_diff(ref.splitlines(True), ours.splitlines(True), "spirv-dis", "ours", n=1))
        pytest.fail(f"disassembly differs from spirv-dis:\n{diff[:6000]}")


def words_of(*insts: list[int], bound: int = 100, generator: int = sm.GENERATOR) -> bytes:
    words = [sm.MAGIC, sm.VERSION, generator, bound, 0]
    for ins in insts:
        words += ins
    return struct.pack(f"<{len(words)}I", *words)


I = sm.Module.inst  # noqa: E741


@pytest.mark.parametrize("flavour", S.FLAVOURS)
@pytest.mark.parametrize("shader", SHADERS)
def test_glslang_modules(shader, flavour):
    require_tool("glslangValidator")
    stage, source = SHADERS[shader]
    module = S.compile_glsl(source, stage, flavour)
    same_as_spirv_dis(module)
    # the module uses only the opcodes we know (else the test above compared less than it says)
    assert not re.search(r"^ *(%\S+ = )?Op\d", disassemble(module), re.M)


@pytest.mark.parametrize("via", ["glslang", "direct"])
@pytest.mark.parametrize("flavour", S.FLAVOURS)
@pytest.mark.parametrize("effect", ["phong", "normalmap"])
def test_effect_modules(effect, flavour, via):
    from fxc.effect.load import run_frontend

    require_tool("glslangValidator")
    r = run_frontend(str(ROOT / "effects" / f"{effect}.fx"))
    assert r.effect is not None and not r.diagnostics.has_errors, r.diagnostics.render()
    passes = S.compile_effect_spirv(r.effect, flavour, diagnostics=r.diagnostics, check=False, via=via)
    assert passes, r.diagnostics.render(caret=False)
    for sp in passes.values():
        same_as_spirv_dis(sp.vertex)
        same_as_spirv_dis(sp.fragment)


def test_builder_module():
    m = sm.Module()
    m.capability("Shader")
    glsl = m.glsl_std()
    m.memory_model.append(m.inst("OpMemoryModel", 0, 1))
    v4 = m.vector(m.float(), 4)
    out = m.global_variable(m.pointer("Output", v4), "Output", "out.color")
    pos = m.global_variable(m.pointer("Input", v4), "Input")
    m.decorate(out, "Location", 0)
    m.decorate(pos, "BuiltIn", sm.BUILTIN["FragCoord"])
    fn_t = m.function_type(m.void(), [])
    main = m.id()
    m.entry_points.append(m.inst("OpEntryPoint", sm.EXECUTION_MODEL["Fragment"], main, "main", out, pos))
    m.exec_modes.append(m.inst("OpExecutionMode", main, sm.EXECUTION_MODE["OriginUpperLeft"]))
    m.name(main, "main")
    half, one, zero = m.const_float(0.5), m.const_float(1.0), m.const_float(-0.0)
    c = m.const_composite(v4, [half, one, zero, m.const_float(float("inf"))])
    i, u, t = m.const_int(-1), m.const_uint(7), m.const_bool(True)
    null = m.const_null(v4)
    label, x, y, s = m.id(), m.id(), m.id(), m.id()
    m.functions += [
        m.inst("OpFunction", m.void(), main, sm.FUNCTION_CONTROL["None"], fn_t),
        m.inst("OpLabel", label),
        m.inst("OpLoad", v4, x, pos),
        m.inst("OpExtInst", v4, y, glsl, sm.GLSL450["FClamp"], x, null, c),
        m.inst("OpVectorShuffle", v4, s, y, y, 3, 2, 1, 0xFFFFFFFF),
        m.inst("OpStore", out, s),
        m.inst("OpReturn"),
        m.inst("OpFunctionEnd"),
    ]
    del i, u, t
    binary = m.binary()
    same_as_spirv_dis(binary)
    text = disassemble(binary)
    assert "; Generator: Khronos; 0\n" in text
    assert "%out_color = OpVariable %_ptr_Output_v4float Output" in text
    assert "OpDecorate %gl_FragCoord BuiltIn FragCoord" in text
    assert " = OpExtInst %v4float %1 FClamp " in text
    assert "%float_0x1p_128 = OpConstant %float 0x1p+128" in text


def test_numbers_and_names():
    """Literals of every numeric type and the friendly names spirv-dis makes of them and of OpName."""
    types = [
        I("OpTypeInt", 2, 32, 1), I("OpTypeInt", 3, 32, 0), I("OpTypeInt", 4, 8, 1), I("OpTypeInt", 5, 16, 0),
        I("OpTypeInt", 6, 64, 1), I("OpTypeInt", 7, 64, 0), I("OpTypeInt", 8, 7, 1), I("OpTypeFloat", 9, 32),
        I("OpTypeFloat", 10, 16), I("OpTypeFloat", 11, 64), I("OpTypeBool", 12), I("OpTypeVoid", 13),
    ]  # fmt: skip
    consts = [
        (2, [5]), (2, [0xFFFFFFF9]), (3, [0xFFFFFFFF]), (4, [0xFF]), (5, [0xFFFF]), (6, [0xFFFFFFFE, 0xFFFFFFFF]),
        (7, [5, 1]), (8, [0x7F]), (9, [0x00000001]), (9, [0x00800000]), (9, [0x7FC00000]), (9, [0xFF800000]),
        (9, [0x7F800001]), (9, [0x3F800001]), (9, [0x4B800000]), (9, [0x33D6BF95]), (9, [0x80000000]),
        (9, [0xC1200000]), (9, [0x501502F9]), (10, [0x3C00]), (10, [0x3555]), (10, [0x0001]), (10, [0x7C00]),
        (10, [0]), (11, [0x9999999A, 0x3FB99999]), (11, [1, 0]), (11, [0, 0x7FF00000]), (11, [0, 0x80000000]),
    ]  # fmt: skip
    names = [I("OpName", 20, "a.b"), I("OpName", 21, "a.b"), I("OpName", 22, ""), I("OpName", 23, "é x"),
             I("OpName", 24, "a_b"), I("OpName", 25, 'q"\\z'), I("OpName", 26, "gl_Position"),
             I("OpMemberName", 30, 1, "m")]  # fmt: skip
    decorations = [I("OpDecorate", 27, 11, 0), I("OpDecorate", 28, 11, 0), I("OpDecorate", 29, 11, 5)]
    rest = [
        I("OpTypeVector", 30, 9, 4), I("OpTypeMatrix", 31, 30, 4), I("OpTypeArray", 32, 30, 40),
        I("OpTypeRuntimeArray", 33, 9), I("OpTypeStruct", 34, 9, 30), I("OpTypePointer", 35, 7, 34),
        I("OpTypeSampler", 36), I("OpTypeImage", 37, 9, 1, 0, 0, 0, 1, 0), I("OpTypeSampledImage", 38, 37),
        I("OpTypeFunction", 39, 13, 9), I("OpConstant", 3, 40, 4), I("OpConstantTrue", 12, 41),
        I("OpConstantFalse", 12, 42), I("OpUndef", 9, 43), I("OpConstantNull", 30, 44),
        I("OpSource", 2, 450, 45, "line 1\nline \"2\""), I("OpString", 45, "f.glsl"),
    ]  # fmt: skip
    insts = [*names, *decorations, *types, *(I("OpConstant", t, 100 + n, w) for n, (t, w) in enumerate(consts)), *rest]
    binary = words_of(*insts, bound=200)
    same_as_spirv_dis(binary)
    text = disassemble(binary)
    for expected in ["%int_n7 = OpConstant %int -7", "%float_0x1pn149 = OpConstant %float 0x1p-149",
                     "%float_n0 = OpConstant %float -0", "%half_0x1_554pn2 = OpConstant %half 0x1.554p-2",
                     "%double_0_10000000000000001 = ", "OpName %a_b_0 \"a.b\"", "OpName %_ \"\"",
                     "%_struct_34 = OpTypeStruct", "OpDecorate %gl_Position_0 BuiltIn Position",
                     "%_arr_v4float_40 = OpTypeArray %v4float %uint_4"]:  # fmt: skip
        assert expected in text


def test_switch_literals():
    """OpSwitch literals are as wide and as signed as the selector's type."""
    insts = [
        I("OpTypeInt", 2, 32, 1), I("OpTypeInt", 3, 64, 0), I("OpConstant", 2, 4, 1), I("OpConstant", 3, 5, 1, 0),
        I("OpSwitch", 4, 9, 0xFFFFFFFD, 10, 2, 11), I("OpSwitch", 5, 9, [1, 0], 10, [0xFFFFFFFF, 0xFFFFFFFF], 11),
    ]  # fmt: skip
    same_as_spirv_dis(words_of(*insts))
    assert "OpSwitch %ulong_1 %9 1 %10 18446744073709551615 %11" in disassemble(words_of(*insts))


def test_where_spirv_dis_refuses():
    """What we print where spirv-dis rejects the module (the module docstring's list)."""
    known = [I("OpCapability", sm.CAPABILITY["Shader"])]
    unknown_op = [(2 << 16) | 4, *sm.string_words("ab")]  # OpSourceExtension "ab", not in OPCODES
    text = disassemble(words_of(*known, unknown_op))
    assert text.splitlines()[-2:] == ["               OpCapability Shader", "               Op4 25185"]
    text = disassemble(words_of(I("OpExtInstImport", 1, "OpenCL.std"), I("OpExtInst", 2, 3, 1, 17, 4)))
    assert text.splitlines()[-1] == "          %3 = OpExtInst %2 %1 17 %4"
    text = disassemble(words_of(I("OpCapability", 4400), I("OpLoopMerge", 1, 2, 0x401), I("OpExtInstImport", 3, "GLSL.std.450"),
                                I("OpExtInst", 2, 4, 3, 999, 5), I("OpName", 6, b"\xff".decode("latin-1"))))  # fmt: skip
    assert text.splitlines()[-5:-1] == [
        "               OpCapability 4400",
        "               OpLoopMerge %1 %2 Unroll|0x400",
        '          %3 = OpExtInstImport "GLSL.std.450"',
        "          %4 = OpExtInst %2 %3 999 %5",
    ]


@pytest.mark.parametrize(
    "module, message",
    [
        (b"", "shorter than its 5-word header"),
        (words_of()[:-2], "not a whole number of words"),
        (b"\x00" * 20, "magic number"),
        (words_of(I("OpCapability", 1))[:-4], "needs 2 words, 1 left"),
        (words_of([0x00000011]), "word count of 0"),
        (words_of([(1 << 16) | sm.OPCODES["OpTypeInt"]]), "OpTypeInt at word 5 ends before its operands do"),
        (words_of(I("OpTypeInt", 1, 32)), "OpTypeInt at word 5 ends before its operands do"),
        (words_of(I("OpTypeInt", 1, 32, 1, 7)), "OpTypeInt at word 5 has 1 words too many"),
        (words_of([(2 << 16) | sm.OPCODES["OpExtension"], 0x41414141]), "OpExtension at word 5 has a string without its terminating NUL"),
        (words_of([(2 << 16) | sm.OPCODES["OpName"], 1]), "OpName at word 5 ends before its operands do"),
    ],
    ids=["empty", "odd-length", "magic", "truncated", "zero-count", "no-result-id", "short", "long", "string",
         "name"],
)  # fmt: skip
def test_bad_module(module, message):
    with pytest.raises(ValueError) as exc:
        disassemble(module)
    assert message in str(exc.value)
    assert "\n" not in str(exc.value) and str(exc.value).startswith("bad SPIR-V module: ")


def test_big_endian():
    le = S.compile_glsl(FRAGMENT_NUMBERS, "pixel", "vulkan") if _have("glslangValidator") else words_of()
    n = len(le) // 4
    be = struct.pack(f">{n}I", *struct.unpack(f"<{n}I", le))
    assert disassemble(be) == disassemble(le)


def _have(tool: str) -> bool:
    import shutil

    return shutil.which(tool) is not None


def test_deterministic():
    require_tool("glslangValidator")
    module = S.compile_glsl(FRAGMENT, "pixel", "opengl")
    assert disassemble(module) == disassemble(bytes(module))
    code = "import sys; from fxc.back.spirv_text import disassemble; sys.stdout.write(disassemble(sys.stdin.buffer.read()))"
    runs = {
        subprocess.run(
            [sys.executable, "-c", code],
            input=module,
            capture_output=True,
            cwd=ROOT,
            check=True,
            env={"PYTHONHASHSEED": seed, "PYTHONDONTWRITEBYTECODE": "1"},
        ).stdout  # fmt: skip
        for seed in ("1", "2", "3")
    }
    assert runs == {disassemble(module).encode()}
