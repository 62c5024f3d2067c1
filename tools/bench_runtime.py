"""Runtime overhead: a 10-pass post-process effect through `fxc.Runtime` against a hand-written
ModernGL program doing the same passes (same GLSL math, targets, samplers, draw calls) in the
same process and context; then every shipped post-process technique through the runtime.

    python tools/bench_runtime.py [--sizes 1920x1080,64x64] [--rounds R] [--frames F]
                                  [--shipped | --no-shipped] [--shipped-size 1920x1080]

Method.  Per size, R paired blocks (default 24 at >= 512x512 pixels, else 40); a block is F
frames of the runtime then F frames of the raw path, the order swapped every other block, so
slow drift and bursts of load on the machine hit both paths alike (F defaults to 3 at 1920x1080
and scales with 1 / pixel count up to 100; 64x64 gets 100).  Each path renders one more, untimed
frame at the start of its block (the runtime uploads its input image in its first frame of a
render; the raw path's first frame after a switch warms it the same way).  Every frame is timed
the same way for both paths, start to the end of `ctx.finish()`: wall time
(`time.perf_counter`, the runtime's `Frame.times`) and the calling thread's CPU time
(`time.thread_time`, `Frame.cpu_times`).

Printed per size: the median wall frame time of each path with its spread (min..max of the
per-block medians); the ratio runtime / raw as the median over blocks of (runtime block median /
raw block median of the same pair) with its min..max and a ~95% confidence interval of that
median (order statistics: how far the noise leaves the figure); and the per-pass overhead in
microseconds from the calling thread's CPU time, "CPU overhead" = (median runtime CPU - median
raw CPU) / (passes + 1 draws), with the min..max of the same figure per block and the same
difference taken between the fastest frames of each path (the cost with the least interference
from other load), next to the wall-clock version of it.

The CPU-time figure is the overhead figure: thread CPU time counts what the calling thread does
(Python, ModernGL, the driver's command submission and binning), not llvmpipe's rasteriser
threads, nor time spent waiting in `finish()` or for a free scene.  A wall-clock difference of
two ~1 ms (64x64) or ~160 ms (1080p) llvmpipe frames carries the rasteriser's run-to-run noise
(tens of microseconds per frame and more on a loaded 2-core machine), which is bigger than the
Python cost being measured.  The small size's CPU figure is the per-pass Python overhead; at
1080p the same Python code takes several times more CPU time (it runs between waits for the
rasteriser threads, which share the cores and caches), so the 1080p CPU figure is an upper
bound, not the Python cost.  Besides its Python, the runtime does one thing per frame that the
raw path does not: it clears its back buffer (colour and depth, about 1 ms of llvmpipe time at
1080p), which is in the wall-clock ratio.

Last for the sizes, `python_only`: both paths at 64x64 with the draw calls and `ctx.finish()`
stubbed out (every other GL call still made), timed by thread CPU: the runtime's own per-pass
Python cost without the driver's work and its cache pollution, the steadiest of the figures.

Then (skip with --no-shipped; only it with --shipped) every technique of every shipped
post-process effect (effects/*.fx whose STANDARDSGLOBAL has ScriptOrder = "postprocess") at
--shipped-size with a random input image, through the runtime alone (there is no hand-written
version of those): median wall ms per frame [min..max], median thread-CPU ms per frame, the
draws per frame (counted through `moderngl.VertexArray.render` in one untimed frame, the
ScriptExternal blit included) and CPU per draw (the whole calling-thread cost of a frame over
its draws: runtime, ModernGL and driver submission, not an overhead over raw).
"""
from __future__ import annotations

import argparse
import os
import statistics
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

import numpy as np  # noqa: E402

PASSES = 10

FX = """
float Script : STANDARDSGLOBAL < string ScriptClass = "scene"; string ScriptOrder = "postprocess";
    string ScriptOutput = "color"; string Script = "Technique=Chain;"; > = 0.8;
float2 VPS : ViewportPixelSize;
texture A : RENDERCOLORTARGET < float2 ViewPortRatio = {1, 1}; string Format = "A8R8G8B8"; >;
texture B : RENDERCOLORTARGET < float2 ViewPortRatio = {1, 1}; string Format = "A8R8G8B8"; >;
sampler2D SA = sampler_state { Texture = <A>; MinFilter = Point; MagFilter = Point; MipFilter = None;
    AddressU = Clamp; AddressV = Clamp; };
sampler2D SB = sampler_state { Texture = <B>; MinFilter = Point; MagFilter = Point; MipFilter = None;
    AddressU = Clamp; AddressV = Clamp; };
float Gain = 0.9;
struct VO { float4 Pos : POSITION; float2 UV : TEXCOORD0; };
VO QuadVS(float3 p : POSITION, float2 uv : TEXCOORD0) { VO o; o.Pos = float4(p, 1); o.UV = uv; return o; }
float4 Blur(float2 uv : TEXCOORD0, uniform sampler2D S) : COLOR0 {
    float2 d = 1.0 / VPS;
    return Gain * (tex2D(S, uv) * 0.4 + (tex2D(S, uv + float2(d.x, 0)) + tex2D(S, uv - float2(d.x, 0))
                 + tex2D(S, uv + float2(0, d.y)) + tex2D(S, uv - float2(0, d.y))) * 0.15);
}
%PASSES%
technique Chain < string Script = "RenderColorTarget0=A; ScriptExternal=color; %SCRIPT%"; > { %PASSDECLS% }
"""


def effect_source() -> str:
    script, decls = [], []
    for i in range(PASSES):
        src, dst = ("SA", "B") if i % 2 == 0 else ("SB", "A")
        last = i == PASSES - 1
        script.append(f"Pass=P{i};")
        decls.append(f'pass P{i} < string Script = "RenderColorTarget0={"" if last else dst}; Draw=Buffer;"; > '
                     f"{{ VertexShader = compile vs_4_0 QuadVS(); PixelShader = compile ps_4_0 Blur({src}); "
                     f"ZEnable = false; ZWriteEnable = false; CullMode = None; }}")
    return FX.replace("%PASSES%", "").replace("%SCRIPT%", " ".join(script)).replace("%PASSDECLS%", "\n".join(decls))


RAW_VS = """#version 330 core
layout(location = 0) in vec3 pos; layout(location = 2) in vec2 uv_in; out vec2 uv;
void main() { uv = uv_in; gl_Position = vec4(pos.x, -pos.y, pos.z, 1.0); }
"""
RAW_FS = """#version 330 core
uniform sampler2D S; uniform vec2 VPS; uniform float Gain; in vec2 uv; out vec4 color;
void main() {
    vec2 d = 1.0 / VPS;
    color = Gain * (texture(S, uv) * 0.4 + (texture(S, uv + vec2(d.x, 0)) + texture(S, uv - vec2(d.x, 0))
            + texture(S, uv + vec2(0, d.y)) + texture(S, uv - vec2(0, d.y))) * 0.15);
}
"""


COPY_FS = """#version 330 core
uniform sampler2D S; in vec2 uv; out vec4 color;
void main() { color = texture(S, uv); }
"""


class Raw:
    """The hand-written version: two RGBA8 targets, the input in a float32 texture (as the
    runtime keeps it), a copy program for the ScriptExternal copy (the runtime's blit), the blur
    program and a quad: eleven draws."""

    def __init__(self, ctx, size, image):
        self.ctx = ctx
        w, h = size
        self.prog = ctx.program(vertex_shader=RAW_VS, fragment_shader=RAW_FS)
        self.prog["VPS"].value = (w, h)
        self.prog["Gain"].value = 0.9
        self.prog["S"].value = 0
        self.copy = ctx.program(vertex_shader=RAW_VS, fragment_shader=COPY_FS)
        self.copy["S"].value = 0
        quad = np.array([[-1, 1, 0, 0, 0], [1, 1, 0, 1, 0], [-1, -1, 0, 0, 1], [1, -1, 0, 1, 1]], "f4")
        self.vbo = ctx.buffer(quad.tobytes())
        self.ibo = ctx.buffer(np.array([0, 1, 2, 2, 1, 3], "u4").tobytes())
        self.vao = ctx.vertex_array(self.prog, [(self.vbo, "3f 2f", "pos", "uv_in")], index_buffer=self.ibo,
                                    index_element_size=4)
        self.copy_vao = ctx.vertex_array(self.copy, [(self.vbo, "3f 2f", "pos", "uv_in")],
                                         index_buffer=self.ibo, index_element_size=4)
        self.texs = [ctx.texture(size, 4) for _ in range(2)]
        self.out = ctx.texture(size, 4)
        self.fbos = [ctx.framebuffer([t]) for t in self.texs]
        self.out_fbo = ctx.framebuffer([self.out])
        self.src = ctx.texture(size, 4, np.ascontiguousarray(image, np.float32).tobytes(), dtype="f4")
        self.sampler = ctx.sampler(repeat_x=False, repeat_y=False, filter=(ctx.NEAREST, ctx.NEAREST))

    def frame(self):
        ctx = self.ctx
        ctx.disable(ctx.DEPTH_TEST | ctx.CULL_FACE | ctx.BLEND)
        self.fbos[0].use()
        self.sampler.use(0)
        self.src.use(0)
        self.copy_vao.render()  # the ScriptExternal copy (the runtime blits the input here)
        for i in range(PASSES):
            src, dst = (0, 1) if i % 2 == 0 else (1, 0)
            (self.out_fbo if i == PASSES - 1 else self.fbos[dst]).use()
            self.texs[src].use(0)
            self.vao.render()
        ctx.finish()

    def timed(self, frames):
        """`frames` frames, each timed like `Runtime.render` times its frames."""
        clock, cpu_clock = time.perf_counter, time.thread_time
        wall, cpu = [], []
        with self.ctx:
            for _ in range(frames):
                t0, c0 = clock(), cpu_clock()
                self.frame()
                c1, t1 = cpu_clock(), clock()
                wall.append(t1 - t0)
                cpu.append(c1 - c0)
        return wall, cpu

    def release(self):
        for o in [self.prog, self.copy, self.vbo, self.ibo, self.vao, self.copy_vao, self.out, self.out_fbo,
                  self.src, self.sampler, *self.texs, *self.fbos]:
            o.release()


def default_frames(size) -> int:
    return max(3, min(100, round(3 * 1920 * 1080 / (size[0] * size[1]))))


def default_rounds(size) -> int:
    return 24 if size[0] * size[1] >= 512 * 512 else 40


def median_ci(values, z=1.96):
    """A distribution-free ~95% confidence interval of the median of `values` (order statistics,
    the binomial's normal approximation); the whole range when there are too few values."""
    v = sorted(values)
    n = len(v)
    k = int((n - z * n ** 0.5) / 2)  # 0-based rank of the lower bound
    if k < 0 or n < 6:
        return v[0], v[-1]
    return v[k], v[n - 1 - k]


def test_image(size):
    rng = np.random.default_rng(1)
    return rng.random((size[1], size[0], 4)).astype(np.float32)


def warmed_up(rt, size):
    """(effect, input image, Raw) at `size`, both paths rendered twice: programs compiled and
    JIT-ed, targets allocated.  The caller releases the Raw (inside `rt.ctx`)."""
    import fxc
    rt.size = size
    eff = fxc.load(None, text=effect_source())
    img = test_image(size)
    rt.render(eff, input=img, frames=2)
    with rt.ctx:
        raw = Raw(rt.ctx, size, img)
    raw.timed(2)
    return eff, img, raw


def bench(rt, size, frames, rounds):
    """Per path: [(wall times, cpu times)] per block, the warm-up frame of each block dropped."""
    eff, img, raw = warmed_up(rt, size)
    blocks = {"rt": [], "raw": []}

    def run_rt():
        f = rt.render(eff, input=img, frames=frames + 1)
        blocks["rt"].append((f.times[1:], f.cpu_times[1:]))

    def run_raw():
        wall, cpu = raw.timed(frames + 1)
        blocks["raw"].append((wall[1:], cpu[1:]))

    for b in range(rounds):
        for run in ((run_rt, run_raw) if b % 2 == 0 else (run_raw, run_rt)):
            run()
    with rt.ctx:
        raw.release()
    return blocks


def report(size, blocks) -> list[str]:
    med = statistics.median
    draws = PASSES + 1
    rt_b, raw_b = blocks["rt"], blocks["raw"]
    rt_wall = [med(w) for w, _ in rt_b]
    raw_wall = [med(w) for w, _ in raw_b]
    ratios = [a / b for a, b in zip(rt_wall, raw_wall)]
    rt_cpu = [med(c) for _, c in rt_b]
    raw_cpu = [med(c) for _, c in raw_b]
    cpu_over = [(a - b) / draws * 1e6 for a, b in zip(rt_cpu, raw_cpu)]
    wall_over = [(a - b) / draws * 1e6 for a, b in zip(rt_wall, raw_wall)]
    all_ = lambda bl, k: [x for blk in bl for x in blk[k]]  # noqa: E731
    a, b = med(all_(rt_b, 0)), med(all_(raw_b, 0))
    ca, cb = med(all_(rt_b, 1)), med(all_(raw_b, 1))
    cpu_min = (min(all_(rt_b, 1)) - min(all_(raw_b, 1))) / draws * 1e6
    lo, hi = median_ci(ratios)
    w, h = size
    n = len(rt_b[0][0])
    return [
        f"{w}x{h}, {PASSES} passes + ScriptExternal copy, {len(rt_b)} blocks x {n} frames per path: "
        f"wall runtime {a * 1e3:.3f} ms [{min(rt_wall) * 1e3:.3f}..{max(rt_wall) * 1e3:.3f}], "
        f"raw moderngl {b * 1e3:.3f} ms [{min(raw_wall) * 1e3:.3f}..{max(raw_wall) * 1e3:.3f}], "
        f"ratio {med(ratios):.3f} [{min(ratios):.3f}..{max(ratios):.3f}], 95% CI of the median {lo:.3f}..{hi:.3f}",
        f"{w}x{h}, thread CPU per frame: runtime {ca * 1e3:.3f} ms, raw moderngl {cb * 1e3:.3f} ms; "
        f"CPU overhead {(ca - cb) / draws * 1e6:.1f} us/pass [{min(cpu_over):.1f}..{max(cpu_over):.1f}], "
        f"from the fastest frames {cpu_min:.1f} us/pass "
        f"(wall-clock: {(a - b) / draws * 1e6:.1f} us/pass [{min(wall_over):.1f}..{max(wall_over):.1f}])",
    ]


def python_only(rt, size=(64, 64), frames=2000) -> str:
    """Both paths with the draw calls and ctx.finish() replaced by no-ops (every other GL call
    still runs): what is left is each path's own Python and its GL state calls, without the
    driver's per-draw work or its cache pollution, so the difference is the runtime's per-pass
    Python cost itself (deterministic, unlike the CPU figure of a real frame)."""
    import moderngl
    eff, img, raw = warmed_up(rt, size)
    saved = moderngl.VertexArray.render, moderngl.Context.finish
    moderngl.VertexArray.render = lambda self, *a, **k: None
    moderngl.Context.finish = lambda self: None
    try:
        a, b = [], []
        for _ in range(5):
            a.append(statistics.median(rt.render(eff, input=img, frames=frames).cpu_times))
            b.append(statistics.median(raw.timed(frames)[1]))
    finally:
        moderngl.VertexArray.render, moderngl.Context.finish = saved
        with rt.ctx:
            raw.release()
    ma, mb = statistics.median(a), statistics.median(b)
    over = [(x - y) / (PASSES + 1) * 1e6 for x, y in zip(a, b)]
    return (f"{size[0]}x{size[1]}, draws and finish stubbed (Python + GL state calls only), thread CPU per frame: "
            f"runtime {ma * 1e6:.1f} us, raw moderngl {mb * 1e6:.1f} us; runtime Python overhead "
            f"{(ma - mb) / (PASSES + 1) * 1e6:.1f} us/pass [{min(over):.1f}..{max(over):.1f}]")


def shipped_effects():
    """(name, Effect) of every shipped post-process effect."""
    import fxc
    root = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "effects")
    out = []
    for fn in sorted(os.listdir(root)):
        if not fn.endswith(".fx"):
            continue
        eff = fxc.load(os.path.join(root, fn))
        sg = eff.by_semantic("STANDARDSGLOBAL")
        if sg and str(sg[0].annotation("ScriptOrder", "")).lower() == "postprocess":
            out.append((fn, eff))
    return out


def count_draws(rt, eff, tech, img) -> int:
    import moderngl
    real = moderngl.VertexArray.render
    n = [0]

    def counting(self, *a, **k):
        n[0] += 1
        return real(self, *a, **k)

    moderngl.VertexArray.render = counting
    try:
        rt.render(eff, tech, input=img)
    finally:
        moderngl.VertexArray.render = real
    return n[0]


def shipped(rt, size, frames) -> list[str]:
    med = statistics.median
    rt.size = size
    img = test_image(size)
    w, h = size
    lines = [f"shipped post-process techniques at {w}x{h} through the runtime, {frames} frames each "
             f"(wall ms per frame [min..max], thread-CPU ms per frame, draws per frame, CPU per draw):"]
    for fn, eff in shipped_effects():
        for tech in eff.techniques:
            rt.render(eff, tech.name, input=img, frames=2)  # compile, JIT, allocate
            draws = count_draws(rt, eff, tech.name, img)
            f = rt.render(eff, tech.name, input=img, frames=frames + 1)
            wall, cpu = f.times[1:], f.cpu_times[1:]
            per_draw = f"{med(cpu) / draws * 1e6:.1f} us/draw" if draws else "-"
            lines.append(f"  {fn} {tech.name}: wall {med(wall) * 1e3:.3f} ms [{min(wall) * 1e3:.3f}.."
                         f"{max(wall) * 1e3:.3f}], cpu {med(cpu) * 1e3:.3f} ms, {draws} draws, {per_draw}")
    return lines


def parse_size(s):
    w, h = (int(x) for x in s.lower().split("x"))
    return w, h


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=None,
                    help="timed frames per path per block (default: 3 at 1920x1080, scaled by 1 / pixels, <= 100)")
    ap.add_argument("--rounds", type=int, default=None,
                    help="paired blocks per size (default: 24 at >= 512x512, else 40)")
    ap.add_argument("--sizes", default="1920x1080,64x64")
    g = ap.add_mutually_exclusive_group()
    g.add_argument("--shipped", action="store_true", help="only the shipped post-process techniques")
    g.add_argument("--no-shipped", action="store_true", help="skip the shipped post-process techniques")
    ap.add_argument("--shipped-size", default="1920x1080")
    ap.add_argument("--shipped-frames", type=int, default=5)
    args = ap.parse_args(argv)
    import platform

    import fxc
    rt = fxc.Runtime(size=(64, 64))
    renderer = rt.ctx.info.get("GL_RENDERER", "?")
    print(f"machine: {platform.machine()} {os.cpu_count()} cpu, Python {platform.python_version()}, "
          f"GL {renderer}", flush=True)
    try:
        if not args.shipped:
            for s in args.sizes.split(","):
                size = parse_size(s)
                frames = args.frames or default_frames(size)
                rounds = args.rounds or default_rounds(size)
                for line in report(size, bench(rt, size, frames, rounds)):
                    print(line, flush=True)
            print(python_only(rt), flush=True)
        if not args.no_shipped:
            for line in shipped(rt, parse_size(args.shipped_size), args.shipped_frames):
                print(line, flush=True)
    finally:
        rt.release()
    return 0


if __name__ == "__main__":
    sys.exit(main())
