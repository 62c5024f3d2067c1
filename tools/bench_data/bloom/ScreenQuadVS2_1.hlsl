// glslangValidator -D -V -S vert -e ScreenQuadVS2 bloom/ScreenQuadVS2_1.hlsl
// The vertex shader ScreenQuadVS2(TexelOffsets = QuarterOffsets) of effects/bloom.fx (vs_3_0; Bloom/Bright, Bloom/Copy, Bloom/BlurH, Bloom/BlurV) as plain HLSL,
// written by tools/make_bench_hlsl.py.

struct QuadVertexOutput
{
    float4 Position : POSITION;
    float2 UV : TEXCOORD0;
};

float2 ViewportPixelSize;
static float2 QuarterTexel = 1.0 / max(floor(ViewportPixelSize * 0.25), 1.0);
static float2 QuarterOffsets = 0.5 * QuarterTexel;

#define TexelOffsets QuarterOffsets
QuadVertexOutput ScreenQuadVS2(float4 Position : POSITION, float2 UV : TEXCOORD0)
{
    QuadVertexOutput OUT;
    OUT.Position = Position;
    OUT.UV = UV + TexelOffsets;
    return OUT;
}
#undef TexelOffsets
