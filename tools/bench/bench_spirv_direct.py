#!/usr/bin/env python3
"""Direct SPIR-V benchmark: one cold `fxc compile effects/X.fx -t spirv` process (SPIR-V made
from fxc's IR, fxc/back/spirv_direct.py) against glslangValidator run once per pass stage of the
same effect on our glsl450 GLSL, the SPIR-V a user without fxc would make from hand-written GLSL.

    python tools/bench/bench_spirv_direct.py [--pairs 7] [--quick] [--only EFFECT]... [--no-profile]
                                             [--no-wheel] [--write]
    python tools/bench/bench_spirv_direct.py --profile EFFECT [--pairs 7]

A = `fxc compile effects/X.fx -t spirv -o TMP --no-cache`, the `fxc` command next to this
interpreter (tools/bench/per_effect.fxc_command), every module checked by spirv-val and
disassembled by spirv-dis as the command does by default. The wheel columns time the same
command of a regular install (tools/bench/per_effect.wheel_install: a wheel of this checkout in
a fresh venv, without the editable install's path finder at start-up; `--no-wheel`: not). A0 =
the checkout's command with spirv-val off: fxc has no flag for that, but the direct route skips
validation when spirv-val is not on PATH (fxc.back.spirv.can_validate), so A0 runs with PATH
holding only glslangValidator and spirv-dis (the first is what `compile -t spirv` checks for
before it starts, the second writes the .spvasm files). B = `glslangValidator -G -S vert|frag
-o TMP FILE` once per pass stage (every vertex and fragment shader of every pass, each
shader-array combination a pass of its own, as fxc's glslang route compiles them), FILE being
that stage's glsl450 GLSL (`fxc.back.glsl.compile_pass`), written once to a temporary folder
before the timing. Each pair runs A, the wheel's A, A0 and B back to back, the order reversed
every other pair; wall time and CPU time (user + system from wait4: the process and the
children it waited for, spirv-val included) are recorded; a pair's ratio is A /
B. Figures are the median (min..max) over the pairs; the total row sums one pair's effects
before dividing. One untimed round first writes the .pyc files (bytecode cached, as an
installed package runs); FXC_CACHE_DIR points at a temporary folder, removed afterwards, like
every output.

The in-process columns time `compile_effect_spirv(effect, "opengl", via="direct", check=False)`
against `via="glslang", check=False` on an already-parsed effect (median of the pairs' count of
runs, after one warm-up): the back end alone, without interpreter start-up, imports, front end,
spirv-val or spirv-dis.

`--profile EFFECT` prints where one cold `fxc compile EFFECT -t spirv --no-cache` spends its
wall time instead: interpreter start-up (`python -c pass`), every import the run makes (imported
up front, in the order a real run imports them), then the phases of `fxc.app.cli.main` timed by
wrapping the functions it calls (front end, IR lowering, GLSL generation, direct SPIR-V
emission, spirv-val, spirv-dis, manifest, file writing), the `-X importtime` sum and its
costliest modules, and the top `cProfile` entries of one run; the full run appends that
breakdown for effects/bump.fx to the table (`--no-profile`: not).  `--write` puts the section
into tools/bench/RESULTS.md (replacing its previous one); tools/bench/run.py regenerates it with
everything else.
"""

from __future__ import annotations

import argparse
import io
import json
import os
import pstats
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tools"))
sys.path.insert(0, str(ROOT / "tools" / "bench"))

import batch_check  # noqa: E402
import per_effect  # noqa: E402

HEADING = "## 8. Direct SPIR-V: cold `fxc compile -t spirv` vs `glslangValidator -G` once per stage"
GOAL = 0.25  # fxc cold <= 0.25x glslang once per pass stage (wall and CPU)
STAGE = {"vertex": "vert", "pixel": "frag"}


def spread(xs, scale=1e3, fmt="{:.1f}") -> str:
    return per_effect.spread(xs, scale, fmt)


def pass_stages(path: Path) -> list[tuple[str, str]]:
    """[(vert|frag, glsl450 text)] of every pass stage of the effect, in pass order: what the
    glslang route hands glslangValidator -G (a shader-array pass once per combination)."""
    from fxc.back.glsl import compile_pass
    from fxc.diagnostics import Diagnostics
    from fxc.effect.load import run_frontend

    r = run_frontend(str(path))
    if r.effect is None or r.diagnostics.has_errors:
        raise SystemExit(f"{path.name} does not compile:\n{r.diagnostics.render(caret=False)}")
    out = []
    for t in r.effect.techniques:
        for p in t.passes:
            for c in p.variants():
                d = Diagnostics(r.effect.unit)
                pp = compile_pass(r.effect, t.name, p.name, "glsl450", d, select=c or None)
                if pp is None or not pp.ok:
                    raise SystemExit(f"{path.name} {t.name}/{p.name}: no glsl450\n{d.render(caret=False)}")
                out += [("vert", pp.vertex), ("frag", pp.fragment)]
    return out


def no_val_path(tmp: Path) -> str:
    """A PATH folder holding glslangValidator and spirv-dis only: fxc's direct route finds no
    spirv-val there and skips validation (the one way to turn it off from the command line)."""
    b = tmp / "bin"
    b.mkdir()
    for tool in ("glslangValidator", "spirv-dis"):
        found = shutil.which(tool)
        if found is None:
            raise SystemExit(f"{tool} not found (Debian packages glslang-tools, spirv-tools)")
        (b / tool).symlink_to(found)
    return str(b)


def in_process(path: Path, runs: int) -> tuple[list[float], list[float]]:
    """(direct s per run, glslang s per run) of compile_effect_spirv on the parsed effect,
    check=False, alternating."""
    from fxc.back.spirv import compile_effect_spirv
    from fxc.diagnostics import Diagnostics
    from fxc.effect.load import run_frontend

    eff = run_frontend(str(path)).effect
    ways = ("direct", "glslang")
    for via in ways:  # warm-up, and both routes give every pass
        d = Diagnostics(eff.unit)
        got = compile_effect_spirv(eff, "opengl", diagnostics=d, check=False, via=via)
        if d.has_errors or not got:
            raise SystemExit(f"{path.name} via {via}: {d.render(caret=False)}")
    times: dict = {v: [] for v in ways}
    for i in range(runs):
        for via in ways if i % 2 == 0 else ways[::-1]:
            t0 = time.perf_counter()
            compile_effect_spirv(eff, "opengl", check=False, via=via)
            times[via].append(time.perf_counter() - t0)
    return times["direct"], times["glslang"]


def measure(pairs: int, only=(), wheel: bool = True) -> dict:
    """{"rows": {effect | "total": {"a", "w", "n", "b": [(wall, cpu)], "direct", "glslang": [s],
    "stages": n}}, "fxc": command, "wheel": note} ("a" the checkout's command with spirv-val, "w"
    the same from a wheel in a fresh venv (empty without `wheel` or when it cannot be built),
    "n" the checkout's without spirv-val, "b" glslang per pass stage)."""
    glslang = shutil.which("glslangValidator")
    if glslang is None:
        raise SystemExit("glslangValidator not found (Debian package glslang-tools)")
    if shutil.which("spirv-val") is None:
        raise SystemExit("spirv-val not found (Debian package spirv-tools): the A column validates")
    effects = sorted(p.stem for p in (ROOT / "effects").glob("*.fx"))
    if only:
        unknown = sorted(set(only) - set(effects))
        if unknown:
            raise SystemExit(f"no shipped effect {', '.join(unknown)}")
        effects = [e for e in effects if e in only]
    tmp = Path(tempfile.mkdtemp(prefix="fxc-bench-spv-"))
    try:
        env = per_effect.fxc_env(tmp)
        env.pop("FXC_NO_CACHE")  # the command's own --no-cache says it
        nenv = dict(env, PATH=no_val_path(tmp))
        wfxc, wnote = per_effect.wheel_install(tmp) if wheel else (None, "not timed (--no-wheel)")
        wenv = per_effect.fxc_env(tmp, checkout=False)
        wenv.pop("FXC_NO_CACHE")
        fxc = per_effect.fxc_command()
        if not os.path.isabs(fxc[0]):
            fxc[0] = shutil.which(fxc[0]) or fxc[0]
        ours = {e: fxc + ["compile", f"effects/{e}.fx", "-t", "spirv", "-o", str(tmp / e), "--no-cache"]
                for e in effects}  # fmt: skip
        wours = {e: wfxc + ours[e][len(fxc) :] for e in effects} if wfxc else {}
        theirs, rows = {}, {}
        for e in effects:
            d = tmp / "glsl" / e
            d.mkdir(parents=True)
            cmds = []
            for i, (st, text) in enumerate(pass_stages(ROOT / "effects" / f"{e}.fx")):
                f = d / f"{i:02d}.{st}"
                f.write_text(text, encoding="utf-8")
                cmds.append([glslang, "-G", "-S", st, "-o", str(tmp / "stage.spv"), str(f)])
            theirs[e] = cmds
            rows[e] = {"a": [], "w": [], "n": [], "b": [], "stages": len(cmds)}
        for e in effects:  # warm-up: .pyc files, the page cache
            per_effect.timed(ours[e], env)
            per_effect.timed(ours[e], nenv)
            if wours:
                per_effect.timed(wours[e], wenv)
            per_effect.timed_all(theirs[e])
        for i in range(pairs):
            for e in effects:
                runs = [
                    ("a", lambda e=e: per_effect.timed(ours[e], env)),
                    ("n", lambda e=e: per_effect.timed(ours[e], nenv)),
                    ("b", lambda e=e: per_effect.timed_all(theirs[e])),
                ]
                if wours:
                    runs.insert(1, ("w", lambda e=e: per_effect.timed(wours[e], wenv)))
                for k, f in runs if i % 2 == 0 else runs[::-1]:
                    rows[e][k].append(f())
        for e in effects:
            rows[e]["direct"], rows[e]["glslang"] = in_process(ROOT / "effects" / f"{e}.fx", pairs)
        total: dict = {
            k: [tuple(map(sum, zip(*(rows[e][k][i] for e in effects)))) for i in range(pairs)]
            for k in ("awnb" if wours else "anb")
        }
        total.setdefault("w", [])  # --no-wheel: an empty wheel column, as each effect's
        for k in ("direct", "glslang"):
            total[k] = [sum(rows[e][k][i] for e in effects) for i in range(pairs)]
        total["stages"] = sum(rows[e]["stages"] for e in effects)
        rows["total"] = total
        return {"rows": rows, "fxc": " ".join(fxc), "wheel": wnote}
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def _ratios(r: dict, k: str, i: int) -> list[float]:
    return [x[i] / y[i] for x, y in zip(r[k], r["b"])]


def _cols(r: dict, k: str, f2: str) -> list[str]:
    """wall, CPU, wall ratio, CPU ratio of one fxc command's runs ("n/a" cells without runs)."""
    if not r[k]:
        return ["n/a"] * 4
    w, c = zip(*r[k])
    return [spread(w), spread(c), spread(_ratios(r, k, 0), 1, f2), spread(_ratios(r, k, 1), 1, f2)]


def table(res: dict, pairs: int) -> list[str]:
    f2 = "{:.2f}"
    rows = res["rows"]
    out = [
        "| effect | pass stages | glslang wall ms | glslang CPU ms | fxc wall ms | fxc CPU ms | wall ratio | "
        "CPU ratio | wheel fxc wall ms | wheel CPU ms | wheel wall ratio | wheel CPU ratio | fxc no-val wall ms | "
        "no-val CPU ms | no-val wall ratio | no-val CPU ratio | in-process direct ms | in-process glslang ms | "
        "direct / glslang |",
        "|---|" + "---:|" * 18,
    ]
    over: dict = {"a": [], "w": [], "n": []}
    for e, r in rows.items():
        bw, bc = zip(*r["b"])
        ip = [x / y for x, y in zip(r["direct"], r["glslang"])]
        label = f"**all {len(rows) - 1} effects**" if e == "total" else f"{e}.fx"
        cells = [label, str(r["stages"]), spread(bw), spread(bc)]
        cells += _cols(r, "a", f2) + _cols(r, "w", f2) + _cols(r, "n", f2)
        cells += [spread(r["direct"]), spread(r["glslang"]), spread(ip, 1, f2)]
        out.append("| " + " | ".join(cells) + " |")
        for k in over:
            if r[k] and max(statistics.median(_ratios(r, k, i)) for i in (0, 1)) > GOAL:
                over[k].append(e)
    which = {"a": "the checkout's command", "w": "the wheel's", "n": "without spirv-val"}
    out += [
        "",
        f"{pairs} pairs; ratio = fxc / glslang of each pair, median (min..max); goal <= {GOAL} (wall and CPU) "
        f"against glslang once per pass stage. Above it (wall or CPU): "
        + "; ".join(f"{which[k]}: {', '.join(over[k]) or 'none'}" for k in over if rows["total"][k])
        + f". Wheel: {res['wheel']}.",
    ]
    return out


def section(pairs: int, only=(), profile_effect: str | None = "effects/bump.fx", wheel: bool = True) -> list[str]:
    """The RESULTS.md section: heading, what it times, the table, then (unless None) the
    breakdown of one cold compile of `profile_effect`."""
    load0 = os.getloadavg()[0]
    res = measure(pairs, only, wheel)
    load = f"load average {load0:.1f} before, {os.getloadavg()[0]:.1f} after ({os.cpu_count()} CPUs)"
    prof = ["", "### Where the cold time goes", ""] + profile(profile_effect, pairs) if profile_effect else []
    return (
        [
            HEADING,
            "",
            f"Measured {time.strftime('%Y-%m-%d %H:%M')} by `python tools/bench/bench_spirv_direct.py"
            f"{f' --pairs {pairs}' if pairs != 7 else ''}`. A = one `{res['fxc'].replace(str(ROOT) + '/', '')} "
            f"compile effects/X.fx -t spirv -o TMP --no-cache` process (SPIR-V straight from the IR, every "
            f"distinct module through spirv-val side by side, the .spvasm from fxc's own disassembler, as the "
            f"command does by default); wheel = the same "
            f"command of a wheel of this checkout installed in a fresh venv (a user's `pip install`: no "
            f"editable-install path finder at start-up); no-val = the checkout's "
            f"command with no spirv-val on PATH (fxc has no flag to skip validation; the direct route "
            f"skips it when spirv-val is missing); B = one `glslangValidator -G -S vert|frag` process per "
            f"pass stage on our glsl450 GLSL of that stage, written to files before the timing. Wall and "
            f"CPU (user + sys of the process and its waited-for children) of each; paired runs in "
            f'alternating order, bytecode cached. In-process: `compile_effect_spirv(effect, "opengl", '
            f'check=False)` `via="direct"` vs `via="glslang"` on a parsed effect, back end only; {load}.',
            "",
        ]
        + table(res, pairs)
        + prof
    )


# ----------------------------------------------------------------------------- profile
_MODS = r"""
import sys, json
sys.argv = ["fxc"] + sys.argv[1:]
import gc; gc.disable()
from fxc.app.cli import main
main()
print("\n@@MODS@@" + json.dumps([m for m in sys.modules if m != "__main__"]))
"""

_PROBE = r"""
import sys, time
w0 = time.perf_counter()
import json, importlib, resource
mods = json.loads(open(sys.argv[1]).read())
sys.argv = ["fxc"] + sys.argv[2:]
import gc; gc.disable()  # as fxc.app.cli.run does for `compile`
for m in mods:
    try:
        importlib.import_module(m)
    except Exception:
        pass
w_imp = time.perf_counter() - w0
acc = {}
def wrap(obj, name, key):
    f = getattr(obj, name)
    def w(*a, **k):
        t = time.perf_counter()
        try:
            return f(*a, **k)
        finally:
            acc[key] = acc.get(key, 0.0) + time.perf_counter() - t
    setattr(obj, name, w)
import fxc.effect.load as L, fxc.back.glsl as G, fxc.back.spirv as S, fxc.back.spirv_direct as SD
import fxc.app.compile as C
wrap(L, "run_frontend", "front")
wrap(SD, "compile_pass_gen", "gen")
wrap(G.PassGen, "generate", "glsl")
wrap(G, "lower_pass", "lower")
wrap(SD, "stage_module", "emit")
wrap(S, "validate", "val")
wrap(S, "disassemble", "dis")
wrap(C, "render_spirv_outputs", "render")
wrap(C, "write_files", "write")
from fxc.app.cli import main
t = time.perf_counter()
rc = main()
acc["main"] = time.perf_counter() - t
acc["imports"] = w_imp
ch = resource.getrusage(resource.RUSAGE_CHILDREN)
acc["children_cpu"] = ch.ru_utime + ch.ru_stime
print("\n@@PHASES@@" + json.dumps(acc))
"""

_IMPORT_LINE = re.compile(r"^import time:\s+(\d+) \|\s+(\d+) \|( *)(\S+)")


def _group(mod: str) -> str:
    """fxc.back.spirv_direct -> fxc.back; json.decoder -> json."""
    parts = mod.split(".")
    return ".".join(parts[:2]) if parts[0] == "fxc" else parts[0]


def profile(effect: str, runs: int) -> list[str]:
    """The RESULTS.md breakdown of one cold `fxc compile EFFECT -t spirv --no-cache`."""
    py = sys.executable
    with tempfile.TemporaryDirectory(prefix="fxc-prof-spv-") as t:
        tmp = Path(t)
        env = per_effect.fxc_env(tmp)
        env.pop("FXC_NO_CACHE")
        args = ["compile", effect, "-t", "spirv", "-o", str(tmp / "out"), "--no-cache"]
        fxc = per_effect.fxc_command()
        for _ in range(2):  # .pyc files
            subprocess.run(fxc + args, check=True, capture_output=True, cwd=ROOT, env=env)
        p = subprocess.run([py, "-c", _MODS, *args], check=True, capture_output=True, text=True, cwd=ROOT, env=env)
        mods = p.stdout.split("@@MODS@@")[1]
        (tmp / "mods.json").write_text(mods, encoding="utf-8")
        whole, bare, phases, imps = [], [], [], []
        for _ in range(runs):
            whole.append(per_effect.timed(fxc + args, env))
            bare.append(per_effect.timed([py, "-c", "pass"], env))
            p = subprocess.run(
                [py, "-c", _PROBE, str(tmp / "mods.json"), *args], check=True, capture_output=True, text=True,
                cwd=ROOT, env=env,
            )  # fmt: skip
            phases.append(json.loads(p.stdout.split("@@PHASES@@")[1]))
            p = subprocess.run(
                [py, "-X", "importtime", "-m", "fxc", *args], check=True, capture_output=True, text=True,
                cwd=ROOT, env=env,
            )  # fmt: skip
            imps.append([m.groups() for m in map(_IMPORT_LINE.match, p.stderr.splitlines()) if m])
        code = f"import sys; sys.argv = {['fxc', *args]!r}; from fxc.app.cli import main; main()"
        p = subprocess.run(
            [py, "-c", "import cProfile, sys; cProfile.run(sys.argv[1], sys.argv[2])", code, str(tmp / "prof")],
            check=True, capture_output=True, text=True, cwd=ROOT, env=env,
        )  # fmt: skip
        st = pstats.Stats(str(tmp / "prof"), stream=io.StringIO())
        prows = _pstats_rows(st)
        tot_lines = sorted(prows, key=lambda r: -r[2])[:14]
        cum_lines = sorted(prows, key=lambda r: -r[3])
        total_tt = st.total_tt
    med = statistics.median
    ph = {k: med(r[k] for r in phases) for k in phases[0]}
    w_bare, c_bare = med(w for w, _ in bare), med(c for _, c in bare)
    w_all, c_all = med(w for w, _ in whole), med(c for _, c in whole)
    gen_other = ph.get("gen", 0) - ph.get("glsl", 0)
    glsl_text = ph.get("glsl", 0) - ph.get("lower", 0)
    render_other = ph.get("render", 0) - ph.get("dis", 0)
    back_rest = ph["main"] - sum(ph.get(k, 0) for k in ("front", "gen", "emit", "val", "render", "write"))
    ms = lambda x: f"{x * 1e3:.1f}"  # noqa: E731
    out = [
        f"Where one cold `fxc compile {effect} -t spirv --no-cache` spends its wall time (median of {runs} "
        f"runs each; `python tools/bench/bench_spirv_direct.py --profile {effect}`). Whole process: wall "
        f"{ms(w_all)} ms, CPU {ms(c_all)} ms (children included).",
        "",
        "| phase | wall ms | share |",
        "|---|---:|---:|",
    ]
    items = [
        ("interpreter start-up (`python -c pass`)", w_bare),
        ("imports (every module the run imports, in its order)", ph["imports"]),
        ("front end (`run_frontend`: preprocess, parse, check, effect model)", ph.get("front", 0)),
        ("IR lowering (`lower_pass`)", ph.get("lower", 0)),
        (
            "GLSL text and reflection (`PassGen.generate` less lowering, `compile_pass_gen`'s rest)",
            glsl_text + gen_other,
        ),
        ("direct SPIR-V emission (`stage_module`)", ph.get("emit", 0)),
        ("spirv-val subprocesses (`validate`, one per module, in turn)", ph.get("val", 0)),
        ("spirv-dis subprocesses (`disassemble` for the .spvasm files, in turn)", ph.get("dis", 0)),
        ("manifest (`render_spirv_outputs` less spirv-dis)", render_other),
        ("file writing (`write_files`)", ph.get("write", 0)),
        ("rest of `cli.main` (argument parsing, tool look-up, reporting)", back_rest),
    ]
    accounted = sum(v for _, v in items)
    out += [f"| {k} | {ms(v)} | {v / accounted:.0%} |" for k, v in items]
    out += [
        f"| **sum** (the whole `fxc compile` process, timed apart: {ms(w_all)}) | {ms(accounted)} | 100% |",
        "",
        f"Children's CPU (spirv-val, spirv-dis): {ms(ph['children_cpu'])} ms; interpreter start-up CPU "
        f"{ms(c_bare)} ms.",
        "",
    ]
    # -X importtime: per module self time, median over the runs
    per: dict = {}
    for run in imps:
        for self_us, cum_us, indent, name in run:
            per.setdefault(name, []).append((int(self_us), int(cum_us), len(indent)))
    sums = [sum(int(x[0]) for x in run) for run in imps]
    groups: dict = {}
    for name, v in per.items():
        groups[_group(name)] = groups.get(_group(name), 0) + med(x[0] for x in v)
    top_groups = sorted(groups.items(), key=lambda kv: -kv[1])[:10]
    top_mods = sorted(((med(x[0] for x in v), name) for name, v in per.items()), reverse=True)[:10]
    top_cum = sorted(((med(x[1] for x in v), name) for name, v in per.items()), reverse=True)[:10]
    out += [
        f"`python -X importtime -m fxc compile ...`: {len(per)} modules, self times sum to {med(sums) / 1e3:.1f} ms "
        f"(median of {runs}; importtime's own overhead included). Costliest packages (self time summed), "
        "modules (self time) and modules with what they import (cumulative; `site` and the editable finder "
        "belong to interpreter start-up):",
        "",
        "| package | self ms | | module | self ms | | module | cumulative ms |",
        "|---|---:|---|---|---:|---|---|---:|",
    ]
    for (g, gv), (mv, m), (cv, c) in zip(top_groups, top_mods, top_cum):
        out.append(f"| {g} | {gv / 1e3:.1f} | | {m} | {mv / 1e3:.1f} | | {c} | {cv / 1e3:.1f} |")
    out += [
        "",
        f"cProfile of one run (profiler overhead inflates the Python parts; total {total_tt * 1e3:.0f} ms): "
        "top by own time, then the fxc functions with the most cumulative time.",
        "",
        "| function (own time) | calls | tottime ms | cumtime ms |",
        "|---|---:|---:|---:|",
    ]
    out += [f"| `{fn}` | {nc} | {tt:.1f} | {ct:.1f} |" for fn, nc, tt, ct in tot_lines]
    out += ["", "| function (cumulative) | calls | tottime ms | cumtime ms |", "|---|---:|---:|---:|"]
    fx = [r for r in cum_lines if "fxc/" in r[0] and "<module>" not in r[0]][:12]
    out += [f"| `{fn}` | {nc} | {tt:.1f} | {ct:.1f} |" for fn, nc, tt, ct in fx]
    return out


def _pstats_rows(st: pstats.Stats) -> list[tuple[str, str, float, float]]:
    """(function, calls, tottime ms, cumtime ms) of every profiled function, paths made short."""
    rows = []
    for (file, line, name), (cc, nc, tt, ct, _) in st.stats.items():  # type: ignore[attr-defined]
        file = re.sub(r"^.*/lib/python3\.\d+/", "", file.replace(str(ROOT) + "/", ""))
        fn = f"{file}:{line}({name})" if file != "~" else name
        calls = f"{nc}/{cc}" if nc != cc else str(nc)
        rows.append((fn, calls, tt * 1e3, ct * 1e3))
    return rows


def write_section(lines: list[str], path: Path) -> None:
    batch_check.write_section(lines, path, HEADING)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description="cold fxc compile -t spirv per shipped effect vs glslang -G per stage")
    ap.add_argument("--pairs", type=int, default=None, help="paired runs (default 7, 3 with --quick)")
    ap.add_argument("--quick", action="store_true", help="3 pairs (with --profile: 3 runs)")
    ap.add_argument("--only", action="append", default=[], metavar="EFFECT", help="only this effect (file stem)")
    ap.add_argument("--profile", metavar="EFFECT", help="only the breakdown of one cold compile of EFFECT")
    ap.add_argument("--no-profile", action="store_true", help="the table without the bump.fx breakdown")
    ap.add_argument("--write", action="store_true", help="put the section into tools/bench/RESULTS.md")
    ap.add_argument("--no-wheel", action="store_true", help="time only the checkout's command, not a wheel install")
    args = ap.parse_args(argv)
    pairs = args.pairs or (3 if args.quick else 7)
    if args.profile:
        print("\n".join(profile(args.profile, pairs)))
    else:
        lines = section(pairs, args.only, None if args.no_profile else "effects/bump.fx", not args.no_wheel)
        print("\n".join(lines))
        if args.write:
            write_section(lines, ROOT / "tools" / "bench" / "RESULTS.md")
            print("wrote tools/bench/RESULTS.md", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
