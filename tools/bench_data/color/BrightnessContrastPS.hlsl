// glslangValidator -D -V -S frag -e BrightnessContrastPS color/BrightnessContrastPS.hlsl
// The pixel shader BrightnessContrastPS() of effects/color.fx (ps_3_0; BrightnessContrast/Post) as plain HLSL,
// written by tools/make_bench_hlsl.py.

float Brightness = 0.05;
float Contrast = 1.6;
sampler2D SceneSamplerPoint;

float4 Scene(float2 UV)
{
    return tex2D(SceneSamplerPoint, UV);
}

float4 BrightnessContrastPS(float2 UV : TEXCOORD0) : COLOR0
{
    float4 c = Scene(UV);
    float3 f = (c.rgb - 0.5) * Contrast + 0.5;
    f = f + Brightness;
    return float4(saturate(f), c.a);
}
