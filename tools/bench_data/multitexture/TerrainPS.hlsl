// glslangValidator -D -V -S frag -e TerrainPS multitexture/TerrainPS.hlsl
// The pixel shader TerrainPS() of effects/multitexture.fx (ps_2_0; Terrain/p0) as plain HLSL,
// written by tools/make_bench_hlsl.py.

sampler2D tex1Sampler;
sampler2D tex2Sampler;
sampler2D tex3Sampler;

struct vertex2fragment
{
    float4 hposition : POSITION;
    float2 UV : TEXCOORD0;
};

float4 TerrainPS(vertex2fragment IN) : COLOR0
{
    float4 texel1 = tex2D(tex1Sampler, IN.UV);
    float4 texel2 = tex2D(tex2Sampler, IN.UV);
    float4 texel3 = tex2D(tex3Sampler, IN.UV);
    float4 result = lerp(texel1, texel2, texel2.a);
    result = lerp(result, texel3, texel3.a);
    return float4(result.rgb, texel1.a);
}
