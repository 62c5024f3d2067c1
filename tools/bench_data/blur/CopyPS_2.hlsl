// glslangValidator -D -V -S frag -e CopyPS blur/CopyPS_2.hlsl
// The pixel shader CopyPS(Src = BlurSamplerPoint) of effects/blur.fx (ps_3_0; Repeated/Show) as plain HLSL,
// written by tools/make_bench_hlsl.py.

sampler2D BlurSamplerPoint;

#define Src BlurSamplerPoint
float4 CopyPS(float2 UV : TEXCOORD0) : COLOR0
{
    return tex2D(Src, UV);
}
#undef Src
