// glslangValidator -D -V -S vert -e ScreenQuadVS2 color/ScreenQuadVS2.hlsl
// The vertex shader ScreenQuadVS2(TexelOffsets = TexelOffsets) of effects/color.fx (vs_3_0; BrightnessContrast/Post, GreyAverage/Post, GreyHSV/Post, GreyYIQ/Post, TintYIQ/Post) as plain HLSL,
// written by tools/make_bench_hlsl.py.

struct QuadVertexOutput
{
    float4 Position : POSITION;
    float2 UV : TEXCOORD0;
};

float2 ViewportPixelSize;
static float2 TexelOffsets = 0.5 / ViewportPixelSize;

#define TexelOffsets TexelOffsets
QuadVertexOutput ScreenQuadVS2(float4 Position : POSITION, float2 UV : TEXCOORD0)
{
    QuadVertexOutput OUT;
    OUT.Position = Position;
    OUT.UV = UV + TexelOffsets;
    return OUT;
}
#undef TexelOffsets
