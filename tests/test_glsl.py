"""GLSL backend: every pass of the corpus validates (glslang), links (llvmpipe via ModernGL) and
matches its snapshot; dead-code elimination; HLSL semantics checked by rendering."""
from __future__ import annotations

import glob
import subprocess
from pathlib import Path

import numpy as np
import pytest

from conftest import ROOT, compare_snapshot, require_tool
from fxc.back.glsl import compile_effect, compile_pass
from fxc.effect.load import run_frontend
from glharness import H, W, gl, render  # noqa: F401 - gl is a fixture

TARGETS = ("glsl330", "glsl450", "essl300")
FILES = sorted(glob.glob(str(ROOT / "tests/in/*.fx"))) + sorted(glob.glob(str(ROOT / "effects/*.fx")))
D3D10 = {"DIRECT3D_VERSION": "0xa00"}


def _variants():
    out = []
    for f in FILES:
        name = Path(f).stem
        out.append(pytest.param(f, {}, name, id=name))
        if "DIRECT3D_VERSION" in Path(f).read_text(encoding="utf-8"):
            out.append(pytest.param(f, D3D10, name + "_d3d10", id=name + "_d3d10"))
    return out


_CACHE: dict = {}


def _compiled(path, defines, target):
    key = (path, tuple(sorted(defines.items())), target)
    if key not in _CACHE:
        r = run_frontend(path, defines=defines)
        assert r.effect is not None and not r.diagnostics.has_errors, r.diagnostics.render()
        progs = compile_effect(r.effect, target, diagnostics=r.diagnostics)
        assert not r.diagnostics.has_errors, r.diagnostics.render(caret=False)
        _CACHE[key] = progs
    return _CACHE[key]


@pytest.mark.parametrize("target", TARGETS)
@pytest.mark.parametrize("path,defines,name", _variants())
def test_glslang_accepts(path, defines, name, target, tmp_path):
    tool = require_tool("glslangValidator")
    progs = _compiled(path, defines, target)
    assert progs
    for (tech, ps), pp in progs.items():
        for ext, src in (("vert", pp.vertex), ("frag", pp.fragment)):
            f = tmp_path / f"{tech}_{ps}.{ext}"
            f.write_text(src, encoding="utf-8")
            r = subprocess.run([tool, str(f)], capture_output=True, text=True)
            assert r.returncode == 0, f"{tech}/{ps}.{ext}:\n{r.stdout}\n{src}"


@pytest.mark.parametrize("target", TARGETS)
@pytest.mark.parametrize("path,defines,name", _variants())
def test_links_on_gl(path, defines, name, target, gl):
    for pp in _compiled(path, defines, target).values():
        prog = gl.program(vertex_shader=pp.vertex, fragment_shader=pp.fragment)
        prog.release()


@pytest.mark.parametrize("target", TARGETS)
@pytest.mark.parametrize("path,defines,name", _variants())
def test_snapshot(path, defines, name, target, update_snapshots):
    for (tech, ps), pp in _compiled(path, defines, target).items():
        base = ROOT / "tests/out" / target / name / tech
        compare_snapshot(base / f"{ps}.vert", pp.vertex, update_snapshots)
        compare_snapshot(base / f"{ps}.frag", pp.fragment, update_snapshots)


def test_deterministic():
    a = _compiled(FILES[0], {}, "glsl330")
    r = run_frontend(FILES[0])
    b = compile_effect(r.effect, "glsl330")
    assert [(k, p.vertex, p.fragment) for k, p in a.items()] == [(k, p.vertex, p.fragment) for k, p in b.items()]


# ----------------------------------------------------------------------------- dead code
DEAD = """
struct VSOut { float4 Pos : POSITION; float2 UV : TEXCOORD0; float3 UnusedVarying : TEXCOORD3; };
struct Bag { float kept; float droppedField; };
float4x4 WVP;
float UnusedUniform;
float UsedUniform = 1;
texture UnusedTex;
sampler2D UnusedSampler = sampler_state { Texture = <UnusedTex>; };
float UnusedHelper(float x) { return x * UnusedUniform; }
float UsedHelper(Bag b) { return b.kept * UsedUniform; }
VSOut VS(float4 p : POSITION, float2 uv : TEXCOORD0)
{
    VSOut o;
    o.Pos = mul(p, WVP);
    o.UV = uv;
    o.UnusedVarying = float3(1, 2, 3);
    return o;
}
float4 PS(VSOut i) : COLOR0
{
    Bag b = (Bag)0;
    b.kept = i.UV.x;
    return float4(UsedHelper(b), 0, 0, 1);
}
technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }
"""


def test_dead_code_left_out():
    r = run_frontend(text=DEAD)
    assert not r.diagnostics.has_errors, r.diagnostics.render()
    pp = compile_pass(r.effect, "T", "P", "glsl330")
    both = pp.vertex + pp.fragment
    for absent in ("UnusedHelper", "UnusedUniform", "UnusedSampler", "droppedField", "TEXCOORD3"):
        assert absent not in both, absent
    for present in ("UsedHelper", "UsedUniform", "kept", "WVP"):
        assert present in both, present
    rep = pp.report
    assert "float UnusedHelper(float)" in rep["functions"]
    assert "UnusedUniform" in rep["uniforms"]
    assert "UnusedSampler" in rep["samplers"]
    assert "Bag.droppedField" in rep["struct_fields"]
    assert "TEXCOORD3" in rep["varyings"]
    assert {u["name"] for u in pp.reflection["uniforms"]} == {"WVP", "UsedUniform"}


@pytest.mark.parametrize("prof", [("vs_4_0", "ps_4_0", "SV_Position", "SV_Target"), ("vs_2_0", "ps_2_0", "POSITION", "COLOR0"),
                                  ("vs_3_0", "ps_3_0", "POSITION", "COLOR0")])
@pytest.mark.parametrize("target", TARGETS)
def test_unwritten_input_error_sm4_warning_d3d9(prof, target):
    # D3D10+ links by register and rejects the draw: FX3002, an error; D3D9 (SM1-3 pixel
    # shaders) reads 0: FX3009, a warning, and the input is 0 in the GLSL
    vsp, psp, pos, col = prof
    sm4 = psp == "ps_4_0"
    code = "FX3002" if sm4 else "FX3009"
    src = f"""
    float4 VS(float4 p : POSITION) : {pos} {{ return p; }}
    float4 PS(float2 uv : TEXCOORD1) : {col} {{ return float4(uv, 0, 1); }}
    technique T {{ pass P {{ VertexShader = compile {vsp} VS(); PixelShader = compile {psp} PS(); }} }}
    """
    r = run_frontend(text=src)
    assert not r.diagnostics.has_errors, r.diagnostics.render()
    pp = compile_pass(r.effect, "T", "P", target, r.diagnostics)
    errs = [d for d in r.diagnostics.items if d.code == code]
    assert len(errs) == 1 and errs[0].severity == ("error" if sm4 else "warning"), r.diagnostics.render(caret=False)
    assert all(d.code == code for d in r.diagnostics.items)
    text = r.diagnostics.render(caret=False)
    assert (f"(3,15): {errs[0].severity} {code}: pixel shader 'PS' reads TEXCOORD1, which vertex shader 'VS' "
            "does not write") in text, text
    assert "(2,12): note: vertex shader 'VS'" in text, text  # both locations
    if not sm4:
        assert pp is not None and pp.ok and "TEXCOORD1" not in pp.vertex
        assert "_fxc_p0 = vec2(0.0, 0.0);" in pp.fragment and " in " not in pp.fragment, pp.fragment


def test_cli_compile(tmp_path):
    from fxc.app.cli import main
    out = tmp_path / "o"
    assert main(["compile", str(ROOT / "tests/in/fxcomposer_post.fx"), "/T", "fx_2_0", "/Fo", str(out), "--report"]) == 0
    assert (out / "Main" / "Blur.vert").exists() and (out / "Main" / "Composite.frag").exists()
    import json
    m = json.loads((out / "manifest.json").read_text())
    assert [p["pass"] for p in m["passes"]] == ["Blur", "Composite"]


# ----------------------------------------------------------------------------- rendering

def test_render_fmod_and_int_mod(gl):
    out = render("""
    float A; float B; int IA; int IB;
    float4 PS(float2 UV : TEXCOORD0) : COLOR0 { return float4(fmod(A, B), A % B, (float)(IA % IB), (float)(IA / IB)); }
    """, uniforms={"A": np.float32(-5.5), "B": np.float32(2.0), "IA": np.int32(-7), "IB": np.int32(3)}, gl=gl)
    assert np.allclose(out[0, 0], [-1.5, -1.5, -1.0, -2.0], atol=1e-5)


def test_render_matrix_conventions(gl):
    M = np.arange(16, dtype=np.float64).reshape(4, 4) + np.diag([1, 5, 2, 7])
    v = np.array([1.0, -2.0, 0.5, 3.0])
    out = render("""
    float4x4 M; float4 V;
    float4 PS(float2 UV : TEXCOORD0) : COLOR0
    {
        if (UV.x < 0.25) return mul(V, M);
        if (UV.x < 0.5) return mul(M, V);
        if (UV.x < 0.75) return M[1];
        return float4(M._m12, M._m21, M._m30, M._m03);
    }
    """, uniforms={"M": M.astype("f4"), "V": v.astype("f4")}, gl=gl)
    assert np.allclose(out[1, 0], v @ M, atol=1e-5)
    assert np.allclose(out[1, 1], M @ v, atol=1e-5)
    assert np.allclose(out[1, 2], M[1], atol=1e-5)
    assert np.allclose(out[1, 3], [M[1, 2], M[2, 1], M[3, 0], M[0, 3]], atol=1e-5)


def test_render_matrix_constructor_and_mul_mm(gl):
    A = np.array([[1.0, 2.0], [3.0, 4.0]])
    B = np.array([[0.5, -1.0], [2.0, 3.0]])
    out = render("""
    float4 PS(float2 UV : TEXCOORD0) : COLOR0
    {
        float2x2 a = float2x2(1, 2, 3, 4);
        float2x2 b = float2x2(0.5, -1, 2, 3);
        float2x2 c = mul(a, b);
        if (UV.x < 0.5) return float4(a[0], a[1]);
        return float4(c[0], c[1]);
    }
    """, gl=gl)
    assert np.allclose(out[0, 0], A.reshape(4), atol=1e-5)
    assert np.allclose(out[0, 3], (A @ B).reshape(4), atol=1e-5)


def test_render_texture_orientation(gl):
    img = np.zeros((H, W, 4))
    for j in range(H):
        for i in range(W):
            img[j, i] = [i, j, 10 * j + i, 1]
    out = render("""
    texture Tex; sampler2D S = sampler_state { Texture = <Tex>; MinFilter = Point; MagFilter = Point; };
    float4 PS(float2 UV : TEXCOORD0) : SV_Target { return tex2D(S, UV); }
    """, sm=4, texture=img, gl=gl)
    assert np.allclose(out, img, atol=1e-5)  # first row uploaded first = D3D v=0 = readback row 0


def test_render_pixel_centres_and_derivatives(gl):
    jj, ii = np.mgrid[0:H, 0:W].astype(np.float64)
    out3 = render("""
    float4 PS(float2 UV : TEXCOORD0, float2 P : VPOS) : COLOR0 { return float4(P, UV); }
    """, gl=gl)
    assert np.allclose(out3[..., 0], ii, atol=1e-5) and np.allclose(out3[..., 1], jj, atol=1e-5)  # SM3: integer centres
    assert np.allclose(out3[..., 2], ii / W, atol=1e-5) and np.allclose(out3[..., 3], jj / H, atol=1e-5)  # D3D9 quad uv = i/W
    out4 = render("""
    float4 PS(float2 UV : TEXCOORD0, float4 P : SV_Position) : SV_Target { return float4(P.xy, UV); }
    """, sm=4, gl=gl)
    assert np.allclose(out4[..., 0], ii + 0.5, atol=1e-5) and np.allclose(out4[..., 1], jj + 0.5, atol=1e-5)
    assert np.allclose(out4[..., 2], (ii + 0.5) / W) and np.allclose(out4[..., 3], (jj + 0.5) / H, atol=1e-5)
    d = render("""
    float4 PS(float2 UV : TEXCOORD0) : SV_Target { return float4(ddx(UV.x), ddy(UV.y), ddx(UV.y), ddy(UV.x)); }
    """, sm=4, size=(4, 4), gl=gl)
    assert np.allclose(d[..., 0], 1 / 4, atol=1e-5) and np.allclose(d[..., 1], 1 / 4, atol=1e-5)  # y grows downwards, as D3D
    assert np.allclose(d[..., 2], 0, atol=1e-5) and np.allclose(d[..., 3], 0, atol=1e-5)


def test_render_vector_ternary_and_saturate(gl):
    out = render("""
    float4 PS(float2 UV : TEXCOORD0) : SV_Target
    {
        float4 v = float4(0.2, 0.7, 0.4, 0.9);
        float4 r = (v > 0.5) ? v : -v;
        return r + saturate(float4(-1, 2, 0.5, 0)) * 0.0;
    }
    """, sm=4, gl=gl)
    assert np.allclose(out[0, 0], [-0.2, 0.7, -0.4, 0.9], atol=1e-5)


# ----------------------------------------------------------------------------- reflection
REFL = """
struct L { float3 dir; float4 colour; };
float4x4 WVP; float Gain[3]; L Light; float2 Offset;
texture TA; texture TB;
sampler2D SB = sampler_state { Texture = <TB>; }; sampler2D SA = sampler_state { Texture = <TA>; };
struct VO { float4 Pos : POSITION; float2 UV : TEXCOORD0; };
VO VS(float4 p : POSITION, float2 uv : TEXCOORD0) { VO o; o.Pos = mul(p, WVP); o.UV = uv + Offset; return o; }
float4 PS(float2 uv : TEXCOORD0) : COLOR0
{ return tex2D(SA, uv) * Gain[2] + tex2D(SB, uv) * float4(Light.dir, 1) + Light.colour + Offset.x; }
technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }
"""


def test_reflection_locations_450(gl):
    r = run_frontend(text=REFL)
    pp = compile_pass(r.effect, "T", "P", "glsl450", r.diagnostics)
    assert pp.ok, r.diagnostics.render()
    locs = {u["name"]: u["location"] for u in pp.reflection["uniforms"]}
    # by GLSL name: Gain (3 locations), Light (2 members), Offset, WVP, then _fxc_half_pixel
    assert locs == {"Gain": 0, "Light": 3, "Offset": 5, "WVP": 6}
    assert pp.reflection["half_pixel"]["location"] == 7
    assert [(s["glsl_name"], s["unit"], s["binding"]) for s in pp.reflection["samplers"]] == [("SA", 0, 0), ("SB", 1, 1)]
    assert "layout(location = 5) uniform vec2 Offset;" in pp.vertex and "layout(location = 5) uniform vec2 Offset;" in pp.fragment
    assert "layout(binding = 1) uniform sampler2D SB;" in pp.fragment
    prog = gl.program(vertex_shader=pp.vertex, fragment_shader=pp.fragment)
    try:  # the driver agrees with the reflection
        for u in pp.reflection["uniforms"]:
            if u["name"] != "Light":
                assert prog[u["glsl_name"]].location == u["location"], u
    finally:
        prog.release()


def test_reflection_locations_330_are_null():
    r = run_frontend(text=REFL)
    pp = compile_pass(r.effect, "T", "P", "glsl330", r.diagnostics)
    assert all(u["location"] is None for u in pp.reflection["uniforms"])
    assert all(s["binding"] is None for s in pp.reflection["samplers"])
    assert pp.reflection["half_pixel"]["location"] is None
    assert "layout(location" not in pp.fragment.replace("layout(location = 0) out", "")
