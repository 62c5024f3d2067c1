// glslangValidator -D -V -S vert -e ScreenQuadVS2 toon/ScreenQuadVS2.hlsl
// The vertex shader ScreenQuadVS2(TexelOffsets = (0.5 * TexelSize)) of effects/toon.fx (vs_3_0; ToonEdges/Edges, ToonEdges/Composite) as plain HLSL,
// written by tools/make_bench_hlsl.py.

struct QuadVertexOutput
{
    float4 Position : POSITION;
    float2 UV : TEXCOORD0;
};

float2 ViewportPixelSize;
static float2 TexelSize = 1.0 / ViewportPixelSize;

#define TexelOffsets (0.5 * TexelSize)
QuadVertexOutput ScreenQuadVS2(float4 Position : POSITION, float2 UV : TEXCOORD0)
{
    QuadVertexOutput OUT;
    OUT.Position = Position;
    OUT.UV = UV + TexelOffsets;
    return OUT;
}
#undef TexelOffsets
