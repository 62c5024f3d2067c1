// glslangValidator -D -V -S frag -e Blur5PS blur/Blur5PS_2.hlsl
// The pixel shader Blur5PS(Src = BlurTempSamplerPoint, Dir = float2(0.0, 1.0)) of effects/blur.fx (ps_3_0; Separable/BlurV) as plain HLSL,
// written by tools/make_bench_hlsl.py.

float2 ViewportPixelSize;
sampler2D BlurTempSamplerPoint;
static float2 Texel = 1.0 / ViewportPixelSize;
static const float Binomial5[5] = {1.0, 4.0, 6.0, 4.0, 1.0};

#define Src BlurTempSamplerPoint
#define Dir float2(0.0, 1.0)
float4 Blur5PS(float2 UV : TEXCOORD0) : COLOR0
{
    float2 d = Dir * Texel;
    float4 sum = 0;
    for (int i = -2; i <= 2; i++)
        sum += Binomial5[i + 2] * tex2D(Src, UV + d * i);
    return sum / 16.0;
}
#undef Src
#undef Dir
