// glslangValidator -D -V -S frag -e CompositePS toon/CompositePS.hlsl
// The pixel shader CompositePS() of effects/toon.fx (ps_3_0; ToonEdges/Composite) as plain HLSL,
// written by tools/make_bench_hlsl.py.

sampler2D ToneSamplerPoint;
sampler2D EdgeSamplerPoint;

float4 CompositePS(float2 UV : TEXCOORD0) : COLOR0
{
    float3 tone = tex2D(ToneSamplerPoint, UV).rgb;
    float edge = tex2D(EdgeSamplerPoint, UV).r;
    return float4(tone * (1.0 - edge), 1.0);
}
