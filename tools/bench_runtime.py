"""Runtime overhead: a 10-pass post-process effect through `fxc.Runtime` against a hand-written
ModernGL program doing the same passes (same GLSL math, targets, samplers, draw calls) in the
same process and context kind.

    python tools/bench_runtime.py [--frames 30] [--sizes 1920x1080,64x64]

Prints, per size: median frame time (and the spread: min..max of the per-round medians) of both
paths, their ratio, and the per-pass Python overhead in microseconds ((runtime - raw) / passes),
which the small size isolates.  Rounds alternate runtime / raw so drift hits both alike.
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


class Raw:
    """The hand-written version: two RGBA8 targets, one program, a quad, ten draws."""

    def __init__(self, ctx, size, image):
        self.ctx = ctx
        w, h = size
        self.prog = ctx.program(vertex_shader=RAW_VS, fragment_shader=RAW_FS)
        self.prog["VPS"].value = (w, h)
        self.prog["Gain"].value = 0.9
        self.prog["S"].value = 0
        quad = np.array([[-1, 1, 0, 0, 0], [1, 1, 0, 1, 0], [-1, -1, 0, 0, 1], [1, -1, 0, 1, 1]], "f4")
        self.vbo = ctx.buffer(quad.tobytes())
        self.ibo = ctx.buffer(np.array([0, 1, 2, 2, 1, 3], "u4").tobytes())
        self.vao = ctx.vertex_array(self.prog, [(self.vbo, "3f 2f", "pos", "uv_in")], index_buffer=self.ibo,
                                    index_element_size=4)
        self.texs = [ctx.texture(size, 4) for _ in range(2)]
        self.out = ctx.texture(size, 4)
        self.fbos = [ctx.framebuffer([t]) for t in self.texs]
        self.out_fbo = ctx.framebuffer([self.out])
        self.src = ctx.texture(size, 4, (np.clip(image, 0, 1) * 255).astype(np.uint8).tobytes())
        self.sampler = ctx.sampler(repeat_x=False, repeat_y=False, filter=(ctx.NEAREST, ctx.NEAREST))

    def frame(self):
        ctx = self.ctx
        ctx.disable(ctx.DEPTH_TEST | ctx.CULL_FACE | ctx.BLEND)
        self.fbos[0].use()
        self.sampler.use(0)
        self.src.use(0)
        self.vao.render()  # the ScriptExternal copy (the runtime blits the input here)
        for i in range(PASSES):
            src, dst = (0, 1) if i % 2 == 0 else (1, 0)
            (self.out_fbo if i == PASSES - 1 else self.fbos[dst]).use()
            self.texs[src].use(0)
            self.vao.render()
        ctx.finish()

    def release(self):
        for o in [self.prog, self.vbo, self.ibo, self.vao, self.out, self.out_fbo, self.src, self.sampler,
                  *self.texs, *self.fbos]:
            o.release()


def bench(size, frames, rounds=5):
    import fxc
    rt = fxc.Runtime(size=size)
    eff = fxc.load(None, text=effect_source())
    rng = np.random.default_rng(1)
    img = rng.random((size[1], size[0], 4)).astype(np.float32)
    rt.render(eff, input=img)  # compile, JIT, allocate
    with rt.ctx:
        raw = Raw(rt.ctx, size, img)
        raw.frame()
    rt_med, raw_med = [], []
    for _ in range(rounds):
        f = rt.render(eff, input=img, frames=frames)
        rt_med.append(statistics.median(f.times))
        with rt.ctx:
            ts = []
            for _ in range(frames):
                t0 = time.perf_counter()
                raw.frame()
                ts.append(time.perf_counter() - t0)
        raw_med.append(statistics.median(ts))
    with rt.ctx:
        raw.release()
    rt.release()
    return rt_med, raw_med


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=30)
    ap.add_argument("--sizes", default="1920x1080,64x64")
    args = ap.parse_args(argv)
    import platform
    print(f"machine: {platform.machine()} {os.cpu_count()} cpu, Python {platform.python_version()}")
    for s in args.sizes.split(","):
        w, h = (int(x) for x in s.lower().split("x"))
        rt_med, raw_med = bench((w, h), args.frames)
        a, b = statistics.median(rt_med), statistics.median(raw_med)
        print(f"{w}x{h}, {PASSES} passes + ScriptExternal copy: runtime {a * 1e3:.3f} ms "
              f"[{min(rt_med) * 1e3:.3f}..{max(rt_med) * 1e3:.3f}], raw moderngl {b * 1e3:.3f} ms "
              f"[{min(raw_med) * 1e3:.3f}..{max(raw_med) * 1e3:.3f}], ratio {a / b:.3f}, "
              f"overhead {(a - b) / (PASSES + 1) * 1e6:.1f} us/pass")
    return 0


if __name__ == "__main__":
    sys.exit(main())
