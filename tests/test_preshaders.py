"""Preshaders and shader arrays (issue 14, items 6 and 7).

* Compile arguments that are expressions over parameters, calling user functions
  (`PS(fadeout(gTimer, 0.1), Size * 2)`, `britePS(star_scale())`): evaluated in the shader, so
  the functions they call (and the uniforms those read) are emitted; checked against numpy on
  the library's preshader_starglow.fx.
* State values that are expressions (`AlphaRef = (int)(Threshold * 255);`): evaluated on the
  CPU at every draw from float32 parameter values, as D3DX does; changing the parameter
  between renders changes the alpha test.
* Shader arrays (`VertexShader vsArray[4] = { compile ... };` + `VertexShader =
  (vsArray[CurNumBones]);`): the runtime selects (and compiles, lazily) the element the index
  picks at draw time; -1 selects element 0 and an index out of range skips the draw with a
  located warning (D3DX: BeginPass fails); `fxc compile` writes every element.
"""
from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from conftest import ROOT, gl_runtime, require_tool

LIB = ROOT / "tests" / "in" / "library"


def load_text(tmp_path, text, name="e.fx"):
    import fxc
    p = tmp_path / name
    p.write_text(text)
    return fxc.load(str(p))


@pytest.fixture(scope="module")
def rt():
    r = gl_runtime(size=(32, 32))
    yield r
    r.release()


# ----------------------------------------------------------------------------- compile arguments
PRESHADER_ARGS = """
float gTimer : TIME;
float Size = 2;
float gGain = 3;
float fadeout(float t, float f) { return saturate(1 - frac(t * f)); }
float star_scale() { return gGain * 0.5; }
float4 VS(float4 p : POSITION) : POSITION { return p; }
float4 PS(uniform float k, uniform float s, uniform float b) : COLOR { return float4(k, s * 0.1, b * 0.25, 1); }
technique T { pass P {
  VertexShader = compile vs_2_0 VS();
  PixelShader = compile ps_2_0 PS(fadeout(gTimer, 0.1), Size * 2, star_scale());
} }
"""


def test_compile_argument_functions_are_emitted(tmp_path):
    """The GLSL defines every function a compile argument calls and declares the uniforms those
    functions read (before: `fadeout(...)` was called but never defined)."""
    from fxc.back.glsl import compile_pass
    eff = load_text(tmp_path, PRESHADER_ARGS)
    pp = compile_pass(eff, "T", "P")
    assert pp is not None and pp.ok
    frag = pp.fragment
    assert "float fadeout(float t, float f)\n{" in frag
    assert "float star_scale()\n{" in frag
    assert "uniform float gGain;" in frag and "uniform float gTimer;" in frag
    assert "fadeout" not in pp.report["functions"] and "star_scale()" not in " ".join(pp.report["functions"])
    ba = eff.technique("T").passes[0].pixel.bound_args
    assert ba[0].value == {"expression": "fadeout(gTimer, 0.1)", "globals": ["gTimer"], "functions": ["fadeout"]}
    glslang = require_tool("glslangValidator")
    p = subprocess.run([glslang, "--stdin", "-S", "frag"], input=frag, capture_output=True, text=True)
    assert p.returncode == 0, p.stdout + p.stderr


def test_compile_argument_values_render(tmp_path, rt):
    """The preshader arguments evaluate to D3DX's values in every pixel (the reference backend
    evaluates the same expressions)."""
    import fxc
    eff = load_text(tmp_path, PRESHADER_ARGS)
    scene = fxc.Scene()
    scene.time = 2.5
    f = rt.render(eff, "T", scene=scene, params={"Size": 1.5, "gGain": 2.0}, mesh="quad", reference=True)
    img = np.asarray(f)
    want = [np.clip(1 - ((2.5 * 0.1) % 1.0), 0, 1), 1.5 * 2 * 0.1, 2.0 * 0.5 * 0.25, 1.0]
    drawn = img[..., 3] > 0.5
    assert drawn.mean() > 0.9
    assert np.abs(img[drawn] - want).max() <= 0.5 / 255 + 1e-6
    assert f.reference.errors[0].max_abs <= 1 / 255


def _starglow_expected(inp, t, thr=0.55, scale=3.0, spread=3, rate=2.0, floor=0.35):
    bright = np.maximum(inp[..., :3] - thr, 0) * scale
    h, w = bright.shape[:2]
    bright = bright.astype(np.float16).astype(np.float64)  # the A16B16G16R16F target
    yy, xx = np.mgrid[0:h, 0:w]

    def at(dy, dx):
        return bright[np.clip(yy + dy, 0, h - 1), np.clip(xx + dx, 0, w - 1)]
    glow = 0.4 * bright + 0.15 * (at(0, spread) + at(0, -spread) + at(spread, 0) + at(-spread, 0))
    fade = floor + (1 - floor) * (0.5 + 0.5 * np.cos(2 * np.pi * rate * t))
    return np.clip(inp[..., :3] + glow * fade, 0, 1), fade


@pytest.mark.parametrize("t", [0.0, 0.1, 0.25])
def test_starglow_matches_numpy(rt, t):
    """preshader_starglow.fx: star_scale() (a user function reading its own global) and
    fadeout(gTimer, rate, floor) reach the shaders as D3DX's preshaders would compute them."""
    from test_library import library_input

    import fxc
    eff = fxc.load(str(LIB / "preshader_starglow.fx"))
    inp = library_input((32, 32))
    scene = fxc.Scene()
    scene.time = t
    f = rt.render(eff, scene=scene, input=inp)
    want, fade = _starglow_expected(inp, t)
    got = np.asarray(f, np.float64)[..., :3]
    assert np.abs(got - want).max() <= 1.5 / 255, np.abs(got - want).max()
    if t == 0.25:  # the pulse at its floor: the glow is 0.35 of what it is at t = 0
        assert fade == pytest.approx(0.35)
        want0, _ = _starglow_expected(inp, 0.0)
        assert np.abs(want0 - want).max() > 0.1  # the test can tell the two apart


# ----------------------------------------------------------------------------- state preshaders
ALPHA_QUAD = """
float Threshold = 0.5;
float Probe = 0.5;
float4 VS(float4 p : POSITION, float2 uv : TEXCOORD0, out float2 oUV : TEXCOORD0) : POSITION
{ oUV = uv; return float4(p.xy, 0.5, 1); }
float4 GradientPS(float2 uv : TEXCOORD0) : COLOR { return float4(1, 1, 1, uv.x); }
float4 ProbePS(float2 uv : TEXCOORD0) : COLOR { return float4(1, 1, 1, Probe); }
technique Gradient { pass P {
  VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 GradientPS();
  ZEnable = false; CullMode = None;
  AlphaTestEnable = Threshold > 0; AlphaFunc = Greater; AlphaRef = (int)(Threshold * 255);
} }
technique ProbeRef { pass P {
  VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 ProbePS();
  ZEnable = false; CullMode = None;
  AlphaTestEnable = true; AlphaFunc = GreaterEqual; AlphaRef = (int)(Threshold * 100);
} }
"""


def test_state_expressions_are_preshaders_in_the_model(tmp_path):
    eff = load_text(tmp_path, ALPHA_QUAD)
    sv = {s.name: s for s in eff.technique("Gradient").passes[0].states}
    assert sv["AlphaRef"].value == {"expression": "(int)(Threshold * 255)", "params": ["Threshold"]}
    assert sv["AlphaRef"].expr is not None and sv["AlphaFunc"].value == "greater"
    assert "Gradient/P" in eff.parameter("Threshold").used_by


def test_alpha_ref_follows_the_parameter_between_renders(tmp_path):
    """One runtime, one effect: each render evaluates AlphaRef from that render's Threshold,
    and the kept pixels are exactly those whose alpha is above AlphaRef / 255."""
    eff = load_text(tmp_path, ALPHA_QUAD)
    w = 64
    with gl_runtime(size=(w, 4), format="rgba32f") as r:
        kept = []
        for th in (0.3, 0.7, 0.3, 0.0):
            img = np.asarray(r.render(eff, "Gradient", params={"Threshold": th}, mesh="quad"))
            u = np.arange(w) / w  # D3D9 pixel centres at integers: the quad's uv at pixel i is i / W
            ref = int(np.float32(th) * np.float32(255))
            want = u > ref / 255 if th > 0 else np.ones(w, bool)
            got = img[0, :, 0] > 0  # drawn white over the opaque black clear
            assert np.array_equal(got, want), (th, np.flatnonzero(got != want))
            kept.append(int(got.sum()))
        assert kept[0] > kept[1] and kept[0] == kept[2] and kept[3] == w


def test_alpha_ref_is_computed_in_float32(tmp_path):
    """(int)(0.57 * 100): 56 in float64 arithmetic, 57 in D3DX's float32 one (0.57f * 100 =
    56.9999993 rounds to 57.0f): a probe alpha of 56.5 / 255 fails `GreaterEqual` only with
    D3DX's value."""
    eff = load_text(tmp_path, ALPHA_QUAD)
    assert int(0.57 * 100) == 56 and int(np.float32(np.float32(0.57) * np.float32(100))) == 57
    with gl_runtime(size=(4, 4), format="rgba32f") as r:
        img = np.asarray(r.render(eff, "ProbeRef", params={"Threshold": 0.57, "Probe": 56.5 / 255}, mesh="quad"))
        assert (img[..., 0] == 0).all()  # discarded: AlphaRef is 57 (only the black clear)
        img = np.asarray(r.render(eff, "ProbeRef", params={"Threshold": 0.57, "Probe": 57.5 / 255}, mesh="quad"))
        assert (img[..., 0] == 1).all()


def test_library_cutout_changes_with_the_cutoff(rt):
    """alpha_cutout.fx: AlphaRef = (int)(gCutoff * 255) on the CPU each render; every pixel
    drawn has alpha >= AlphaRef / 255, and a higher cutoff keeps fewer."""
    import fxc
    eff = fxc.load(str(LIB / "alpha_cutout.fx"))
    with gl_runtime(size=(64, 64), format="rgba32f") as r:
        counts = []
        for c in (0.2, 0.45, 0.7):
            img = np.asarray(r.render(eff, params={"gCutoff": c}))
            drawn = img[..., :3].max(axis=-1) > 0
            ref = int(np.float32(c) * np.float32(255)) / 255
            assert drawn.any() and (img[drawn, 3] >= ref - 1e-6).all()
            counts.append(int(drawn.sum()))
        img = np.asarray(r.render(eff, params={"gCutoff": 0.0}))  # AlphaTestEnable = gCutoff > 0: off
        assert (img[..., :3].max(axis=-1) > 0).sum() > counts[0]
    assert counts[0] > counts[1] > counts[2] > 0


def test_unevaluable_state_preshader_warns(tmp_path, rt):
    """A state expression the CPU cannot evaluate (a texture read) keeps the state, with a
    located warning, instead of failing the render."""
    eff = load_text(tmp_path, """
texture T; sampler2D S = sampler_state { Texture = <T>; };
float4 VS(float4 p : POSITION) : POSITION { return p; }
float4 PS() : COLOR { return 1; }
technique X { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS();
  StencilRef = (int)(tex2Dlod(S, float4(0, 0, 0, 0)).r * 255); } }
""")
    f = rt.render(eff, mesh="quad")
    w = [d for d in f.diagnostics if d.code == "FX4006"]
    assert w and w[0].loc is not None and w[0].loc.line_col[0] == 6, [str(d) for d in f.diagnostics]


# ----------------------------------------------------------------------------- shader arrays
SELECT = """
int Choice = 1;
float Level = 0.5;
float4 VS(float4 p : POSITION) : POSITION { return float4(p.xy, 0.5, 1); }
float4 PS(uniform float k) : COLOR { return float4(k, 0, 0, 1); }
float4 GreenPS() : COLOR { return float4(0, 1, 0, 1); }
PixelShader psArray[3] = { compile ps_2_0 PS(0.25), compile ps_2_0 PS(0.5), compile ps_2_0 PS(0.75) };
PixelShader psGreen = compile ps_2_0 GreenPS();
technique ByParam { pass P {
  VertexShader = compile vs_2_0 VS(); ZEnable = false; CullMode = None;
  PixelShader = (psArray[Choice]);
} }
technique ByExpression { pass P {
  VertexShader = compile vs_2_0 VS(); ZEnable = false; CullMode = None;
  PixelShader = (psArray[(int)(Level * 2.99)]);
} }
technique ByConstant { pass P {
  VertexShader = compile vs_2_0 VS(); ZEnable = false; CullMode = None;
  PixelShader = (psArray[2]);
} }
technique Variable { pass P {
  VertexShader = compile vs_2_0 VS(); ZEnable = false; CullMode = None;
  PixelShader = psGreen;
} }
technique VariableParens { pass P {
  VertexShader = compile vs_2_0 VS(); ZEnable = false; CullMode = None;
  PixelShader = (psGreen);
} }
"""


def _red(rt, eff, tech, **params):
    f = rt.render(eff, tech, params=params, mesh="quad")
    return float(np.asarray(f)[4, 4, 0]), f


def test_shader_array_model(tmp_path):
    eff = load_text(tmp_path, SELECT)
    p = eff.technique("ByParam").passes[0]
    sel = p.selectors["pixel"]
    assert sel.array == "psArray" and sel.index == {"param": "Choice"} and sel.default == 1
    assert [ep.bound_args[0].value for ep in sel.elements] == [0.25, 0.5, 0.75]
    assert p.pixel is sel.elements[1]  # readers that do not select see the default element
    e = eff.technique("ByExpression").passes[0].selectors["pixel"]
    assert e.index["expression"] == "(int)(Level * 2.99)" and e.default == 1
    assert not eff.technique("ByConstant").passes[0].selectors
    assert eff.technique("ByConstant").passes[0].pixel.bound_args[0].value == 0.75
    assert eff.technique("Variable").passes[0].pixel.function == "GreenPS"
    assert "ByParam/P" in eff.parameter("Choice").used_by
    j = eff.to_json()["techniques"][0]["passes"][0]
    assert j["selectors"]["pixel"]["index"] == {"param": "Choice"} and len(j["selectors"]["pixel"]["elements"]) == 3
    assert "selectors" not in eff.to_json()["techniques"][2]["passes"][0]


def test_runtime_selects_by_the_parameter(tmp_path, rt):
    eff = load_text(tmp_path, SELECT)
    for choice, want in ((0, 0.25), (1, 0.5), (2, 0.75), (1, 0.5), (-1, 0.25)):
        red, f = _red(rt, eff, "ByParam", Choice=choice)
        assert abs(red - want) <= 1 / 255, (choice, red)
        assert not [d for d in f.diagnostics if d.severity == "warning"]
    for level, want in ((0.0, 0.25), (0.5, 0.5), (0.9, 0.75)):
        red, _ = _red(rt, eff, "ByExpression", Level=level)
        assert abs(red - want) <= 1 / 255, (level, red)
    assert abs(_red(rt, eff, "ByConstant")[0] - 0.75) <= 1 / 255
    for tech in ("Variable", "VariableParens"):
        f = rt.render(eff, tech, mesh="quad")
        assert np.allclose(np.asarray(f)[4, 4], (0, 1, 0, 1))


def test_only_selected_elements_are_compiled(tmp_path, rt):
    eff = load_text(tmp_path, SELECT)
    rt.render(eff, "ByParam", params={"Choice": 2}, mesh="quad")
    rt.render(eff, "ByParam", params={"Choice": 2}, mesh="quad")
    sels = sorted(k[4] for k in rt._state(eff).programs if k[0] == "ByParam")
    assert sels == [(("pixel", 2),)]
    rt.render(eff, "ByParam", params={"Choice": 0}, mesh="quad")
    sels = sorted(k[4] for k in rt._state(eff).programs if k[0] == "ByParam")
    assert sels == [(("pixel", 0),), (("pixel", 2),)]


@pytest.mark.parametrize("choice", [3, 7, -2])
def test_index_out_of_range_skips_the_draw(tmp_path, rt, choice):
    """D3DX: BeginPass fails (E_FAIL) and leaves the shader as it was; fxc does not draw the
    pass, with a warning at the shader state."""
    eff = load_text(tmp_path, SELECT)
    red, f = _red(rt, eff, "ByParam", Choice=choice)
    assert np.allclose(np.asarray(f)[..., :3], 0)  # only the clear
    w = [d for d in f.diagnostics if d.code == "FX4006"]
    assert len(w) == 1 and w[0].loc.line_col[0] == 11 and f"is {choice}" in w[0].message, w


def test_reference_backend_evaluates_the_selected_element(tmp_path, rt):
    eff = load_text(tmp_path, SELECT)
    f = rt.render(eff, "ByParam", params={"Choice": 2}, mesh="quad", reference=True)
    assert abs(float(f.reference.image[4, 4, 0]) - 0.75) < 1e-9
    assert f.reference.errors[0].max_abs <= 1 / 255


def test_compile_writes_every_element(tmp_path):
    """`fxc compile`: one program per element (`<pass>.<array>-<i>`), each valid GLSL; the
    manifest says how the index selects them and which is the default."""
    src = tmp_path / "sel.fx"
    src.write_text(SELECT)
    out = tmp_path / "out"
    p = subprocess.run([sys.executable, "-m", "fxc", "compile", str(src), "-o", str(out), "--no-cache"],
                       capture_output=True, text=True, cwd=ROOT)
    assert p.returncode == 0, p.stderr
    man = json.loads((out / "manifest.json").read_text())
    entry = next(e for e in man["passes"] if e["technique"] == "ByParam")
    assert entry["selectors"]["pixel"]["index"] == {"param": "Choice"}
    assert entry["selectors"]["pixel"]["elements"] == 3 and entry["selectors"]["pixel"]["default"] == 1
    assert entry["fragment"] == "ByParam/P.psArray-1.frag"
    assert [v["select"] for v in entry["variants"]] == [{"pixel": 0}, {"pixel": 1}, {"pixel": 2}]
    frags = [(out / v["fragment"]).read_text() for v in entry["variants"]]
    assert [("const float k = 0.25;" in f, "const float k = 0.5;" in f, "const float k = 0.75;" in f)
            for f in frags] == [(True, False, False), (False, True, False), (False, False, True)]
    assert not (out / "ByParam" / "P.frag").exists() and (out / "ByConstant" / "P.frag").exists()
    glslang = require_tool("glslangValidator")
    for v in entry["variants"]:
        for f in (v["vertex"], v["fragment"]):
            r = subprocess.run([glslang, str(out / f)], capture_output=True, text=True)
            assert r.returncode == 0, r.stdout
    # deterministic
    out2 = tmp_path / "out2"
    subprocess.run([sys.executable, "-m", "fxc", "compile", str(src), "-o", str(out2), "--no-cache"], cwd=ROOT,
                   check=True, capture_output=True)
    assert (out / "manifest.json").read_bytes() == (out2 / "manifest.json").read_bytes()


def test_spirv_compile_writes_every_element(tmp_path):
    require_tool("glslangValidator")
    require_tool("spirv-val")
    require_tool("spirv-dis")
    from fxc.app.compile import render_spirv_outputs
    from fxc.back.spirv import compile_effect_spirv
    eff = load_text(tmp_path, SELECT)
    passes = compile_effect_spirv(eff, "opengl", "ByParam")
    sp = passes[("ByParam", "P")]
    assert [v.glsl.selection for v in sp.variants] == [{"pixel": 0}, {"pixel": 1}, {"pixel": 2}]
    names = [n for n, _ in render_spirv_outputs(eff, passes, "spirv")]
    assert "ByParam/P.psArray-2.frag.spv" in names and "ByParam/P.frag.spv" not in names


def test_info_shows_the_selection(tmp_path):
    from fxc.app.info import format_effect as format_info
    eff = load_text(tmp_path, SELECT)
    text = format_info(eff)
    assert 'pixel: psArray[{"param":"Choice"}] (default element 1)' in text
    assert "[2] ps_2_0 PS(k=0.75)" in text


# ----------------------------------------------------------------------------- the skinning sample
def _skinned_bbox(num_bones: int, size: int):
    """The pixel box numpy expects for skinned_palette.fx: its vertex shader transcribed (weights
    from the position, NumBones palette matrices, the last weight 1 - the others), the scene's
    ViewProjection, D3D9's viewport mapping."""
    import fxc
    from fxc.runtime.meshes import builtin
    from fxc.runtime.scene import Bindings
    eff = fxc.load(str(LIB / "skinned_palette.fx"))
    pal = np.asarray(eff.parameter("mWorldMatrixArray").default, np.float64).reshape(4, 4, 3)
    mesh = builtin("sphere")
    p = np.asarray(mesh.positions, np.float64)

    def smooth(a, b, x):
        t = np.clip((x - a) / (b - a), 0, 1)
        return t * t * (3 - 2 * t)
    top = smooth(-0.35, 0.35, p[:, 1])
    right = smooth(-0.2, 0.6, p[:, 0]) * top
    w = np.stack([1 - top, top - right, right * 0.5, right * 0.5], 1)
    p4 = np.concatenate([p, np.ones((len(p), 1))], 1)
    pos, last = np.zeros((len(p), 3)), np.zeros(len(p))
    for b in range(num_bones - 1):
        last += w[:, b]
        pos += (p4 @ pal[b]) * w[:, b:b + 1]
    pos += (p4 @ pal[num_bones - 1]) * (1 - last)[:, None]
    vp = Bindings(fxc.Scene(), (size, size)).matrix("ViewProjection")
    clip = np.concatenate([pos, np.ones((len(p), 1))], 1) @ vp
    ndc = clip[:, :2] / clip[:, 3:4]
    x = (ndc[:, 0] + 1) / 2 * size
    y = (1 - ndc[:, 1]) / 2 * size
    return x.min(), x.max(), y.min(), y.max()


def test_skinning_follows_cur_num_bones():
    """skinned_palette.fx: vsArray[CurNumBones] picks VShade(CurNumBones + 1); each render's
    silhouette box is the one the numpy transcription of that shader projects (D3D9 pixel
    centres at integers, +-1 pixel for coverage at the edge), and the boxes differ."""
    import fxc
    size = 96
    eff = fxc.load(str(LIB / "skinned_palette.fx"))
    boxes = []
    with gl_runtime(size=(size, size)) as r:
        for cur in range(4):
            img = np.asarray(r.render(eff, params={"CurNumBones": cur}, mesh="sphere"))
            ys, xs = np.nonzero(img[..., :3].max(axis=-1) > 0.01)
            got = (xs.min(), xs.max(), ys.min(), ys.max())
            x0, x1, y0, y1 = _skinned_bbox(cur + 1, size)
            want = (np.ceil(x0), np.floor(x1), np.ceil(y0), np.floor(y1))
            assert np.abs(np.subtract(got, want)).max() <= 1, (cur, got, want)
            boxes.append(got)
    assert len(set(boxes)) == 4


def test_sampler_state_preshader(tmp_path, rt):
    """A sampler state computed from a parameter (`AddressU = (gWrap ? 1 : 3);`, D3DTADDRESS
    numbers): re-evaluated for each render."""
    eff = load_text(tmp_path, """
bool gWrap = true;
texture Tex;
sampler2D S = sampler_state { Texture = <Tex>; MinFilter = Point; MagFilter = Point; MipFilter = None;
                              AddressU = (gWrap ? 1 : 3); AddressV = Clamp; };
float4 VS(float4 p : POSITION, float2 uv : TEXCOORD0, out float2 oUV : TEXCOORD0) : POSITION
{ oUV = uv; return float4(p.xy, 0.5, 1); }
float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2D(S, float2(uv.x * 2, 0.5)); }
technique T { pass P { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS();
  ZEnable = false; CullMode = None; } }
""")
    tex = np.zeros((1, 4, 4), np.float32)
    tex[0, :, 0] = (0.0, 0.25, 0.5, 1.0)
    tex[..., 3] = 1
    reds = {}
    for wrap in (True, False, True):
        f = rt.render(eff, params={"gWrap": wrap}, textures={"Tex": tex}, mesh="quad")
        reds.setdefault(wrap, []).append(float(np.asarray(f)[4, 24, 0]))  # uv.x = 24/32: sampled at 1.5
    assert abs(reds[True][0] - 0.5) <= 1 / 255 and reds[True][0] == reds[True][1]  # wrap: 0.5, texel 2
    assert abs(reds[False][0] - 1.0) <= 1 / 255  # clamp: the last texel


def test_spirv_runtime_selects_the_element(tmp_path):
    eff = load_text(tmp_path, SELECT)
    with gl_runtime(size=(8, 8), backend="spirv") as r:
        for choice, want in ((0, 0.25), (2, 0.75)):
            f = r.render(eff, "ByParam", params={"Choice": choice}, mesh="quad")
            assert abs(float(np.asarray(f)[4, 4, 0]) - want) <= 1 / 255


@pytest.mark.parametrize("op", [0, 1, 2, 3])
def test_tonemap_operator_follows_the_parameter(rt, op):
    """tonemap_select.fx: `PixelShader = (gToneOps[gOperator]);` draws the operator gOperator
    names (numpy transcriptions of the four; the scene target is A16B16G16R16F)."""
    from test_library import library_input

    import fxc
    eff = fxc.load(str(LIB / "tonemap_select.fx"))
    inp = library_input((32, 32))
    f = rt.render(eff, "Select", params={"gOperator": op, "gExposure": 2.5}, input=inp)
    c = inp[..., :3].astype(np.float16).astype(np.float64) * 2.5
    if op == 0:
        want = np.clip(c, 0, 1)
    elif op == 1:
        want = c / (1 + c)
    elif op == 2:
        x = np.maximum(0, c - 0.004)
        want = (x * (6.2 * x + 0.5)) / (x * (6.2 * x + 1.7) + 0.06)
    else:
        lum = c @ np.array([0.2126, 0.7152, 0.0722])
        want = c / (1 + lum)[..., None]
    got = np.asarray(f, np.float64)[..., :3]
    assert np.abs(got - np.clip(want, 0, 1)).max() <= 1 / 255
