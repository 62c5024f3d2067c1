#!/usr/bin/env python3
"""`fxc check` of a folder of 100+ effects on the process pool against one `fxc check` process
per file (issue 18, part 3: fxc/app/pool.py), and, with --gallery / --conformance, `fxc
gallery` and `tools/conformance.py` with `-j 1` against `-j N`:

    python tools/bench/batch_check.py [--runs 5] [--jobs 2] [--gallery] [--conformance] [--write]

The corpus is built under a temporary folder, never in the checkout: `copies` copies of
effects/ and tests/in/ (their includes and textures with them, so every file checks as it does
in place), 120 `.fx` files with the default 2.  Each run is a fresh process (bytecode cached,
`FXC_NO_CACHE=1`); the variants run in turn, in alternating order, `--runs` times.  Wall time
is the command's own; CPU time is user + system of the command and of every process under it,
the pool's fork server and workers included: this process is made the subreaper of what it
starts (Linux `PR_SET_CHILD_SUBREAPER`), so the orphaned fork server is reaped here and
counted.  `--write` puts the section into tools/bench/RESULTS.md (replacing its previous
one); tools/bench/run.py regenerates it with everything else.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tools" / "bench"))

import per_effect  # noqa: E402

HEADING = "## 7. Batch work on the process pool (tools/bench/batch_check.py)"


def _subreaper() -> bool:
    """Make this process the reaper of its orphaned descendants (Linux); False where it cannot."""
    try:
        import ctypes

        libc = ctypes.CDLL(None, use_errno=True)
        return libc.prctl(36, 1, 0, 0, 0) == 0  # PR_SET_CHILD_SUBREAPER
    except (OSError, AttributeError):
        return False


def timed_tree(cmd: list[str], env: dict, cwd=ROOT) -> tuple[float, float]:
    """(wall s of `cmd`, CPU s of it and every process under it)."""
    t0 = time.perf_counter()
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, cwd=cwd, env=env)
    wall, cpu, rc = 0.0, 0.0, None
    while True:
        try:
            pid, status, usage = os.wait4(-1, 0)
        except ChildProcessError:
            break
        cpu += usage.ru_utime + usage.ru_stime
        if pid == p.pid:
            wall, rc = time.perf_counter() - t0, os.waitstatus_to_exitcode(status)
    p.returncode = rc
    if rc not in (0, 1):  # 1: the corpus holds files with errors on purpose (tests/in/invalid...)
        raise SystemExit(f"{' '.join(cmd)} failed ({rc})")
    return wall, cpu


def timed_each(cmds: list[list[str]], env: dict) -> tuple[float, float]:
    wall = cpu = 0.0
    for c in cmds:
        w, u = timed_tree(c, env)
        wall += w
        cpu += u
    return wall, cpu


def corpus(tmp: Path, copies: int) -> list[str]:
    """`copies` copies of effects/ and tests/in/ under tmp/corpus; its .fx files, sorted."""
    from fxc.app.batch import folder_effects

    top = tmp / "corpus"
    for k in range(copies):
        shutil.copytree(ROOT / "effects", top / f"c{k}" / "effects")
        shutil.copytree(ROOT / "tests" / "in", top / f"c{k}" / "in")
    return [str(top / rel) for rel in folder_effects(str(top))]


def spread(xs, scale=1e3, fmt="{:.1f}") -> str:
    return per_effect.spread(xs, scale, fmt)


def measure(variants: dict, runs: int, env: dict) -> dict[str, list[tuple[float, float]]]:
    """{name: [(wall, cpu)] * runs}; a variant is a command or a list of commands (run in turn)."""
    out: dict[str, list[tuple[float, float]]] = {k: [] for k in variants}
    names = list(variants)
    for r in range(runs):
        for name in names if r % 2 == 0 else names[::-1]:
            v = variants[name]
            out[name].append(timed_each(v, env) if isinstance(v[0], list) else timed_tree(v, env))
    return out


def table(results: dict, base: str) -> list[str]:
    lines = [
        "| | wall ms | CPU ms (user+sys, all processes) | wall ratio to the first row | CPU ratio |",
        "|---|---:|---:|---:|---:|",
    ]
    for name, xs in results.items():
        walls, cpus = [w for w, _ in xs], [c for _, c in xs]
        rw = [w / b for (w, _), (b, _) in zip(xs, results[base])]
        rc = [c / b for (_, c), (_, b) in zip(xs, results[base])]
        lines.append(
            f"| {name} | {spread(walls)} | {spread(cpus)} | {spread(rw, 1, '{:.2f}')} | {spread(rc, 1, '{:.2f}')} |"
        )
    return lines


def section(
    runs: int = 5, jobs: int = 2, copies: int = 2, gallery: bool = False, conformance: bool = False
) -> list[str]:
    reaped = _subreaper()
    fxc = per_effect.fxc_command()
    tmp = Path(tempfile.mkdtemp(prefix="fxc-bench-batch-"))
    try:
        env = per_effect.fxc_env(tmp)
        files = corpus(tmp, copies)
        folder = str(tmp / "corpus")
        subprocess.run(fxc + ["check", "-j", "1", folder], capture_output=True, cwd=ROOT, env=env)  # writes .pyc
        check = {
            f"one `fxc check -j {jobs} DIR` process": fxc + ["check", "-j", str(jobs), folder],
            "one `fxc check -j 1 DIR` process (in-process loop)": fxc + ["check", "-j", "1", folder],
            f"one `fxc check FILE` process per file ({len(files)} processes, one after the other)": [
                fxc + ["check", f] for f in files
            ],
        }
        load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
        how = (
            "(the pool's fork server and workers reaped and counted)"
            if reaped
            else "(NOT of orphaned processes: no subreaper here)"
        )
        lines = [
            HEADING,
            "",
            f"`fxc check` of {len(files)} effects ({copies} copies of effects/ and tests/in/ in a temporary "
            f"folder); {runs} runs of each, in alternating order, fresh processes, bytecode cached, "
            f"`FXC_NO_CACHE=1`; CPU of every process under the command {how}. Load average "
            f"(1 min) when it started: {load:.1f} on {os.cpu_count()} CPUs (other work on the machine "
            f"takes CPUs the pool's workers would use).",
            "",
        ]
        lines += table(measure(check, runs, env), next(iter(check)))
        if gallery:
            g = {
                f"`fxc gallery -j {jobs}`": fxc + ["gallery", "-j", str(jobs), "-o", str(tmp / "g2")],
                "`fxc gallery -j 1`": fxc + ["gallery", "-j", "1", "-o", str(tmp / "g1")],
            }
            lines += ["", f"`fxc gallery` (every shipped technique, 256x256, 3 frames each), {runs} runs of each:", ""]
            lines += table(measure(g, runs, env), next(iter(g)))
        if conformance:
            c = {
                f"`tools/conformance.py -j {jobs}`": [sys.executable, "tools/conformance.py", "-j", str(jobs)],
                "`tools/conformance.py -j 1`": [sys.executable, "tools/conformance.py", "-j", "1"],
            }
            lines += ["", f"`tools/conformance.py` (every case on every path), {runs} runs of each:", ""]
            lines += table(measure(c, runs, env), next(iter(c)))
        return lines + [""]
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def write_section(lines: list[str], path: Path, heading: str | None = None) -> None:
    """Put a section (its first line `heading`, by default this script's) into RESULTS.md: in
    place of its previous one, else at the end; one blank line before the next section.  The
    other benchmark scripts write their sections through this too."""
    heading = HEADING if heading is None else heading
    text = path.read_text(encoding="utf-8")
    new = "\n".join(lines).rstrip("\n")
    if heading in text:
        start = text.index(heading)
        nxt = text.find("\n## ", start + len(heading))
        text = text[:start] + new + ("\n\n" + text[nxt + 1 :] if nxt >= 0 else "\n")
    else:
        text = text.rstrip("\n") + "\n\n" + new + "\n"
    path.write_text(text, encoding="utf-8")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="the pool's N (default: the CPU count)")
    ap.add_argument("--copies", type=int, default=2, help="copies of effects/ and tests/in/ (default 2: 120 files)")
    ap.add_argument("--gallery", action="store_true", help="also fxc gallery -j 1 / -j N")
    ap.add_argument("--conformance", action="store_true", help="also tools/conformance.py -j 1 / -j N")
    ap.add_argument("--write", action="store_true", help="put the section into tools/bench/RESULTS.md")
    args = ap.parse_args(argv)
    lines = section(args.runs, args.jobs, args.copies, args.gallery, args.conformance)
    print("\n".join(lines))
    if args.write:
        write_section(lines, ROOT / "tools" / "bench" / "RESULTS.md")
        print("wrote tools/bench/RESULTS.md", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
