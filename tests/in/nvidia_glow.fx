// nvidia_glow.fx -- a glow post-process in the style of the NVIDIA shader library's
// post_glow.fx (written for fxc's tests): Quad.fxh macros, `uniform` compile arguments for the
// texel offsets and blur direction, a full-size scene target with its depth buffer and three
// quarter-size half-float targets, and a technique Script that clears, draws the scene at
// ScriptExternal and runs the passes in order.
//
//   Bright:    quarter-size, the 4x4 box average of the scene (four bilinear taps at texel
//              corners) minus Threshold, clamped at 0
//   BlurH/V:   five taps at texel centres, weights 1 4 6 4 1 / 16, clamp to edge
//   Composite: scene + Glow * blurred (bilinear up-sampling)

#include <include\\Quad.fxh>

float Script : STANDARDSGLOBAL <
    string UIWidget = "none";
    string ScriptClass = "scene";
    string ScriptOrder = "postprocess";
    string ScriptOutput = "color";
    string Script = "Technique=Glow;";
> = 0.8;

float4 ClearColor < string UIWidget = "color"; string UIName = "Background"; > = { 0, 0, 0, 0 };
float ClearDepth < string UIWidget = "None"; > = 1.0;
float2 ViewportPixelSize : VIEWPORTPIXELSIZE < string UIName = "Screen Size"; string UIWidget = "None"; >;

float Threshold < string UIName = "Threshold"; string UIWidget = "slider";
                  float UIMin = 0.0; float UIMax = 1.0; float UIStep = 0.01; > = 0.25;
float Glow < string UIName = "Glow"; string UIWidget = "slider";
             float UIMin = 0.0; float UIMax = 4.0; float UIStep = 0.05; > = 1.5;

DECLARE_QUAD_TEX(SceneTexture, SceneSampler, A8R8G8B8)
DECLARE_QUAD_DEPTH_BUFFER(SceneDepth, D24S8)
DECLARE_SIZED_QUAD_TEX(BrightTexture, BrightSampler, A16B16G16R16F, 0.25)
DECLARE_SIZED_QUAD_TEX(BlurHTexture, BlurHSampler, A16B16G16R16F, 0.25)
DECLARE_SIZED_QUAD_TEX(BlurVTexture, BlurVSampler, A16B16G16R16F, 0.25)

static float2 FullTexel = 1.0 / ViewportPixelSize;
static float2 QuarterTexel = 4.0 / ViewportPixelSize;

float4 BrightPS(float2 UV : TEXCOORD0, uniform sampler2D Src, uniform float2 Step) : COLOR0
{
    // UV is a quarter-size texel centre: the four 2x2 corners of its 4x4 block
    float4 c = tex2D(Src, UV + Step * float2(-1, -1));
    c += tex2D(Src, UV + Step * float2(1, -1));
    c += tex2D(Src, UV + Step * float2(-1, 1));
    c += tex2D(Src, UV + Step * float2(1, 1));
    return max(c * 0.25 - Threshold, 0.0);
}

float4 Blur5PS(float2 UV : TEXCOORD0, uniform sampler2D Src, uniform float2 Dir) : COLOR0
{
    float2 d = Dir * QuarterTexel;
    return (tex2D(Src, UV - 2 * d) + 4 * tex2D(Src, UV - d) + 6 * tex2D(Src, UV)
            + 4 * tex2D(Src, UV + d) + tex2D(Src, UV + 2 * d)) / 16.0;
}

float4 CompositePS(float2 UV : TEXCOORD0) : COLOR0
{
    float4 scene = tex2D(SceneSampler, UV);
    return float4(scene.rgb + Glow * tex2D(BlurVSampler, UV).rgb, 1.0);
}

technique Glow <
    string Script =
        "RenderColorTarget0=SceneTexture;"
        "RenderDepthStencilTarget=SceneDepth;"
        "ClearSetColor=ClearColor;"
        "ClearSetDepth=ClearDepth;"
        "Clear=Color;"
        "Clear=Depth;"
        "ScriptExternal=color;"
        "Pass=Bright;"
        "Pass=BlurH;"
        "Pass=BlurV;"
        "Pass=Composite;";
> {
    pass Bright < string Script = "RenderColorTarget0=BrightTexture;" "RenderDepthStencilTarget=;" "Draw=Buffer;"; >
    {
        VertexShader = compile vs_2_0 ScreenQuadVS2(QUAD_TEXEL_OFFSET * QuarterTexel);
        PixelShader = compile ps_2_0 BrightPS(SceneSampler, FullTexel);
        ZEnable = false; ZWriteEnable = false; AlphaBlendEnable = false; CullMode = None;
    }
    pass BlurH < string Script = "RenderColorTarget0=BlurHTexture;" "Draw=Buffer;"; >
    {
        VertexShader = compile vs_2_0 ScreenQuadVS2(QUAD_TEXEL_OFFSET * QuarterTexel);
        PixelShader = compile ps_2_0 Blur5PS(BrightSampler, float2(1, 0));
        ZEnable = false; ZWriteEnable = false; AlphaBlendEnable = false; CullMode = None;
    }
    pass BlurV < string Script = "RenderColorTarget0=BlurVTexture;" "Draw=Buffer;"; >
    {
        VertexShader = compile vs_2_0 ScreenQuadVS2(QUAD_TEXEL_OFFSET * QuarterTexel);
        PixelShader = compile ps_2_0 Blur5PS(BlurHSampler, float2(0, 1));
        ZEnable = false; ZWriteEnable = false; AlphaBlendEnable = false; CullMode = None;
    }
    pass Composite < string Script = "RenderColorTarget0=;" "Draw=Buffer;"; >
    {
        VertexShader = compile vs_2_0 ScreenQuadVS2(QUAD_TEXEL_OFFSET * FullTexel);
        PixelShader = compile ps_2_0 CompositePS();
        ZEnable = false; ZWriteEnable = false; AlphaBlendEnable = false; CullMode = None;
    }
}
