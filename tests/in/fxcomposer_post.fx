// fxcomposer_post.fx -- an FX Composer style post-process effect (fx_2_0; fx_4_0 when
// DIRECT3D_VERSION >= 0xa00, compiled as FX Composer does, in D3D9 compatibility mode).
// Covers: the STANDARDSGLOBAL Script parameter with a conditional Technique=Technique?A:B,
// #include <...> with a double-backslash path, macros from Quad.fxh declaring a full-size and
// a half-size RENDERCOLORTARGET and a RENDERDEPTHSTENCILTARGET, VIEWPORTPIXELSIZE, clear
// colour/depth parameters, technique and pass Script strings written as adjacent string
// literals (targets, clears, ScriptExternal, Pass, Draw=Buffer, back to the default target
// with an empty value), uniform compile arguments including a float2 constructor, and a
// technique10 behind #if.

#include <include\\Quad.fxh>

float Script : STANDARDSGLOBAL <
    string UIWidget = "none";
    string ScriptClass = "scene";
    string ScriptOrder = "postprocess";
    string ScriptOutput = "color";
    string Script = "Technique=Technique?Main:Main10;";
> = 0.8;

float4 ClearColor < string UIWidget = "color"; string UIName = "Background"; > = { 0, 0, 0, 1.0 };
float ClearDepth < string UIWidget = "None"; > = 1.0;
float2 ViewportPixelSize : VIEWPORTPIXELSIZE < string UIName = "Screen Size"; string UIWidget = "None"; >;

float BlurWidth < string UIName = "Blur width"; string UIWidget = "slider";
                  float UIMin = 0.0; float UIMax = 8.0; float UIStep = 0.1; > = 2.0;
float GlowStrength < string UIName = "Glow"; string UIWidget = "slider";
                     float UIMin = 0.0; float UIMax = 1.0; float UIStep = 0.01; > = 0.6;

static float2 QuadTexelOffsets = QUAD_TEXEL_OFFSET / ViewportPixelSize;
static float2 HalfTexelOffsets = QUAD_TEXEL_OFFSET / (ViewportPixelSize * 0.5);

DECLARE_QUAD_TEX(SceneTexture, SceneSampler, A8R8G8B8)
DECLARE_SIZED_QUAD_TEX(HalfTexture, HalfSampler, A8R8G8B8, 0.5)
DECLARE_QUAD_DEPTH_BUFFER(DepthBuffer, D24S8)

// five-tap separable Gaussian with linear-filtering offsets
float4 BlurPS(float2 UV : TEXCOORD0, uniform sampler2D Src, uniform float2 Direction) : COLOR0
{
    float2 stepUV = Direction * BlurWidth / ViewportPixelSize;
    float4 sum = tex2D(Src, UV) * 0.2270270;
    sum += tex2D(Src, UV + stepUV * 1.3846154) * 0.3162162;
    sum += tex2D(Src, UV - stepUV * 1.3846154) * 0.3162162;
    sum += tex2D(Src, UV + stepUV * 3.2307692) * 0.0702703;
    sum += tex2D(Src, UV - stepUV * 3.2307692) * 0.0702703;
    return sum;
}

float4 CompositePS(float2 UV : TEXCOORD0) : COLOR0
{
    float4 scene = tex2D(SceneSampler, UV);
    float3 glow = tex2D(HalfSampler, UV).rgb;
    return float4(scene.rgb + glow * GlowStrength, scene.a);
}

technique Main <
    string Script =
        "RenderColorTarget0=SceneTexture;"
        "RenderDepthStencilTarget=DepthBuffer;"
        "ClearSetColor=ClearColor;"
        "ClearSetDepth=ClearDepth;"
        "Clear=Color;"
        "Clear=Depth;"
        "ScriptExternal=color;"
        "Pass=Blur;"
        "Pass=Composite;";
> {
    pass Blur < string Script = "RenderColorTarget0=HalfTexture;" "Draw=Buffer;"; >
    {
        VertexShader = compile vs_2_0 ScreenQuadVS2(HalfTexelOffsets);
        PixelShader = compile ps_2_0 BlurPS(SceneSampler, float2(1, 0));
        ZEnable = false; ZWriteEnable = false;
        AlphaBlendEnable = false; CullMode = None;
    }
    pass Composite < string Script = "RenderColorTarget0=;" "Draw=Buffer;"; >
    {
        VertexShader = compile vs_2_0 ScreenQuadVS2(QuadTexelOffsets);
        PixelShader = compile ps_2_0 CompositePS();
        ZEnable = false; ZWriteEnable = false;
        AlphaBlendEnable = false; CullMode = None;
    }
}

#if DIRECT3D_VERSION >= 0xa00
DepthStencilState QuadDepth10 { DepthEnable = FALSE; DepthWriteMask = ZERO; };
RasterizerState QuadCull10 { CullMode = NONE; };
BlendState QuadBlend10 { BlendEnable[0] = FALSE; };

technique10 Main10 <
    string Script =
        "RenderColorTarget0=SceneTexture;"
        "RenderDepthStencilTarget=DepthBuffer;"
        "ClearSetColor=ClearColor;"
        "ClearSetDepth=ClearDepth;"
        "Clear=Color;"
        "Clear=Depth;"
        "ScriptExternal=color;"
        "Pass=Blur;"
        "Pass=Composite;";
> {
    pass Blur < string Script = "RenderColorTarget0=HalfTexture;" "Draw=Buffer;"; >
    {
        SetVertexShader(CompileShader(vs_4_0, ScreenQuadVS2(HalfTexelOffsets)));
        SetGeometryShader(NULL);
        SetPixelShader(CompileShader(ps_4_0, BlurPS(SceneSampler, float2(1, 0))));
        SetDepthStencilState(QuadDepth10, 0);
        SetRasterizerState(QuadCull10);
        SetBlendState(QuadBlend10, float4(0, 0, 0, 0), 0xFFFFFFFF);
    }
    pass Composite < string Script = "RenderColorTarget0=;" "Draw=Buffer;"; >
    {
        SetVertexShader(CompileShader(vs_4_0, ScreenQuadVS2(QuadTexelOffsets)));
        SetGeometryShader(NULL);
        SetPixelShader(CompileShader(ps_4_0, CompositePS()));
        SetDepthStencilState(QuadDepth10, 0);
        SetRasterizerState(QuadCull10);
        SetBlendState(QuadBlend10, float4(0, 0, 0, 0), 0xFFFFFFFF);
    }
}
#endif
