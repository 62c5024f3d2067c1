"""Cost of `--safe-math`: frame time of shipped lighting effects with and without the GLSL
backend's guards (normalize of a zero vector -> 0, pow(0, 0) -> 1, frac below 1, fmod with a
huge quotient -> 0), on the same headless EGL context kind.

    python tools/bench/bench_safe_math.py [--size 512x512] [--frames 20] [--rounds 5]

Per effect / technique (phong Phong + BlinnPhong, normalmap NormalMapping, bump BumpMapping,
toon Toon3 + ToonEdges; sphere, yaw 30 deg, pitch -35 deg as in the gallery): the median frame
time over `--frames` frames, the median of that over `--rounds` rounds that alternate plain /
safe (so drift hits both alike), the ratio safe / plain, and how many guarded calls the pass
GLSL holds.  Prints a Markdown table.
"""
from __future__ import annotations

import argparse
import math
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))

CASES = [("phong.fx", "Phong"), ("phong.fx", "BlinnPhong"), ("normalmap.fx", "NormalMapping"),
         ("bump.fx", "BumpMapping"), ("toon.fx", "Toon3"), ("toon.fx", "ToonEdges")]
GUARDS = ("_fxc_safe_normalize(", "_fxc_safe_pow(", "_fxc_safe_frac(", "_fxc_fmod(")


def guarded_calls(effect, technique) -> int:
    from fxc.back.glsl import compile_pass
    n = 0
    for p in effect.technique(technique).passes:
        pp = compile_pass(effect, technique, p.name, "glsl330", safe_math=True)
        for src in (pp.vertex, pp.fragment):
            body = "\n".join(ln for ln in src.split("\n") if not ln.startswith(("float _fxc", "vec")))
            n += sum(body.count(g) for g in GUARDS)
    return n


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--size", default="512x512")
    ap.add_argument("--frames", type=int, default=20)
    ap.add_argument("--rounds", type=int, default=5)
    args = ap.parse_args(argv)
    w, h = (int(x) for x in args.size.lower().split("x"))
    import fxc
    effects_dir = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))), "effects")
    rts = {s: fxc.Runtime(size=(w, h), safe_math=s) for s in (False, True)}
    scene = fxc.Scene()
    scene.rotate(math.radians(30), math.radians(-35))
    renderer = rts[False].ctx.info.get("GL_RENDERER", "?")
    print(f"safe-math cost, {w}x{h} RGBA8, sphere, {args.frames} frames x {args.rounds} rounds, {renderer}, "
          f"{os.cpu_count()} CPUs\n")
    print("| effect | technique | guarded calls | plain ms | safe ms | safe / plain |")
    print("|---|---|---:|---:|---:|---:|")
    total = {False: 0.0, True: 0.0}
    for name, tech in CASES:
        eff = fxc.load(os.path.join(effects_dir, name))
        times = {False: [], True: []}
        for s in (False, True):  # warm-up: compile and link outside the timing
            rts[s].render(eff, tech, scene=scene, mesh="sphere")
        for r in range(args.rounds):
            for s in ((False, True) if r % 2 == 0 else (True, False)):
                f = rts[s].render(eff, tech, scene=scene, mesh="sphere", frames=args.frames)
                times[s].append(f.median_time * 1000)
        med = {s: statistics.median(v) for s, v in times.items()}
        for s in total:
            total[s] += med[s]
        print(f"| {name} | {tech} | {guarded_calls(eff, tech)} | {med[False]:.2f} | {med[True]:.2f} | "
              f"{med[True] / med[False]:.3f} |")
    print(f"| all | | | {total[False]:.2f} | {total[True]:.2f} | {total[True] / total[False]:.3f} |")
    for rt in rts.values():
        rt.release()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
