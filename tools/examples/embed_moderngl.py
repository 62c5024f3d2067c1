"""fxc inside a ModernGL application: the application draws its own scene, fxc post-processes
it on the GPU, the application draws the result.

    python tools/examples/embed_moderngl.py [-o embed.png] [--size 320x240] [--angle 0.4]
                                            [--effect effects/color.fx] [--technique NAME]

The application (headless EGL here; a window's context works the same) owns the context and
its GL state.  Each frame it
1. draws a flat-coloured triangle, turned by `--angle` radians, over its clear colour into a
   texture of its own (with a depth buffer and the depth test on, its own viewport and
   program),
2. hands that texture to fxc as `input=` and one more texture of its own as `target=`: the
   effect (default effects/color.fx, its Script's technique) runs on the GPU, reading the
   scene the way the application drew it and writing the result the way the application will
   draw it (GL's orientation both ways; no pixels go through the CPU),
3. draws the result on a quad of its own, inset in a dark frame, with its state as before (fxc
   saved and restored everything it changed, and left the context current),
and writes the frame as a PNG (`-o`, default embed.png in the working folder), top row first.
tests/test_embed_example.py runs it and checks the colours against the effect's formula.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import moderngl
import numpy as np
from PIL import Image

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))  # run from a checkout without installing

import fxc  # noqa: E402

CLEAR = (0.12, 0.2, 0.6, 1.0)  # the application's background (x 255 is no half: RGBA8 stores it unambiguously)
TRIANGLE = (0.92, 0.32, 0.12)  # and its triangle's colour
FRAME = (0.05, 0.05, 0.05, 1.0)  # around the quad that shows the post-processed image
INSET = 1 / 8  # the quad leaves this fraction of the window on each side

SCENE_VS = """#version 330
uniform float angle;
in vec2 pos;
void main() {
    mat2 turn = mat2(cos(angle), sin(angle), -sin(angle), cos(angle));
    gl_Position = vec4(turn * pos * 0.45 + vec2(-0.4, 0.4), 0.5, 1.0);  // up and to the left
}
"""
SCENE_FS = """#version 330
uniform vec3 colour;
out vec4 o;
void main() { o = vec4(colour, 1.0); }
"""
QUAD_VS = """#version 330
uniform float inset;
in vec2 pos;
out vec2 uv;
void main() { gl_Position = vec4(pos * (1.0 - 2.0 * inset), 0.0, 1.0); uv = pos * 0.5 + 0.5; }
"""
QUAD_FS = """#version 330
uniform sampler2D image;
in vec2 uv;
out vec4 o;
void main() { o = texture(image, uv); }
"""


def parse_size(text: str) -> tuple[int, int]:
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected WxH, e.g. 320x240, not {text!r}") from None
    if w < 1 or h < 1:
        raise argparse.ArgumentTypeError(f"{text}: the size must be at least 1x1")
    return w, h


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("-o", "--out", default="embed.png", help="the PNG to write (default embed.png)")
    ap.add_argument("--size", type=parse_size, default=(320, 240), metavar="WxH", help="window size (320x240)")
    ap.add_argument("--angle", type=float, default=0.4, help="the triangle's turn in radians (0.4)")
    ap.add_argument("--effect", default=str(ROOT / "effects" / "color.fx"), help="the post-process (.fx)")
    ap.add_argument("--technique", default=None, help="its technique (default: what its Script picks)")
    args = ap.parse_args(argv)
    w, h = args.size
    out = Path(args.out)
    if not out.parent.is_dir():
        print(f"embed_moderngl: error: cannot write '{out}': no folder '{out.parent}'", file=sys.stderr)
        return 1

    # --- the application's own GL objects and state
    ctx = moderngl.create_standalone_context(backend="egl")
    scene_tex = ctx.texture((w, h), 4)
    scene = ctx.framebuffer(color_attachments=[scene_tex], depth_attachment=ctx.depth_renderbuffer((w, h)))
    post_tex = ctx.texture((w, h), 4)  # fxc renders into this one
    post_tex.filter = (moderngl.NEAREST, moderngl.NEAREST)
    window = ctx.simple_framebuffer((w, h))

    scene_prog = ctx.program(vertex_shader=SCENE_VS, fragment_shader=SCENE_FS)
    corners = [(math.cos(a), math.sin(a)) for a in (math.pi / 2, math.pi * 7 / 6, math.pi * 11 / 6)]  # CCW
    tri = ctx.vertex_array(scene_prog, [(ctx.buffer(np.array(corners, "f4").tobytes()), "2f", "pos")])
    quad_prog = ctx.program(vertex_shader=QUAD_VS, fragment_shader=QUAD_FS)
    quad_buf = ctx.buffer(np.array([-1, -1, 1, -1, -1, 1, 1, 1], "f4").tobytes())
    quad = ctx.vertex_array(quad_prog, [(quad_buf, "2f", "pos")])
    ctx.enable(moderngl.DEPTH_TEST | moderngl.CULL_FACE)
    ctx.depth_func = "<="

    # --- fxc, on the application's context
    effect = fxc.load(args.effect)
    with fxc.Runtime(ctx=ctx, size=(w, h)) as rt:
        # 1. the application's scene, into its own texture
        scene.use()
        scene.clear(*CLEAR, depth=1.0)
        scene_prog["angle"] = args.angle
        scene_prog["colour"] = TRIANGLE
        tri.render()
        # 2. the post-process: GPU to GPU, nothing read back
        info = rt.render(effect, args.technique, input=scene_tex, target=post_tex)
        for d in info.diagnostics:
            print(d.render(), file=sys.stderr)
        # 3. the application draws the result with its own state (depth test, culling: as it set them)
        window.use()
        window.clear(*FRAME, depth=1.0)
        post_tex.use(0)
        quad_prog["image"] = 0
        quad_prog["inset"] = INSET
        quad.render(moderngl.TRIANGLE_STRIP)
        pixels = np.frombuffer(window.read(components=4), np.uint8).reshape(h, w, 4)[::-1]  # top row first
    ctx.release()
    try:
        Image.fromarray(np.ascontiguousarray(pixels), "RGBA").save(out)
    except OSError as exc:
        print(f"embed_moderngl: error: cannot write '{out}': {exc.strerror or exc}", file=sys.stderr)
        return 1
    ms = info.times[0] * 1000
    print(f"wrote {out} ({w}x{h}, technique {info.technique}, {ms:.1f} ms with the programs' compile)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
