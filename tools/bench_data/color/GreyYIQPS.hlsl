// glslangValidator -D -V -S frag -e GreyYIQPS color/GreyYIQPS.hlsl
// The pixel shader GreyYIQPS() of effects/color.fx (ps_3_0; GreyYIQ/Post) as plain HLSL,
// written by tools/make_bench_hlsl.py.

sampler2D SceneSamplerPoint;
static const float3x3 RGBtoYIQ = {0.299, 0.587, 0.114, 0.595716, -0.274453, -0.321263, 0.211456, -0.522591, 0.311135};

float4 Scene(float2 UV)
{
    return tex2D(SceneSamplerPoint, UV);
}

float4 GreyYIQPS(float2 UV : TEXCOORD0) : COLOR0
{
    float4 c = Scene(UV);
    float y = dot(RGBtoYIQ[0], c.rgb);
    return float4(saturate(y.xxx), c.a);
}
