// glslangValidator -D -V -S vert -e ScreenQuadVS2 blur/ScreenQuadVS2.hlsl
// The vertex shader ScreenQuadVS2(TexelOffsets = TexelOffsets) of effects/blur.fx (vs_3_0; Box3x3/Blur, Gaussian3x3/Blur, Gaussian5x5/Blur, Separable/BlurH, Separable/BlurV, Repeated/Copy, Repeated/BlurH, Repeated/BlurV, Repeated/Show) as plain HLSL,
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
