#!/usr/bin/env python3
"""SPIR-V compile benchmark: per shipped effect, in-process, the median of N runs of the back
end on an already-parsed effect:

* GLSL      `compile_effect(effect, "glsl450")` (text only)
* SPIR-V GL `compile_effect_spirv(effect, "opengl")` (glsl450 + glslangValidator -G + spirv-val)
* SPIR-V VK `compile_effect_spirv(effect, "vulkan")` (glsl450vk + glslangValidator -V + spirv-val)

and each SPIR-V time as a ratio of the GLSL time.  The tools run as child processes (both
stages of every pass side by side, up to the CPU count), so the SPIR-V numbers are mostly
glslang start-up.  Nothing is written to disk.

    python tools/bench_spirv.py [--runs 5] [--no-validate]
"""
from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def median_ms(fn, runs: int) -> float:
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times) * 1000


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5, help="runs per measurement (median; default 5)")
    ap.add_argument("--no-validate", action="store_true", help="skip spirv-val (glslang only)")
    args = ap.parse_args(argv)

    from fxc.back.glsl import compile_effect
    from fxc.back.spirv import compile_effect_spirv, compile_glsl, glslang_path
    from fxc.diagnostics import Diagnostics
    from fxc.effect.load import run_frontend

    if glslang_path() is None:
        print("glslangValidator not found: install the Debian package glslang-tools", file=sys.stderr)
        return 1
    check = not args.no_validate
    rows = []
    for p in sorted((ROOT / "effects").glob("*.fx")):
        r = run_frontend(str(p))
        if r.effect is None or r.diagnostics.has_errors:
            print(f"{p.name}: does not compile, skipped", file=sys.stderr)
            continue
        npass = sum(len(t.passes) for t in r.effect.techniques)
        d = Diagnostics(r.effect.unit)
        compile_effect_spirv(r.effect, "opengl", diagnostics=d, check=check)  # warm-up, and a sanity check
        if d.has_errors:
            print(f"{p.name}: {d.render(caret=False)}", file=sys.stderr)
        glsl = median_ms(lambda r=r: compile_effect(r.effect, "glsl450"), args.runs)
        gl = median_ms(lambda r=r: compile_effect_spirv(r.effect, "opengl", check=check), args.runs)
        vk = median_ms(lambda r=r: compile_effect_spirv(r.effect, "vulkan", check=check), args.runs)
        rows.append((p.name, npass, glsl, gl, vk))

    one = median_ms(lambda: compile_glsl("#version 450 core\nvoid main() {}\n", "vertex"), args.runs)
    print(f"median of {args.runs} runs, in-process back end only (front end excluded); "
          f"{os.cpu_count()} CPUs; spirv-val {'on' if check else 'off'}")
    head = (f"{'effect':<18} {'passes':>6} {'GLSL ms':>9} {'SPV-GL ms':>10} {'x GLSL':>7} {'SPV-VK ms':>10} "
            f"{'x GLSL':>7}")
    print(head)
    print("-" * len(head))
    for name, n, glsl, gl, vk in rows:
        print(f"{name:<18} {n:>6} {glsl:>9.1f} {gl:>10.1f} {gl / glsl:>7.1f} {vk:>10.1f} {vk / glsl:>7.1f}")
    tg, tgl, tvk = (sum(r[i] for r in rows) for i in (2, 3, 4))
    print("-" * len(head))
    print(f"{'total':<18} {sum(r[1] for r in rows):>6} {tg:>9.1f} {tgl:>10.1f} {tgl / tg:>7.1f} {tvk:>10.1f} "
          f"{tvk / tg:>7.1f}")
    print(f"one glslangValidator run on an empty vertex shader: {one:.1f} ms")
    return 0


if __name__ == "__main__":
    sys.exit(main())
