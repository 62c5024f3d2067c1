// expect: FX4005   (fuzz seed 7 input 63582: ViewportRatio 1e38 on a render target)
#include <include\\Quad.fxh>.8;
float2 ViewportPixelSize< string UIN= "ze"; string U= "None"; >;
float Threshold < string UI = "d"; string U= "sr"; float UI= 0.00; float UI = 0.01; > = 0.25;
float Glow < string UIName = "Glow"; string UIWidget = "slider";
    float UIMin =  4.0; float UIStep = 0.05; > = 1.5;
DECLARE_QUAD_TEX(Sre, SceneSampler, A8R8G8B8)
DECLARE_SIZED_QUAD_TEX(BrightTexture, BrightSampler, R16F, 0.25)
DECLARE_SIZED_QUAD_TEX(BlurHTexture, BlurHSampler, R16F, 1e38)
DECLARE_SIZED_QUAD_TEX(BlurVTexture, BlurVSampler, R16F, 0.25)
static float2 FullTexel = 1.0 / ViewportPixelSize;
static float2 QuarterTexel = 4.0 / ViewportPixelSize;
float4 BrightPS(float2 UV : TEXCOORD0, uniform sampler2D Src, uniform float2 Step) : COLOR0
{
    float4 c = tex2D(Src, UV + Step * float2(-1, -1));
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
        "Pass=BlurH;"
        "Pass=Composite;";
> {
    pass Bright < string Script = "RenderColorTarget0=BrightTexture;" "RenderDepthStencilTarget=;" "Draw=Buffer;"; >
    {
        VertexShader = compile vs_2_0 ScreenQuadVS2(QUAD_TEXEL_OFFSET * QuarterTexel);
    }
    pass BlurH < string Script = "RenderColorTarget0=BlurHTexture;" "Draw=Buffer;"; >
    {
        VertexShader = compile vs_2_0 ScreenQuadVS2(QUAD_TEXEL_OFFSET * QuarterTexel);
    }
    pass BlurV < string Script = "RenderColorTarget0=BlurVTexture;" "Draw=Buffer;"; >
    {
        VertexShader = compile vs_2_0 ScreenQuadVS2(QUAD_TEXEL_OFFSET * QuarterTexel);
    }
    pass Composite < string Script = "RenderColorTarget0=;" "Draw=Buffer;"; >
    {
        VertexShader = compile vs_2_0 ScreenQuadVS2(QUAD_TEXEL_OFFSET * FullTexel);
    }
}
