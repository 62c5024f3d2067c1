#!/usr/bin/env python3
"""Where a cold `fxc compile EFFECT` process spends its time, by phase, in one fresh process:

    python tools/bench/profile_compile.py effects/bump.fx [--runs 7]

Each run is a new interpreter (`-X importtime` off, bytecode cached) that times, with
`time.perf_counter` and `time.process_time`: the imports `fxc compile` needs, the front end
(preprocess + parse + check + effect model), the GLSL backend for every pass, and writing the
outputs; interpreter start-up is a bare `python -c pass` (same flags) alongside.  Median of
--runs runs, ms.  For a function-level view run `python -m cProfile -s cumtime -m fxc compile ...`.
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]

PROBE = r"""
import sys, time
c0, w0 = time.process_time(), time.perf_counter()
marks = []
def mark(name):
    marks.append((name, time.perf_counter() - w0, time.process_time() - c0))
import gc; gc.disable()  # as fxc.__main__ does for `compile`
from fxc.app import compile as C
from fxc.sema.check import check
from fxc.diagnostics import Diagnostics
from fxc.effect.model import build_effect
from fxc.front.preprocess import preprocess
from fxc.front.syntax.parser import parse
mark("imports (fxc.app.compile and the front end)")
d = Diagnostics()
unit = preprocess(sys.argv[1], None, diagnostics=d)
d.unit = unit
mark("preprocess")
tu = parse(unit, d)
mark("parse")
prog = check(tu, d, unit.pragmas)
mark("check")
eff = build_effect(prog, d, sys.argv[1], unit)
mark("effect model")
programs = C.compile_effect(eff, C.DEFAULT_TARGET)
mark("GLSL backend (every pass)")
C.write_outputs(eff, programs, C.DEFAULT_TARGET, sys.argv[2])
mark("outputs (files + manifest)")
import json; print(json.dumps(marks))
"""

def _timed(cmd, env) -> tuple[float, float]:
    t0 = time.perf_counter()
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, cwd=ROOT, env=env)
    _, _, usage = os.wait4(p.pid, 0)
    return time.perf_counter() - t0, usage.ru_utime + usage.ru_stime


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description="phases of a cold fxc compile")
    ap.add_argument("effect")
    ap.add_argument("--runs", type=int, default=7)
    args = ap.parse_args(argv)
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    env["PYTHONPATH"] = str(ROOT) + os.pathsep + env.get("PYTHONPATH", "")
    with tempfile.TemporaryDirectory(prefix="fxc-prof-") as tmp:
        cmd = [sys.executable, "-c", PROBE, args.effect, tmp]
        subprocess.run(cmd, check=True, capture_output=True, cwd=ROOT, env=env)  # .pyc
        runs = []
        for _ in range(args.runs):
            p = subprocess.run(cmd, check=True, capture_output=True, text=True, cwd=ROOT, env=env)
            runs.append(json.loads(p.stdout))
        bare = [_timed([sys.executable, "-c", "pass"], env) for _ in range(args.runs)]
    sw, sc = statistics.median(w for w, _ in bare), statistics.median(c for _, c in bare)
    print(f"| phase of `fxc compile {args.effect}` | wall ms | CPU ms |\n|---|---:|---:|")
    print(f"| interpreter start-up (`python -c pass`) | {sw * 1e3:.1f} | {sc * 1e3:.1f} |")
    prev_w = prev_c = 0.0
    for i, (name, _, _) in enumerate(runs[0]):
        w = statistics.median(r[i][1] for r in runs)
        c = statistics.median(r[i][2] for r in runs)
        print(f"| {name} | {(w - prev_w) * 1e3:.1f} | {(c - prev_c) * 1e3:.1f} |")
        prev_w, prev_c = w, c
    print(f"| **sum** | {(sw + prev_w) * 1e3:.1f} | {(sc + prev_c) * 1e3:.1f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
