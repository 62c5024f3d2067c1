// glslangValidator -D -V -S frag -e LinearPS texture/LinearPS.hlsl
// The pixel shader LinearPS() of effects/texture.fx (ps_2_0; Linear/p0) as plain HLSL,
// written by tools/make_bench_hlsl.py.

sampler2D tex1LinearSampler;

struct vertex2fragment
{
    float4 hposition : POSITION;
    float2 UV : TEXCOORD0;
};

float4 LinearPS(vertex2fragment IN) : COLOR0
{
    return tex2D(tex1LinearSampler, IN.UV);
}
