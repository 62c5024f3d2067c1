"""Reachability over the IR: what a lowered pass emits against what its program declares.

Takes: a `PassModule` (fxc/ir/lower.py) and the checked `Program` it was lowered from.
Gives: `left_out`, the "left out" report of a pass (`PassProgram.report`, `fxc compile
--report`): the defined functions, uniforms, statics and samplers no stage of the module
holds, the struct fields its emitted structs (`StageModule.structs`) drop, and the vertex
outputs no pixel input reads (`PassModule.dropped`).  What to lower in the first place comes
from the checker's call graph (fxc/sema/uses.py): the module holds exactly that, so this is
the one comparison of "emitted" with "declared".
"""

from __future__ import annotations

from ..sema.uses import global_kind
from . import nodes as N

TYPE_CHECKING = False  # typing stays off the run-time path (~4.7 ms to import); mypy reads the block
if TYPE_CHECKING:
    from collections.abc import Collection
    from typing import Any


def emitted_functions(module: N.PassModule) -> set[Any]:
    """The FunctionSymbols some stage of the module holds."""
    return {fn.symbol for sm in module.stages for fn in sm.functions}


def emitted_globals(module: N.PassModule) -> set[Any]:
    """The VarSymbols of the uniforms, samplers, textures and static globals the stages hold."""
    out: set[Any] = set()
    for sm in module.stages:
        out |= {v.symbol for v in (*sm.uniforms, *sm.samplers, *sm.textures)}
        out |= {g.var.symbol for g in sm.statics if g.var.storage == "static"}
    return out


def emitted_structs(module: N.PassModule) -> list[N.Struct]:
    """Each struct some stage emits, once (vertex stage's order first)."""
    seen: dict[int, N.Struct] = {}
    for sm in module.stages:
        for s in sm.structs:
            seen.setdefault(id(s.type), s)
    return list(seen.values())


def left_out(
    program: Any, module: N.PassModule, texture_shader_functions: Collection[Any] = frozenset()
) -> dict[str, list[str]]:
    """What the pass does not use: function signatures, uniforms, statics, samplers, struct
    fields (of the structs the pass emits), varyings (vertex outputs no pixel input reads).
    Functions that only texture shaders reach (`texture_shader_functions`: FunctionSymbols
    evaluated on the CPU when textures are made) are not dead: they are listed under
    "texture_shader_functions" (a key present only then)."""
    funcs = emitted_functions(module)
    globs = emitted_globals(module)
    fn_out: list[str] = []
    cpu: list[str] = []
    for overloads in program.functions.values():
        for f in overloads:
            if f.defined and f not in funcs:
                (cpu if f in texture_shader_functions else fn_out).append(f.signature())
    lists: dict[str, list[str]] = {"uniform": [], "static": [], "sampler": []}
    for name, sym in program.globals.items():
        kind = global_kind(sym)
        if sym not in globs and kind in lists:
            lists[kind].append(name)
    fields = []
    for s in emitted_structs(module):
        kept = {f.name for f in s.fields}
        fields += [f"{s.type.sname}.{f.name}" for f in s.type.fields if f.name not in kept]
    out = {
        "functions": sorted(fn_out),
        "uniforms": sorted(lists["uniform"]),
        "statics": sorted(lists["static"]),
        "samplers": sorted(lists["sampler"]),
        "struct_fields": sorted(fields),
    }
    if cpu:
        out["texture_shader_functions"] = sorted(cpu)
    out["varyings"] = list(module.dropped)
    return out
