"""Reachability as a pass over the IR (fxc/ir/reach.py), the AST call graph it is lowered from
(fxc/sema/uses.py), and what PassGen now takes from the PassModule instead of the AST: the
structs a stage emits (`StageModule.structs`) and the dimension of untyped samplers
(`PassModule.sampler_dims`)."""
import subprocess
import sys

from fxc.back.glsl import compile_pass
from fxc.diagnostics import Diagnostics
from fxc.effect.load import load_effect
from fxc.ir import reach as ir_reach
from fxc.ir.lower import lower_pass, stage_of

DEAD = """
float4x4 WVP;
float Unused;
float3 Tint = {1, 1, 1};
static float DeadStatic = 2.0;
texture Tex;
sampler Used = sampler_state { Texture = <Tex>; };
sampler Dead = sampler_state { Texture = <Tex>; };
struct VSOut { float4 pos : POSITION; float2 uv : TEXCOORD0; float3 n : TEXCOORD1; float junk : TEXCOORD2; };
float dead_fn(float x) { return x * Unused; }
float3 tint(float3 c) { return c * Tint; }
VSOut VS(float4 p : POSITION, float2 uv : TEXCOORD0)
{
    VSOut o;
    o.pos = mul(p, WVP);
    o.uv = uv;
    o.n = p.xyz;
    return o;
}
float4 PS(float2 uv : TEXCOORD0) : COLOR { return float4(tint(tex2D(Used, uv).rgb), 1); }
technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }
"""


def _module(text: str, tech: str = "T", ps: str = "P"):
    eff = load_effect(text=text)
    d = Diagnostics(eff.unit)
    t, p = eff.find_pass(tech, ps, d)
    return eff, lower_pass(eff, t, p, d)


def test_left_out_is_computed_from_the_module():
    eff, mod = _module(DEAD)
    report = ir_reach.left_out(eff.program, mod)
    assert report == {"functions": ["float dead_fn(float)"], "uniforms": ["Unused"], "statics": ["DeadStatic"],
                      "samplers": ["Dead"], "struct_fields": ["VSOut.junk"], "varyings": ["TEXCOORD1"]}
    # the backend's report is that pass, over the module it printed
    assert compile_pass(eff, "T", "P").report == report
    assert ir_reach.emitted_functions(mod) == {f for f in eff.program.functions["tint"]} | \
        {eff.program.functions["VS"][0], eff.program.functions["PS"][0]}


def test_stage_structs_are_in_the_module_in_emission_order():
    text = """
struct Inner { float2 uv : TEXCOORD0; float unused : TEXCOORD3; };
struct Outer { float4 pos : POSITION; Inner i; };
float4x4 WVP;
Outer VS(float4 p : POSITION) { Outer o; o.pos = mul(p, WVP); o.i.uv = p.xy; o.i.unused = 0; return o; }
float4 PS(float2 uv : TEXCOORD0) : COLOR { return float4(uv, 0, 1); }
technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }
"""
    _, mod = _module(text)
    vs = stage_of(mod, "vertex")
    assert [s.type.sname for s in vs.structs] == ["Inner", "Outer"]  # a field's struct first
    assert [[f.name for f in s.fields] for s in vs.structs] == [["uv", "unused"], ["pos", "i"]]
    assert stage_of(mod, "pixel").structs == []


STATIC_STRUCT = """
float4x4 WVP;
textureCUBE EnvTex;
sampler EnvSampler = sampler_state { Texture = <EnvTex>; };
struct S { float a; float b; };
static float k = ((S)0.5).b;
float4 VS(float4 p : POSITION, float3 d : NORMAL, out float3 od : TEXCOORD0) : POSITION { od = d; return mul(p, WVP); }
float4 PS(uniform sampler env, float3 d : TEXCOORD0) : COLOR { return texCUBE(env, d) * k; }
technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(EnvSampler); } }
"""


def test_untyped_sampler_takes_the_dimension_of_the_call_through_a_bound_parameter():
    # `sampler EnvSampler` is sampled by texCUBE through the entry's `uniform sampler env`:
    # the AST scan looked only for calls naming the global and fell back to 2D
    eff, mod = _module(STATIC_STRUCT)
    assert mod.sampler_dims == {"EnvSampler": "CUBE"}
    pp = compile_pass(eff, "T", "P")
    assert "uniform samplerCube EnvSampler;" in pp.fragment
    assert [s["glsl_type"] for s in pp.reflection["samplers"]] == ["samplerCube"]


def test_struct_used_only_by_a_static_initializer_is_declared():
    # the struct S appears only in the initializer of a static global: GLSL needs it declared
    eff, mod = _module(STATIC_STRUCT)
    assert [s.type.sname for s in stage_of(mod, "pixel").structs] == ["S"]
    pp = compile_pass(eff, "T", "P")
    assert pp.fragment.index("struct S") < pp.fragment.index("k = S(0.5).b;")
    assert pp.report["struct_fields"] == ["S.a"]


def test_the_effect_model_does_not_import_the_ir():
    # front < sema < effect < ir: the effect model's reachability (Effect.pass_reaches, texture
    # shaders) is the AST call graph of fxc.sema.uses
    code = ("import sys; from fxc.effect.load import load_effect; load_effect('effects/phong.fx'); "
            "print(sorted(m for m in sys.modules if m.startswith(('fxc.ir', 'fxc.back'))))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"
