// glslangValidator -D -V -S frag -e TintYIQPS color/TintYIQPS.hlsl
// The pixel shader TintYIQPS() of effects/color.fx (ps_3_0; TintYIQ/Post) as plain HLSL,
// written by tools/make_bench_hlsl.py.

float3 TintColor = {1.0, 0.78, 0.52};
float TintAmount = 1.0;
sampler2D SceneSamplerPoint;
static const float3x3 RGBtoYIQ = {0.299, 0.587, 0.114, 0.595716, -0.274453, -0.321263, 0.211456, -0.522591, 0.311135};
static const float3x3 YIQtoRGB = {1.0, 0.9563, 0.6210, 1.0, -0.2721, -0.6474, 1.0, -1.1070, 1.7046};

float4 Scene(float2 UV)
{
    return tex2D(SceneSamplerPoint, UV);
}

float4 TintYIQPS(float2 UV : TEXCOORD0) : COLOR0
{
    float4 c = Scene(UV);
    float3 yiq = mul(RGBtoYIQ, c.rgb);
    float3 tint = mul(RGBtoYIQ, TintColor);
    yiq.yz = tint.yz * TintAmount;
    return float4(saturate(mul(YIQtoRGB, yiq)), c.a);
}
