// glslangValidator -D -V -S frag -e Blur5PS bloom/Blur5PS_1.hlsl
// The pixel shader Blur5PS(Src = BlurSamplerPoint, Dir = float2(1.0, 0.0)) of effects/bloom.fx (ps_3_0; Bloom/BlurH) as plain HLSL,
// written by tools/make_bench_hlsl.py.

float2 ViewportPixelSize;
sampler2D BlurSamplerPoint;
static float2 QuarterTexel = 1.0 / max(floor(ViewportPixelSize * 0.25), 1.0);
static const float Binomial5[5] = {1.0, 4.0, 6.0, 4.0, 1.0};

#define Src BlurSamplerPoint
#define Dir float2(1.0, 0.0)
float4 Blur5PS(float2 UV : TEXCOORD0) : COLOR0
{
    float2 d = Dir * QuarterTexel;
    float4 sum = 0;
    for (int i = -2; i <= 2; i++)
        sum += Binomial5[i + 2] * tex2D(Src, UV + d * i);
    return sum / 16.0;
}
#undef Src
#undef Dir
