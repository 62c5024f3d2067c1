#!/usr/bin/env python3
"""Per-effect benchmark: one cold `fxc compile effects/X.fx` process against glslangValidator
run once per shader stage of the same effect, on the plain HLSL a user without fxc would write
(tools/bench_data/<effect>/<stage>.hlsl, one file per distinct stage, written by
tools/make_bench_hlsl.py).

    python tools/bench/per_effect.py [--pairs 15] [--quick] [--only EFFECT]...

A = `fxc compile effects/X.fx -o TMP` with FXC_NO_CACHE=1 (every stage runs; the default
target, GLSL 330 for every pass), the `fxc` command next to this interpreter (`python -m fxc`
where there is none).  B = `glslangValidator -D -V -S vert|frag -e ENTRY -o TMP FILE` once per
pass stage: every `compile` in every pass of every technique is one glslang run, as a user
compiling each pass's shaders would (phong.fx: 2 passes x 2 stages = 4 runs; a stage file used
by several passes runs once for each).  The stricter column D counts a distinct (stage, entry,
bound arguments) once, for a user who notices the shared stages (phong.fx: 3): it is the sum of
the first run of each stage file within the same B sequence, so both come from the same runs.
(HLSL to SPIR-V: the nearest thing glslang makes to a compiled shader; without -V it only
parses.)  Each pair runs A and B back to back, in alternating order; each process's wall time
and CPU time (user + system, from wait4) are recorded; a pair's ratio is A / B (and A / D).
Figures are the median (min..max) over the pairs.  The total row sums a round's effects before
dividing.  The secondary row is the old single-stage comparison: the same A for phong.fx
against one glslang run on tools/bench_data/phong_ps.hlsl.

One untimed round first writes the .pyc files (bytecode cached, as an installed package runs);
FXC_CACHE_DIR points at a temporary folder, removed afterwards, like every output.
"""
from __future__ import annotations

import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))

from make_bench_hlsl import pass_stages  # noqa: E402

SINGLE = ROOT / "tools" / "bench_data" / "phong_ps.hlsl"


def fxc_command() -> list[str]:
    """The command a user runs: the `fxc` script installed next to this interpreter."""
    exe = shutil.which("fxc", path=str(Path(sys.executable).parent))
    return [exe] if exe else [sys.executable, "-m", "fxc"]


def fxc_env(tmp: Path, checkout: bool = True) -> dict:
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONDONTWRITEBYTECODE", "FXC_DEBUG", "PYTHONPATH")}
    if checkout:
        env["PYTHONPATH"] = str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", "")
    env["FXC_CACHE_DIR"] = str(tmp / "cache")
    env["FXC_NO_CACHE"] = "1"
    return env


def wheel_install(tmp: Path) -> tuple[list[str] | None, str]:
    """(the `fxc` command of a regular install of this checkout, or None; a note): the wheel,
    built offline from a copy of the packaged folders, installed into a fresh venv without pip.
    A development venv's `pip install -e .` adds a path finder that every interpreter start
    imports (pathlib, re, urllib.parse: ~15 ms of CPU); a user's `pip install` does not."""
    import venv
    src = tmp / "src"
    for name in ("pyproject.toml", "README.md", "bin", "fxc", "grammar", "effects"):
        if (ROOT / name).is_dir():
            shutil.copytree(ROOT / name, src / name, ignore=shutil.ignore_patterns("__pycache__"))
        elif (ROOT / name).exists():
            src.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / name, src / name)
    pip = [sys.executable, "-m", "pip"]
    p = subprocess.run(pip + ["wheel", "-q", "--no-deps", "--no-build-isolation", "--no-index", "-w",
                              str(tmp / "wheel"), str(src)], capture_output=True, text=True)
    wheels = list((tmp / "wheel").glob("fxc-*.whl"))
    if p.returncode != 0 or not wheels:
        return None, "wheel build failed: " + (p.stderr.strip().splitlines() or ["?"])[-1]
    venv.create(tmp / "venv", with_pip=False)
    py = tmp / "venv" / "bin" / "python"
    p = subprocess.run(pip + ["--python", str(py), "install", "-q", "--no-deps", "--no-index", str(wheels[0])],
                       capture_output=True, text=True)
    if p.returncode != 0:
        return None, "wheel install failed: " + (p.stderr.strip().splitlines() or ["?"])[-1]
    exe = shutil.which("fxc", path=str(py.parent))
    how = "fxc" if exe else "python -m fxc"
    return ([exe] if exe else [str(py), "-m", "fxc"]), f"`{how}` of the wheel in a fresh venv"


def timed(cmd: list[str], env=None) -> tuple[float, float]:
    """(wall s, CPU s: user + system of the child) of one run of `cmd`; exits on failure."""
    t0 = time.perf_counter()
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, cwd=ROOT, env=env)
    _, status, usage = os.wait4(p.pid, 0)
    wall = time.perf_counter() - t0
    err = p.stderr.read()
    p.stderr.close()
    p.returncode = os.waitstatus_to_exitcode(status)
    if p.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} failed ({p.returncode}): {err.decode(errors='replace')[-2000:]}")
    return wall, usage.ru_utime + usage.ru_stime


def timed_all(cmds: list[list[str]], env=None) -> tuple[float, float]:
    wall = cpu = 0.0
    for c in cmds:
        w, c_ = timed(c, env)
        wall += w
        cpu += c_
    return wall, cpu


def timed_pass_stages(cmds: list[tuple[list[str], bool]]) -> tuple[tuple[float, float], tuple[float, float]]:
    """((wall, CPU) of every run, (wall, CPU) of the runs marked first of their stage file)."""
    every, first = [0.0, 0.0], [0.0, 0.0]
    for cmd, is_first in cmds:
        w, c = timed(cmd)
        every[0] += w
        every[1] += c
        if is_first:
            first[0] += w
            first[1] += c
    return (every[0], every[1]), (first[0], first[1])


def spread(xs, scale=1e3, fmt="{:.1f}") -> str:
    f = fmt.format
    return f"{f(statistics.median(xs) * scale)} ({f(min(xs) * scale)}..{f(max(xs) * scale)})"


def measure(pairs: int, only=(), wheel: bool = True) -> dict:
    """{"rows": {row: {"a": [(wall, cpu)], "w": [...], "b": [...], "d": [...], "passes": n,
    "stages": m}}, "notes": [...]} with rows per effect, "total" and "single" (phong.fx against
    phong_ps.hlsl alone); "a" is the checkout's command, "w" the wheel's (empty without
    `wheel`), "b" glslang once per pass stage (n runs), "d" once per distinct stage (m runs)."""
    glslang = shutil.which("glslangValidator")
    if glslang is None:
        raise SystemExit("glslangValidator not found (Debian package glslang-tools)")
    stages = pass_stages()
    effects = sorted(p.stem for p in (ROOT / "effects").glob("*.fx"))
    missing = [e for e in effects if e not in stages]
    if missing:
        raise SystemExit(f"no stage files for {', '.join(missing)}: run tools/make_bench_hlsl.py")
    if only:
        unknown = sorted(set(only) - set(effects))
        if unknown:
            raise SystemExit(f"no shipped effect {', '.join(unknown)}")
        effects = [e for e in effects if e in only]
    tmp = Path(tempfile.mkdtemp(prefix="fxc-bench-"))
    try:
        env, wenv = fxc_env(tmp), fxc_env(tmp, checkout=False)
        fxc = fxc_command()
        notes = [f"checkout: `{' '.join(fxc)}` (this interpreter's environment, the checkout first on PYTHONPATH)"]
        wfxc = None
        if wheel:
            wfxc, note = wheel_install(tmp)
            notes.append("regular install: " + note)
        ours = {e: fxc + ["compile", f"effects/{e}.fx", "-o", str(tmp / e)] for e in effects}
        wours = {e: wfxc + ["compile", f"effects/{e}.fx", "-o", str(tmp / e)] for e in effects} if wfxc else {}
        # every pass stage in turn; a file's first run is its distinct stage's
        theirs = {e: [([glslang, *args, "-o", str(tmp / "stage.spv"), str(f)], i == 0)
                      for f, args, used_by in stages[e] for i in range(len(used_by))] for e in effects}
        single = [[glslang, "-D", "-V", "-S", "frag", "-e", "main", "-o", str(tmp / "ps.spv"), str(SINGLE)]]
        rows = {e: {"a": [], "w": [], "b": [], "d": [], "passes": len(theirs[e]), "stages": len(stages[e])}
                for e in effects}
        rows["single"] = {"a": [], "w": [], "b": [], "d": [], "passes": 1, "stages": 1}
        for e in effects:  # warm-up: .pyc files, the page cache
            timed(ours[e], env)
            if wours:
                timed(wours[e], wenv)
            timed_pass_stages(theirs[e])
        for i in range(pairs):
            for e in effects:
                runs = [("a", lambda e=e: timed(ours[e], env)), ("bd", lambda e=e: timed_pass_stages(theirs[e]))]
                if wours:
                    runs.insert(1, ("w", lambda e=e: timed(wours[e], wenv)))
                got = {k: f() for k, f in (runs if i % 2 == 0 else runs[::-1])}  # alternate the order
                got["b"], got["d"] = got.pop("bd")
                for k, v in got.items():
                    rows[e][k].append(v)
                if e == "phong":
                    rows["single"]["a"].append(got["a"])
                    if wours:
                        rows["single"]["w"].append(got["w"])
                    one = timed_all(single)
                    rows["single"]["b"].append(one)
                    rows["single"]["d"].append(one)
        rows["total"] = {k: [tuple(map(sum, zip(*(rows[e][k][i] for e in effects)))) for i in range(pairs)]
                         if rows[effects[0]][k] else [] for k in ("a", "w", "b", "d")}
        for k in ("passes", "stages"):
            rows["total"][k] = sum(rows[e][k] for e in effects)
        if not rows["single"]["a"]:
            del rows["single"]
        return {"rows": rows, "notes": notes}
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def table(rows: dict, pairs: int, which: str = "a") -> list[str]:
    """The Markdown table of one fxc command's pairs ("a": the checkout's, "w": the wheel's):
    against glslang once per pass stage (the comparison the goal is for), then once per
    distinct stage (the stricter one)."""
    f2 = "{:.2f}"
    out = ["| effect | pass stages | fxc wall ms | glslang wall ms | wall ratio | fxc CPU ms | glslang CPU ms | "
           "CPU ratio | distinct stages | glslang wall ms | wall ratio | glslang CPU ms | CPU ratio |",
           "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]

    def line(label, r):
        aw, ac = zip(*r[which])
        cells = [label, str(r["passes"]), spread(aw)]
        for k in ("b", "d"):
            bw, bc = zip(*r[k])
            rw = [x / y for x, y in zip(aw, bw)]
            rc = [x / y for x, y in zip(ac, bc)]
            if k == "b":
                cells += [spread(bw), spread(rw, 1, f2), spread(ac), spread(bc), spread(rc, 1, f2)]
            else:
                cells += [str(r["stages"]), spread(bw), spread(rw, 1, f2), spread(bc), spread(rc, 1, f2)]
        return "| " + " | ".join(cells) + " |"
    effects = [k for k in rows if k not in ("total", "single")]
    out += [line(f"{e}.fx", rows[e]) for e in effects]
    out.append(line(f"**all {len(effects)} effects**", rows["total"]))
    if "single" in rows:
        out.append(line("phong.fx vs phong_ps.hlsl only (old single-stage row)", rows["single"]))
    over = {k: [e for e in effects + ["total"] if _median_ratio(rows[e], which, k) > 0.5] for k in ("b", "d")}
    out += ["", f"{pairs} pairs; ratio = fxc / glslang of each pair, median (min..max); goal <= 0.5 (wall and "
                f"CPU) against glslang once per pass stage. Above it (wall or CPU): {', '.join(over['b']) or 'none'}. "
                f"Against the distinct stages only: {', '.join(over['d']) or 'none'}."]
    return out


def _median_ratio(r, which: str, k: str = "b") -> float:
    return max(statistics.median(a[i] / b[i] for a, b in zip(r[which], r[k])) for i in (0, 1))


def report(res: dict, pairs: int) -> list[str]:
    """Both tables (checkout command, regular install) with the commands they timed."""
    rows, notes = res["rows"], res["notes"]
    out = ["fxc: " + notes[0] + ".", ""] + table(rows, pairs, "a")
    if rows["total"]["w"]:
        out += ["", "The same pairs, fxc as a user's `pip install` runs it (" + notes[1].split(": ", 1)[1] + "):", ""]
        out += table(rows, pairs, "w")
    elif len(notes) > 1:
        out += ["", notes[1] + "."]
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description="cold fxc compile per shipped effect vs glslang once per stage")
    ap.add_argument("--pairs", type=int, default=None, help="paired runs (default 15, 5 with --quick)")
    ap.add_argument("--quick", action="store_true", help="5 pairs")
    ap.add_argument("--only", action="append", default=[], metavar="EFFECT", help="only this effect (file stem)")
    ap.add_argument("--no-wheel", action="store_true", help="time only the checkout's command, not a wheel install")
    args = ap.parse_args(argv)
    pairs = args.pairs or (5 if args.quick else 15)
    print("\n".join(report(measure(pairs, args.only, wheel=not args.no_wheel), pairs)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
