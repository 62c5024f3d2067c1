// blur.fx -- blur filters as post-processing (the paper's section 7.2, EFFECTS.md sections 7 and
// 7.2): convolution masks over the rendered frame.
//
// Every technique renders the scene into SceneTexture (ScriptExternal=color) and then draws
// full-screen quads (Draw=Buffer); the last pass writes the default target (RenderColorTarget0=;).
// The quad's uv is moved to the texel centre (QUAD_TEXEL_OFFSET / size: D3D9 pixel centres), and
// every tap reads a texel centre through a point sampler, so the filters are exact sums of
// texels. Addressing is Clamp: a tap outside the image reads the nearest edge texel (the image
// is extended by repeating its border). All four channels are filtered.
//
//   Box3x3       Fig. 28: the 3x3 mask with all nine weights 1/9 (Fig. 27: nine reads a pixel)
//   Gaussian3x3  the 3x3 Gaussian (binomial) mask  [1 2 1]^T [1 2 1] / 16
//   Gaussian5x5  the 5x5 Gaussian (binomial) mask  [1 4 6 4 1]^T [1 4 6 4 1] / 256 (25 reads)
//   Separable    Fig. 29: the same 5x5 Gaussian in two passes: horizontal [1 4 6 4 1] / 16 into
//                BlurTempTexture, then vertical [1 4 6 4 1] / 16 into the default target
//                (5 + 5 reads a pixel instead of 25; equal to Gaussian5x5, clamp edges included,
//                since clamping is separable too)
//   Repeated     Fig. 30: the small separable blur [1 2 1] / 4 (horizontal into BlurTempTexture,
//                vertical back into BlurTexture) applied BlurRepeats times
//                (LoopByCount=BlurRepeats); n repeats equal one blur with the binomial mask of
//                size 2n + 1, ([1 2 1] / 4)^(*n) per axis (away from the edges), i.e. a Gaussian
//                of standard deviation sqrt(n / 2) pixels. SceneTexture is first copied into
//                BlurTexture (pass Copy), and BlurTexture is shown at the end (pass Show), so
//                BlurRepeats = 0 shows the frame unchanged.
//
// Targets: SceneTexture (A8R8G8B8, the frame), BlurTempTexture and BlurTexture (the
// intermediates, BLUR_TARGET_FORMAT: A16B16G16R16F unless defined otherwise, e.g.
// -D BLUR_TARGET_FORMAT=A32B32G32R32F; half floats keep repeated blurs from rounding to 8 bits
// at every pass).

#include "include/Quad.fxh"

#ifndef BLUR_TARGET_FORMAT
#define BLUR_TARGET_FORMAT A16B16G16R16F
#endif

// one more level of expansion, so that the format macro is replaced before Quad.fxh's #PixFmt
#define DECLARE_BLUR_TEX(TexName, SampName, PixFmt) DECLARE_QUAD_TEX(TexName, SampName, PixFmt)

float Script : STANDARDSGLOBAL <
    string UIWidget = "none";
    string ScriptClass = "scene";
    string ScriptOrder = "postprocess";
    string ScriptOutput = "color";
    string Script = "Technique=Box3x3;";
> = 0.8;

float4 ClearColor <
    string UIName = "Background"; string UIWidget = "Color";
    float UIMin = 0.0; float UIMax = 1.0;
> = { 0.0, 0.0, 0.0, 1.0 };
float ClearDepth < string UIWidget = "None"; > = 1.0;
float2 ViewportPixelSize : VIEWPORTPIXELSIZE < string UIName = "Screen Size"; string UIWidget = "None"; >;

int BlurRepeats <
    string UIName = "Blur repeats"; string UIWidget = "Slider";
    int UIMin = 0; int UIMax = 32; int UIStep = 1;
> = 4;

DECLARE_QUAD_TEX(SceneTexture, SceneSampler, A8R8G8B8)
DECLARE_QUAD_DEPTH_BUFFER(DepthBuffer, D24S8)
DECLARE_BLUR_TEX(BlurTempTexture, BlurTempSampler, BLUR_TARGET_FORMAT)
DECLARE_BLUR_TEX(BlurTexture, BlurSampler, BLUR_TARGET_FORMAT)

static float2 Texel = 1.0 / ViewportPixelSize;
static float2 TexelOffsets = QUAD_TEXEL_OFFSET / ViewportPixelSize;

static const float Binomial3[3] = { 1.0, 2.0, 1.0 };            // sum 4
static const float Binomial5[5] = { 1.0, 4.0, 6.0, 4.0, 1.0 };  // sum 16

// ---------------------------------------------------------------- 2D masks, one pass
float4 Box3x3PS(float2 UV : TEXCOORD0) : COLOR0
{
    float4 sum = 0;
    for (int j = -1; j <= 1; j++)
        for (int i = -1; i <= 1; i++)
            sum += tex2D(SceneSamplerPoint, UV + Texel * float2(i, j));
    return sum / 9.0;
}

float4 Gaussian3x3PS(float2 UV : TEXCOORD0) : COLOR0
{
    float4 sum = 0;
    for (int j = -1; j <= 1; j++)
        for (int i = -1; i <= 1; i++)
            sum += Binomial3[j + 1] * Binomial3[i + 1] * tex2D(SceneSamplerPoint, UV + Texel * float2(i, j));
    return sum / 16.0;
}

float4 Gaussian5x5PS(float2 UV : TEXCOORD0) : COLOR0
{
    float4 sum = 0;
    for (int j = -2; j <= 2; j++)
        for (int i = -2; i <= 2; i++)
            sum += Binomial5[j + 2] * Binomial5[i + 2] * tex2D(SceneSamplerPoint, UV + Texel * float2(i, j));
    return sum / 256.0;
}

// ---------------------------------------------------------------- 1D masks (separable passes)
// Dir is (1, 0) for the horizontal pass, (0, 1) for the vertical one
float4 Blur3PS(float2 UV : TEXCOORD0, uniform sampler2D Src, uniform float2 Dir) : COLOR0
{
    float2 d = Dir * Texel;
    return (tex2D(Src, UV - d) + 2.0 * tex2D(Src, UV) + tex2D(Src, UV + d)) / 4.0;
}

float4 Blur5PS(float2 UV : TEXCOORD0, uniform sampler2D Src, uniform float2 Dir) : COLOR0
{
    float2 d = Dir * Texel;
    float4 sum = 0;
    for (int i = -2; i <= 2; i++)
        sum += Binomial5[i + 2] * tex2D(Src, UV + d * i);
    return sum / 16.0;
}

float4 CopyPS(float2 UV : TEXCOORD0, uniform sampler2D Src) : COLOR0
{
    return tex2D(Src, UV);
}

// ---------------------------------------------------------------- techniques
#define SCENE_PASS_STATES \
    ZEnable = false; ZWriteEnable = false; AlphaBlendEnable = false; CullMode = None;

technique Box3x3 <
    string Script =
        "RenderColorTarget0=SceneTexture;"
        "RenderDepthStencilTarget=DepthBuffer;"
        "ClearSetColor=ClearColor;"
        "ClearSetDepth=ClearDepth;"
        "Clear=Color;"
        "Clear=Depth;"
        "ScriptExternal=color;"
        "Pass=Blur;";
> {
    pass Blur < string Script = "RenderColorTarget0=;" "RenderDepthStencilTarget=;" "Draw=Buffer;"; >
    {
        VertexShader = compile vs_3_0 ScreenQuadVS2(TexelOffsets);
        PixelShader = compile ps_3_0 Box3x3PS();
        SCENE_PASS_STATES
    }
}

technique Gaussian3x3 <
    string Script =
        "RenderColorTarget0=SceneTexture;"
        "RenderDepthStencilTarget=DepthBuffer;"
        "ClearSetColor=ClearColor;"
        "ClearSetDepth=ClearDepth;"
        "Clear=Color;"
        "Clear=Depth;"
        "ScriptExternal=color;"
        "Pass=Blur;";
> {
    pass Blur < string Script = "RenderColorTarget0=;" "RenderDepthStencilTarget=;" "Draw=Buffer;"; >
    {
        VertexShader = compile vs_3_0 ScreenQuadVS2(TexelOffsets);
        PixelShader = compile ps_3_0 Gaussian3x3PS();
        SCENE_PASS_STATES
    }
}

technique Gaussian5x5 <
    string Script =
        "RenderColorTarget0=SceneTexture;"
        "RenderDepthStencilTarget=DepthBuffer;"
        "ClearSetColor=ClearColor;"
        "ClearSetDepth=ClearDepth;"
        "Clear=Color;"
        "Clear=Depth;"
        "ScriptExternal=color;"
        "Pass=Blur;";
> {
    pass Blur < string Script = "RenderColorTarget0=;" "RenderDepthStencilTarget=;" "Draw=Buffer;"; >
    {
        VertexShader = compile vs_3_0 ScreenQuadVS2(TexelOffsets);
        PixelShader = compile ps_3_0 Gaussian5x5PS();
        SCENE_PASS_STATES
    }
}

technique Separable <
    string Script =
        "RenderColorTarget0=SceneTexture;"
        "RenderDepthStencilTarget=DepthBuffer;"
        "ClearSetColor=ClearColor;"
        "ClearSetDepth=ClearDepth;"
        "Clear=Color;"
        "Clear=Depth;"
        "ScriptExternal=color;"
        "Pass=BlurH;"
        "Pass=BlurV;";
> {
    pass BlurH < string Script = "RenderColorTarget0=BlurTempTexture;" "RenderDepthStencilTarget=;" "Draw=Buffer;"; >
    {
        VertexShader = compile vs_3_0 ScreenQuadVS2(TexelOffsets);
        PixelShader = compile ps_3_0 Blur5PS(SceneSamplerPoint, float2(1, 0));
        SCENE_PASS_STATES
    }
    pass BlurV < string Script = "RenderColorTarget0=;" "Draw=Buffer;"; >
    {
        VertexShader = compile vs_3_0 ScreenQuadVS2(TexelOffsets);
        PixelShader = compile ps_3_0 Blur5PS(BlurTempSamplerPoint, float2(0, 1));
        SCENE_PASS_STATES
    }
}

technique Repeated <
    string Script =
        "RenderColorTarget0=SceneTexture;"
        "RenderDepthStencilTarget=DepthBuffer;"
        "ClearSetColor=ClearColor;"
        "ClearSetDepth=ClearDepth;"
        "Clear=Color;"
        "Clear=Depth;"
        "ScriptExternal=color;"
        "Pass=Copy;"
        "LoopByCount=BlurRepeats;"
            "Pass=BlurH;"
            "Pass=BlurV;"
        "LoopEnd=;"
        "Pass=Show;";
> {
    pass Copy < string Script = "RenderColorTarget0=BlurTexture;" "RenderDepthStencilTarget=;" "Draw=Buffer;"; >
    {
        VertexShader = compile vs_3_0 ScreenQuadVS2(TexelOffsets);
        PixelShader = compile ps_3_0 CopyPS(SceneSamplerPoint);
        SCENE_PASS_STATES
    }
    pass BlurH < string Script = "RenderColorTarget0=BlurTempTexture;" "Draw=Buffer;"; >
    {
        VertexShader = compile vs_3_0 ScreenQuadVS2(TexelOffsets);
        PixelShader = compile ps_3_0 Blur3PS(BlurSamplerPoint, float2(1, 0));
        SCENE_PASS_STATES
    }
    pass BlurV < string Script = "RenderColorTarget0=BlurTexture;" "Draw=Buffer;"; >
    {
        VertexShader = compile vs_3_0 ScreenQuadVS2(TexelOffsets);
        PixelShader = compile ps_3_0 Blur3PS(BlurTempSamplerPoint, float2(0, 1));
        SCENE_PASS_STATES
    }
    pass Show < string Script = "RenderColorTarget0=;" "Draw=Buffer;"; >
    {
        VertexShader = compile vs_3_0 ScreenQuadVS2(TexelOffsets);
        PixelShader = compile ps_3_0 CopyPS(BlurSamplerPoint);
        SCENE_PASS_STATES
    }
}
