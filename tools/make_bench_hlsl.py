#!/usr/bin/env python3
"""Write tools/bench_data/<effect>/<stage>.hlsl: every shader stage of every shipped effect as
the plain HLSL a user without fxc would hand to `glslangValidator -D -V` (its HLSL front end
reads no effect files), for the per-effect benchmark in tools/bench/per_effect.py.

    python tools/make_bench_hlsl.py [--check]

A stage is a distinct (entry point, bound `uniform` arguments) pair of the effect's passes; one
used by several passes is written once, as a user would compile it once.  Each file holds what
that stage uses, in source order: the structs its code names, the globals it reaches (uniforms
keep their type and default; `sampler_state` samplers become plain `sampler2D`/`samplerCUBE`
declarations; textures, annotations and FX Composer semantics go), and its functions printed by
fxc's own printer.  The entry point's bound `uniform` parameters leave its signature and become
`#define`s around it (`#define Dir float2(1.0, 0.0)`), which is how one writes a specialised
shader without an effect framework.  The first lines say how the file is compiled; the
benchmark and tests/test_bench_hlsl.py read them from there.

The files are checked in (the benchmark needs no fxc internals to find its inputs); rerun this
after changing a shipped effect, `--check` says whether the checked-in files are current.
"""
from __future__ import annotations

import argparse
import json
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from fxc.effect.load import run_frontend  # noqa: E402
from fxc.front.syntax import ast as A  # noqa: E402
from fxc.front.syntax.printer import print_fx  # noqa: E402
from fxc.sema import uses as reach  # noqa: E402

OUT = ROOT / "tools" / "bench_data"
GLSLANG_STAGE = {"vertex": "vert", "pixel": "frag"}
_IDENT = re.compile(r"[A-Za-z_]\w*")
HEADER = re.compile(r"// glslangValidator (-D -V -S (\w+) -e (\w+)) \S+\n")
# the second line's "(PROFILE; Tech/Pass, Tech/Pass) as plain HLSL,": the passes that compile the stage
USED_BY = re.compile(r"\((\w+); ([\w/, ]+)\) as plain HLSL,$")


def stages_of(effect) -> list[tuple[str, object, list[str]]]:
    """(stage, EntryPoint, ["technique/pass", ...]) per distinct (stage, entry, bound args)."""
    seen: dict = {}
    for tech in effect.techniques:
        for p in tech.passes:
            for stage, ep in p.shaders.items():
                if stage not in GLSLANG_STAGE:
                    raise SystemExit(f"{effect.path}: no glslang stage for {stage} shaders")
                key = (stage, ep.function, json.dumps([(b.param, b.value) for b in ep.bound_args]))
                seen.setdefault(key, (stage, ep, []))[2].append(f"{tech.name}/{p.name}")
    return list(seen.values())


def arg_text(b) -> str:
    """The HLSL a bound argument stands for: a literal of its type, or the global it names."""
    v = b.value
    if isinstance(v, dict):
        if "expression" in v:
            return f"({v['expression']})"
        return next(v[k] for k in ("sampler", "texture", "param", "static") if k in v)

    def lit(x) -> str:
        if isinstance(x, bool):
            return "true" if x else "false"
        return repr(float(x)) if isinstance(x, float) else str(x)
    if isinstance(v, list):
        flat = []
        stack = [v]
        while stack:  # row-major flattening of nested lists (matrices)
            x = stack.pop(0)
            if isinstance(x, list):
                stack[:0] = x
            else:
                flat.append(x)
        return f"{b.type}({', '.join(lit(x) for x in flat)})"
    return lit(v)


def _plain_global(decl: A.VarDecl, d: A.Declarator) -> A.VarDecl:
    """One declarator of a global as plain HLSL: no annotations, semantic or register; a
    sampler loses its `sampler_state` block (the application binds the texture and states)."""
    sampler = decl.type.name.lower().startswith("sampler")
    init = None if sampler or isinstance(d.init, A.SamplerStateBlock) else d.init
    if sampler and decl.type.name.lower() == "sampler":
        decl_type = A.TypeRef(name="sampler2D")
    else:
        decl_type = decl.type
    mods = [m for m in decl.modifiers if m != "uniform"]
    return A.VarDecl(modifiers=mods, type=decl_type,
                     declarators=[A.Declarator(name=d.name, array_dims=d.array_dims, init=init)])


def _entry_decl(fn: A.FunctionDecl, bound: set) -> A.FunctionDecl:
    params = [p for p in fn.params if p.name not in bound]
    return A.FunctionDecl(modifiers=fn.modifiers, return_type=fn.return_type, name=fn.name, params=params,
                          semantic=fn.semantic, body=fn.body, attributes=fn.attributes)


def stage_hlsl(fe, stage: str, ep, used_by: list[str], rel: str) -> str:
    reached = reach.compute(fe.program, {stage: ep})
    funcs = {id(f.decl) for f in reached.functions[stage] if f.decl is not None}  # nodes compare by value
    globs = reached.globals[stage]
    structs = {d.name: d for d in fe.ast.decls if isinstance(d, A.StructDecl)}
    bound = {b.param for b in ep.bound_args}

    parts: list = []  # (kind, node) in source order
    for d in fe.ast.decls:
        if isinstance(d, A.FunctionDecl) and id(d) in funcs and d.body is not None:
            parts.append(("entry" if d.name == ep.function else "fn", d))
        elif isinstance(d, A.VarDecl):
            for dd in d.declarators:
                if dd.symbol in globs:
                    parts.append(("var", _plain_global(d, dd)))
        elif isinstance(d, A.StructDecl):
            parts.append(("struct", d))
        elif isinstance(d, (A.Typedef, A.BufferDecl)):
            raise SystemExit(f"{rel}: {type(d).__name__} at top level is not handled")

    # the structs the emitted code names, and the structs their fields name (to a fixed point)
    text_of = {id(n): print_fx(A.TranslationUnit(decls=[_entry_decl(n, bound) if k == "entry" else n]))
               for k, n in parts}
    named = set()
    for k, n in parts:
        if k != "struct":
            named |= set(_IDENT.findall(text_of[id(n)]))
    todo = [s for s in named if s in structs]
    while todo:
        s = todo.pop()
        for t in _IDENT.findall(text_of[id(structs[s])]):
            if t in structs and t not in named:
                named.add(t)
                todo.append(t)

    what = "vertex shader" if stage == "vertex" else "pixel shader"
    args = ", ".join(f"{b.param} = {arg_text(b)}" for b in ep.bound_args)
    out = [f"// glslangValidator -D -V -S {GLSLANG_STAGE[stage]} -e {ep.function} {rel}",
           f"// The {what} {ep.function}({args}) of effects/{rel.split('/')[0]}.fx ({ep.profile}; "
           f"{', '.join(used_by)}) as plain HLSL,",
           "// written by tools/make_bench_hlsl.py.", ""]
    # the entry point last: its bound arguments may name globals declared after it (Quad.fxh's
    # ScreenQuadVS2 bound to the effect's own texel offsets)
    parts.sort(key=lambda kn: kn[0] == "entry")
    prev = None
    for k, n in parts:
        if k == "struct" and n.name not in named:
            continue
        if prev == "var" and k != "var":
            out.append("")  # a blank line between the globals and a block, none between globals
        prev = k
        if k == "entry" and bound:
            out += [f"#define {b.param} {arg_text(b)}" for b in ep.bound_args]
            out.append(text_of[id(n)].rstrip("\n"))
            out += [f"#undef {b.param}" for b in ep.bound_args]
        else:
            out.append(text_of[id(n)].rstrip("\n"))
        if k != "var":
            out.append("")
    while out[-1] == "":
        out.pop()
    return "\n".join(out) + "\n"


def generate() -> dict[Path, str]:
    files: dict[Path, str] = {}
    for fx in sorted((ROOT / "effects").glob("*.fx")):
        fe = run_frontend(str(fx))
        if not fe.ok:
            raise SystemExit(f"{fx}: does not compile:\n{fe.diagnostics}")
        stages = stages_of(fe.effect)
        count: dict = {}
        for _, ep, _ in stages:
            count[ep.function] = count.get(ep.function, 0) + 1
        nth: dict = {}
        for stage, ep, used_by in stages:
            name = ep.function
            if count[name] > 1:
                nth[name] = nth.get(name, 0) + 1
                name = f"{name}_{nth[name]}"
            rel = f"{fx.stem}/{name}.hlsl"
            files[OUT / rel] = stage_hlsl(fe, stage, ep, used_by, rel)
    return files


def stage_files(folder: Path = OUT) -> dict[str, list[tuple[Path, list[str]]]]:
    """effect stem -> [(file, glslang arguments before the file name)], from the files' first lines."""
    out: dict = {}
    for sub in sorted(p for p in folder.iterdir() if p.is_dir()):
        for f in sorted(sub.glob("*.hlsl")):
            m = HEADER.match(f.read_text(encoding="utf-8"))
            if m is None:
                raise SystemExit(f"{f}: no '// glslangValidator -D -V -S STAGE -e ENTRY' first line")
            out.setdefault(sub.name, []).append((f, m.group(1).split()))
    return out


def pass_stages(folder: Path = OUT) -> dict[str, list[tuple[Path, list[str], list[str]]]]:
    """effect stem -> [(file, glslang arguments, ["technique/pass", ...])]: stage_files() with the
    passes whose `compile` each file stands for (from its second line), one glslang run per pass
    stage for a user who compiles every pass's shaders as the effect lists them."""
    out: dict = {}
    for effect, files in stage_files(folder).items():
        for f, args in files:
            m = USED_BY.search(f.read_text(encoding="utf-8").splitlines()[1])
            if m is None:
                raise SystemExit(f"{f}: no '(PROFILE; Technique/Pass, ...) as plain HLSL,' on its second line")
            out.setdefault(effect, []).append((f, args, m.group(2).split(", ")))
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--check", action="store_true", help="only say whether the checked-in files are current")
    args = ap.parse_args(argv)
    files = generate()
    existing = {p for sub in OUT.iterdir() if sub.is_dir() for p in sub.glob("*.hlsl")}
    stale = sorted(str(p.relative_to(ROOT)) for p in existing - set(files))
    changed = sorted(str(p.relative_to(ROOT)) for p, t in files.items()
                     if not p.exists() or p.read_text(encoding="utf-8") != t)
    if args.check:
        for p in changed + stale:
            print(f"out of date: {p}")
        return 1 if changed or stale else 0
    for p, t in files.items():
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(t, encoding="utf-8")
    for p in stale:
        (ROOT / p).unlink()
    print(f"{len(files)} stage files for {len({p.parent for p in files})} effects "
          f"({len(changed)} written, {len(stale)} removed)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
