"""Render harness for the GLSL backend tests: an EGL ModernGL context (fixture `gl`) and
`render()`, which compiles a one-pass effect around a pixel shader and draws a full-screen quad
into an RGBA32F target.  Under CI=true a missing GL context fails, never skips."""
from __future__ import annotations

import numpy as np
import pytest

from conftest import missing_tool
from fxc.back.glsl import compile_pass
from fxc.effect.load import run_frontend

W, H = 4, 3
VS_SM3 = """
struct VO { float4 Pos : POSITION; float2 UV : TEXCOORD0; };
VO QuadVS(float4 p : POSITION, float2 uv : TEXCOORD0) { VO o; o.Pos = p; o.UV = uv; return o; }
"""


@pytest.fixture(scope="module")
def gl():
    try:
        import moderngl
        ctx = moderngl.create_standalone_context(backend="egl")
    except Exception as exc:  # noqa: BLE001
        missing_tool(f"no EGL OpenGL context ({exc})", "CI must provide Mesa EGL")
    yield ctx
    ctx.release()


def compile_body(body: str, sm: int = 3, target: str = "glsl450", vs: str = VS_SM3):
    prof = ("vs_3_0", "ps_3_0") if sm == 3 else ("vs_4_0", "ps_4_0")
    src = vs + body + f"\ntechnique T {{ pass P {{ VertexShader = compile {prof[0]} QuadVS(); " \
                      f"PixelShader = compile {prof[1]} PS(); }} }}\n"
    r = run_frontend(text=src)
    assert not r.diagnostics.has_errors, r.diagnostics.render()
    pp = compile_pass(r.effect, "T", "P", target, r.diagnostics)
    assert pp is not None and pp.ok, r.diagnostics.render()
    return pp


def _write_uniform(prog, name, v):
    arr = np.asarray(v)
    prog[name].write(arr.astype("i4" if arr.dtype.kind in "ib" else "u4" if arr.dtype.kind == "u" else "f4").tobytes())


def render(body: str, sm: int = 3, uniforms=None, texture=None, textures=None, size=(W, H), gl=None,
           clear=(0.0, 0.0, 0.0, 0.0), target: str = "glsl450", raw_uniforms=None, vs: str = VS_SM3):
    """Draw a full-screen quad with pixel shader `body` (a function PS(float2 UV : TEXCOORD0 ...))
    into an RGBA32F target cleared to `clear`; returns the (H, W, 4) float64 array, row 0 at the top.

    `uniforms`: HLSL name -> value (numpy, uploaded as f4 / i4 / u4 bytes by dtype kind).
    `texture`: an (h, w, 4) image bound to every sampler (point filtering, no mips).
    `textures`: texture *object* name (the `Texture = <...>` / `Texture2D` name) -> callable(gl)
    returning a ModernGL texture; each is bound to the samplers reading that texture."""
    import moderngl
    pp = compile_body(body, sm, target, vs)
    w, h = size
    prog = gl.program(vertex_shader=pp.vertex, fragment_shader=pp.fragment)
    if "_fxc_half_pixel" in prog:
        prog["_fxc_half_pixel"].value = (1.0 / w, 1.0 / h)
    by_name = {u["name"]: u["glsl_name"] for u in pp.reflection["uniforms"]}
    for name, v in (uniforms or {}).items():
        _write_uniform(prog, by_name.get(name, name), v)
    for name, v in (raw_uniforms or {}).items():
        prog[name].write(v)
    pos = np.array([[-1, 1, 0, 1], [1, 1, 0, 1], [-1, -1, 0, 1], [1, -1, 0, 1]], "f4")
    uv = np.array([[0, 0], [1, 0], [0, 1], [1, 1]], "f4")
    content = []
    if "_fxc_a_POSITION0" in prog:
        content.append((gl.buffer(pos.tobytes()), "4f", "_fxc_a_POSITION0"))
    if "_fxc_a_TEXCOORD0" in prog:
        content.append((gl.buffer(uv.tobytes()), "2f", "_fxc_a_TEXCOORD0"))
    vao = gl.vertex_array(prog, content)
    texs = []
    if texture is not None:
        img = np.asarray(texture, "f4")
        tex = gl.texture((img.shape[1], img.shape[0]), 4, img.tobytes(), dtype="f4")
        tex.filter = (gl.NEAREST, gl.NEAREST)
        tex.use(0)
        texs.append(tex)
        for s in pp.reflection["samplers"]:
            prog[s["glsl_name"]].value = 0
    made = {}
    for s in pp.reflection["samplers"]:
        tname = s.get("texture")
        if textures and tname in textures:
            if tname not in made:
                made[tname] = textures[tname](gl)
                texs.append(made[tname])
            unit = s["unit"]
            made[tname].use(unit)
            if s["glsl_name"] in prog:
                prog[s["glsl_name"]].value = unit
    # glsl450 binds samplers by layout(binding); moderngl's use(unit) above matches it
    target_tex = gl.texture((w, h), 4, dtype="f4")
    fbo = gl.framebuffer([target_tex])
    fbo.use()
    fbo.clear(*clear)
    vao.render(moderngl.TRIANGLE_STRIP)
    out = np.frombuffer(fbo.read(components=4, dtype="f4"), "f4").reshape(h, w, 4)
    for o in [vao, prog, fbo, target_tex] + texs:
        o.release()
    return out.astype(np.float64)


def close(out, expected, rtol=1e-5, atol=1e-6):
    """float32 result vs float64 reference; NaN never passes."""
    out = np.asarray(out, np.float64)
    expected = np.broadcast_to(np.asarray(expected, np.float64), out.shape)
    assert not np.isnan(out).any(), out
    assert np.allclose(out, expected, rtol=rtol, atol=atol), f"\n got {out}\nwant {expected}"
