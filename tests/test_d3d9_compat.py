"""D3D9 compatibility rules (issue 14, item 5).

* An effect parameter (a non-static global) assigned inside a function compiles for SM1-3
  profiles -- each invocation works on its own copy, initialised from the parameter's value --
  with warning FX1007 at the assignment; X3025 stays an error for each SM4+ pass that reaches
  it (named in the message), also when the same function serves an SM3 pass elsewhere.
* A pixel-shader input the pass's vertex shader does not write reads 0 for SM1-3 (warning
  FX3009); FX3002 stays an error for SM4+.

Renders: one module-scoped 8x6 RGBA32F Runtime, against numpy float64 (1e-6: float32 values of
exact binary fractions) and against the float64 reference backend.
"""
from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

import fxc
from conftest import ROOT, gl_runtime
from fxc.back.glsl import compile_pass
from fxc.diagnostics import Diagnostics, FxError
from fxc.effect.load import run_frontend

W, H = 8, 6
TOL = 1e-6


@pytest.fixture(scope="module")
def rt():
    r = gl_runtime(size=(W, H), format="rgba32f")
    yield r
    r.release()


def close(a, v, tol=TOL):
    a = np.asarray(a, np.float64)
    assert np.isfinite(a).all()
    np.testing.assert_allclose(a, np.broadcast_to(v, a.shape), rtol=0, atol=tol)


def diag_codes(r):
    return [(d.severity, d.code) for d in r.diagnostics.sorted()]


HEAD = """
float Script : STANDARDSGLOBAL < string ScriptClass = "scene"; string ScriptOrder = "postprocess";
    string ScriptOutput = "color"; string Script = "Technique=Main;"; > = 0.8;
float2 VP : VIEWPORTPIXELSIZE;
struct VO { float4 Pos : POSITION; float2 UV : TEXCOORD0; };
VO QuadVS(float3 p : POSITION, float2 uv : TEXCOORD0) { VO o; o.Pos = float4(p, 1); o.UV = uv + 0.5 / VP; return o; }
texture T1 : RENDERCOLORTARGET < float2 ViewPortRatio = {1.0, 1.0}; string Format = "A32B32G32R32F"; >;
sampler2D S1 = sampler_state { Texture = <T1>; MinFilter = Point; MagFilter = Point; MipFilter = None; };
float4 Color = {0.125, 0.25, 0.0625, 0.5};
float Gain = 2.0;
"""


# ----------------------------------------------------------------------------- global writes: check
WRITE_FN = HEAD + """
float4 Doubled() : COLOR0 { Color *= Gain; return Color; }
"""


def test_global_write_in_sm3_is_a_warning_at_the_assignment():
    src = WRITE_FN + "technique Main { pass P { VertexShader = compile vs_3_0 QuadVS(); " \
                     "PixelShader = compile ps_3_0 Doubled(); } }"
    r = run_frontend("w.fx", text=src)
    assert diag_codes(r) == [("warning", "FX1007")], r.diagnostics.render()
    (d,) = r.diagnostics.items
    line = src.splitlines()[d.loc.line_col[0] - 1]
    assert line[d.loc.line_col[1] - 1:].startswith("Color *= Gain")
    assert "'Color'" in d.message and "'Doubled'" in d.message


@pytest.mark.parametrize("profile", ["ps_2_0", "ps_2_b", "ps_3_0"])
def test_every_d3d9_profile_allows_it(profile):
    src = WRITE_FN + f"technique Main {{ pass P {{ VertexShader = compile vs_2_0 QuadVS(); " \
                     f"PixelShader = compile {profile} Doubled(); }} }}"
    assert diag_codes(run_frontend("w.fx", text=src)) == [("warning", "FX1007")]


def test_global_write_in_sm4_stays_x3025_naming_the_pass():
    src = WRITE_FN.replace("COLOR0", "SV_Target") + \
        "technique10 Main { pass P { SetVertexShader(CompileShader(vs_4_0, QuadVS())); " \
        "SetPixelShader(CompileShader(ps_4_0, Doubled())); } }"
    r = run_frontend("w.fx", text=src)
    assert diag_codes(r) == [("error", "X3025")], r.diagnostics.render()
    d = r.diagnostics.items[0]
    assert "pass 'Main/P' (ps_4_0)" in d.message and "'Color'" in d.message
    assert src.splitlines()[d.loc.line_col[0] - 1][d.loc.line_col[1] - 1:].startswith("Color *= Gain")


def test_same_function_sm3_in_one_pass_sm4_in_another():
    # the error belongs to the pass whose profile rejects the write; the SM3 pass keeps its warning
    src = WRITE_FN + """
technique Main { pass P { VertexShader = compile vs_3_0 QuadVS(); PixelShader = compile ps_3_0 Doubled(); } }
technique10 Main10 { pass Q { SetVertexShader(CompileShader(vs_4_0, QuadVS()));
                              SetPixelShader(CompileShader(ps_4_0, Doubled())); } }
"""
    r = run_frontend("w.fx", text=src)
    assert sorted(diag_codes(r)) == [("error", "X3025"), ("warning", "FX1007")], r.diagnostics.render()
    err = r.diagnostics.errors[0]
    assert "pass 'Main10/Q' (ps_4_0)" in err.message and "Main/P" not in err.message
    assert err.loc.offset == r.diagnostics.warnings[0].loc.offset  # both at the assignment


def test_global_write_reaches_through_calls_and_out_arguments():
    src = HEAD + """
void Boost() { Color.rgb *= Gain; }
void Set(out float4 c) { c = 1; }
float4 PS() : COLOR0 { Boost(); Set(Color); return Color; }
technique10 Main { pass P { SetVertexShader(CompileShader(vs_4_0, QuadVS())); SetPixelShader(CompileShader(ps_4_0, PS())); } }
"""
    r = run_frontend("w.fx", text=src)
    assert diag_codes(r) == [("error", "X3025"), ("error", "X3025")], r.diagnostics.render()


def test_fxc_check_exit_0_for_d3d9_global_writes(tmp_path):
    p = tmp_path / "w.fx"
    p.write_text(WRITE_FN + "technique Main { pass P { VertexShader = compile vs_3_0 QuadVS(); "
                            "PixelShader = compile ps_3_0 Doubled(); } }")
    r = subprocess.run([sys.executable, "-m", "fxc", "check", str(p)], capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0 and "warning FX1007" in r.stderr, r.stderr


# ----------------------------------------------------------------------------- global writes: render
RENDER = HEAD + """
void Boost() { Color *= Gain; }
static float4 Half = Color * 0.5;            // a static initialised from the parameter: before any write
float4 Doubled() : COLOR0 { Boost(); return Color + 0 * Half; }
float4 Sum(float2 uv : TEXCOORD0) : COLOR0 { return tex2D(S1, uv) + Color + Half; }
struct VC { float4 Pos : POSITION; float2 UV : TEXCOORD0; float4 C : TEXCOORD1; };
VC ColorVS(float3 p : POSITION, float2 uv : TEXCOORD0) {   // the vertex stage writes its own copy
    VC o; Color = float4(1, 1, 1, 1); o.Pos = float4(p, 1); o.UV = uv + 0.5 / VP; o.C = Color; return o; }
float4 BothStages(float4 c : TEXCOORD1) : COLOR0 { Color *= Gain; return Color + c; }
technique Main < string Script = "RenderColorTarget0=T1; Pass=P0; RenderColorTarget0=; Pass=P1;"; > {
  pass P0 { VertexShader = compile vs_3_0 QuadVS(); PixelShader = compile ps_3_0 Doubled(); }
  pass P1 { VertexShader = compile vs_3_0 QuadVS(); PixelShader = compile ps_3_0 Sum(); }
}
technique Stages {
  pass P { VertexShader = compile vs_3_0 ColorVS(); PixelShader = compile ps_3_0 BothStages(); }
}
"""
COLOR = np.array([0.125, 0.25, 0.0625, 0.5])


def test_pixel_shader_doubles_its_copy_and_the_next_pass_sees_the_parameter(rt):
    eff = fxc.load(None, text=RENDER)
    f = rt.render(eff, "Main", keep_targets=True, frames=2)
    close(f.targets["T1"], 2 * COLOR)                 # Color *= Gain on every pixel
    close(f, 2 * COLOR + COLOR + 0.5 * COLOR)         # P1 reads the parameter's own value
    f2 = rt.render(eff, "Main", params={"Color": [0.25, 0.5, 0.125, 1.0]}, keep_targets=True)
    close(f2.targets["T1"], [0.5, 1.0, 0.25, 2.0])    # the next render: the new value, doubled once
    assert [d.code for d in f.diagnostics if d.severity == "warning"] == []


def test_vertex_and_pixel_stage_write_independent_copies(rt):
    f = rt.render(fxc.load(None, text=RENDER), "Stages")
    close(f, 2 * COLOR + 1.0)  # the pixel stage's copy starts at the parameter, not at the VS's 1


def test_reference_backend_follows_the_copy_rule(rt):
    f = rt.render(fxc.load(None, text=RENDER), "Main", reference=True)
    close(f.reference.image, 3.5 * COLOR)
    assert all(e.max_abs <= TOL for e in f.reference.errors), f.reference.table()


def test_glsl_keeps_the_uniform_and_works_on_a_copy():
    r = run_frontend(None, text=RENDER)
    pp = compile_pass(r.effect, "Stages", "P", "glsl330", Diagnostics(r.unit))
    assert pp is not None and pp.ok
    for src in (pp.vertex, pp.fragment):
        assert "uniform vec4 Color;" in src and "vec4 _fxc_w_Color;" in src
        main = src[src.index("void main()"):]
        assert main.index("_fxc_w_Color = Color;") < main.index("ColorVS(" if src is pp.vertex else "BothStages(")
    assert "Color" in {u["name"] for u in pp.reflection["uniforms"]}


# ----------------------------------------------------------------------------- missing PS inputs
MISSING_INPUT = HEAD + """
float4 ReadsT3(float2 uv : TEXCOORD0, float4 t3 : TEXCOORD3) : COLOR0 { return float4(uv, 0.25, 1) + 8 * t3; }
technique Main { pass P { VertexShader = compile vs_3_0 QuadVS(); PixelShader = compile ps_3_0 ReadsT3(); } }
"""


def test_missing_pixel_input_reads_zero_d3d9(rt):
    eff = fxc.load(None, text=MISSING_INPUT)
    f = rt.render(eff, reference=True)
    y, x = np.mgrid[0:H, 0:W].astype(np.float64)
    want = np.stack([(x + 0.5) / W, (y + 0.5) / H, np.full_like(x, 0.25), np.ones_like(x)], -1)  # t3 = 0
    close(f, want)
    close(f.reference.image, want)
    (w,) = [d for d in f.diagnostics if d.severity == "warning"]
    assert w.code == "FX3009" and "reads TEXCOORD3" in w.message and w.loc is not None


def test_missing_pixel_input_sm4_is_still_fx3002(rt):
    src = MISSING_INPUT.replace("COLOR0 {", "SV_Target {").replace(
        "technique Main { pass P { VertexShader = compile vs_3_0 QuadVS(); PixelShader = compile ps_3_0 ReadsT3(); } }",
        "technique10 Main { pass P { SetVertexShader(CompileShader(vs_4_0, QuadVS())); "
        "SetPixelShader(CompileShader(ps_4_0, ReadsT3())); } }")
    with pytest.raises(FxError) as exc:
        rt.render(fxc.load(None, text=src))
    assert [d.code for d in exc.value.diagnostics] == ["FX3002"]
