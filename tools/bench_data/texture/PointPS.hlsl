// glslangValidator -D -V -S frag -e PointPS texture/PointPS.hlsl
// The pixel shader PointPS() of effects/texture.fx (ps_2_0; Point/p0) as plain HLSL,
// written by tools/make_bench_hlsl.py.

sampler2D tex1PointSampler;

struct vertex2fragment
{
    float4 hposition : POSITION;
    float2 UV : TEXCOORD0;
};

float4 PointPS(vertex2fragment IN) : COLOR0
{
    return tex2D(tex1PointSampler, IN.UV);
}
