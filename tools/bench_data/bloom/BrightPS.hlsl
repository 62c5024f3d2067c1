// glslangValidator -D -V -S frag -e BrightPS bloom/BrightPS.hlsl
// The pixel shader BrightPS() of effects/bloom.fx (ps_3_0; Bloom/Bright) as plain HLSL,
// written by tools/make_bench_hlsl.py.

float2 ViewportPixelSize;
float BloomThreshold = 0.5;
sampler2D SceneSampler;
static float2 FullTexel = 1.0 / ViewportPixelSize;

float4 BrightPS(float2 UV : TEXCOORD0) : COLOR0
{
    float4 c = tex2D(SceneSampler, UV + FullTexel * float2(-1, -1));
    c += tex2D(SceneSampler, UV + FullTexel * float2(1, -1));
    c += tex2D(SceneSampler, UV + FullTexel * float2(-1, 1));
    c += tex2D(SceneSampler, UV + FullTexel * float2(1, 1));
    return float4(max(c.rgb * 0.25 - BloomThreshold, 0.0), 1.0);
}
