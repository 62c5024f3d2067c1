// glslangValidator -D -V -S frag -e CopyPS bloom/CopyPS.hlsl
// The pixel shader CopyPS(Src = BrightSamplerPoint) of effects/bloom.fx (ps_3_0; Bloom/Copy) as plain HLSL,
// written by tools/make_bench_hlsl.py.

sampler2D BrightSamplerPoint;

#define Src BrightSamplerPoint
float4 CopyPS(float2 UV : TEXCOORD0) : COLOR0
{
    return tex2D(Src, UV);
}
#undef Src
