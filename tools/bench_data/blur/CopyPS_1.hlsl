// glslangValidator -D -V -S frag -e CopyPS blur/CopyPS_1.hlsl
// The pixel shader CopyPS(Src = SceneSamplerPoint) of effects/blur.fx (ps_3_0; Repeated/Copy) as plain HLSL,
// written by tools/make_bench_hlsl.py.

sampler2D SceneSamplerPoint;

#define Src SceneSamplerPoint
float4 CopyPS(float2 UV : TEXCOORD0) : COLOR0
{
    return tex2D(Src, UV);
}
#undef Src
