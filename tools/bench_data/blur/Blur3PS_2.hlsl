// glslangValidator -D -V -S frag -e Blur3PS blur/Blur3PS_2.hlsl
// The pixel shader Blur3PS(Src = BlurTempSamplerPoint, Dir = float2(0.0, 1.0)) of effects/blur.fx (ps_3_0; Repeated/BlurV) as plain HLSL,
// written by tools/make_bench_hlsl.py.

float2 ViewportPixelSize;
sampler2D BlurTempSamplerPoint;
static float2 Texel = 1.0 / ViewportPixelSize;

#define Src BlurTempSamplerPoint
#define Dir float2(0.0, 1.0)
float4 Blur3PS(float2 UV : TEXCOORD0) : COLOR0
{
    float2 d = Dir * Texel;
    return (tex2D(Src, UV - d) + 2.0 * tex2D(Src, UV) + tex2D(Src, UV + d)) / 4.0;
}
#undef Src
#undef Dir
