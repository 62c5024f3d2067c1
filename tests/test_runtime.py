"""The runtime's API and the things around the Script executor: loading, Frames and their
orientation, semantics bound from the scene against numpy, attributes uploaded only when read,
targets allocated only when touched, textures from files / placeholders / overrides, wrapping an
existing context, an NVIDIA-shader-library style post effect checked stage by stage against a
float64 transcription, and `fxc render`.  Script commands and render states have their own files
(test_runtime_script.py, test_runtime_states.py)."""
from __future__ import annotations

import os
import subprocess
import sys

import numpy as np
import pytest

import fxc
from conftest import gl_runtime
from fxc.diagnostics import FxError
from fxc.runtime import scene as S

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
IN = os.path.join(ROOT, "tests", "in")


_runtime = gl_runtime


@pytest.fixture(scope="module")
def rt():
    r = _runtime(size=(16, 12), format="rgba32f")
    yield r
    r.release()


POST_HEAD = """
float Script : STANDARDSGLOBAL < string ScriptClass = "scene"; string ScriptOrder = "postprocess";
    string ScriptOutput = "color"; string Script = "Technique=Main;"; > = 0.8;
texture SceneTex : RENDERCOLORTARGET < float2 ViewPortRatio = {1, 1}; string Format = "A32B32G32R32F"; >;
sampler2D SceneSamp = sampler_state { Texture = <SceneTex>; MinFilter = Point; MagFilter = Point;
    MipFilter = None; AddressU = Clamp; AddressV = Clamp; };
float2 VPS_ : ViewportPixelSize;
struct VO { float4 Pos : POSITION; float2 UV : TEXCOORD0; };
// D3D9 rasterisation gives uv = i/W at pixel i; the half-texel offset moves it to the texel centre
VO QuadVS(float3 p : POSITION, float2 uv : TEXCOORD0) { VO o; o.Pos = float4(p, 1); o.UV = uv + 0.5 / VPS_; return o; }
"""


def post(body, script="RenderColorTarget0=SceneTex; ScriptExternal=color; RenderColorTarget0=; Pass=P;"):
    return fxc.load(None, text=POST_HEAD + body + f"""
technique Main < string Script = "{script}"; > {{
    pass P < string Script = "Draw=Buffer;"; > {{
        VertexShader = compile vs_3_0 QuadVS(); PixelShader = compile ps_3_0 PS();
        ZEnable = false; CullMode = None; }} }}""")


# ----------------------------------------------------------------------------- API
def test_load_gives_parameters_by_name_and_semantic():
    e = fxc.load(os.path.join(ROOT, "effects", "phong.fx"))
    assert [t.name for t in e.techniques] == ["Phong", "BlinnPhong"]
    assert e.parameter("materialShininess").default == 32.0
    assert e.parameter("materialShininess").annotation("uimax") == 128.0
    assert [p.name for p in e.by_semantic("worldviewprojection")] == ["matWVP"]
    assert [p.name for p in e.techniques[0].passes] == ["p0"] or e.techniques[0].passes


def test_load_reports_errors_as_fxerror(tmp_path):
    f = tmp_path / "bad.fx"
    f.write_text("float4 PS() : COLOR0 { return foo; }\n")
    with pytest.raises(FxError) as ei:
        fxc.load(str(f))
    assert "X3004" in str(ei.value) and "bad.fx(1," in str(ei.value)


def test_frame_is_float32_rgba_top_row_first(rt, tmp_path):
    e = post("float4 PS(float2 uv : TEXCOORD0) : COLOR0 { return tex2D(SceneSamp, uv); }")
    img = np.zeros((12, 16, 4), np.float32)
    img[..., 3] = 1
    img[0, 0] = (1, 0, 0, 1)      # top-left red
    img[-1, -1] = (0, 0, 1, 1)    # bottom-right blue
    f = rt.render(e, input=img)
    assert isinstance(f, fxc.Frame) and f.dtype == np.float32 and f.shape == (12, 16, 4)
    assert np.array_equal(np.asarray(f), img)
    f.save(str(tmp_path / "o.png"))
    from PIL import Image
    back = np.asarray(Image.open(tmp_path / "o.png").convert("RGBA"))
    assert tuple(back[0, 0]) == (255, 0, 0, 255) and tuple(back[-1, -1]) == (0, 0, 255, 255)
    f.save(str(tmp_path / "o.npy"))
    assert np.array_equal(np.load(tmp_path / "o.npy"), img)


def test_frame_times_and_thread_cpu_times(rt):
    e = post("float4 PS(float2 uv : TEXCOORD0) : COLOR0 { return tex2D(SceneSamp, uv); }")
    f = rt.render(e, input=np.ones((12, 16, 4), np.float32), frames=3)
    assert len(f.times) == len(f.cpu_times) == 3
    for wall, cpu in zip(f.times, f.cpu_times):
        assert np.isfinite(wall) and np.isfinite(cpu) and wall > 0 and cpu >= 0
        assert cpu <= wall + 1e-3  # one thread's CPU time over a span; 1 ms for clock granularity
    view = f[:2]  # numpy views and copies keep them, as they keep times
    assert view.cpu_times == f.cpu_times and view.times == f.times


def test_uv_orientation_top_left(rt):
    e = post("float4 PS(float2 uv : TEXCOORD0) : COLOR0 { return float4(uv, 0, 1); }", script="Pass=P;")
    f = np.asarray(rt.render(e), np.float64)
    w, h = rt.size
    u = (np.arange(w) + 0.5) / w
    v = (np.arange(h) + 0.5) / h
    assert np.allclose(f[..., 0], u[None, :], atol=1e-6)
    assert np.allclose(f[..., 1], v[:, None], atol=1e-6)
    # without the offset: D3D9's uv = i/W (SM1-3 pixel centres are emulated)
    e = fxc.load(None, text=POST_HEAD.replace("uv + 0.5 / VPS_", "uv") + """
float4 PS(float2 uv : TEXCOORD0) : COLOR0 { return float4(uv, 0, 1); }
technique Main { pass P { VertexShader = compile vs_3_0 QuadVS(); PixelShader = compile ps_3_0 PS(); CullMode = None; } }""")
    f = np.asarray(rt.render(e), np.float64)
    assert np.allclose(f[..., 0], (np.arange(w) / w)[None, :], atol=1e-6)
    assert np.allclose(f[..., 1], (np.arange(h) / h)[:, None], atol=1e-6)


# ----------------------------------------------------------------------------- semantics
SEM_FX = """
float4x4 W : World; float4x4 V : View; float4x4 P : Projection; float4x4 WV : WorldView;
float4x4 VP : ViewProjection; float4x4 WVP : WorldViewProjection; float4x4 WI : WorldInverse;
float4x4 WIT : WorldInverseTranspose; float4x4 VI : ViewInverse; float4x4 WVPT : WorldViewProjectionTranspose;
float3 Eye : CameraPosition; float2 VPS : ViewportPixelSize; float T : Time;
float3 LightPos : Position < string Object = "PointLight0"; string Space = "World"; >;
float3 LightPosV : Position < string Object = "PointLight0"; string Space = "View"; >;
int Which = 0; int Row = 0;
float4 PS(float2 uv : TEXCOORD0) : COLOR0 {
    float4x4 m = W;
    if (Which == 1) m = V; if (Which == 2) m = P; if (Which == 3) m = WV; if (Which == 4) m = VP;
    if (Which == 5) m = WVP; if (Which == 6) m = WI; if (Which == 7) m = WIT; if (Which == 8) m = VI;
    if (Which == 9) m = WVPT;
    if (Which == 10) return float4(Eye, T);
    if (Which == 11) return float4(VPS, 0, 0);
    if (Which == 12) return float4(LightPos, 0);
    if (Which == 13) return float4(LightPosV, 0);
    return m[Row];
}
"""


def test_semantic_matrices_match_numpy(rt):
    e = post(SEM_FX, script="Pass=P;")
    sc = S.Scene()
    sc.world = S.scaling(1.5, 0.5, 2.0) @ S.rotation_y(0.7) @ S.translation(0.3, -0.2, 0.5)
    sc.time = 2.5
    w, h = rt.size
    W = sc.world
    V = sc.camera.view()
    P = sc.camera.projection(w / h)
    want = [W, V, P, W @ V, V @ P, W @ V @ P, np.linalg.inv(W), np.linalg.inv(W).T, np.linalg.inv(V),
            (W @ V @ P).T]
    for which, m in enumerate(want):
        for row in range(4):
            f = rt.render(e, params={"Which": which, "Row": row}, scene=sc)
            got = np.asarray(f[0, 0], np.float64)
            assert np.allclose(got, m[row], rtol=1e-5, atol=1e-5), (which, row, got, m[row])
    eye = np.linalg.inv(V)[3, :3]
    f = rt.render(e, params={"Which": 10}, scene=sc)
    assert np.allclose(f[0, 0], [*eye, 2.5], atol=1e-5)
    f = rt.render(e, params={"Which": 11}, scene=sc)
    assert np.allclose(f[0, 0, :2], [w, h])
    light = np.array(sc.lights[0].position, np.float64)
    f = rt.render(e, params={"Which": 12}, scene=sc)
    assert np.allclose(f[0, 0, :3], light, atol=1e-5)
    f = rt.render(e, params={"Which": 13}, scene=sc)
    assert np.allclose(f[0, 0, :3], (np.append(light, 1) @ V)[:3], atol=1e-4)


def test_user_value_wins_over_semantic(rt):
    e = post(SEM_FX, script="Pass=P;")
    m = np.arange(16, dtype=np.float64).reshape(4, 4)
    f = rt.render(e, params={"Which": 5, "Row": 2, "WVP": m})
    assert np.allclose(f[0, 0], m[2])


def test_singular_world_inverse_warns_and_stays_finite(rt):
    e = post(SEM_FX, script="Pass=P;")
    sc = S.Scene()
    sc.world = S.scaling(0.0, 1.0, 1.0)
    f = rt.render(e, params={"Which": 7, "Row": 1}, scene=sc)
    assert np.isfinite(np.asarray(f)).all()
    assert any(d.code == "FX4003" for d in f.diagnostics)
    assert np.allclose(f[0, 0], np.linalg.pinv(sc.world).T[1], atol=1e-6)


# ----------------------------------------------------------------------------- what is uploaded
OBJ_FX = """
float4x4 WVP : WorldViewProjection;
struct VO { float4 Pos : POSITION; float3 N : TEXCOORD0; };
VO VS(float4 p : POSITION, float3 n : NORMAL) { VO o; o.Pos = mul(p, WVP); o.N = n; return o; }
VO VS2(float4 p : POSITION) { VO o; o.Pos = mul(p, WVP); o.N = 0; return o; }
float4 PS(float3 n : TEXCOORD0) : COLOR0 { return float4(normalize(n) * 0.5 + 0.5, 1); }
technique PosOnly { pass P { VertexShader = compile vs_3_0 VS2(); PixelShader = compile ps_3_0 PS(); } }
technique WithNormal { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }
"""


def test_attributes_uploaded_only_when_read():
    r = _runtime(size=(8, 8))
    try:
        e = fxc.load(None, text=OBJ_FX)
        r.render(e, "PosOnly", mesh="torus")
        assert r.uploaded_attributes("torus") == ["POSITION0"]
        r.render(e, "WithNormal", mesh="torus")
        assert r.uploaded_attributes("torus") == ["NORMAL0", "POSITION0"]
    finally:
        r.release()


def test_sphere_is_front_facing_under_default_cull(rt):
    e = fxc.load(None, text=OBJ_FX)
    f = np.asarray(rt.render(e, "WithNormal", mesh="sphere"))
    w, h = rt.size
    c = f[h // 2, w // 2]
    # the default camera looks along +z: the visible normal at the centre faces it (-z)
    assert c[2] < 0.1 and abs(c[0] - 0.5) < 0.1 and abs(c[1] - 0.5) < 0.1
    assert np.allclose(f[0, 0], [0, 0, 0, 1])  # background


TWO_TARGETS = POST_HEAD.replace("Technique=Main;", "Technique=UsesA;") + """
texture A : RENDERCOLORTARGET < float2 ViewPortRatio = {0.5, 0.5}; >;
texture B : RENDERCOLORTARGET < int2 Dimensions = {5, 3}; string Format = "R32F"; >;
texture C : RENDERCOLORTARGET < int Width = 7; int Height = 2; >;
float4 PS() : COLOR0 { return 1; }
technique UsesA < string Script = "RenderColorTarget0=A; Pass=P; RenderColorTarget0=; Pass=P;"; > {
    pass P < string Script = "Draw=Buffer;"; > { VertexShader = compile vs_3_0 QuadVS(); PixelShader = compile ps_3_0 PS(); } }
technique UsesB < string Script = "RenderColorTarget0=B; Pass=P; RenderColorTarget0=C; Pass=P;"; > {
    pass P < string Script = "Draw=Buffer;"; > { VertexShader = compile vs_3_0 QuadVS(); PixelShader = compile ps_3_0 PS(); } }
"""


def test_targets_allocated_only_when_touched_and_resized():
    r = _runtime(size=(1023, 767))
    try:
        e = fxc.load(None, text=TWO_TARGETS)
        r.render(e, "UsesA")
        assert r.allocated_targets(e) == {"A": (511, 383)}
        r.render(e, "UsesB")
        assert r.allocated_targets(e) == {"A": (511, 383), "B": (5, 3), "C": (7, 2)}
        r.size = (64, 32)
        assert r.allocated_targets(e) == {}
        r.render(e, "UsesA")
        assert r.allocated_targets(e) == {"A": (32, 16)}
    finally:
        r.release()


def test_target_size_rules():
    from fxc.runtime.execute import target_size

    class T:
        dimensions, viewport_ratio = None, [0.25, 0.25]
    assert target_size(T, (1023, 767)) == (255, 191)
    T.viewport_ratio = [0.001, 0.001]
    assert target_size(T, (100, 100)) == (1, 1)
    T.dimensions = [9, 4]
    assert target_size(T, (100, 100)) == (9, 4)


def test_target_over_gl_limit_is_a_clear_error(rt):
    big = rt.max_texture_size * 2
    e = fxc.load(None, text=POST_HEAD + f"""
texture Huge : RENDERCOLORTARGET < int2 Dimensions = {{{big}, 4}}; >;
float4 PS() : COLOR0 {{ return 1; }}
technique Main < string Script = "RenderColorTarget0=Huge; Pass=P;"; > {{
    pass P < string Script = "Draw=Buffer;"; > {{ VertexShader = compile vs_3_0 QuadVS(); PixelShader = compile ps_3_0 PS(); }} }}""")
    with pytest.raises(FxError) as ei:
        rt.render(e)
    assert ei.value.diagnostics[0].code == "FX4005" and "GL_MAX_TEXTURE_SIZE" in str(ei.value)
    assert "Huge" not in rt.allocated_targets(e)
    with pytest.raises(FxError):
        fxc.Runtime(size=(big, 4))


# ----------------------------------------------------------------------------- textures
TEX_FX = POST_HEAD + """
texture Tex < string ResourceName = "%s"; string ResourceType = "2D"; >;
sampler2D Samp = sampler_state { Texture = <Tex>; MinFilter = Point; MagFilter = Point; MipFilter = None; };
float4 PS(float2 uv : TEXCOORD0) : COLOR0 { return tex2D(Samp, uv); }
technique Main < string Script = "Pass=P;"; > {
    pass P < string Script = "Draw=Buffer;"; > { VertexShader = compile vs_3_0 QuadVS(); PixelShader = compile ps_3_0 PS(); } }
"""


def test_texture_file_relative_to_effect_and_override(rt, tmp_path):
    from PIL import Image
    img = (np.arange(16 * 12 * 4).reshape(12, 16, 4) * 7 % 256).astype(np.uint8)
    img[..., 3] = 255
    sub = tmp_path / "media"
    sub.mkdir()
    Image.fromarray(img, "RGBA").save(sub / "Pic.png")
    fx = tmp_path / "t.fx"
    fx.write_text(TEX_FX % "MEDIA\\\\pic.png")  # backslashes and another case, as FX Composer files have
    e = fxc.load(str(fx))
    f = rt.render(e)
    assert np.allclose(f, img / 255.0, atol=1e-7)
    other = np.full((12, 16, 4), 0.25, np.float32)
    f = rt.render(e, textures={"Tex": other})
    assert np.allclose(f, 0.25)


def test_missing_texture_is_a_warning_and_a_checker(rt, tmp_path):
    fx = tmp_path / "t.fx"
    fx.write_text(TEX_FX % "nowhere.png")
    e = fxc.load(str(fx))
    f = rt.render(e)
    assert [d.code for d in f.diagnostics] == ["FX4002"]
    assert "nowhere.png" in f.diagnostics[0].message and "t.fx(" in f.diagnostics[0].headline()
    vals = {tuple(np.round(x, 3)) for x in np.asarray(f).reshape(-1, 4)}
    assert vals == {(1.0, 0.0, 1.0, 1.0), (0.0, 0.0, 0.0, 1.0)}


def test_bad_parameter_values_are_diagnostics(rt):
    e = post("float3 C = {1, 2, 3}; float4 PS() : COLOR0 { return float4(C, 1); }", script="Pass=P;")
    with pytest.raises(FxError) as ei:
        rt.render(e, params={"C": [1, 2]})
    assert ei.value.diagnostics[0].code == "FX4006"
    with pytest.raises(FxError) as ei:
        rt.render(e, params={"Nope": 1})
    assert ei.value.diagnostics[0].code == "FX4007"
    with pytest.raises(FxError) as ei:
        rt.render(e, "NoSuchTechnique")
    assert ei.value.diagnostics[0].code == "FX4007"
    f = rt.render(e, params={"C": 0.5})  # a scalar splats
    assert np.allclose(f[0, 0], [0.5, 0.5, 0.5, 1])


def test_wraps_an_existing_context():
    import moderngl
    try:
        ctx = moderngl.create_standalone_context(backend="egl")
    except Exception as exc:  # noqa: BLE001
        if os.environ.get("CI", "").lower() == "true":
            pytest.fail(f"no EGL context: {exc}")
        pytest.skip(str(exc))
    r = fxc.Runtime(size=(4, 4), ctx=ctx)
    e = post("float4 PS() : COLOR0 { return float4(0.25, 0.5, 0.75, 1); }", script="Pass=P;")
    f = r.render(e)
    assert np.allclose(f, [64 / 255, 128 / 255, 191 / 255, 1], atol=0.5 / 255 + 1e-6)
    r.release()
    assert ctx.info["GL_RENDERER"]  # still alive: wrapped contexts are not released
    ctx.release()


# ----------------------------------------------------------------------------- NVIDIA-style post effect
def _bilinear(img, u, v):
    """D3D bilinear sampling with clamp-to-edge, float64: texel centres at (i + 0.5) / size."""
    h, w = img.shape[:2]
    x = np.asarray(u) * w - 0.5
    y = np.asarray(v) * h - 0.5
    x0, y0 = np.floor(x).astype(int), np.floor(y).astype(int)
    fx, fy = (x - x0)[..., None], (y - y0)[..., None]

    def at(yy, xx):
        return img[np.clip(yy, 0, h - 1), np.clip(xx, 0, w - 1)]
    return ((1 - fy) * ((1 - fx) * at(y0, x0) + fx * at(y0, x0 + 1))
            + fy * ((1 - fx) * at(y0 + 1, x0) + fx * at(y0 + 1, x0 + 1)))


def _glow_reference(scene, threshold, glow):
    h, w = scene.shape[:2]
    h4, w4 = h // 4, w // 4
    bright = np.maximum(scene.reshape(h4, 4, w4, 4, 4).mean(axis=(1, 3)) - threshold, 0.0)
    k = np.array([1, 4, 6, 4, 1], np.float64) / 16

    def blur(img, axis):
        pad = np.pad(img, [(2, 2) if a == axis else (0, 0) for a in range(3)], mode="edge")
        n = img.shape[axis]
        return sum(k[i] * np.take(pad, np.arange(i, i + n), axis=axis) for i in range(5))
    bh = blur(bright, 1)
    bv = blur(bh, 0)
    u = (np.arange(w) + 0.5) / w
    v = (np.arange(h) + 0.5) / h
    up = _bilinear(bv, u[None, :].repeat(h, 0), v[:, None].repeat(w, 1))
    out = scene.copy()
    out[..., :3] = scene[..., :3] + glow * up[..., :3]
    out[..., 3] = 1.0
    return bright, bh, bv, out


# Tolerances: linear filtering of an 8-bit texture may itself round to 8 bits (D3D10+ allows
# it; llvmpipe does it), so the bright pass's four bilinear taps of the A8R8G8B8 scene carry up
# to 1/255; the half-float targets add 2^-10 relative per stage; the composite scales the
# blurred error by Glow (1.25) and an RGBA8 output rounds once more (0.5/255).
TAP8 = 1 / 255
HALF = 2.0 ** -10


@pytest.mark.parametrize("fmt,tol", [("rgba32f", 1.25 * (TAP8 + 3 * HALF)),
                                     ("rgba8", 1.25 * (TAP8 + 3 * HALF) + 0.5 / 255)])
def test_nvidia_style_glow_matches_its_transcription(fmt, tol):
    r = _runtime(size=(64, 48), format=fmt)
    try:
        e = fxc.load(os.path.join(IN, "nvidia_glow.fx"))
        rng = np.random.default_rng(7)
        scene = rng.integers(0, 256, (48, 64, 4)).astype(np.float64) / 255  # exact in A8R8G8B8
        scene[8:24, 16:40, :3] = 1.0  # a bright block that glows
        f = r.render(e, input=scene.astype(np.float32), params={"Threshold": 0.3, "Glow": 1.25}, keep_targets=True)
        assert f.technique == "Glow"
        assert set(f.targets) == {"SceneTexture", "BrightTexture", "BlurHTexture", "BlurVTexture"}
        assert r.allocated_targets(e)["BrightTexture"] == (16, 12)
        bright, bh, bv, out = _glow_reference(scene, 0.3, 1.25)
        assert np.array_equal(f.targets["SceneTexture"], scene.astype(np.float32))
        for got, want in ((f.targets["BrightTexture"], bright), (f.targets["BlurHTexture"], bh),
                          (f.targets["BlurVTexture"], bv)):
            assert np.isfinite(got).all()
            assert np.abs(got - want).max() <= TAP8 + 3 * HALF
        if fmt == "rgba8":
            out = np.clip(out, 0, 1)
        assert np.isfinite(np.asarray(f)).all()
        assert np.abs(np.asarray(f, np.float64) - out).max() <= tol
    finally:
        r.release()


# ----------------------------------------------------------------------------- CLI
def _fxc(*args, cwd=None):
    env = dict(os.environ, PYTHONPATH=ROOT)
    return subprocess.run([sys.executable, "-m", "fxc", *args], capture_output=True, text=True, cwd=cwd, env=env)


def test_cli_render_writes_png_and_raw(tmp_path):
    png, raw = tmp_path / "p.png", tmp_path / "p.npy"
    r = _fxc("render", os.path.join(ROOT, "effects", "phong.fx"), "--technique", "BlinnPhong", "--size", "32x24",
             "--mesh", "torus", "--set", "materialColor=0.2,0.8,0.2", "-o", str(png), "--raw", str(raw),
             "--frames", "3")
    assert r.returncode == 0, r.stderr
    assert "median frame" in r.stdout and "BlinnPhong" in r.stdout
    a = np.load(raw)
    assert a.shape == (24, 32, 4) and a.dtype == np.float32 and np.isfinite(a).all()
    centre = a[12, 16]
    assert centre[1] > centre[0] and centre[1] > centre[2]  # the green material
    from PIL import Image
    assert Image.open(png).size == (32, 24)


def test_cli_render_post_effect_with_scene_and_input(tmp_path):
    out = tmp_path / "g.npy"
    r = _fxc("render", os.path.join(IN, "nvidia_glow.fx"), "--scene", os.path.join(ROOT, "effects", "phong.fx"),
             "--size", "32x32", "--raw", str(out))
    assert r.returncode == 0, r.stderr
    assert np.load(out)[16, 16, :3].max() > 0.2
    from PIL import Image
    img = np.zeros((32, 32, 4), np.uint8)
    img[..., 3] = 255
    img[:4, :4] = 255
    Image.fromarray(img).save(tmp_path / "in.png")
    r = _fxc("render", os.path.join(IN, "nvidia_glow.fx"), "--input", str(tmp_path / "in.png"), "--size", "32x32",
             "--raw", str(out), "--set", "Glow=0")
    assert r.returncode == 0, r.stderr
    a = np.load(out)
    assert np.allclose(a[0, 0, :3], 1) and np.allclose(a[-1, -1, :3], 0)


def test_cli_render_errors_are_diagnostics_not_tracebacks(tmp_path):
    phong = os.path.join(ROOT, "effects", "phong.fx")
    r = _fxc("render", phong, "--technique", "Nope")
    assert r.returncode == 1 and "error FX4007" in r.stderr and "Traceback" not in r.stderr
    r = _fxc("render", phong, "--size", "12")
    assert r.returncode == 2
    r = _fxc("render", phong, "--set", "materialKd=abc")
    assert r.returncode == 2 and "not a number" in r.stderr
    r = _fxc("render", phong, "--mesh", str(tmp_path / "missing.obj"))
    assert r.returncode == 1 and "FX4010" in r.stderr and "Traceback" not in r.stderr
    r = _fxc("render", phong, "--size", "100000x4")
    assert r.returncode == 1 and "FX4005" in r.stderr
    assert not list(tmp_path.iterdir())  # nothing written without -o / --raw


def test_driver_errors_map_back_to_the_fx_line(monkeypatch):
    """A GLSL line the driver rejects is reported at the HLSL statement that produced it (the
    backend's statement markers), naming effect, technique and pass, with the GLSL as a note."""
    import fxc.back.glsl as B
    real = B.compile_pass

    def broken(*a, **kw):
        pp = real(*a, **kw)
        if pp is not None and not kw.get("mark_statements"):
            # break one statement's GLSL, keeping the line count (as a driver bug would)
            pp.fragment = pp.fragment.replace("float diff = ", "float diff = no_such_fn() + ", 1)
        return pp
    monkeypatch.setattr(B, "compile_pass", broken)
    r = _runtime(size=(8, 8))
    try:
        e = fxc.load(os.path.join(ROOT, "effects", "phong.fx"))
        with pytest.raises(FxError) as ei:
            r.render(e, "Phong")
        d = ei.value.diagnostics[0]
        assert d.code == "FX4009" and "'Phong/p0' of phong.fx" in d.message and "no_such_fn" in d.message
        src = open(os.path.join(ROOT, "effects", "phong.fx")).read().splitlines()
        want = next(i for i, line in enumerate(src, 1) if "float diff = saturate(dot(N, L));" in line)
        assert d.loc is not None and d.loc.line_col[0] == want, d.render()
        assert any("fragment_shader line" in n.message and "no_such_fn" not in n.message for n in d.notes)
    finally:
        r.release()
