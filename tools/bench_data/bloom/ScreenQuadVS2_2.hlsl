// glslangValidator -D -V -S vert -e ScreenQuadVS2 bloom/ScreenQuadVS2_2.hlsl
// The vertex shader ScreenQuadVS2(TexelOffsets = FullOffsets) of effects/bloom.fx (vs_3_0; Bloom/Composite) as plain HLSL,
// written by tools/make_bench_hlsl.py.

struct QuadVertexOutput
{
    float4 Position : POSITION;
    float2 UV : TEXCOORD0;
};

float2 ViewportPixelSize;
static float2 FullTexel = 1.0 / ViewportPixelSize;
static float2 FullOffsets = 0.5 * FullTexel;

#define TexelOffsets FullOffsets
QuadVertexOutput ScreenQuadVS2(float4 Position : POSITION, float2 UV : TEXCOORD0)
{
    QuadVertexOutput OUT;
    OUT.Position = Position;
    OUT.UV = UV + TexelOffsets;
    return OUT;
}
#undef TexelOffsets
