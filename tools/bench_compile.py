#!/usr/bin/env python3
"""Compile benchmark (issue 3): in-process compile time per effect (front end + GLSL backend,
each target), the whole `effects/` folder in one process, and `fxc compile effects/phong.fx`
process wall time against `glslangValidator -D -V -S frag` on the same pixel shader written as
plain HLSL (tools/bench_data/phong_ps.hlsl), as a ratio of paired runs.

    python tools/bench_compile.py [--runs 15]

The process figure here is the cold one (FXC_NO_CACHE=1); `python tools/bench/run.py` also
measures the compile-cache hit and writes tools/bench/RESULTS.md.

Outputs go to a temporary folder that is removed afterwards.
"""
from __future__ import annotations

import argparse
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def in_process(paths: list[Path], targets=("glsl330", "glsl450"), repeat: int = 5):
    from fxc.back.glsl import compile_effect
    from fxc.effect.load import run_frontend
    rows = []
    for p in paths:
        best_fe, best = 1e9, {t: 1e9 for t in targets}
        for _ in range(repeat):
            t0 = time.perf_counter()
            r = run_frontend(str(p))
            t1 = time.perf_counter()
            best_fe = min(best_fe, t1 - t0)
            for t in targets:
                t2 = time.perf_counter()
                compile_effect(r.effect, t)
                best[t] = min(best[t], time.perf_counter() - t2)
        rows.append((p.relative_to(ROOT).as_posix(), best_fe, best))
    return rows


def folder_once(paths: list[Path]) -> float:
    from fxc.back.glsl import compile_effect
    from fxc.effect.load import run_frontend
    t0 = time.perf_counter()
    for p in paths:
        r = run_frontend(str(p))
        for t in ("glsl330", "glsl450"):
            compile_effect(r.effect, t)
    return time.perf_counter() - t0


def paired(runs: int):
    glslang = shutil.which("glslangValidator")
    tmp = Path(tempfile.mkdtemp(prefix="fxc-bench-"))
    try:
        ours = [sys.executable, "-m", "fxc", "compile", str(ROOT / "effects" / "phong.fx"), "-o", str(tmp / "out")]
        theirs = [glslang, "-D", "-V", "-S", "frag", "-e", "main", "-o", str(tmp / "ps.spv"),
                  str(ROOT / "tools" / "bench_data" / "phong_ps.hlsl")] if glslang else None
        import os
        env = dict(os.environ, FXC_NO_CACHE="1")  # the cold figure: every stage runs (see tools/bench/run.py)
        a, b, ratios = [], [], []
        for _ in range(runs):
            t0 = time.perf_counter()
            subprocess.run(ours, check=True, capture_output=True, cwd=ROOT, env=env)
            ta = time.perf_counter() - t0
            a.append(ta)
            if theirs:
                t0 = time.perf_counter()
                subprocess.run(theirs, check=True, capture_output=True)
                tb = time.perf_counter() - t0
                b.append(tb)
                ratios.append(ta / tb)
        return a, b, ratios
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=15)
    args = ap.parse_args()
    shipped = sorted((ROOT / "effects").glob("*.fx"))
    corpus = sorted((ROOT / "tests" / "in").glob("*.fx"))
    from fxc.front.syntax import parser as P
    t0 = time.perf_counter()
    P.parse_text("float x;")
    print(f"# fxc compile benchmark (python {sys.version.split()[0]})")
    print(f"parser tables built once per process: {(time.perf_counter() - t0) * 1e3:.0f} ms\n")
    print("| effect | front end ms | glsl330 ms | glsl450 ms |")
    print("|---|---:|---:|---:|")
    for name, fe, be in in_process(shipped + corpus):
        print(f"| {name} | {fe * 1e3:.1f} | {be['glsl330'] * 1e3:.1f} | {be['glsl450'] * 1e3:.1f} |")
    print(f"\nwhole effects/ folder ({len(shipped)} files), both targets, one process: "
          f"{folder_once(shipped) * 1e3:.1f} ms")
    a, b, r = paired(args.runs)
    print(f"\n`fxc compile effects/phong.fx` process wall time: median {statistics.median(a) * 1e3:.0f} ms "
          f"(min {min(a) * 1e3:.0f}, max {max(a) * 1e3:.0f}) over {len(a)} runs")
    if b:
        print(f"`glslangValidator -D -V -S frag` on tools/bench_data/phong_ps.hlsl: median "
              f"{statistics.median(b) * 1e3:.0f} ms (min {min(b) * 1e3:.0f}, max {max(b) * 1e3:.0f})")
        print(f"paired ratio fxc/glslang: median {statistics.median(r):.2f} "
              f"(min {min(r):.2f}, max {max(r):.2f})")
    else:
        print("glslangValidator not found (Debian package glslang-tools): no ratio")
    return 0


if __name__ == "__main__":
    sys.exit(main())
