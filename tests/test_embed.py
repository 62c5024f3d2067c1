"""fxc inside someone else's GL program (issue 17): `Runtime(ctx=app_ctx)` leaves the
application's context current and its GL state as it was (checked by the application's own
draws before and after, and by glGet of every state fxc touches); `target=` renders into the
application's texture or framebuffer, upright when the application draws it with its own uv;
intermediate targets as moderngl textures; `input=` / `textures=` take what people pass (float,
uint8, uint16 arrays, PIL images, paths, moderngl textures; anything else is a TypeError);
`Frame.to_uint8()` / `to_pil()`; the package's face (`fxc.load`, `fxc.Runtime`, `fxc.Effect`,
`fxc.FxError`, `fxc.__version__`) and clear errors for wrong arguments."""
from __future__ import annotations

import ctypes
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import fxc
from conftest import ROOT, gl_context, gl_runtime

W, H = 8, 6

HEAD = """
float Script : STANDARDSGLOBAL < string ScriptClass = "scene"; string ScriptOrder = "postprocess";
    string ScriptOutput = "color"; string Script = "Technique=Main;"; > = 0.8;
texture SceneTex : RENDERCOLORTARGET < float2 ViewPortRatio = {1, 1}; string Format = "A32B32G32R32F"; >;
sampler2D SceneSamp = sampler_state { Texture = <SceneTex>; MinFilter = Point; MagFilter = Point;
    MipFilter = None; AddressU = Clamp; AddressV = Clamp; };
float2 VPS_ : ViewportPixelSize;
struct VO { float4 Pos : POSITION; float2 UV : TEXCOORD0; };
VO QuadVS(float3 p : POSITION, float2 uv : TEXCOORD0) { VO o; o.Pos = float4(p, 1); o.UV = uv + 0.5 / VPS_; return o; }
"""
# the input drawn as it is (point sampling at texel centres)
IDENTITY = HEAD + """
float4 PS(float2 uv : TEXCOORD0) : COLOR0 { return tex2D(SceneSamp, uv); }
technique Main < string Script = "RenderColorTarget0=SceneTex; ScriptExternal=color; RenderColorTarget0=; Pass=P;"; > {
    pass P < string Script = "Draw=Buffer;"; > { VertexShader = compile vs_3_0 QuadVS(); PixelShader = compile ps_3_0 PS();
        ZEnable = false; CullMode = None; } }
"""
# a texture parameter drawn as it is
TEXTURED = HEAD + """
texture Tex;
sampler2D TexSamp = sampler_state { Texture = <Tex>; MinFilter = Point; MagFilter = Point; MipFilter = None;
    AddressU = Clamp; AddressV = Clamp; };
float4 PS(float2 uv : TEXCOORD0) : COLOR0 { return tex2D(TexSamp, uv); }
technique Main < string Script = "Pass=P;"; > {
    pass P < string Script = "Draw=Buffer;"; > { VertexShader = compile vs_3_0 QuadVS(); PixelShader = compile ps_3_0 PS();
        ZEnable = false; CullMode = None; } }
"""
# an effect that sets every kind of state fxc maps to GL: targets, depth, stencil, blend,
# culling, write masks, fill mode, textures on several units, ScriptExternal's blit
STATEFUL = HEAD + """
texture Tex;
sampler2D TexSamp = sampler_state { Texture = <Tex>; MinFilter = Linear; MagFilter = Linear; MipFilter = Linear;
    AddressU = Mirror; AddressV = Border; BorderColor = 0xff00ff00; };
texture Depth : RENDERDEPTHSTENCILTARGET < float2 ViewPortRatio = {1, 1}; string Format = "D24S8"; >;
float4 PS(float2 uv : TEXCOORD0) : COLOR0 { return tex2D(SceneSamp, uv) * 0.5 + tex2D(TexSamp, uv * 3) * 0.5; }
technique Main < string Script = "RenderColorTarget0=SceneTex; RenderDepthStencilTarget=Depth; ClearSetDepth=VPS_;"
        "Clear=Depth; ScriptExternal=color; RenderColorTarget0=; RenderDepthStencilTarget=; Pass=A; Pass=B;"; > {
    pass A < string Script = "Draw=Buffer;"; > { VertexShader = compile vs_3_0 QuadVS(); PixelShader = compile ps_3_0 PS();
        ZEnable = true; ZFunc = Greater; ZWriteEnable = false; CullMode = CW; StencilEnable = true;
        StencilFunc = Always; StencilPass = Incr; StencilRef = 3; StencilWriteMask = 0x0f;
        AlphaBlendEnable = true; SrcBlend = InvDestColor; DestBlend = SrcAlpha; BlendOp = RevSubtract;
        ColorWriteEnable = Red | Alpha; FillMode = Wireframe; }
    pass B < string Script = "Draw=Buffer;"; > { VertexShader = compile vs_3_0 QuadVS(); PixelShader = compile ps_3_0 PS();
        ZEnable = false; CullMode = CCW; AlphaBlendEnable = true; SrcBlend = One; DestBlend = One;
        FillMode = Point; ColorWriteEnable = Green; } }
"""


def asymmetric(w=W, h=H) -> np.ndarray:
    """Quadrants red / green (top), blue / white (bottom), a yellow top-left pixel: any flip
    or transpose shows."""
    img = np.zeros((h, w, 4), np.float32)
    img[..., 3] = 1
    img[: h // 2, : w // 2, 0] = 1
    img[: h // 2, w // 2 :, 1] = 1
    img[h // 2 :, : w // 2, 2] = 1
    img[h // 2 :, w // 2 :, :3] = 1
    img[0, 0] = (1, 1, 0, 1)
    return img


def gl_rows(tex, dtype="f1") -> np.ndarray:
    """A moderngl texture's level 0 as numpy, GL row 0 (the bottom of the picture) first."""
    w, h = tex.size
    raw = np.frombuffer(tex.read(), np.uint8 if dtype == "f1" else np.float32).reshape(h, w, tex.components)
    return raw.astype(np.float32) / (255 if dtype == "f1" else 1)


@pytest.fixture(scope="module")
def app_ctx():
    ctx = gl_context()
    yield ctx
    ctx.release()


@pytest.fixture(scope="module")
def rt(app_ctx):
    r = fxc.Runtime(size=(W, H), ctx=app_ctx)
    yield r
    r.release()


# ----------------------------------------------------------------------------- raw GL queries
class _Raw:
    """glGet* through ctypes (moderngl has no glGet): the test's own look at GL, independent of
    fxc.runtime.gl."""

    def __init__(self):
        lib = None
        for name in ("libOpenGL.so.0", "libGL.so.1"):
            try:
                lib = ctypes.CDLL(name)
                break
            except OSError:
                continue
        assert lib is not None, "no libOpenGL / libGL"
        self.lib = lib
        egl = ctypes.CDLL("libEGL.so.1")
        egl.eglGetCurrentContext.restype = ctypes.c_void_p
        self.egl_current = egl.eglGetCurrentContext
        lib.glIsEnabled.restype = ctypes.c_ubyte
        lib.glIsEnabledi.restype = ctypes.c_ubyte
        lib.glIsEnabledi.argtypes = [ctypes.c_uint, ctypes.c_uint]
        lib.glActiveTexture.argtypes = [ctypes.c_uint]

    def ints(self, pname, n=1):
        a = (ctypes.c_int * 16)()
        self.lib.glGetIntegerv(ctypes.c_uint(pname), a)
        return tuple(a[:n])

    def floats(self, pname, n=1):
        a = (ctypes.c_float * 16)()
        self.lib.glGetFloatv(ctypes.c_uint(pname), a)
        return tuple(a[:n])

    def index_ints(self, pname, i):
        a = (ctypes.c_int * 4)()
        self.lib.glGetIntegeri_v(ctypes.c_uint(pname), ctypes.c_uint(i), a)
        return a[0]

    def index_bools(self, pname, i, n=4):
        a = (ctypes.c_ubyte * 4)()
        self.lib.glGetBooleani_v(ctypes.c_uint(pname), ctypes.c_uint(i), a)
        return tuple(a[:n])

    def enabled(self, cap):
        return self.lib.glIsEnabled(ctypes.c_uint(cap))


INT_STATES = {  # name: (enum, count)
    "DRAW_FRAMEBUFFER_BINDING": (0x8CA6, 1), "READ_FRAMEBUFFER_BINDING": (0x8CAA, 1),
    "VIEWPORT": (0x0BA2, 4), "SCISSOR_BOX": (0x0C10, 4), "CURRENT_PROGRAM": (0x8B8D, 1),
    "VERTEX_ARRAY_BINDING": (0x85B5, 1), "ARRAY_BUFFER_BINDING": (0x8894, 1),
    "PIXEL_PACK_BUFFER_BINDING": (0x88ED, 1), "PIXEL_UNPACK_BUFFER_BINDING": (0x88EF, 1),
    "ACTIVE_TEXTURE": (0x84E0, 1), "DEPTH_FUNC": (0x0B74, 1), "DEPTH_WRITEMASK": (0x0B72, 1),
    "CULL_FACE_MODE": (0x0B45, 1), "FRONT_FACE": (0x0B46, 1), "POLYGON_MODE": (0x0B40, 2),
    "CLIP_ORIGIN": (0x935C, 1), "CLIP_DEPTH_MODE": (0x935D, 1), "PACK_ALIGNMENT": (0x0D05, 1),
    "UNPACK_ALIGNMENT": (0x0CF5, 1), "UNPACK_ROW_LENGTH": (0x0CF2, 1), "STENCIL_FUNC": (0x0B92, 1),
    "STENCIL_REF": (0x0B97, 1), "STENCIL_VALUE_MASK": (0x0B93, 1), "STENCIL_FAIL": (0x0B94, 1),
    "STENCIL_PASS_DEPTH_FAIL": (0x0B95, 1), "STENCIL_PASS_DEPTH_PASS": (0x0B96, 1),
    "STENCIL_WRITEMASK": (0x0B98, 1), "STENCIL_BACK_FUNC": (0x8800, 1), "STENCIL_BACK_REF": (0x8CA3, 1),
    "STENCIL_BACK_WRITEMASK": (0x8CA5, 1), "STENCIL_BACK_PASS_DEPTH_PASS": (0x8803, 1),
    "PROVOKING_VERTEX": (0x8E4F, 1), "STENCIL_CLEAR_VALUE": (0x0B91, 1),
}
FLOAT_STATES = {
    "DEPTH_RANGE": (0x0B70, 2), "BLEND_COLOR": (0x8005, 4), "POINT_SIZE": (0x0B11, 1), "LINE_WIDTH": (0x0B21, 1),
    "COLOR_CLEAR_VALUE": (0x0C22, 4), "DEPTH_CLEAR_VALUE": (0x0B73, 1),
    "POLYGON_OFFSET_FACTOR": (0x8038, 1), "POLYGON_OFFSET_UNITS": (0x2A00, 1),
}
CAPS = {
    "BLEND": 0x0BE2, "DEPTH_TEST": 0x0B71, "CULL_FACE": 0x0B44, "STENCIL_TEST": 0x0B90, "SCISSOR_TEST": 0x0C11,
    "RASTERIZER_DISCARD": 0x8C89, "PROGRAM_POINT_SIZE": 0x8642, "DEPTH_CLAMP": 0x864F,
    "POLYGON_OFFSET_FILL": 0x8037, "FRAMEBUFFER_SRGB": 0x8DB9, "PRIMITIVE_RESTART": 0x8F9D,
    "MULTISAMPLE": 0x809D, "SAMPLE_ALPHA_TO_COVERAGE": 0x809E, "DITHER": 0x0BD0,
    "TEXTURE_CUBE_MAP_SEAMLESS": 0x884F, "COLOR_LOGIC_OP": 0x0BF2,
}
UNIT_BINDINGS = {"2D": 0x8069, "CUBE": 0x8514, "3D": 0x806A, "2D_ARRAY": 0x8C1D, "SAMPLER": 0x8919}


def gl_state(raw: _Raw, ctx) -> dict:
    """Everything fxc could change, read with glGet (and moderngl's own view of it)."""
    s = {k: raw.ints(e, n) for k, (e, n) in INT_STATES.items()}
    s.update({k: raw.floats(e, n) for k, (e, n) in FLOAT_STATES.items()})
    s.update({k: raw.enabled(e) for k, e in CAPS.items()})
    for i in range(8):  # per draw buffer
        s[f"BLEND[{i}]"] = raw.lib.glIsEnabledi(0x0BE2, i)
        s[f"BLEND_FUNC[{i}]"] = tuple(raw.index_ints(e, i) for e in (0x80C9, 0x80C8, 0x80CB, 0x80CA))
        s[f"BLEND_EQUATION[{i}]"] = tuple(raw.index_ints(e, i) for e in (0x8009, 0x883D))
        s[f"COLOR_WRITEMASK[{i}]"] = raw.index_bools(0x0C23, i)
    active = raw.ints(0x84E0)[0]
    for u in range(ctx.max_texture_units):
        raw.lib.glActiveTexture(0x84C0 + u)
        for k, e in UNIT_BINDINGS.items():
            s[f"unit{u}.{k}"] = raw.ints(e)
    raw.lib.glActiveTexture(active)
    s["moderngl fbo"] = ctx.fbo
    s["moderngl viewport"] = ctx.viewport
    s["moderngl front_face"] = ctx.front_face
    s["moderngl cull_face"] = ctx.cull_face
    return s


def changed(a: dict, b: dict) -> dict:
    return {k: (a[k], b[k]) for k in a if a[k] != b[k]}


# ----------------------------------------------------------------------------- the application
APP_VS = """#version 330
in vec2 in_pos; in float in_z; in vec3 in_col; out vec3 col; out vec2 uv;
void main() { gl_Position = vec4(in_pos, in_z, 1.0); col = in_col; uv = in_pos * 0.5 + 0.5; }
"""
APP_FS = """#version 330
uniform sampler2D tex; in vec3 col; in vec2 uv; out vec4 o;
void main() { o = vec4(col * texture(tex, uv).rgb, 0.75); }
"""


class App:
    """A small GL program with state of its own, set once: its framebuffer with a viewport
    inside it, depth test <, blending, back-face culling, a colour mask, a scissor box, a
    texture on unit 0 and one on the unit moderngl creates textures on, and GL's own clip
    control (a triangle at z < 0 is visible: D3D's [0, 1] range would clip it)."""

    def __init__(self, ctx):
        import moderngl
        self.ctx = ctx
        self.fbo = ctx.framebuffer(color_attachments=[ctx.texture((32, 32), 4)],
                                   depth_attachment=ctx.depth_texture((32, 32)))
        self.prog = ctx.program(vertex_shader=APP_VS, fragment_shader=APP_FS)
        tri = np.array([
            # x, y, z, r, g, b: a front-facing (CCW) triangle at z = -0.4 ...
            [-0.9, -0.9, -0.4, 1, 0, 0], [0.6, -0.9, -0.4, 1, 0, 0], [-0.9, 0.6, -0.4, 1, 0, 0],
            # ... one behind it, partly hidden by the depth test ...
            [-0.5, -0.5, 0.5, 0, 1, 1], [0.9, -0.5, 0.5, 0, 1, 1], [-0.5, 0.9, 0.5, 0, 1, 1],
            # ... and a back-facing (CW) one, culled
            [0.9, 0.9, 0.0, 1, 1, 1], [0.9, 0.0, 0.0, 1, 1, 1], [0.0, 0.9, 0.0, 1, 1, 1],
        ], np.float32)
        self.vbo = ctx.buffer(tri.tobytes())
        self.vao = ctx.vertex_array(self.prog, [(self.vbo, "2f 1f 3f", "in_pos", "in_z", "in_col")])
        pattern = np.array([[[255, 255, 255, 255], [128, 255, 255, 255]],
                            [[255, 128, 255, 255], [255, 255, 128, 255]]], np.uint8)
        self.tex = ctx.texture((2, 2), 4, pattern.tobytes())
        self.tex.filter = (moderngl.NEAREST, moderngl.NEAREST)
        self.other = ctx.texture((1, 1), 4, bytes([9, 9, 9, 9]))  # left on moderngl's own unit
        self.prog["tex"] = 0
        self.tex.use(0)
        self.fbo.viewport = (3, 2, 26, 28)
        self.fbo.scissor = (1, 1, 29, 30)
        self.fbo.color_mask = (True, True, False, True)
        self.fbo.use()
        ctx.enable(moderngl.DEPTH_TEST | moderngl.BLEND | moderngl.CULL_FACE)
        ctx.depth_func = "<"
        ctx.blend_func = (moderngl.SRC_ALPHA, moderngl.ONE_MINUS_SRC_ALPHA)
        ctx.front_face, ctx.cull_face = "ccw", "back"

    def frame(self) -> tuple[np.ndarray, np.ndarray]:
        """Clear and draw with whatever state GL holds now; read colour and depth back."""
        self.fbo.clear(0.1, 0.2, 0.3, 1.0, depth=1.0)
        self.vao.render()
        color = np.frombuffer(self.fbo.read(components=4), np.uint8).reshape(32, 32, 4)
        depth = np.frombuffer(self.fbo.read(attachment=-1, components=1, dtype="f4"), np.float32).reshape(32, 32)
        return color.copy(), depth.copy()


def test_the_application_draws_the_same_after_fxc_renders(app_ctx):
    raw = _Raw()
    app = App(app_ctx)
    before_img, before_depth = app.frame()
    colours = {tuple(p) for p in before_img.reshape(-1, 4)}
    assert len(colours) >= 4  # clear, the red triangle (its texels), the one behind it
    assert np.any(before_depth < 0.5)  # the z = -0.4 triangle (depth 0.3 in GL's range) was drawn
    out = app_ctx.texture((W, H), 4)  # (made before the snapshot: moderngl binds it on its own unit)
    state = gl_state(raw, app_ctx)
    current = raw.egl_current()
    rt = fxc.Runtime(size=(W, H), ctx=app_ctx)
    eff = fxc.load(None, text=STATEFUL)
    frame = rt.render(eff, input=asymmetric(), textures={"Tex": asymmetric(5, 3)}, reference=True)
    rt.render(fxc.load(str(ROOT / "effects" / "phong.fx")), target=out, keep_targets=True)
    rt.render(eff, input=out, textures={"Tex": out})
    assert raw.egl_current() == current, "the application's context is no longer current"
    assert changed(state, gl_state(raw, app_ctx)) == {}
    after_img, after_depth = app.frame()
    assert np.array_equal(after_img, before_img) and np.array_equal(after_depth, before_depth)
    rt.release()  # releasing deletes fxc's objects, and touches nothing else either
    assert raw.egl_current() == current
    assert changed(state, gl_state(raw, app_ctx)) == {}
    assert np.array_equal(app.frame()[0], before_img)
    assert frame.shape == (H, W, 4)


def test_the_application_state_does_not_leak_into_fxc(app_ctx):
    """The same render on an fxc context of its own and inside an application whose GL state is
    far from the defaults (scissor, sRGB writes, depth clamp, unpack row length, bound unpack
    buffer, blending, wireframe ...) gives the same pixels."""
    import moderngl
    eff = fxc.load(None, text=STATEFUL)
    img, tex = asymmetric(), asymmetric(5, 3)
    own = gl_runtime(size=(W, H))
    want = own.render(eff, input=img, textures={"Tex": tex})
    own.release()
    raw = _Raw()
    app = App(app_ctx)
    lib = raw.lib
    for cap in ("SCISSOR_TEST", "FRAMEBUFFER_SRGB", "DEPTH_CLAMP", "POLYGON_OFFSET_FILL", "RASTERIZER_DISCARD",
                "PROGRAM_POINT_SIZE", "COLOR_LOGIC_OP"):
        lib.glEnable(CAPS[cap])
    lib.glScissor(0, 0, 1, 1)
    lib.glPixelStorei(0x0CF2, 3)  # UNPACK_ROW_LENGTH
    lib.glPixelStorei(0x0D02, 2)  # PACK_ROW_LENGTH
    lib.glLogicOp(0x1501)  # GL_SET
    lib.glPolygonMode(0x0408, 0x1B01)  # FRONT_AND_BACK, LINE
    lib.glPolygonOffset(ctypes.c_float(4.0), ctypes.c_float(4.0))
    lib.glClipControl(0x8CA2, 0x935E)  # UPPER_LEFT, NEGATIVE_ONE_TO_ONE
    unpack = app_ctx.buffer(reserve=1 << 16)
    lib.glBindBuffer(0x88EC, unpack.glo)  # PIXEL_UNPACK_BUFFER
    lib.glBindBuffer(0x88EB, unpack.glo)  # PIXEL_PACK_BUFFER
    app_ctx.enable(moderngl.BLEND)
    state = gl_state(raw, app_ctx)
    rt = fxc.Runtime(size=(W, H), ctx=app_ctx)
    got = rt.render(eff, input=img, textures={"Tex": tex})
    assert changed(state, gl_state(raw, app_ctx)) == {}
    rt.release()
    lib.glBindBuffer(0x88EC, 0)
    lib.glBindBuffer(0x88EB, 0)
    assert np.array_equal(np.asarray(got), np.asarray(want))
    for cap in ("SCISSOR_TEST", "FRAMEBUFFER_SRGB", "DEPTH_CLAMP", "POLYGON_OFFSET_FILL", "RASTERIZER_DISCARD",
                "PROGRAM_POINT_SIZE", "COLOR_LOGIC_OP"):
        lib.glDisable(CAPS[cap])
    lib.glPixelStorei(0x0CF2, 0)
    lib.glPixelStorei(0x0D02, 0)
    lib.glPolygonMode(0x0408, 0x1B02)
    lib.glPolygonOffset(ctypes.c_float(0.0), ctypes.c_float(0.0))
    lib.glClipControl(0x8CA1, 0x935E)
    del app


def test_bound_scope_batches_renders_and_restores_once(app_ctx):
    raw = _Raw()
    App(app_ctx)
    state = gl_state(raw, app_ctx)
    current = raw.egl_current()
    with fxc.Runtime(size=(W, H), ctx=app_ctx) as rt:
        eff = fxc.load(None, text=IDENTITY)
        with rt.bound():
            a = rt.render(eff, input=asymmetric())
            b = rt.render(eff, input=asymmetric()[::-1])
            assert raw.ints(0x935D) == (0x935F,)  # inside: D3D's [0, 1] depth range
        assert np.array_equal(np.asarray(a), asymmetric()) and np.array_equal(np.asarray(b), asymmetric()[::-1])
        assert changed(state, gl_state(raw, app_ctx)) == {}
        assert raw.egl_current() == current


def test_an_own_runtime_leaves_the_application_context_current(app_ctx):
    raw = _Raw()
    app_ctx.__enter__()  # (no `with`: glcontext's EGL exit would leave no context current)
    current = raw.egl_current()
    assert current
    rt = gl_runtime(size=(4, 4))  # a context of fxc's own, made while the application's is current
    assert raw.egl_current() == current
    rt.render(fxc.load(None, text=IDENTITY), input=np.ones((4, 4, 4), np.float32))
    assert raw.egl_current() == current
    rt.release()
    assert raw.egl_current() == current


# ----------------------------------------------------------------------------- targets
def test_target_texture_is_upright_for_the_application(app_ctx, rt):
    """`target=` writes GL's convention: the application draws the texture on a quad with its
    own uv ((0, 0) bottom-left) and sees the picture the right way up; its rows, read with
    moderngl (bottom row first), are the Frame's rows (top first) reversed."""
    import moderngl
    eff = fxc.load(None, text=IDENTITY)
    img = asymmetric()
    tex = app_ctx.texture((W, H), 4)
    info = rt.render(eff, input=img, target=tex)
    assert not isinstance(info, np.ndarray) and info.technique == "Main" and len(info.times) == 1
    assert np.array_equal(gl_rows(tex)[::-1], img)
    assert np.array_equal(np.asarray(info.read()), img)  # read back only when asked
    # the application draws it on a full-screen quad of its own
    prog = app_ctx.program(vertex_shader="""#version 330
        in vec2 p; out vec2 uv; void main() { gl_Position = vec4(p, 0, 1); uv = p * 0.5 + 0.5; }""",
                           fragment_shader="""#version 330
        uniform sampler2D t; in vec2 uv; out vec4 o; void main() { o = texture(t, uv); }""")
    quad = app_ctx.buffer(np.array([-1, -1, 1, -1, -1, 1, 1, 1], np.float32).tobytes())
    vao = app_ctx.vertex_array(prog, [(quad, "2f", "p")])
    screen = app_ctx.simple_framebuffer((W, H))
    screen.use()
    screen.clear()
    app_ctx.enable_only(moderngl.NOTHING)  # (the module's other applications left their state)
    tex.use(0)
    vao.render(mode=app_ctx.TRIANGLE_STRIP)
    shown = np.frombuffer(screen.read(components=4), np.uint8).reshape(H, W, 4)[::-1]  # as a screen shows it
    assert np.array_equal(shown.astype(np.float32) / 255, img)
    assert tuple(shown[0, 0]) == (255, 255, 0, 255)  # yellow at the top-left


def test_target_framebuffer_and_size_follows_the_target(app_ctx):
    eff = fxc.load(None, text=IDENTITY)
    img = asymmetric(10, 4)
    col = app_ctx.texture((10, 4), 4, dtype="f4")
    fbo = app_ctx.framebuffer(color_attachments=[col])
    with fxc.Runtime(size=(3, 3), ctx=app_ctx) as rt:
        info = rt.render(eff, input=img, target=fbo)
        assert rt.size == (10, 4)
        assert np.array_equal(gl_rows(col, "f4")[::-1], img)
        assert np.array_equal(np.asarray(info.read()), img)
        rb = app_ctx.framebuffer(color_attachments=[app_ctx.renderbuffer((10, 4), 4, dtype="f4")])
        assert np.array_equal(np.asarray(rt.render(eff, input=img, target=rb).read()), img)
        with pytest.raises(TypeError, match="moderngl"):
            rt.render(eff, input=img, target=np.zeros((4, 10, 4)))
        with pytest.raises(ValueError, match="depth"):
            rt.render(eff, input=img, target=app_ctx.depth_texture((10, 4)))
    assert info.placeholders == {} and info.diagnostics == []


def test_intermediate_targets_as_moderngl_textures(app_ctx, rt):
    """`rt.target_texture(effect, name)`: the target itself (no copy), in fxc's orientation:
    texel row 0 is the top of the image (D3D's v = 0), the same rows as `read_target`."""
    import moderngl
    eff = fxc.load(None, text=IDENTITY)
    img = asymmetric()
    rt.render(eff, input=img)
    t = rt.target_texture(eff, "SceneTex")
    assert isinstance(t, moderngl.Texture) and t.size == (W, H)
    assert np.array_equal(gl_rows(t, "f4"), img) and np.array_equal(rt.read_target(eff, "SceneTex"), img)
    with pytest.raises(fxc.FxError, match="SceneTexx"):
        rt.target_texture(eff, "SceneTexx")


# ----------------------------------------------------------------------------- image values
def test_uint8_uint16_float_pil_and_paths_are_scaled_by_type(app_ctx, rt, tmp_path):
    from PIL import Image
    eff = fxc.load(None, text=IDENTITY)
    tex_eff = fxc.load(None, text=TEXTURED)
    img = asymmetric()
    u8 = np.round(img * 255).astype(np.uint8)
    u8[1, 2] = (10, 20, 30, 255)
    want8 = u8.astype(np.float32) / 255
    got = rt.render(eff, input=u8)  # before: taken as 0..255 floats, a white frame
    assert np.array_equal(np.asarray(got), want8)
    assert np.array_equal(np.asarray(rt.render(tex_eff, textures={"Tex": u8})), want8)
    assert np.array_equal(np.asarray(rt.render(tex_eff, params={"Tex": u8})), want8)
    u16 = (np.arange(W * H * 4).reshape(H, W, 4) * 1000 % 65536).astype(np.uint16)
    u16[..., 3] = 65535
    got = rt.render(eff, input=u16)
    assert np.allclose(np.asarray(got), np.round(u16 / 65535 * 255) / 255, atol=1e-6)  # the RGBA8 back buffer
    for f in (np.float16, np.float32, np.float64):
        assert np.array_equal(np.asarray(rt.render(eff, input=img.astype(f))), img)
    pil = Image.fromarray(u8[..., :3], "RGB")
    assert np.array_equal(np.asarray(rt.render(eff, input=pil)), want8)
    assert np.array_equal(np.asarray(rt.render(tex_eff, textures={"Tex": pil})), want8)
    grey = Image.fromarray(u8[..., 0], "L")
    assert np.array_equal(np.asarray(rt.render(eff, input=grey))[..., 1], want8[..., 0])
    Image.fromarray(u8, "RGBA").save(tmp_path / "in.png")
    for p in (str(tmp_path / "in.png"), tmp_path / "in.png"):
        assert np.array_equal(np.asarray(rt.render(eff, input=p)), want8)
        assert np.array_equal(np.asarray(rt.render(tex_eff, textures={"Tex": p})), want8)


def test_moderngl_textures_are_taken_as_the_application_draws_them(app_ctx, rt):
    """A moderngl texture passed as `input=` or `textures=` is read the way the application
    sees it: GL row 0 is the bottom of the picture.  So what the application rendered into a
    texture goes through fxc the right way up (and `target=` gives it back the same way)."""
    eff = fxc.load(None, text=IDENTITY)
    tex_eff = fxc.load(None, text=TEXTURED)
    img = asymmetric()
    gl_order = np.ascontiguousarray(img[::-1])  # what an upright picture holds in GL's row order
    for dtype, data in (("f1", np.round(gl_order * 255).astype(np.uint8)), ("f4", gl_order), ("f2", gl_order.astype(np.float16))):
        tex = app_ctx.texture((W, H), 4, data.tobytes(), dtype=dtype)
        assert np.array_equal(np.asarray(rt.render(eff, input=tex)), img), dtype
        assert np.array_equal(np.asarray(rt.render(tex_eff, textures={"Tex": tex})), img), dtype
    out = app_ctx.texture((W, H), 4)
    rt.render(eff, input=tex, target=out)  # round trip: the application's texture, post-processed, same way up
    assert np.array_equal(gl_rows(out), gl_order)
    rgb = app_ctx.texture((W, H), 3, np.round(gl_order[..., :3] * 255).astype(np.uint8).tobytes())
    assert np.array_equal(np.asarray(rt.render(tex_eff, textures={"Tex": rgb})), img)
    assert np.array_equal(np.asarray(rt.render(eff, input=rgb)), img)


@pytest.mark.parametrize("bad", [np.zeros((H, W, 4), np.int32), np.zeros((H, W, 4), bool),
                                 np.zeros((H, W, 4), np.complex64), [[0.5, 0.5], [0.5, 0.5]], 3.0, object()])
def test_other_image_types_are_a_type_error_naming_what_is_accepted(rt, bad):
    eff = fxc.load(None, text=IDENTITY)
    tex_eff = fxc.load(None, text=TEXTURED)
    for call in (lambda: rt.render(eff, input=bad), lambda: rt.render(tex_eff, textures={"Tex": bad})):
        with pytest.raises(TypeError) as ei:
            call()
        msg = str(ei.value)
        assert "uint8" in msg and "uint16" in msg and "float" in msg and "PIL" in msg and "moderngl" in msg


# ----------------------------------------------------------------------------- Frame
def test_frame_to_uint8_rounds_as_the_rgba8_target_and_to_pil(app_ctx):
    eff = fxc.load(None, text=IDENTITY)
    ramp = np.zeros((H, W, 4), np.float32)
    ramp[..., 0] = np.linspace(-0.5, 1.5, W * H).reshape(H, W)
    ramp[..., 1] = (np.arange(W * H).reshape(H, W) + 0.5) / 255  # exactly halfway between codes
    ramp[..., 2] = np.arange(W * H).reshape(H, W) / 255 + 0.49 / 255
    ramp[..., 3] = 1
    with fxc.Runtime(size=(W, H), ctx=app_ctx, format="rgba32f") as r32, \
            fxc.Runtime(size=(W, H), ctx=app_ctx) as r8:
        f32 = r32.render(eff, input=ramp)
        f8 = r8.render(eff, input=ramp)
    u8 = f32.to_uint8()
    assert u8.dtype == np.uint8 and u8.shape == (H, W, 4)
    x = np.clip(np.asarray(f32, np.float64), 0, 1) * 255
    assert np.array_equal(u8, np.floor(x + 0.5))  # round(clamp(x, 0, 1) * 255), halves up
    # what the RGBA8 target stored, except at (float32) halves, which D3D's and GL's 0.6 ULP
    # conversion tolerance leaves to the hardware (llvmpipe rounds some down)
    clear = np.abs(x - np.floor(x) - 0.5) > 1e-3
    assert clear[..., 0].any() and clear[..., 2].all() and not clear[..., 1].any()
    assert np.array_equal(u8[clear], np.round(np.asarray(f8) * 255).astype(np.uint8)[clear])
    pil = f32.to_pil()
    assert pil.mode == "RGBA" and pil.size == (W, H)
    assert np.array_equal(np.asarray(pil), u8)
    assert "row 0" in fxc.Frame.__doc__ and "fbo.read" in fxc.Frame.__doc__


# ----------------------------------------------------------------------------- the package's face
def test_the_package_face_is_importable_and_lazy(tmp_path):
    from fxc.diagnostics import FxError
    from fxc.effect.model import Effect
    assert fxc.FxError is FxError and fxc.Effect is Effect
    assert isinstance(fxc.load(str(ROOT / "effects" / "color.fx")), fxc.Effect)
    assert isinstance(fxc.__version__, str) and fxc.__version__[0].isdigit()
    assert {"load", "Runtime", "Effect", "FxError", "Frame", "__version__"} <= set(fxc.__all__) <= set(dir(fxc))
    code = ("import sys, fxc\n"
            "from fxc import load, Effect, FxError, __version__\n"
            "assert 'numpy' not in sys.modules and 'moderngl' not in sys.modules, sorted(sys.modules)\n"
            "e = load(sys.argv[1]); assert isinstance(e, Effect)\n"
            "assert 'moderngl' not in sys.modules\n")
    r = subprocess.run([sys.executable, "-c", code, str(ROOT / "effects" / "color.fx")], capture_output=True,
                       text=True, env={**os.environ, "PYTHONPATH": str(ROOT), "FXC_NO_CACHE": "1"})
    assert r.returncode == 0, r.stderr


def test_the_public_api_has_type_hints():
    import typing

    from fxc.runtime.runtime import FrameInfo
    hints = typing.get_type_hints(fxc.Runtime.render)
    assert hints["return"] == fxc.Frame | FrameInfo
    assert hints["effect"] is fxc.Effect and "target" in hints and "input" in hints and "textures" in hints
    assert typing.get_type_hints(fxc.load)["return"] is fxc.Effect
    init = typing.get_type_hints(fxc.Runtime.__init__)
    assert "size" in init and "ctx" in init
    for m in (fxc.Frame.to_uint8, fxc.Frame.to_pil, fxc.Runtime.target_texture, fxc.Runtime.bound):
        assert "return" in typing.get_type_hints(m), m


def test_wrong_arguments_are_clear_errors(app_ctx, rt):
    eff = fxc.load(None, text=IDENTITY)
    with pytest.raises(TypeError, match=r"fxc\.load\('x\.fx'\)"):
        rt.render("x.fx")
    with pytest.raises(TypeError, match="fxc.load"):
        rt.render(Path("x.fx"))
    with pytest.raises(TypeError, match=r"\(width, height\)"):
        fxc.Runtime(size="256x256", ctx=app_ctx)
    with pytest.raises(TypeError, match=r"\(width, height\)"):
        fxc.Runtime(size=(2.5, 3), ctx=app_ctx)
    for bad in ((-4, 4), (0, 0)):
        with pytest.raises(ValueError, match="at least 1x1"):
            fxc.Runtime(size=bad, ctx=app_ctx)
        with pytest.raises(ValueError, match="at least 1x1"):
            rt.render(eff, size=bad)
    with pytest.raises(ValueError) as ei:
        rt.render(eff, "Mian")
    assert "Main" in str(ei.value) and isinstance(ei.value, fxc.FxError)  # the CLI reports it as a diagnostic
    with pytest.raises(ValueError, match="rgba8"):
        fxc.Runtime(ctx=app_ctx, format="rgb8")
    with pytest.raises(ValueError, match="frames"):
        rt.render(eff, frames=0)
    with pytest.raises(TypeError, match="ctx"):
        fxc.Runtime(ctx="egl")


MANY = "".join(f"Texture2D T{i};\n" for i in range(18)) + """
SamplerState S { Filter = MIN_MAG_MIP_POINT; AddressU = Clamp; AddressV = Clamp; };
struct VO { float4 Pos : SV_Position; float2 UV : TEXCOORD0; };
VO VS(float3 p : POSITION, float2 uv : TEXCOORD0) { VO o; o.Pos = float4(p.xy * 2, 0.5, 1); o.UV = uv; return o; }
float4 PS(VO i) : SV_Target { return (""" + " + ".join(f"T{i}.Sample(S, i.UV)" for i in range(18)) + """) / 18; }
technique10 Main { pass P { SetVertexShader(CompileShader(vs_4_0, VS())); SetPixelShader(CompileShader(ps_4_0, PS())); } }
"""


def test_units_past_the_sixteenth_are_saved_when_fxc_first_binds_them(app_ctx):
    """A D3D10 pass with 18 textures binds units 0..17; the application's textures on units 16
    and 17 are back afterwards (units past 0..15 are saved when fxc first binds them)."""
    raw = _Raw()
    mine = [app_ctx.texture((1, 1), 4, bytes([i, 0, 0, 255])) for i in range(3)]
    mine[0].use(16)
    mine[1].use(17)
    mine[2].use(3)
    state = gl_state(raw, app_ctx)
    with fxc.Runtime(size=(4, 4), ctx=app_ctx) as rt:
        eff = fxc.load(None, text=MANY)
        grey = np.full((2, 2, 4), 0.5, np.float32)
        f = rt.render(eff, mesh="quad", textures={f"T{i}": grey for i in range(18)})
        assert np.allclose(np.asarray(f)[1:3, 1:3], 0.5, atol=1 / 255)
        assert changed(state, gl_state(raw, app_ctx)) == {}
