// glslangValidator -D -V -S vert -e MultitextureVS multitexture/MultitextureVS.hlsl
// The vertex shader MultitextureVS() of effects/multitexture.fx (vs_2_0; Terrain/p0, WeightedSum/p0) as plain HLSL,
// written by tools/make_bench_hlsl.py.

float4x4 matWVP;

struct a2v
{
    float4 position : POSITION;
    float2 UV : TEXCOORD0;
};

struct vertex2fragment
{
    float4 hposition : POSITION;
    float2 UV : TEXCOORD0;
};

vertex2fragment MultitextureVS(a2v IN)
{
    vertex2fragment OUT;
    OUT.hposition = mul(IN.position, matWVP);
    OUT.UV = IN.UV;
    return OUT;
}
