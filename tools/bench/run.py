#!/usr/bin/env python3
"""Regenerate tools/bench/RESULTS.md with one command:

    python tools/bench/run.py [--runs 15] [--quick] [--no-runtime] [--out tools/bench/RESULTS.md]

Items:
  1. Per shipped effect: one cold `fxc compile effects/X.fx` process against glslangValidator run
     once per pass stage of X (every `compile` of every pass) on plain HLSL
     (tools/bench_data/<effect>/*.hlsl), and, stricter, once per distinct stage; paired runs,
     wall and CPU, for the checkout's `fxc` and for a wheel installed in a fresh venv
     (tools/bench/per_effect.py); the old single-stage comparison is its last row.
  2. `fxc compile effects/phong.fx` process wall time against `glslangValidator -D -V -S frag` on
     the same pixel shader as plain HLSL (tools/bench_data/phong_ps.hlsl), paired runs: cold
     (`FXC_NO_CACHE=1`, every stage runs) and warm (a compile-cache hit, fxc/app/cache.py).  The
     command is the installed `fxc` next to this interpreter (per_effect.fxc_command), and each
     run's CPU time (user + system, from wait4) is recorded beside its wall time: on two shared
     cores the CPU figure is the steadier one.
  3. In-process compile of every shipped effect (front end + both GLSL targets) and of the whole
     effects/ folder in one process.
  4. Scaling: generated effects of 1k, 10k and 100k lines through the front end (linear means
     <= 11x per 10x of input).
  5. The cold start-up budget (tools/bench_startup.py): interpreter start, the compile path's
     imports step by step, and the whole cold `fxc compile`, median of N fresh processes.
  6. Runtime: the output of tools/bench_runtime.py (run as a subprocess).
  7. Batch work on the process pool (tools/bench/batch_check.py): `fxc check -j 2 DIR` of 120
     effects against `-j 1` and against one `fxc check FILE` process per file.
  8. Direct SPIR-V: one cold `fxc compile effects/X.fx -t spirv` process per shipped effect (with
     and without spirv-val) against `glslangValidator -G` once per pass stage on our glsl450
     GLSL, paired runs, wall and CPU; the back end in process (direct vs glslang route); and where
     one cold `fxc compile effects/bump.fx -t spirv` spends its time
     (tools/bench/bench_spirv_direct.py).
  9. `fxc report` over the shipped effects, `-j 2`: wall and CPU of every process under it, beside
     the figure before issue 18 part 4, and its slowest rows (tools/bench/bench_report.py).
Each figure is a median with its spread (min..max) over N runs.  The fxc subprocesses run with
bytecode caching allowed (PYTHONDONTWRITEBYTECODE unset), as an installed package would, and
with a private temporary FXC_CACHE_DIR; everything temporary is removed afterwards.
"""
from __future__ import annotations

import argparse
import os
import platform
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
import bench_report  # noqa: E402
import bench_spirv_direct  # noqa: E402
import per_effect  # noqa: E402

import bench_startup  # noqa: E402  (tools/bench_startup.py)


def spread(xs, scale=1e3, fmt="{:.1f}"):
    f = fmt.format
    return f"{f(statistics.median(xs) * scale)} ({f(min(xs) * scale)}..{f(max(xs) * scale)})"


def machine_line() -> str:
    gl = "GL renderer: n/a"
    code = ("import moderngl\nc = moderngl.create_standalone_context(backend='egl')\n"
            "print(c.info.get('GL_RENDERER', '?'), '|', c.info.get('GL_VERSION', '?'))")
    try:
        p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
        if p.returncode == 0 and p.stdout.strip():
            gl = "GL renderer: " + p.stdout.strip().splitlines()[-1]
    except (OSError, subprocess.TimeoutExpired):
        pass
    g = shutil.which("glslangValidator")
    gv = "glslang: not found"
    if g:
        p = subprocess.run([g, "--version"], capture_output=True, text=True)
        gv = "glslang: " + (p.stdout.splitlines()[0].strip() if p.stdout else "?")
    return (f"{os.cpu_count()} CPUs ({platform.machine()}, {platform.processor() or platform.system()}), "
            f"Python {platform.python_version()}, {gl}, {gv}")


def _env(cache_dir: Path, cache: bool) -> dict:
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONDONTWRITEBYTECODE", "FXC_DEBUG", "FXC_NO_CACHE")}
    env["PYTHONPATH"] = str(ROOT) + os.pathsep + env.get("PYTHONPATH", "")
    env["FXC_CACHE_DIR"] = str(cache_dir)
    if not cache:
        env["FXC_NO_CACHE"] = "1"
    return env


run_timed = per_effect.timed  # (wall s, CPU s of the child) of one run; exits on failure


def paired(runs: int) -> dict:
    glslang = shutil.which("glslangValidator")
    tmp = Path(tempfile.mkdtemp(prefix="fxc-bench-"))
    try:
        ours = per_effect.fxc_command() + ["compile", "effects/phong.fx", "-o", str(tmp / "out")]
        theirs = [glslang, "-D", "-V", "-S", "frag", "-e", "main", "-o", str(tmp / "ps.spv"),
                  str(ROOT / "tools" / "bench_data" / "phong_ps.hlsl")] if glslang else None
        cold_env, warm_env = _env(tmp / "cache", False), _env(tmp / "cache", True)
        subprocess.run(ours, check=True, capture_output=True, cwd=ROOT, env=cold_env)  # writes .pyc
        subprocess.run(ours, check=True, capture_output=True, cwd=ROOT, env=warm_env)  # fills the cache
        res = {k: [] for k in ("cold", "warm", "glslang", "r_cold", "r_warm",
                               "cpu_cold", "cpu_warm", "cpu_glslang", "rc_cold", "rc_warm")}
        for _ in range(runs):
            tc, cc = run_timed(ours, cold_env)
            tw, cw = run_timed(ours, warm_env)
            res["cold"].append(tc)
            res["warm"].append(tw)
            res["cpu_cold"].append(cc)
            res["cpu_warm"].append(cw)
            if theirs:
                tg, cg = run_timed(theirs)
                res["glslang"].append(tg)
                res["cpu_glslang"].append(cg)
                res["r_cold"].append(tc / tg)
                res["r_warm"].append(tw / tg)
                res["rc_cold"].append(cc / cg)
                res["rc_warm"].append(cw / cg)
        return res
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def in_process(repeat: int):
    import bench_compile
    shipped = sorted((ROOT / "effects").glob("*.fx"))
    rows = bench_compile.in_process(shipped, repeat=repeat)
    folder = [bench_compile.folder_once(shipped) for _ in range(max(3, repeat))]
    return rows, folder, len(shipped)


def scaling(sizes, repeat: int):
    import bench_frontend
    out = []
    for n in sizes:
        text = bench_frontend.generate(n)
        totals = []
        for _ in range(repeat if n < 100_000 else max(1, repeat // 2)):
            totals.append(bench_frontend.time_stages(text, f"<generated-{n}>", 1)["total"])
        out.append((n, text.count("\n"), totals))
    return out


def runtime_table(timeout: int) -> str:
    try:
        p = subprocess.run([sys.executable, str(ROOT / "tools" / "bench_runtime.py")], capture_output=True,
                           text=True, cwd=ROOT, timeout=timeout)
    except subprocess.TimeoutExpired:
        return f"(tools/bench_runtime.py did not finish within {timeout} s)"
    if p.returncode != 0:
        return "(tools/bench_runtime.py failed: " + (p.stderr.strip().splitlines() or ["?"])[-1] + ")"
    return p.stdout.strip()


def per_effect_section(runs: int) -> list[str]:
    """Item 1: its heading, what it times, and tools/bench/per_effect.py's tables."""
    lines = ["## 1. Per effect: cold `fxc compile` vs `glslangValidator -D -V` once per stage", "",
             f"Each shipped effect's distinct stages as plain HLSL (tools/bench_data/<effect>/*.hlsl, "
             f"tools/make_bench_hlsl.py); A = one `fxc compile effects/X.fx` process (`FXC_NO_CACHE=1`), "
             f"B = one `glslangValidator -D -V -S vert|frag -e ENTRY` process per pass stage (every "
             f"`compile` in every pass of every technique, as a user compiling each pass's shaders "
             f"would: phong.fx 2 passes x 2 stages = 4), in turn; the stricter columns count each "
             f"distinct (stage, entry, bound arguments) once (the first run of each stage file in "
             f"the same sequence: phong.fx 3); {runs} pairs in alternating order, bytecode cached "
             f"(tools/bench/per_effect.py).", ""]
    return lines + per_effect.report(per_effect.measure(runs), runs) + [""]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description="regenerate tools/bench/RESULTS.md")
    ap.add_argument("--runs", type=int, default=15, help="paired process runs (items 1, 2)")
    ap.add_argument("--repeat", type=int, default=5, help="in-process repeats (items 3, 4)")
    ap.add_argument("--quick", action="store_true", help="fewer runs, no 100k-line input")
    ap.add_argument("--no-runtime", action="store_true", help="skip item 6")
    ap.add_argument("--out", default=str(ROOT / "tools" / "bench" / "RESULTS.md"))
    args = ap.parse_args(argv)
    runs, repeat = (5, 2) if args.quick else (args.runs, args.repeat)
    sizes = (1000, 10_000) if args.quick else (1000, 10_000, 100_000)

    lines = ["# fxc benchmark results", "",
             f"Regenerated by `python tools/bench/run.py` on {time.strftime('%Y-%m-%d %H:%M')}.", "",
             "Machine: " + machine_line(), "",
             "Figures: median (min..max) over the runs stated; ms unless marked.", ""]

    lines += per_effect_section(runs)

    t_py = [run_timed([sys.executable, "-c", "pass"]) for _ in range(max(5, runs // 2))]
    r = paired(runs)
    lines += ["## 2. `fxc compile effects/phong.fx` vs `glslangValidator -D -V -S frag`", "",
              f"{runs} paired runs (cold fxc, warm fxc, glslang in turn; fxc is "
              f"`{' '.join(per_effect.fxc_command())}`, "
              f"the installed command). Bare `python -c pass`: wall {spread([w for w, _ in t_py])} ms, "
              f"CPU {spread([c for _, c in t_py])} ms.", "",
              "| | wall ms | wall ratio to glslang | CPU ms (user+sys) | CPU ratio |", "|---|---:|---:|---:|---:|"]
    f2 = "{:.2f}"
    if r["glslang"]:
        lines += [f"| fxc cold (`FXC_NO_CACHE=1`: every stage runs) | {spread(r['cold'])} | "
                  f"{spread(r['r_cold'], 1, f2)} | {spread(r['cpu_cold'])} | {spread(r['rc_cold'], 1, f2)} |",
                  f"| fxc warm (compile-cache hit) | {spread(r['warm'])} | {spread(r['r_warm'], 1, f2)} | "
                  f"{spread(r['cpu_warm'])} | {spread(r['rc_warm'], 1, f2)} |",
                  f"| glslangValidator | {spread(r['glslang'])} | 1 | {spread(r['cpu_glslang'])} | 1 |", ""]
    else:
        lines += [f"| fxc cold | {spread(r['cold'])} | n/a | {spread(r['cpu_cold'])} | n/a |",
                  f"| fxc warm | {spread(r['warm'])} | n/a | {spread(r['cpu_warm'])} | n/a |",
                  "", "glslangValidator not found: no ratio.", ""]

    rows, folder, n = in_process(repeat)
    lines += ["## 3. In-process compile, per shipped effect", "",
              f"Best of {repeat} in one process (parser tables already loaded).", "",
              "| effect | front end ms | glsl330 ms | glsl450 ms |", "|---|---:|---:|---:|"]
    for name, fe, be in rows:
        lines.append(f"| {name} | {fe * 1e3:.1f} | {be['glsl330'] * 1e3:.1f} | {be['glsl450'] * 1e3:.1f} |")
    lines += ["", f"Whole `effects/` folder ({n} files, front end + both targets, one process): "
                  f"{spread(folder)} ms over {len(folder)} runs.", ""]

    sc = scaling(sizes, repeat)
    lines += ["## 4. Scaling (front end: preprocess + parse + check + effect)", "",
              "| input | lines | total ms | lines/s | growth vs previous (10x input) |", "|---|---:|---:|---:|---:|"]
    prev = None
    for size, nl, totals in sc:
        med = statistics.median(totals)
        g = f"{med / prev:.1f}x" if prev else "-"
        lines.append(f"| generated {size // 1000}k | {nl} | {spread(totals)} | {nl / med:,.0f} | {g} |")
        prev = med
    lines += ["", "Linear means <= 11x per 10x of input.", ""]

    lines += ["## 5. Cold start-up budget (tools/bench_startup.py)", ""] + bench_startup.table(max(runs, 5)) + [""]
    lines += ["## 6. Runtime (tools/bench_runtime.py)", ""]
    lines += (["(skipped: --no-runtime)"] if args.no_runtime else ["```", runtime_table(600), "```"]) + [""]
    lines += batch_check.section(runs=min(runs, 5), jobs=2)
    lines += [""] + bench_spirv_direct.section(3 if args.quick else 7) + [""]
    lines += bench_report.section(runs=1, jobs=2) + [""]

    text = "\n".join(lines)
    Path(args.out).write_text(text, encoding="utf-8")
    print(text)
    print(f"\nwrote {args.out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
