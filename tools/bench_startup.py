#!/usr/bin/env python3
"""The cold start-up budget of `fxc compile`, in ms: where a one-shot compile's time goes.

    python tools/bench_startup.py [--runs 20] [--effect effects/phong.fx]

Every figure is the median (min..max) of N fresh processes (bytecode cached, as an installed
package runs).  Rows:
  * interpreter start: `python -c pass` (wall and CPU of the process);
  * the imports of the compile path, each step on top of the one before, timed inside one
    process with `time.perf_counter`: the CLI (argparse), the front end (preprocessor, parser
    and its tables, checker, effect model), the GLSL backend, the outputs (`fxc.app.compile`:
    manifest, json);
  * the whole command: cold `fxc compile EFFECT` (`FXC_NO_CACHE=1`: every stage runs), wall
    and CPU (user + system, from wait4), through the installed `fxc` console script (or
    `python -m fxc` where there is none).
tools/bench/run.py prints this table as its start-up section.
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

ROOT = Path(__file__).resolve().parents[1]

# (row label, modules imported by that step)
STEPS = (
    ("import the CLI (fxc.app.cli: argparse)", ("fxc.app.cli",)),
    ("+ front end (preprocess, parser + tables, checker, effect model)",
     ("fxc.effect.load", "fxc.front.preprocess", "fxc.front.syntax.parser", "fxc.sema.check", "fxc.effect.model")),
    ("+ GLSL backend (fxc.back.glsl)", ("fxc.back.glsl",)),
    ("+ outputs (fxc.app.compile: manifest, json)", ("fxc.app.compile",)),
)

_PROBE = """
import importlib, sys, time
t = time.perf_counter()
out = []
for mods in {steps!r}:
    for m in mods:
        importlib.import_module(m)
    now = time.perf_counter()
    out.append(now - t)
    t = now
print(" ".join(repr(x) for x in out))
"""


def _env() -> dict:
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONDONTWRITEBYTECODE", "FXC_DEBUG")}
    env["PYTHONPATH"] = str(ROOT) + os.pathsep + env.get("PYTHONPATH", "")
    env["FXC_NO_CACHE"] = "1"
    return env


def _timed(cmd, env) -> tuple[float, float]:
    """(wall, CPU) seconds of one run of `cmd`."""
    t0 = time.perf_counter()
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, cwd=ROOT, env=env)
    _, status, usage = os.wait4(p.pid, 0)
    wall = time.perf_counter() - t0
    err = p.stderr.read() if p.stderr else b""
    if p.stderr:
        p.stderr.close()
    if os.waitstatus_to_exitcode(status) != 0:
        raise SystemExit(f"{' '.join(map(str, cmd))} failed: {err.decode(errors='replace')[-2000:]}")
    return wall, usage.ru_utime + usage.ru_stime


def fxc_command() -> list[str]:
    """The installed `fxc` console script beside this interpreter, else `python -m fxc`."""
    script = Path(sys.executable).with_name("fxc")
    return [str(script)] if script.is_file() else [sys.executable, "-m", "fxc"]


def measure(runs: int, effect: str) -> dict[str, list[float]]:
    env = _env()
    probe = [sys.executable, "-c", _PROBE.format(steps=tuple(m for _, m in STEPS))]
    tmp = Path(tempfile.mkdtemp(prefix="fxc-startup-"))
    try:
        compile_cmd = [*fxc_command(), "compile", effect, "-o", str(tmp / "out")]
        subprocess.run(compile_cmd, check=True, capture_output=True, cwd=ROOT, env=env)  # writes .pyc
        res: dict[str, list[float]] = {k: [] for k in ("py_wall", "py_cpu", "fxc_wall", "fxc_cpu")}
        for label, _ in STEPS:
            res[label] = []
        for _ in range(runs):  # interleaved, so a burst of load spreads over all rows
            w, c = _timed([sys.executable, "-c", "pass"], env)
            res["py_wall"].append(w)
            res["py_cpu"].append(c)
            p = subprocess.run(probe, capture_output=True, text=True, cwd=ROOT, env=env, check=True)
            for (label, _), x in zip(STEPS, p.stdout.split()):
                res[label].append(float(x))
            w, c = _timed(compile_cmd, env)
            res["fxc_wall"].append(w)
            res["fxc_cpu"].append(c)
        return res
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def _ms(xs) -> str:
    return f"{statistics.median(xs) * 1e3:.1f} ({min(xs) * 1e3:.1f}..{max(xs) * 1e3:.1f})"


def table(runs: int = 20, effect: str = "effects/phong.fx") -> list[str]:
    r = measure(runs, effect)
    lines = [f"Median (min..max) of {runs} cold processes, ms; Python {sys.version.split()[0]}.", "",
             "| step | wall ms | CPU ms |", "|---|---:|---:|",
             f"| interpreter start (`python -c pass`) | {_ms(r['py_wall'])} | {_ms(r['py_cpu'])} |"]
    for label, _ in STEPS:
        lines.append(f"| {label} | {_ms(r[label])} | |")
    total = [sum(xs) for xs in zip(*(r[label] for label, _ in STEPS))]
    lines += [f"| all compile-path imports | {_ms(total)} | |",
              f"| cold `fxc compile {effect}` (`FXC_NO_CACHE=1`), whole process | {_ms(r['fxc_wall'])} | "
              f"{_ms(r['fxc_cpu'])} |"]
    return lines


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description="the cold start-up budget of fxc compile")
    ap.add_argument("--runs", type=int, default=20, help="cold processes per row (default 20)")
    ap.add_argument("--effect", default="effects/phong.fx", help="effect compiled in the last row")
    args = ap.parse_args(argv)
    print("\n".join(table(args.runs, args.effect)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
