// color.fx -- radiometric transforms as post-processing (the paper's section 7.1, EFFECTS.md
// sections 7 and 7.1): a pixel-by-pixel mapping of the rendered frame, one full-screen pass.
//
// The technique Script renders the scene into SceneTexture (ScriptExternal=color), then one
// pass draws a full-screen quad (Draw=Buffer) into the default target (RenderColorTarget0=;).
// Each output pixel reads only its own texel (point sampler, uv at the texel centre), so the
// transform sees the frame exactly. rgb is transformed; alpha is kept from the input. The
// results are saturated (an image in [0, 1] maps to an image in [0, 1], whatever the output
// format).
//
//   BrightnessContrast  Eq. 7:  f = (f - 0.5) * Contrast + 0.5;  f = f + Brightness
//                       (Fig. 23: Contrast tilts the mapping line about (0.5, 0.5),
//                       Brightness shifts it; Contrast 0 gives flat grey 0.5 + Brightness)
//   GreyAverage         Eq. 8:  g = (r + g + b) / 3
//   GreyHSV             Eq. 8:  g = max(r, g, b)   (the V of HSV)
//   GreyYIQ             Eq. 9:  g = Y = 0.299 R + 0.587 G + 0.114 B
//   TintYIQ             Eq. 9:  (Y, I, Q) of the pixel; keep its Y, take I and Q from TintColor's
//                       YIQ times TintAmount, and convert back with the paper's inverse:
//                       R = Y + 0.9563 I + 0.6210 Q, G = Y - 0.2721 I - 0.6474 Q,
//                       B = Y - 1.1070 I + 1.7046 Q   (TintAmount 0 is GreyYIQ)
// with, as in the paper,
//       I = 0.595716 R - 0.274453 G - 0.321263 B,   Q = 0.211456 R - 0.522591 G + 0.311135 B.

#include "include/Quad.fxh"

float Script : STANDARDSGLOBAL <
    string UIWidget = "none";
    string ScriptClass = "scene";
    string ScriptOrder = "postprocess";
    string ScriptOutput = "color";
    string Script = "Technique=BrightnessContrast;";
> = 0.8;

float4 ClearColor <
    string UIName = "Background"; string UIWidget = "Color";
    float UIMin = 0.0; float UIMax = 1.0;
> = { 0.0, 0.0, 0.0, 1.0 };
float ClearDepth < string UIWidget = "None"; > = 1.0;
float2 ViewportPixelSize : VIEWPORTPIXELSIZE < string UIName = "Screen Size"; string UIWidget = "None"; >;

float Brightness <
    string UIName = "Brightness"; string UIWidget = "Slider";
    float UIMin = -1.0; float UIMax = 1.0; float UIStep = 0.01;
> = 0.05;

float Contrast <
    string UIName = "Contrast"; string UIWidget = "Slider";
    float UIMin = 0.0; float UIMax = 4.0; float UIStep = 0.01;
> = 1.6;

float3 TintColor <
    string UIName = "Tint colour"; string UIWidget = "Color";
    float UIMin = 0.0; float UIMax = 1.0;
> = { 1.0, 0.78, 0.52 };   // sepia

float TintAmount <
    string UIName = "Tint amount"; string UIWidget = "Slider";
    float UIMin = 0.0; float UIMax = 2.0; float UIStep = 0.01;
> = 1.0;

DECLARE_QUAD_TEX(SceneTexture, SceneSampler, A8R8G8B8)
DECLARE_QUAD_DEPTH_BUFFER(DepthBuffer, D24S8)

static float2 TexelOffsets = QUAD_TEXEL_OFFSET / ViewportPixelSize;

// Eq. 9, rows are the Y, I and Q weights (mul(M, c) = one dot product per row)
static const float3x3 RGBtoYIQ = {
    0.299,     0.587,     0.114,
    0.595716, -0.274453, -0.321263,
    0.211456, -0.522591,  0.311135 };
static const float3x3 YIQtoRGB = {
    1.0,  0.9563,  0.6210,
    1.0, -0.2721, -0.6474,
    1.0, -1.1070,  1.7046 };

float4 Scene(float2 UV)
{
    return tex2D(SceneSamplerPoint, UV);
}

float4 BrightnessContrastPS(float2 UV : TEXCOORD0) : COLOR0
{
    float4 c = Scene(UV);
    float3 f = (c.rgb - 0.5) * Contrast + 0.5;
    f = f + Brightness;
    return float4(saturate(f), c.a);
}

float4 GreyAveragePS(float2 UV : TEXCOORD0) : COLOR0
{
    float4 c = Scene(UV);
    float g = (c.r + c.g + c.b) / 3.0;
    return float4(saturate(g.xxx), c.a);
}

float4 GreyHSVPS(float2 UV : TEXCOORD0) : COLOR0
{
    float4 c = Scene(UV);
    float g = max(c.r, max(c.g, c.b));
    return float4(saturate(g.xxx), c.a);
}

float4 GreyYIQPS(float2 UV : TEXCOORD0) : COLOR0
{
    float4 c = Scene(UV);
    float y = dot(RGBtoYIQ[0], c.rgb);
    return float4(saturate(y.xxx), c.a);
}

float4 TintYIQPS(float2 UV : TEXCOORD0) : COLOR0
{
    float4 c = Scene(UV);
    float3 yiq = mul(RGBtoYIQ, c.rgb);
    float3 tint = mul(RGBtoYIQ, TintColor);
    yiq.yz = tint.yz * TintAmount;
    return float4(saturate(mul(YIQtoRGB, yiq)), c.a);
}

technique BrightnessContrast <
    string Script =
        "RenderColorTarget0=SceneTexture;"
        "RenderDepthStencilTarget=DepthBuffer;"
        "ClearSetColor=ClearColor;"
        "ClearSetDepth=ClearDepth;"
        "Clear=Color;"
        "Clear=Depth;"
        "ScriptExternal=color;"
        "Pass=Post;";
> {
    pass Post < string Script = "RenderColorTarget0=;" "RenderDepthStencilTarget=;" "Draw=Buffer;"; >
    {
        VertexShader = compile vs_3_0 ScreenQuadVS2(TexelOffsets);
        PixelShader = compile ps_3_0 BrightnessContrastPS();
        ZEnable = false; ZWriteEnable = false; AlphaBlendEnable = false; CullMode = None;
    }
}

technique GreyAverage <
    string Script =
        "RenderColorTarget0=SceneTexture;"
        "RenderDepthStencilTarget=DepthBuffer;"
        "ClearSetColor=ClearColor;"
        "ClearSetDepth=ClearDepth;"
        "Clear=Color;"
        "Clear=Depth;"
        "ScriptExternal=color;"
        "Pass=Post;";
> {
    pass Post < string Script = "RenderColorTarget0=;" "RenderDepthStencilTarget=;" "Draw=Buffer;"; >
    {
        VertexShader = compile vs_3_0 ScreenQuadVS2(TexelOffsets);
        PixelShader = compile ps_3_0 GreyAveragePS();
        ZEnable = false; ZWriteEnable = false; AlphaBlendEnable = false; CullMode = None;
    }
}

technique GreyHSV <
    string Script =
        "RenderColorTarget0=SceneTexture;"
        "RenderDepthStencilTarget=DepthBuffer;"
        "ClearSetColor=ClearColor;"
        "ClearSetDepth=ClearDepth;"
        "Clear=Color;"
        "Clear=Depth;"
        "ScriptExternal=color;"
        "Pass=Post;";
> {
    pass Post < string Script = "RenderColorTarget0=;" "RenderDepthStencilTarget=;" "Draw=Buffer;"; >
    {
        VertexShader = compile vs_3_0 ScreenQuadVS2(TexelOffsets);
        PixelShader = compile ps_3_0 GreyHSVPS();
        ZEnable = false; ZWriteEnable = false; AlphaBlendEnable = false; CullMode = None;
    }
}

technique GreyYIQ <
    string Script =
        "RenderColorTarget0=SceneTexture;"
        "RenderDepthStencilTarget=DepthBuffer;"
        "ClearSetColor=ClearColor;"
        "ClearSetDepth=ClearDepth;"
        "Clear=Color;"
        "Clear=Depth;"
        "ScriptExternal=color;"
        "Pass=Post;";
> {
    pass Post < string Script = "RenderColorTarget0=;" "RenderDepthStencilTarget=;" "Draw=Buffer;"; >
    {
        VertexShader = compile vs_3_0 ScreenQuadVS2(TexelOffsets);
        PixelShader = compile ps_3_0 GreyYIQPS();
        ZEnable = false; ZWriteEnable = false; AlphaBlendEnable = false; CullMode = None;
    }
}

technique TintYIQ <
    string Script =
        "RenderColorTarget0=SceneTexture;"
        "RenderDepthStencilTarget=DepthBuffer;"
        "ClearSetColor=ClearColor;"
        "ClearSetDepth=ClearDepth;"
        "Clear=Color;"
        "Clear=Depth;"
        "ScriptExternal=color;"
        "Pass=Post;";
> {
    pass Post < string Script = "RenderColorTarget0=;" "RenderDepthStencilTarget=;" "Draw=Buffer;"; >
    {
        VertexShader = compile vs_3_0 ScreenQuadVS2(TexelOffsets);
        PixelShader = compile ps_3_0 TintYIQPS();
        ZEnable = false; ZWriteEnable = false; AlphaBlendEnable = false; CullMode = None;
    }
}
