"""SAS Scripts as FX Composer runs them (issue 14, item 4): `Clear=Color0..Color3` /
`Clear=Depth0`, `ScriptExternal=<any name>`, and Scripts that name what the effect lacks --
warnings at check time (fxc.exe never reads Scripts, so such files must check with exit 0), and
at run time the command that cannot execute is skipped with a located FX4008 warning, once per
render.

Renders use one module-scoped 8x6 RGBA32F Runtime; expected values are exact float32 constants
(1e-6: the readback of float32 values) or the input image itself.
"""
from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

import fxc
from conftest import ROOT, gl_runtime
from fxc.effect.load import run_frontend

W, H = 8, 6
TOL = 1e-6


@pytest.fixture(scope="module")
def rt():
    r = gl_runtime(size=(W, H), format="rgba32f")
    yield r
    r.release()


HEAD = """
float Script : STANDARDSGLOBAL < string ScriptClass = "scene"; string ScriptOrder = "postprocess";
    string ScriptOutput = "color"; string Script = "%s"; > = 0.8;
float2 VP : VIEWPORTPIXELSIZE;
struct VO { float4 Pos : POSITION; float2 UV : TEXCOORD0; };
VO QuadVS(float3 p : POSITION, float2 uv : TEXCOORD0) { VO o; o.Pos = float4(p, 1); o.UV = uv + 0.5 / VP; return o; }
VO ZVS(float3 p : POSITION, float2 uv : TEXCOORD0) { VO o; o.Pos = float4(p.xy, 0.5, 1); o.UV = uv + 0.5 / VP; return o; }
float4 Const(uniform float4 c) : COLOR0 { return c; }
"""


def head(global_script="Technique=Main;"):
    return HEAD % global_script


def rtarget(name):
    return f"""
texture {name} : RENDERCOLORTARGET < float2 ViewPortRatio = {{1.0, 1.0}}; string Format = "A32B32G32R32F"; >;
sampler2D S_{name} = sampler_state {{ Texture = <{name}>; MinFilter = Point; MagFilter = Point; MipFilter = None;
    AddressU = Clamp; AddressV = Clamp; }};
"""


def pas(name, ps, script="Draw=Buffer;", states="", vs="QuadVS()"):
    return f"""
  pass {name} < string Script = "{script}"; > {{ VertexShader = compile vs_3_0 {vs};
    PixelShader = compile ps_3_0 {ps}; ZEnable = false; CullMode = None; {states} }}"""


def tech(name, script, *passes):
    return f"technique {name} < string Script = \"{script}\"; > {{{''.join(passes)}\n}}\n"


def full(v):
    return np.broadcast_to(np.asarray(v, np.float64), (H, W, 4))


def close(a, v, tol=TOL):
    a = np.asarray(a, np.float64)
    assert np.isfinite(a).all()
    np.testing.assert_allclose(a, np.broadcast_to(v, a.shape), rtol=0, atol=tol)


def fx4008(frame):
    return [d for d in frame.diagnostics if d.code == "FX4008"]


COLORS = """
float4 Red = {0.25, 0, 0, 1};
float4 Green = {0, 0.5, 0, 1};
float4 Blue = {0, 0, 0.75, 1};
float4 Grey = {0.125, 0.125, 0.125, 0.5};
"""
MRT = head() + rtarget("T0") + rtarget("T1") + rtarget("T2") + COLORS


# ----------------------------------------------------------------------------- Clear=ColorN
def test_clear_color_slots_each_their_own_colour(rt):
    # three targets bound; each Clear=ColorN clears only its slot, with the colour set before it
    eff = fxc.load(None, text=MRT + tech(
        "Main", "RenderColorTarget0=T0; RenderColorTarget1=T1; RenderColorTarget2=T2; "
                "ClearSetColor=Red; Clear=Color0; ClearSetColor=Green; Clear=Color1; "
                "ClearSetColor=Blue; Clear=Color2;",
        pas("Unused", "Const(float4(1, 1, 1, 1))")))
    f = rt.render(eff, keep_targets=True)
    close(f.targets["T0"], [0.25, 0, 0, 1])
    close(f.targets["T1"], [0, 0.5, 0, 1])
    close(f.targets["T2"], [0, 0, 0.75, 1])
    close(f, [0, 0, 0, 1])  # the default target keeps the background
    assert not fx4008(f)


def test_clear_color_without_index_clears_every_bound_slot(rt):
    # D3D9's Clear(D3DCLEAR_TARGET) clears all render targets of an MRT set; so does Clear=Color
    eff = fxc.load(None, text=MRT + tech(
        "Main", "RenderColorTarget0=T0; RenderColorTarget1=T1; RenderColorTarget2=T2; "
                "ClearSetColor=Grey; Clear=Color; ClearSetColor=Red; Clear=Color0;",
        pas("Unused", "Const(float4(1, 1, 1, 1))")))
    f = rt.render(eff, keep_targets=True)
    close(f.targets["T0"], [0.25, 0, 0, 1])
    close(f.targets["T1"], [0.125, 0.125, 0.125, 0.5])
    close(f.targets["T2"], [0.125, 0.125, 0.125, 0.5])


def test_clear_color_slot_after_a_gap(rt):
    # slots 0 and 2 bound, 1 empty: Color2 must clear T2 (the second attachment), not slot 1
    eff = fxc.load(None, text=MRT + tech(
        "Main", "RenderColorTarget0=T0; RenderColorTarget2=T2; ClearSetColor=Red; Clear=Color0; "
                "ClearSetColor=Blue; Clear=Color2;",
        pas("Unused", "Const(float4(1, 1, 1, 1))")))
    f = rt.render(eff, keep_targets=True)
    close(f.targets["T0"], [0.25, 0, 0, 1])
    close(f.targets["T2"], [0, 0, 0.75, 1])


def test_draw_to_slots_with_a_gap_reaches_each_slot(rt):
    """Slots 0 and 2 bound, 1 empty: COLOR2 goes to T2 and COLOR1 is dropped (as D3D drops a
    write to an unbound slot), on GL and in the float64 reference run."""
    mrt_ps = """
float4 ThreePS(out float4 c1 : COLOR1, out float4 c2 : COLOR2) : COLOR0
{ c1 = float4(0, 1, 0, 1); c2 = float4(0, 0, 0.5, 1); return float4(0.25, 0, 0, 1); }
"""
    eff = fxc.load(None, text=MRT + mrt_ps + tech(
        "Main", "RenderColorTarget0=T0; RenderColorTarget2=T2; ClearSetColor=Grey; Clear=Color; Pass=P;",
        pas("P", "ThreePS()")))
    f = rt.render(eff, keep_targets=True, reference=True)
    close(f.targets["T0"], [0.25, 0, 0, 1])
    close(f.targets["T2"], [0, 0, 0.5, 1])
    assert "T1" not in f.targets or np.abs(np.asarray(f.targets["T1"])).max() == 0
    ref = f.reference.targets
    close(ref["T0"], [0.25, 0, 0, 1])  # the reference writes slot 2's output to slot 2 too
    close(ref["T2"], [0, 0, 0.5, 1])
    errs = {e.name: e for e in f.reference.errors}
    assert errs["T0"].source == errs["T2"].source == "reference"


def test_clear_unbound_slot_warns_once_per_render_at_the_command(rt):
    src = MRT + tech(
        "Main", "RenderColorTarget0=T0; ClearSetColor=Red; Clear=Color1|Color0; Pass=P;",
        pas("P", "Const(float4(0.5, 0.5, 0.5, 1))", script="LoopByCount=3; Draw=Buffer; LoopEnd=;"))
    eff = fxc.load(None, text=src)
    f = rt.render(eff, keep_targets=True, frames=3)
    close(f.targets["T0"], [0.5, 0.5, 0.5, 1])  # cleared, then drawn
    (w,) = fx4008(f)  # three frames, one warning
    assert w.severity == "warning"
    assert w.message == "Script command 'Clear=Color1|Color0' clears nothing there: no colour target is bound at slot 1"
    line = src.splitlines()[w.loc.line_col[0] - 1]
    assert line[w.loc.line_col[1] - 1:].startswith("Clear=Color1|Color0")
    # the next render reports it again (once per render, not once per effect)
    assert len(fx4008(rt.render(eff))) == 1


def test_clear_depth0_is_the_depth_target(rt):
    # a LessEqual draw at z = 0.5 passes after clearing depth to 1 and fails after 0.25
    src = head() + "float Far = 1.0; float Near = 0.25;\n" + tech(
        "Main", "ClearSetDepth=Far; Clear=Depth0; ClearSetDepth=Near; Clear=%s; Pass=Z;",
        pas("Z", "Const(float4(0, 1, 0, 1))", vs="ZVS()", states="ZEnable = true; ZFunc = LessEqual;"))
    close(rt.render(fxc.load(None, text=src % "Depth0")), [0, 0, 0, 1])   # depth 0.25: fails
    close(rt.render(fxc.load(None, text=src % "Stencil")), [0, 1, 0, 1])  # depth 1: passes


# ----------------------------------------------------------------------------- ScriptExternal
@pytest.mark.parametrize("value", ["color", "Scene", "", "Whatever"])
def test_script_external_any_name_draws_the_input(rt, value):
    src = head() + rtarget("SceneTex") + """
float4 Copy(float2 uv : TEXCOORD0) : COLOR0 { return tex2D(S_SceneTex, uv) * 0.5; }
""" + tech("Main", f"RenderColorTarget0=SceneTex; ScriptExternal={value}; RenderColorTarget0=; Pass=P;",
           pas("P", "Copy()"))
    r = run_frontend(None, text=src)
    assert not r.diagnostics.items, r.diagnostics.render()
    img = np.random.default_rng(3).random((H, W, 4)).astype(np.float32)
    f = rt.render(fxc.load(None, text=src), input=img, keep_targets=True)
    close(f.targets["SceneTex"], img)
    close(f, img * np.float32(0.5))


# ----------------------------------------------------------------------------- missing names
MISSING = head("Technique=Main;") + rtarget("T0") + COLORS + """
float4 Show(float2 uv : TEXCOORD0) : COLOR0 { return tex2D(S_T0, uv); }
""" + tech("Main", "RenderColorTarget0=T0; ClearSetColor=Green; ClearSetColor=NoColour; Clear=Color; "
                   "RenderColorTarget0=NoTarget; RenderColorTarget0=; Pass=NoPass; Frobnicate=1; "
                   "LoopByCount=NoCount; Pass=Show; LoopEnd=;",
           pas("Show", "Show()", script="Draw=Quad; Draw=Buffer;"))


def test_missing_names_check_clean_with_located_warnings():
    r = run_frontend("missing.fx", text=MISSING)
    assert not r.diagnostics.errors, r.diagnostics.render()
    got = sorted(d.code for d in r.diagnostics.warnings)
    assert got == ["FX2001", "FX2002", "FX2003", "FX2003", "FX2003", "FX2003"], r.diagnostics.render()
    for d in r.diagnostics.warnings:
        assert d.loc is not None and d.loc.path == "missing.fx"


def test_missing_names_exit_0_from_fxc_check(tmp_path):
    p = tmp_path / "missing.fx"
    p.write_text(MISSING)
    r = subprocess.run([sys.executable, "-m", "fxc", "check", str(p)], capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stderr
    assert "warning FX2003" in r.stderr and "error" not in r.stderr


def test_missing_names_are_skipped_at_run_time(rt):
    eff = fxc.load(None, text=MISSING)
    f = rt.render(eff, keep_targets=True, frames=2)
    # ClearSetColor=NoColour keeps Green; RenderColorTarget0=NoTarget keeps T0 bound until
    # `RenderColorTarget0=;`; Pass=NoPass and Frobnicate are skipped; the loop runs once
    close(f.targets["T0"], [0, 0.5, 0, 1])
    close(f, [0, 0.5, 0, 1])
    msgs = sorted(d.message for d in fx4008(f))
    assert msgs == sorted([
        "Script command 'ClearSetColor=NoColour' skipped: no numeric parameter 'NoColour'",
        "Script command 'RenderColorTarget0=NoTarget' skipped: no RENDERCOLORTARGET texture 'NoTarget'",
        "Script command 'Pass=NoPass' skipped: technique 'Main' has no pass 'NoPass'",
        "Script command 'Frobnicate=1' skipped: unknown SAS Script command 'Frobnicate'",
        "Script command 'LoopByCount=NoCount' skipped, its body runs once: no numeric parameter 'NoCount'",
        "Script command 'Draw=Quad' skipped: bad value 'Quad' for Script command 'Draw' "
        "(allowed: 'Buffer', 'Geometry', 'Scene')",
    ]), msgs
    assert all(d.severity == "warning" and d.loc is not None for d in fx4008(f))
    for d in fx4008(f):  # each points at its command in the Script string
        line = MISSING.splitlines()[d.loc.line_col[0] - 1]
        assert line[d.loc.line_col[1] - 1:].startswith(d.message.split("'")[1].split("=")[0])


def test_target_of_the_wrong_kind_is_skipped(rt):
    # a plain texture the first pass samples (allocated as a file texture by then) is no colour
    # target, and a colour target is no depth-stencil target: both commands are skipped
    src = head() + rtarget("T0") + COLORS + """
texture Plain < string ResourceName = "no_such_file.png"; >;
sampler2D SP = sampler_state { Texture = <Plain>; };
float4 Look(float2 uv : TEXCOORD0) : COLOR0 { return tex2D(SP, uv) * 0 + float4(0, 0.25, 0, 1); }
""" + tech("Main", "Pass=P; RenderColorTarget0=T0; Pass=P; RenderColorTarget0=Plain; RenderColorTarget0=; "
                   "RenderDepthStencilTarget=T0; Pass=P;",
           pas("P", "Look()", states="AlphaBlendEnable = true; SrcBlend = One; DestBlend = One;"))
    f = rt.render(fxc.load(None, text=src), keep_targets=True)
    close(f, [0, 0.5, 0, 3])  # two draws added over the opaque background of the default target
    close(f.targets["T0"], [0, 0.25, 0, 1])  # T0 (allocated as a colour target) drawn once
    assert sorted(d.message for d in fx4008(f)) == [
        "Script command 'RenderColorTarget0=Plain' skipped: no RENDERCOLORTARGET texture 'Plain'",
        "Script command 'RenderDepthStencilTarget=T0' skipped: no RENDERDEPTHSTENCILTARGET texture 'T0'"]


SELECT = head("%s") + """
technique A { pass P { VertexShader = compile vs_3_0 QuadVS(); PixelShader = compile ps_3_0 Const(float4(0.25, 0, 0, 1)); } }
technique B { pass P { VertexShader = compile vs_3_0 QuadVS(); PixelShader = compile ps_3_0 Const(float4(0, 0.5, 0, 1)); } }
"""


def test_technique_selector_missing_runs_the_first_choice(rt):
    src = SELECT % "Technique=Sel?B:A;"
    r = run_frontend(None, text=src)
    assert [d.code for d in r.diagnostics.items] == ["FX2003"]
    assert r.diagnostics.items[0].severity == "warning"
    f = rt.render(fxc.load(None, text=src))
    assert f.technique == "B"
    close(f, [0, 0.5, 0, 1])
    (w,) = fx4008(f)
    assert w.message == "Script command 'Technique=Sel?B:A' uses its first choice: no numeric parameter 'Sel' selects"


def test_technique_selector_parameter_still_selects(rt):
    src = SELECT % "Technique=Sel?B:A;" + "int Sel = 1;\n"
    f = rt.render(fxc.load(None, text=src))
    assert f.technique == "A" and not fx4008(f)


def test_missing_technique_falls_back_with_a_warning(rt):
    f = rt.render(fxc.load(None, text=SELECT % "Technique=Lighting;"))
    assert f.technique == "A"
    (w,) = fx4008(f)
    assert "the effect has no technique 'Lighting'" in w.message and w.loc is not None


# ----------------------------------------------------------------------------- reference run
def test_reference_run_follows_the_clear_slots(rt):
    # the float64 shadow run clears the same slots as GL (Clear=Color1 on an unbound slot too)
    src = MRT + """
float4 Sum(float2 uv : TEXCOORD0) : COLOR0 { return tex2D(S_T0, uv) + tex2D(S_T1, uv) + tex2D(S_T2, uv); }
""" + tech("Main", "RenderColorTarget0=T0; RenderColorTarget1=T1; RenderColorTarget2=T2; ClearSetColor=Grey; "
                   "Clear=Color; ClearSetColor=Red; Clear=Color0; ClearSetColor=Blue; Clear=Color2; "
                   "RenderColorTarget1=; RenderColorTarget2=; Clear=Color1; RenderColorTarget0=; Pass=P;",
           pas("P", "Sum()"))
    f = rt.render(fxc.load(None, text=src), reference=True, keep_targets=True)
    want = [0.375, 0.125, 0.875, 2.5]
    close(f, want)
    close(f.reference.image, want)
    close(f.reference.targets["T1"], [0.125, 0.125, 0.125, 0.5])
    assert all(e.max_abs <= TOL for e in f.reference.errors), f.reference.table()


# ----------------------------------------------------------------------------- the library's MRT effect
def q8(x):
    """What an A8R8G8B8 target holds (D3D UNORM rounding)."""
    return np.round(np.clip(x, 0, 1) * 255) / 255


def test_library_mrt_clear_composite_against_numpy(rt):
    # tests/in/library/mrt_clear_composite.fx on grey columns: the band |l - 0.5| < 0.06 keeps
    # each target's own clear colour; elsewhere bright / dark / edge parts, then the composite
    eff = fxc.load(str(ROOT / "tests" / "in" / "library" / "mrt_clear_composite.fx"))
    grey = np.array([25, 76, 128, 133, 178, 230, 122, 51]) / 255.0  # luminance = grey
    img = np.ones((H, W, 4))
    img[..., :3] = grey[None, :, None]
    f = rt.render(eff, input=img, keep_targets=True)
    assert not [d for d in f.diagnostics if d.severity == "warning"]
    band = np.abs(grey - 0.5) < 0.06
    bright = np.where(grey >= 0.5, grey, 0.0)
    dark = np.where(grey >= 0.5, 0.0, grey)
    dx = grey[np.minimum(np.arange(W) + 1, W - 1)] - grey[np.maximum(np.arange(W) - 1, 0)]  # clamped taps
    edge = np.clip(4 * np.abs(dx), 0, 1)
    clears = {"gBrightTexture": [0.9, 0.25, 0.1], "gDarkTexture": [0.1, 0.3, 0.8], "gEdgeTexture": [0.2, 0.75, 0.3]}
    parts = {}
    for name, v in (("gBrightTexture", bright), ("gDarkTexture", dark), ("gEdgeTexture", edge)):
        want = np.where(band[:, None], q8(np.asarray(clears[name])), q8(v)[:, None])  # (W, 3)
        parts[name] = want
        close(f.targets[name][..., :3], np.broadcast_to(want, (H, W, 3)), 1e-6)
    comp = 0.6 * parts["gBrightTexture"] + 0.45 * parts["gDarkTexture"] + 0.35 * parts["gEdgeTexture"]
    close(f[..., :3], np.broadcast_to(comp, (H, W, 3)), 1e-6)  # the float32 back buffer
    assert band.sum() == 3  # the check covers both the band and the parts
