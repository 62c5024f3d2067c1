"""The effect model: parameters, textures/targets, samplers, techniques, entry points,
compile-argument binding, states, Scripts and STANDARDSGLOBAL."""
from __future__ import annotations

from conftest import ROOT
from fxc.effect.load import load_effect, run_frontend

POST = str(ROOT / "tests" / "in" / "fxcomposer_post.fx")


def model(src: str):
    r = run_frontend("m.fx", text=src)
    assert not r.diagnostics.has_errors, r.diagnostics.render()
    return r.effect


def test_fxcomposer_post_model():
    eff = load_effect(POST)
    sg = eff.standards_global
    assert (sg.script_class, sg.script_order, sg.script_output) == ("scene", "postprocess", "color")
    assert [(c.name, c.value) for c in sg.script] == [("Technique", "Technique?Main:Main10")]
    main = eff.technique("Main")
    cmds = [(c.name, c.index, c.value) for c in main.script]
    assert ("ScriptExternal", None, "color") in cmds and ("Clear", None, "Color") in cmds
    assert [c.value for c in main.script if c.name == "Pass"] == [p.name for p in main.passes]
    last = main.passes[-1]
    assert [(c.name, c.index, c.value) for c in last.script][0] == ("RenderColorTarget", 0, "")
    rts = {t.name: t for t in eff.render_targets}
    assert any(t.render_target == "depth" for t in rts.values())
    assert any(t.viewport_ratio == [0.5, 0.5] for t in rts.values())
    assert eff.technique("Main10") is None  # behind #if DIRECT3D_VERSION >= 0xa00


def test_fxcomposer_post_d3d10_technique_with_define():
    eff = load_effect(POST, defines={"DIRECT3D_VERSION": "0xa00"})
    t = eff.technique("Main10")
    assert t is not None and t.keyword == "technique10"
    assert all(p.vertex is not None and p.pixel is not None for p in t.passes)
    assert t.passes[0].vertex.profile.startswith("vs_4")


def test_uniform_compile_arguments_are_bound():
    eff = model("""
    texture tex; sampler2D samp = sampler_state { Texture = <tex>; MinFilter = Point; AddressU = Clamp; };
    static const float W[3] = {0.25, 0.5, 0.25};
    float4 Blur(float2 uv : TEXCOORD0, uniform sampler2D s, uniform float2 dir, uniform float w[3],
                uniform int taps = 3) : COLOR0
    { return tex2D(s, uv + dir) * w[0] * taps; }
    technique T { pass P { PixelShader = compile ps_2_0 Blur(samp, float2(1, 0), W); } }""")
    ep = eff.technique("T").passes[0].pixel
    assert ep.function == "Blur" and ep.profile == "ps_2_0" and ep.stage == "pixel"
    vals = {b.param: b.value for b in ep.bound_args}
    assert vals == {"s": {"sampler": "samp"}, "dir": [1.0, 0.0], "w": [0.25, 0.5, 0.25], "taps": 3}
    s = eff.samplers[0]
    assert s.texture == "tex" and {v.name: v.value for v in s.states}["MinFilter"] == "point"
    assert eff.parameter("tex").used_by == ["T/P"] and eff.parameter("samp").used_by == ["T/P"]


def test_shader_variables_and_null():
    eff = model("""
    float4 VS(float4 p : POSITION) : POSITION { return p; }
    float4 PS() : COLOR { return 1; }
    vertexshader vsv = compile vs_3_0 VS();
    technique T { pass P { VertexShader = (vsv); PixelShader = compile ps_3_0 PS(); }
                  pass Q { VertexShader = vsv; PixelShader = NULL; } }""")
    p, q = eff.technique("T").passes
    assert p.vertex.function == "VS" and p.vertex.profile == "vs_3_0"
    assert q.vertex.function == "VS" and q.pixel is None


def test_render_states_and_values():
    eff = model("""
    bool useZ = true; float4 PS() : COLOR { return 1; }
    technique T { pass P { ZEnable = useZ; CullMode = CW; SrcBlend = SrcAlpha; AlphaRef = 0x80;
        ColorWriteEnable = RED|GREEN; AddressU[0] = Clamp; PixelShader = compile ps_2_0 PS(); } }""")
    st = {(v.name, v.index): v.value for v in eff.technique("T").passes[0].states}
    assert st[("ZEnable", None)] == {"param": "useZ"} and st[("CullMode", None)] == "cw"
    assert st[("SrcBlend", None)] == "srcalpha" and st[("AlphaRef", None)] == 128
    assert st[("ColorWriteEnable", None)] == "red|green" and st[("AddressU", 0)] == "clamp"
    assert eff.parameter("useZ").used_by == ["T/P"]


def test_d3d10_state_calls():
    eff = model("""
    BlendState NoBlend { BlendEnable[0] = FALSE; SrcBlend = SRC_ALPHA; };
    float4 VS(float4 p : POSITION) : SV_Position { return p; }
    float4 PS() : SV_Target { return 1; }
    technique10 T { pass P { SetVertexShader(CompileShader(vs_4_0, VS())); SetGeometryShader(NULL);
        SetPixelShader(CompileShader(ps_4_0, PS())); SetBlendState(NoBlend, float4(0, 0, 0, 0), 0xFFFFFFFF); } }""")
    p = eff.technique("T").passes[0]
    assert p.vertex.profile == "vs_4_0" and p.pixel.function == "PS" and "geometry" not in p.shaders
    bs = [v for v in p.states if v.name == "BlendState"][0]
    assert bs.value[0] == {"state_object": "NoBlend"} and bs.value[2] == 0xFFFFFFFF
    assert eff.state_objects["NoBlend"][0].name == "BlendEnable"


def test_parameters_defaults_annotations_semantics():
    eff = model("""
    float4x4 wvp : WorldViewProjection;
    float3 col < string UIName = "Colour"; string UIWidget = "Color"; float UIMin = -1; > = {1, 0.5, 0};
    texture img < string ResourceName = "brick.png"; string ResourceType = "2D"; >;
    float4 PS() : COLOR { return float4(col, 1); }
    technique T { pass P { PixelShader = compile ps_2_0 PS(); } }""")
    col = eff.parameter("col")
    assert col.default == [1.0, 0.5, 0.0] and col.annotation("uiname") == "Colour"
    assert col.annotations["UIMin"].value == -1.0 and col.annotations["UIMin"].type == "float"
    assert eff.by_semantic("worldviewprojection")[0].name == "wvp"
    tex = eff.textures[0]
    assert (tex.resource_name, tex.resource_type, tex.render_target) == ("brick.png", "2D", None)
    assert col.used_by == ["T/P"] and eff.parameter("wvp").used_by == []


def test_technique_validation_errors():
    r = run_frontend("v.fx", text="""
    float4 VS(float4 p) : POSITION { return p; }
    float4 PS(uniform float k) : COLOR { return k; }
    float4 NoPos(float4 p : POSITION) : TEXCOORD0 { return p; }
    technique T {
      pass A { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); }
      pass B { VertexShader = compile vs_2_0 NoPos(); PixelShader = compile vs_2_0 PS(1); }
      pass C { PixelShader = compile ps_2_0 PS("x"); VertexShader = compile vs_2_0 Missing(); }
    }""")
    got = [d.code for d in r.diagnostics.sorted()]
    # A: VS input without semantic (X3502), PS missing its uniform argument (FX1003)
    # B: VS outputs no POSITION (FX1002), ps profile in a pixel slot given a vs profile (FX1001)
    # C: string to float (FX1003), unknown entry point (X3501)
    assert got.count("X3502") == 1 and got.count("FX1003") == 2 and "FX1002" in got
    assert "FX1001" in got and "X3501" in got


def test_script_reference_errors():
    r = run_frontend("s.fx", text="""
    texture plain; texture rt : RENDERCOLORTARGET;
    float4 PS() : COLOR { return 1; }
    technique T < string Script = "RenderColorTarget0=plain; Pass=p; Pass=zz; LoopByCount=nope; LoopEnd=;"; >
    { pass p < string Script = "Draw=Buffer; Frobnicate=1;"; > { PixelShader = compile ps_2_0 PS(); } }""")
    # warnings, not errors: fxc.exe compiles the file (it never reads Scripts)
    assert not r.diagnostics.errors, r.diagnostics.render()
    got = sorted(d.code for d in r.diagnostics.warnings)
    assert got == ["FX2001", "FX2003", "FX2003", "FX2003"], r.diagnostics.render()
    # each warning points into the Script string, at the command
    for d in r.diagnostics.warnings:
        assert d.loc is not None and d.loc.line_col[0] in (4, 5)
