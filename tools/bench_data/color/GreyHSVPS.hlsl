// glslangValidator -D -V -S frag -e GreyHSVPS color/GreyHSVPS.hlsl
// The pixel shader GreyHSVPS() of effects/color.fx (ps_3_0; GreyHSV/Post) as plain HLSL,
// written by tools/make_bench_hlsl.py.

sampler2D SceneSamplerPoint;

float4 Scene(float2 UV)
{
    return tex2D(SceneSamplerPoint, UV);
}

float4 GreyHSVPS(float2 UV : TEXCOORD0) : COLOR0
{
    float4 c = Scene(UV);
    float g = max(c.r, max(c.g, c.b));
    return float4(saturate(g.xxx), c.a);
}
