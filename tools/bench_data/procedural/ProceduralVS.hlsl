// glslangValidator -D -V -S vert -e ProceduralVS procedural/ProceduralVS.hlsl
// The vertex shader ProceduralVS() of effects/procedural.fx (vs_2_0; SquareWave/p0, SquareWaveFiltered/p0) as plain HLSL,
// written by tools/make_bench_hlsl.py.

float4x4 matWVP;

struct a2v
{
    float4 position : POSITION;
    float2 UV : TEXCOORD0;
};

struct vertexOutput
{
    float4 hposition : POSITION;
    float2 UV : TEXCOORD0;
};

vertexOutput ProceduralVS(a2v IN)
{
    vertexOutput OUT;
    OUT.hposition = mul(IN.position, matWVP);
    OUT.UV = IN.UV;
    return OUT;
}
