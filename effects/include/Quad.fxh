// Quad.fxh -- shared helpers of the shipped post-process effects (in the style of the NVIDIA
// shader library's include of the same name).
//   DECLARE_QUAD_TEX(Tex, Samp, Format)            a full-size colour target + clamped sampler
//   DECLARE_SIZED_QUAD_TEX(Tex, Samp, Format, r)  the same at r times the viewport size
//   DECLARE_QUAD_DEPTH_BUFFER(Tex, Format)        a full-size depth-stencil target
//   ScreenQuadVS2(TexelOffsets)                   the Draw=Buffer vertex shader; pass
//                                                 QUAD_TEXEL_OFFSET / target size so that uv is
//                                                 the texel centre (D3D9 pixel centres)
// Samplers come in two flavours: ...Samp (bilinear) and ...PointSamp (point); both clamp.

#ifndef _FXC_QUAD_FXH_
#define _FXC_QUAD_FXH_

#ifndef QUAD_TEXEL_OFFSET
#define QUAD_TEXEL_OFFSET 0.5
#endif

struct QuadVertexOutput
{
    float4 Position : POSITION;
    float2 UV       : TEXCOORD0;
};

#define DECLARE_SIZED_QUAD_TEX(TexName, SampName, PixFmt, Multiple) \
    texture TexName : RENDERCOLORTARGET < \
        float2 ViewPortRatio = { Multiple, Multiple }; \
        int MipLevels = 1; \
        string Format = #PixFmt ; \
        string UIWidget = "None"; \
    >; \
    sampler2D SampName = sampler_state { \
        texture = <TexName>; \
        AddressU = Clamp; AddressV = Clamp; \
        MagFilter = Linear; MinFilter = Linear; MipFilter = None; \
    }; \
    sampler2D SampName##Point = sampler_state { \
        texture = <TexName>; \
        AddressU = Clamp; AddressV = Clamp; \
        MagFilter = Point; MinFilter = Point; MipFilter = None; \
    };

#define DECLARE_QUAD_TEX(TexName, SampName, PixFmt) \
    DECLARE_SIZED_QUAD_TEX(TexName, SampName, PixFmt, 1.0)

#define DECLARE_QUAD_DEPTH_BUFFER(TexName, DepthFmt) \
    texture TexName : RENDERDEPTHSTENCILTARGET < \
        float2 ViewPortRatio = { 1.0, 1.0 }; \
        string Format = #DepthFmt ; \
        string UIWidget = "None"; \
    >;

QuadVertexOutput ScreenQuadVS2(float4 Position : POSITION,
                               float2 UV : TEXCOORD0,
                               uniform float2 TexelOffsets)
{
    QuadVertexOutput OUT;
    OUT.Position = Position;
    OUT.UV = UV + TexelOffsets;
    return OUT;
}

#endif /* _FXC_QUAD_FXH_ */
