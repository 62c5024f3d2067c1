// Quad.fxh -- helpers for full-screen post-processing passes (test corpus header).
// Provides: QUAD_REAL* type macros, the QuadVertexOutput struct, the ScreenQuadVS2 vertex
// shader (the D3D9 half-texel offset comes in as a uniform argument), a pass-through
// TexQuadPS, and the DECLARE_QUAD_TEX / DECLARE_SIZED_QUAD_TEX / DECLARE_QUAD_DEPTH_BUFFER
// macros that declare render targets sized relative to the viewport, with their samplers.

#ifndef _QUAD_FXH_
#define _QUAD_FXH_

#define QUAD_REAL   half
#define QUAD_REAL2  half2
#define QUAD_REAL3  half3
#define QUAD_REAL4  half4
#define QUAD_FLOAT  float
#define QUAD_FLOAT2 float2
#define QUAD_FLOAT4 float4

// D3D9 pixel centres sit half a texel away from texel centres
#ifndef QUAD_TEXEL_OFFSET
#define QUAD_TEXEL_OFFSET 0.5
#endif

struct QuadVertexOutput
{
    QUAD_FLOAT4 Position : POSITION;
    QUAD_FLOAT2 UV       : TEXCOORD0;
};

// a colour target the size of the viewport times Multiple, and a clamped bilinear sampler
#define DECLARE_SIZED_QUAD_TEX(TexName, SampName, PixFmt, Multiple) \
    texture TexName : RENDERCOLORTARGET < \
        float2 ViewPortRatio = { Multiple, Multiple }; \
        int MipLevels = 1; \
        string Format = #PixFmt ; \
        string UIWidget = "None"; \
    >; \
    sampler2D SampName = sampler_state { \
        texture = <TexName>; \
        AddressU = Clamp; \
        AddressV = Clamp; \
        MagFilter = Linear; \
        MinFilter = Linear; \
        MipFilter = Point; \
    };

#define DECLARE_QUAD_TEX(TexName, SampName, PixFmt) \
    DECLARE_SIZED_QUAD_TEX(TexName, SampName, PixFmt, 1.0)

#define DECLARE_QUAD_DEPTH_BUFFER(TexName, DepthFmt) \
    texture TexName : RENDERDEPTHSTENCILTARGET < \
        float2 ViewPortRatio = { 1.0, 1.0 }; \
        string Format = #DepthFmt ; \
        string UIWidget = "None"; \
    >;

// Position arrives in clip space already (x, y in -1..1); TexelOffsets is the half-texel
// shift for the target being drawn, e.g. QUAD_TEXEL_OFFSET / ViewportPixelSize.
QuadVertexOutput ScreenQuadVS2(float4 Position : POSITION,
                               float2 UV : TEXCOORD0,
                               uniform float2 TexelOffsets)
{
    QuadVertexOutput OUT;
    OUT.Position = Position;
    OUT.UV = UV + TexelOffsets;
    return OUT;
}

QUAD_REAL4 TexQuadPS(float2 UV : TEXCOORD0, uniform sampler2D InputSampler) : COLOR0
{
    return (QUAD_REAL4)tex2D(InputSampler, UV);
}

#endif /* _QUAD_FXH_ */
