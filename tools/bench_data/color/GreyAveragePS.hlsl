// glslangValidator -D -V -S frag -e GreyAveragePS color/GreyAveragePS.hlsl
// The pixel shader GreyAveragePS() of effects/color.fx (ps_3_0; GreyAverage/Post) as plain HLSL,
// written by tools/make_bench_hlsl.py.

sampler2D SceneSamplerPoint;

float4 Scene(float2 UV)
{
    return tex2D(SceneSamplerPoint, UV);
}

float4 GreyAveragePS(float2 UV : TEXCOORD0) : COLOR0
{
    float4 c = Scene(UV);
    float g = (c.r + c.g + c.b) / 3.0;
    return float4(saturate(g.xxx), c.a);
}
