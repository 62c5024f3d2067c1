#!/usr/bin/env python3
"""`fxc report` over the shipped effects, wall and CPU time (issue 18, part 4):

    python tools/bench/bench_report.py [--runs 1] [--jobs 2] [--serial] [--write]

Each run is a fresh `fxc report -o TMP -j N` process (bytecode cached, `FXC_NO_CACHE=1`, the
output in a temporary folder, removed afterwards); `--serial` also times `-j 1` (one process,
about twice as long).  Wall time is the command's own; CPU time is user + system of the command
and of every process under it, the pool's fork server and workers included (this process is
their subreaper: `batch_check.timed_tree`).  The section also gives the slowest rows, read from
the run's accuracy.csv (`row_s`), and the figure before the work of issue 18 part 4, which can
no longer be measured from this checkout: 407 s wall, 410 s CPU (312.7 user + 97.5 system) for
`fxc report` in one process at commit 0d99f59, measured with /usr/bin/time on this 2-CPU
machine.  `--write` puts the section into tools/bench/RESULTS.md (replacing its previous one);
tools/bench/run.py regenerates it with everything else.
"""

from __future__ import annotations

import argparse
import csv
import os
import shutil
import statistics
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tools" / "bench"))

import batch_check  # noqa: E402
import per_effect  # noqa: E402

HEADING = "## 9. `fxc report` over the shipped effects (tools/bench/bench_report.py)"
BEFORE = {"commit": "0d99f59", "wall": 407.0, "cpu": 410.2, "rows": 113}  # one process, /usr/bin/time


def _fmt(xs: list[float]) -> str:
    if len(xs) == 1:
        return f"{xs[0]:.0f}"
    return f"{statistics.median(xs):.0f} ({min(xs):.0f}..{max(xs):.0f})"


def _rows(csv_path: Path) -> list[dict]:
    with open(csv_path, newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


def section(runs: int = 1, jobs: int = 2, serial: bool = False) -> list[str]:
    reaped = batch_check._subreaper()
    fxc = per_effect.fxc_command()
    tmp = Path(tempfile.mkdtemp(prefix="fxc-bench-report-"))
    try:
        env = per_effect.fxc_env(tmp)
        variants = {f"`fxc report -j {jobs}`": jobs}
        if serial:
            variants["`fxc report -j 1` (one process)"] = 1
        load = os.getloadavg()[0]
        got: dict[str, list[tuple[float, float]]] = {k: [] for k in variants}
        last: dict[str, Path] = {}
        for _ in range(runs):
            for name, j in variants.items():
                out = tmp / f"out-j{j}"
                shutil.rmtree(out, ignore_errors=True)
                got[name].append(batch_check.timed_tree(fxc + ["report", "-o", str(out), "-j", str(j)], env))
                last[name] = out
        how = "(fork server and workers reaped here)" if reaped else "(workers not counted: no subreaper)"
        lines = [
            HEADING,
            "",
            f"{runs} run(s) of each, fresh processes, bytecode cached, `FXC_NO_CACHE=1`, output in a "
            f"temporary folder; CPU of every process under the command {how}. Load average (1 min) "
            f"when it started: {load:.1f} on {os.cpu_count()} CPUs.",
            "",
            "| command | rows | wall s | CPU s (user+sys) | wall vs before |",
            "|---|---:|---:|---:|---:|",
            f"| before: `fxc report` at {BEFORE['commit']}, one process (measured once, /usr/bin/time) "
            f"| {BEFORE['rows']} | {BEFORE['wall']:.0f} | {BEFORE['cpu']:.0f} | 1 |",
        ]
        for name, res in got.items():
            walls, cpus = [w for w, _ in res], [c for _, c in res]
            n = len(_rows(last[name] / "accuracy.csv"))
            lines.append(
                f"| {name} | {n} | {_fmt(walls)} | {_fmt(cpus)} | "
                f"{BEFORE['wall'] / statistics.median(walls):.1f}x faster |"
            )
        rows = _rows(last[next(iter(variants))] / "accuracy.csv")
        rows = [r for r in rows if not r.get("shared_with")]
        total = sum(float(r["row_cpu_s"]) for r in rows)
        slow = sorted(rows, key=lambda r: -float(r["row_s"]))[:8]
        lines += [
            "",
            f"The slowest rows of the `-j {jobs}` run (`row s` of accuracy.md; its rows' CPU time "
            f"adds up to {total:.0f} s):",
            "",
            "| group | effect | technique | knob | size | row s | of it, reference s |",
            "|---|---|---|---|---|---:|---:|",
        ]
        for r in slow:
            lines.append(
                f"| {r['group']} | {r['effect']} | {r['technique']} | {r['knob']} | "
                f"{r['width']}x{r['height']} | {float(r['row_s']):.1f} | {float(r['reference_s']):.1f} |"
            )
        return lines
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def write_section(lines: list[str], path: Path) -> None:
    batch_check.write_section(lines, path, HEADING)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description="time `fxc report` (wall and CPU)")
    ap.add_argument("--runs", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--serial", action="store_true", help="also time -j 1")
    ap.add_argument("--write", action="store_true", help="put the section into tools/bench/RESULTS.md")
    args = ap.parse_args(argv)
    lines = section(args.runs, args.jobs, args.serial)
    print("\n".join(lines))
    if args.write:
        write_section(lines, ROOT / "tools" / "bench" / "RESULTS.md")
        print("\nwrote tools/bench/RESULTS.md", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
