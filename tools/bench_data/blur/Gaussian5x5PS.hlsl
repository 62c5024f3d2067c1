// glslangValidator -D -V -S frag -e Gaussian5x5PS blur/Gaussian5x5PS.hlsl
// The pixel shader Gaussian5x5PS() of effects/blur.fx (ps_3_0; Gaussian5x5/Blur) as plain HLSL,
// written by tools/make_bench_hlsl.py.

float2 ViewportPixelSize;
sampler2D SceneSamplerPoint;
static float2 Texel = 1.0 / ViewportPixelSize;
static const float Binomial5[5] = {1.0, 4.0, 6.0, 4.0, 1.0};

float4 Gaussian5x5PS(float2 UV : TEXCOORD0) : COLOR0
{
    float4 sum = 0;
    for (int j = -2; j <= 2; j++)
        for (int i = -2; i <= 2; i++)
            sum += Binomial5[j + 2] * Binomial5[i + 2] * tex2D(SceneSamplerPoint, UV + Texel * float2(i, j));
    return sum / 256.0;
}
