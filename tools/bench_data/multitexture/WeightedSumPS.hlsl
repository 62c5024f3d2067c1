// glslangValidator -D -V -S frag -e WeightedSumPS multitexture/WeightedSumPS.hlsl
// The pixel shader WeightedSumPS() of effects/multitexture.fx (ps_2_0; WeightedSum/p0) as plain HLSL,
// written by tools/make_bench_hlsl.py.

float alpha1 = 0.6;
float alpha2 = 0.25;
float alpha3 = 0.15;
sampler2D tex1Sampler;
sampler2D tex2Sampler;
sampler2D tex3Sampler;

struct vertex2fragment
{
    float4 hposition : POSITION;
    float2 UV : TEXCOORD0;
};

float4 WeightedSumPS(vertex2fragment IN) : COLOR0
{
    float4 texel1 = tex2D(tex1Sampler, IN.UV);
    float4 texel2 = tex2D(tex2Sampler, IN.UV);
    float4 texel3 = tex2D(tex3Sampler, IN.UV);
    float3 result = texel1.rgb * alpha1 + texel2.rgb * alpha2 + texel3.rgb * alpha3;
    return float4(result, texel1.a);
}
