"""MikuMikuEffect's own semantics (fxc/runtime/scene.py HOST_SEMANTICS): to the checker they
are semantics like any other (kept in the effect model); at render time fxc binds those it has
a meaning for (VIEWPORTPIXELSIZE, TIME, POSITION / DIRECTION with Object "Light" / "Camera",
_INDEX, OFFSCREENRENDERTARGET as a target holding its ClearColor, ...) and leaves the others at
their default value with ONE located FX4011 warning per parameter a pass uses.  Semantics no
host knows stay unbound and silent."""
from __future__ import annotations

import numpy as np
import pytest

from conftest import gl_runtime
from fxc.runtime.scene import HOST_SEMANTICS, Scene, host_semantic, host_semantics_markdown, unbound_host_semantic

SIZE = (16, 8)


def test_table_lookups():
    assert not host_semantic("DIFFUSE", "Geometry").bound
    assert not host_semantic("specularpower", "geometry").bound
    assert host_semantic("DIFFUSE", "Light").bound           # the scene light's colour
    assert not host_semantic("AMBIENT", "Light").bound
    # FX Composer's material colour and UI semantics (no Object, or a light's name) are no
    # host's: silent as before
    assert host_semantic("Diffuse") is None and host_semantic("SpecularPower") is None
    assert host_semantic("Diffuse", "PointLight0") is None
    assert not host_semantic("CONTROLOBJECT").bound
    assert not host_semantic("MaterialTexture").bound
    assert host_semantic("OFFSCREENRENDERTARGET").bound and host_semantic("_INDEX").bound
    assert host_semantic("POSITION", "Camera").bound and host_semantic("TIME").bound
    assert host_semantic("FOOBAR") is None
    for spec in HOST_SEMANTICS:  # messages quote names between apostrophes
        assert "'" not in spec.host_meaning, spec.name
    md = host_semantics_markdown()
    assert "| CONTROLOBJECT |" in md and "| OFFSCREENRENDERTARGET |" in md


MME = r"""
float4x4 WorldViewProj : WORLDVIEWPROJECTION;
float3 LightDirection : DIRECTION < string Object = "Light"; >;
float3 CameraPosition : POSITION < string Object = "Camera"; >;
float4 MaterialDiffuse : DIFFUSE < string Object = "Geometry"; > = { 0.2, 0.4, 0.6, 1.0 };
float3 MaterialToon : TOONCOLOR = { 0.5, 0.25, 0.125 };
float3 Unused : EDGECOLOR;
float HeadScale : CONTROLOBJECT < string name = "(self)"; string item = "Si"; > = 0.75;
float NotAHost : FOOBAR = 0.375;
float2 ViewportSize : VIEWPORTPIXELSIZE;
float Time : TIME < bool SyncInEditMode = true; >;
texture ObjectTexture : MATERIALTEXTURE;
sampler ObjTexSampler = sampler_state { texture = <ObjectTexture>; };
texture OffRT : OFFSCREENRENDERTARGET < string Description = "mask"; float2 ViewPortRatio = { 0.5, 0.5 };
    float4 ClearColor = { 0.25, 0.5, 0.75, 1 }; float ClearDepth = 1.0; string DefaultEffect = "self = hide;"; >;
sampler OffSampler = sampler_state { texture = <OffRT>; MinFilter = Point; MagFilter = Point; };
int Which = 0;

struct VSOut { float4 Pos : POSITION; float2 Tex : TEXCOORD0; float Index : TEXCOORD1; };
VSOut VS(float4 Pos : POSITION, float2 Tex : TEXCOORD0, int index : _INDEX)
{
    VSOut o;
    o.Pos = float4(Pos.xy, 0, 1);
    o.Tex = Tex;
    o.Index = index;
    return o;
}
float4 PS(VSOut i) : COLOR0
{
    if (Which == 0) return MaterialDiffuse;
    if (Which == 1) return float4(LightDirection * 0.5 + 0.5, 1);
    if (Which == 2) return float4(CameraPosition / 8 + 0.5, 1);
    if (Which == 3) return float4(ViewportSize / 100, Time / 10, 1);
    if (Which == 4) return float4(MaterialToon, HeadScale);
    if (Which == 5) return float4(NotAHost, 0, 0, 1);
    if (Which == 6) return tex2D(OffSampler, i.Tex);
    if (Which == 7) return float4(i.Index / 3, 0, 0, 1);
    return tex2D(ObjTexSampler, i.Tex);
}
technique MainTec < string MMDPass = "object"; > {
    pass DrawObject { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); }
}
technique EdgeTec < string MMDPass = "edge"; > { }
"""


@pytest.fixture(scope="module")
def rt():
    r = gl_runtime(size=SIZE)
    yield r
    r.release()


@pytest.fixture
def effect(tmp_path):
    import fxc
    p = tmp_path / "mme.fx"
    p.write_text(MME)
    return fxc.load(str(p))


def render(rt, eff, which, **kw):
    frame = rt.render(eff, "MainTec", mesh="quad", params={"Which": which, **kw.pop("params", {})}, **kw)
    return np.asarray(frame, np.float64), list(frame.diagnostics)


def warnings(diags, code="FX4011"):
    return [d for d in diags if d.code == code]


def test_checks_clean_and_keeps_the_semantics(effect):
    assert effect.parameter("HeadScale").semantic == "CONTROLOBJECT"
    assert effect.parameter("MaterialDiffuse").annotation("Object") == "Geometry"
    off = next(t for t in effect.textures if t.name == "OffRT")
    assert off.render_target == "color" and off.viewport_ratio == [0.5, 0.5]
    assert [p.name for p in effect.parameters if unbound_host_semantic(p)] == [
        "MaterialDiffuse", "MaterialToon", "Unused", "HeadScale", "ObjectTexture"]
    assert not effect.diagnostics.items


def test_unbound_semantic_keeps_its_default_with_one_located_warning(rt, effect):
    img, diags = render(rt, effect, 0, frames=3)
    assert np.allclose(img, (0.2, 0.4, 0.6, 1.0), atol=1 / 255)
    w = warnings(diags)
    named = {d.message.split("'")[1] for d in w}
    # every parameter the pass uses, once; EDGECOLOR's is used by no pass: no warning
    assert named == {"MaterialDiffuse", "MaterialToon", "HeadScale", "ObjectTexture", "OffRT"}, [str(d) for d in w]
    assert len(w) == len(named)  # one each, over three frames
    d = next(d for d in w if "'MaterialDiffuse'" in d.message)
    assert d.severity == "warning" and d.loc.line_col == (5, 8) and "DIFFUSE" in d.message
    assert not warnings(diags, "FX4007") and not warnings(diags, "FX4002")  # no light 'Geometry'
    _, again = render(rt, effect, 0)
    assert not warnings(again)  # reported once per effect, not per render
    rt.release_effect(effect)


def test_control_object_and_toon_colour_keep_their_defaults(rt, effect):
    img, _ = render(rt, effect, 4)
    assert np.allclose(img, (0.5, 0.25, 0.125, 0.75), atol=1 / 255)
    img, diags = render(rt, effect, 4, params={"HeadScale": 0.25})  # a value from the user wins
    assert np.allclose(img[..., 3], 0.25, atol=1 / 255)
    rt.release_effect(effect)


def test_user_value_for_a_host_parameter_is_not_warned_about(rt, effect):
    _, diags = render(rt, effect, 0, params={"MaterialDiffuse": [1, 0, 0, 1], "MaterialToon": [0, 0, 0],
                                             "HeadScale": 1})
    assert {d.message.split("'")[1] for d in warnings(diags)} == {"ObjectTexture", "OffRT"}
    rt.release_effect(effect)


def test_light_and_camera_objects_are_bound(rt, effect):
    scene = Scene()
    light = np.array(scene.lights[0].position, np.float64)
    img, diags = render(rt, effect, 1, scene=scene)
    want = -light / np.linalg.norm(light) * 0.5 + 0.5  # from the light towards the origin
    assert np.allclose(img[..., :3], want, atol=1 / 255), (img[0, 0], want)
    img, _ = render(rt, effect, 2, scene=scene)
    assert np.allclose(img[..., :3], np.array(scene.camera.eye) / 8 + 0.5, atol=1 / 255)
    rt.release_effect(effect)


def test_viewport_size_and_time(rt, effect):
    scene = Scene()
    scene.time = 2.5
    img, _ = render(rt, effect, 3, scene=scene)
    assert np.allclose(img[..., :3], (SIZE[0] / 100, SIZE[1] / 100, 0.25), atol=1 / 255)
    rt.release_effect(effect)


def test_semantic_of_no_host_stays_silent(rt, effect):
    img, diags = render(rt, effect, 5)
    assert np.allclose(img[..., 0], 0.375, atol=1 / 255)
    assert not [d for d in diags if "NotAHost" in d.message]
    rt.release_effect(effect)


def test_offscreen_target_holds_its_clear_colour(rt, effect):
    img, diags = render(rt, effect, 6)
    assert np.allclose(img, (0.25, 0.5, 0.75, 1.0), atol=1 / 255)
    assert rt.allocated_targets(effect)["OffRT"] == (SIZE[0] // 2, SIZE[1] // 2)
    w = [d for d in warnings(diags) if "'OffRT'" in d.message]
    assert len(w) == 1 and "ClearColor (0.25, 0.5, 0.75, 1)" in w[0].message
    rt.release_effect(effect)


def test_material_texture_is_a_placeholder_with_fx4011(rt, effect):
    img, diags = render(rt, effect, 8)
    assert len(np.unique(np.round(img * 255).reshape(-1, 4), axis=0)) >= 2  # the checker
    assert [d.message.split("'")[1] for d in warnings(diags)].count("ObjectTexture") == 1
    assert not warnings(diags, "FX4002")
    rt.release_effect(effect)


def test_index_is_the_vertex_number(rt, effect):
    """The quad's vertices 0..3 sit at (-1, 1), (1, 1), (-1, -1), (1, -1): index = (x + 1) / 2 +
    (1 - y), affine in the position, so the interpolated index at pixel (i, j) is, with D3D9's
    pixel centres (NDC x = -1 + 2i / W, y = 1 - 2j / H), i / W + 2j / H."""
    img, _ = render(rt, effect, 7)
    w, h = SIZE
    j, i = np.mgrid[0:h, 0:w].astype(np.float64)
    want = (i / w + 2 * j / h) / 3
    assert np.abs(img[..., 0] - want).max() <= 1.5 / 255, np.abs(img[..., 0] - want).max()


def test_glsl_reads_gl_vertex_id_for_index(effect):
    from fxc.app.compile import compile_effect
    progs = compile_effect(effect, "glsl330", "MainTec")
    vert = next(iter(progs.values())).vertex
    assert "gl_VertexID" in vert and "_INDEX" not in vert.replace("_fxc", "")


def test_empty_mme_technique_draws_nothing(rt, effect):
    """`technique EdgeTec < string MMDPass = "edge"; > { }` tells MME not to draw edges: the
    technique exists, has no passes and leaves the cleared back buffer."""
    frame = rt.render(effect, "EdgeTec", mesh="quad")
    assert np.allclose(np.asarray(frame), (0, 0, 0, 1))
    rt.release_effect(effect)
