// glslangValidator -D -V -S vert -e TextureVS texture/TextureVS.hlsl
// The vertex shader TextureVS() of effects/texture.fx (vs_2_0; Point/p0, Linear/p0) as plain HLSL,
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

vertex2fragment TextureVS(a2v IN)
{
    vertex2fragment OUT;
    OUT.hposition = mul(IN.position, matWVP);
    OUT.UV = IN.UV;
    return OUT;
}
