// expect: FX1011
// seed 10, input 26326 (a mutation of tests/in/structs_typedefs.fx): a local struct holding
// 65536 lights, zero-initialised by a cast, printed 7 MB of GLSL constant in 2.2 s of CPU
struct Light { float3 Position; float3 Color; float Range; };
struct Surface { float4 Diffuse; Light Lights[65536]; };

float4 PS(float2 uv : TEXCOORD0) : COLOR
{
    Surface s = (Surface)0;
    return s.Diffuse + s.Lights[3].Range;
}

technique T { pass P { PixelShader = compile ps_3_0 PS(); } }
