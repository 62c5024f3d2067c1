#!/usr/bin/env python3
"""Per-effect benchmark: one cold `fxc compile effects/X.fx` process against glslangValidator
run once per shader stage of the same effect, on the plain HLSL a user without fxc would write
(tools/bench_data/<effect>/<stage>.hlsl, one file per distinct stage, written by
tools/make_bench_hlsl.py).

    python tools/bench/per_effect.py [--pairs 15] [--quick] [--only EFFECT]...

A = `fxc compile effects/X.fx -o TMP` with FXC_NO_CACHE=1 (every stage runs; the default
target, GLSL 330 for every pass), the `fxc` command next to this interpreter (`python -m fxc`
where there is none).  B = `glslangValidator -D -V -S vert|frag -e ENTRY -o TMP FILE` for each
stage file of X in turn (HLSL to SPIR-V: the nearest thing glslang makes to a compiled shader;
without -V it only parses).  Each pair runs A and B back to back, in alternating order; each
process's wall time and CPU time (user + system, from wait4) are recorded; a pair's ratio is
A / B.  Figures are the median (min..max) over the pairs.  The total row sums a round's
effects before dividing.  The secondary row is the old single-stage comparison: the same A for
phong.fx against one glslang run on tools/bench_data/phong_ps.hlsl.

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

from make_bench_hlsl import stage_files  # noqa: E402

SINGLE = ROOT / "tools" / "bench_data" / "phong_ps.hlsl"


def fxc_command() -> list[str]:
    """The command a user runs: the `fxc` script installed next to this interpreter."""
    exe = shutil.which("fxc", path=str(Path(sys.executable).parent))
    return [exe] if exe else [sys.executable, "-m", "fxc"]


def fxc_env(tmp: Path) -> dict:
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONDONTWRITEBYTECODE", "FXC_DEBUG")}
    env["PYTHONPATH"] = str(ROOT) + os.pathsep + env.get("PYTHONPATH", "")
    env["FXC_CACHE_DIR"] = str(tmp / "cache")
    env["FXC_NO_CACHE"] = "1"
    return env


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


def spread(xs, scale=1e3, fmt="{:.1f}") -> str:
    f = fmt.format
    return f"{f(statistics.median(xs) * scale)} ({f(min(xs) * scale)}..{f(max(xs) * scale)})"


def measure(pairs: int, only=()) -> dict:
    """{row: {"a": [(wall, cpu)], "b": [...], "stages": n}} with rows per effect, "total" and
    "single" (phong.fx against phong_ps.hlsl alone)."""
    glslang = shutil.which("glslangValidator")
    if glslang is None:
        raise SystemExit("glslangValidator not found (Debian package glslang-tools)")
    stages = stage_files()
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
        env = fxc_env(tmp)
        fxc = fxc_command()
        ours = {e: fxc + ["compile", f"effects/{e}.fx", "-o", str(tmp / e)] for e in effects}
        theirs = {e: [[glslang, *args, "-o", str(tmp / "stage.spv"), str(f)] for f, args in stages[e]]
                  for e in effects}
        single = [[glslang, "-D", "-V", "-S", "frag", "-e", "main", "-o", str(tmp / "ps.spv"), str(SINGLE)]]
        rows = {e: {"a": [], "b": [], "stages": len(stages[e])} for e in effects}
        rows["single"] = {"a": [], "b": [], "stages": 1}
        for e in effects:  # warm-up: .pyc files, the page cache
            timed(ours[e], env)
            timed_all(theirs[e])
        for i in range(pairs):
            for e in effects:
                if i % 2 == 0:
                    a, b = timed(ours[e], env), timed_all(theirs[e])
                else:
                    b, a = timed_all(theirs[e]), timed(ours[e], env)
                rows[e]["a"].append(a)
                rows[e]["b"].append(b)
                if e == "phong":
                    rows["single"]["a"].append(a)
                    rows["single"]["b"].append(timed_all(single))
        rows["total"] = {"a": [tuple(map(sum, zip(*(rows[e]["a"][i] for e in effects)))) for i in range(pairs)],
                         "b": [tuple(map(sum, zip(*(rows[e]["b"][i] for e in effects)))) for i in range(pairs)],
                         "stages": sum(rows[e]["stages"] for e in effects)}
        if not rows["single"]["a"]:
            del rows["single"]
        return rows
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def table(rows: dict, pairs: int) -> list[str]:
    """The Markdown lines of the results (a heading-less section body)."""
    f2 = "{:.2f}"
    out = ["| effect | stages | fxc wall ms | glslang wall ms | wall ratio | fxc CPU ms | glslang CPU ms | CPU ratio |",
           "|---|---:|---:|---:|---:|---:|---:|---:|"]

    def line(label, r):
        aw, ac = zip(*r["a"])
        bw, bc = zip(*r["b"])
        rw = [x / y for x, y in zip(aw, bw)]
        rc = [x / y for x, y in zip(ac, bc)]
        return (f"| {label} | {r['stages']} | {spread(aw)} | {spread(bw)} | {spread(rw, 1, f2)} | "
                f"{spread(ac)} | {spread(bc)} | {spread(rc, 1, f2)} |")
    effects = [k for k in rows if k not in ("total", "single")]
    out += [line(f"{e}.fx", rows[e]) for e in effects]
    out.append(line(f"**all {len(effects)} effects**", rows["total"]))
    if "single" in rows:
        out.append(line("phong.fx vs phong_ps.hlsl only (old single-stage row)", rows["single"]))
    over = [e for e in effects + ["total"] if _median_ratio(rows[e]) > 0.5]
    out += ["", f"{pairs} pairs; ratio = fxc / glslang of each pair, median (min..max); goal <= 0.5 "
                f"(wall and CPU). Above it: {', '.join(over) if over else 'none'}."]
    return out


def _median_ratio(r) -> float:
    return max(statistics.median(a[k] / b[k] for a, b in zip(r["a"], r["b"])) for k in (0, 1))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description="cold fxc compile per shipped effect vs glslang once per stage")
    ap.add_argument("--pairs", type=int, default=None, help="paired runs (default 15, 5 with --quick)")
    ap.add_argument("--quick", action="store_true", help="5 pairs")
    ap.add_argument("--only", action="append", default=[], metavar="EFFECT", help="only this effect (file stem)")
    args = ap.parse_args(argv)
    pairs = args.pairs or (5 if args.quick else 15)
    print(f"fxc command: {' '.join(fxc_command())}")
    print("\n".join(table(measure(pairs, args.only), pairs)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
