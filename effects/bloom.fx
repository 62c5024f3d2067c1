// bloom.fx -- bloom as post-processing (the paper's section 8.1, Fig. 31; EFFECTS.md sections 7,
// 7.2 and 8.1): what is brighter than a threshold glows, bleeding light over its surroundings.
//
// The technique Script renders the scene into SceneTexture (ScriptExternal=color) and then runs
// the paper's three steps as full-screen quads (Draw=Buffer):
//
//   (1) Bright     SceneTexture -> BrightTexture, a quarter of the size in each direction. Each
//                  quarter-size texel is the 4x4 box average of the scene block it covers (four
//                  bilinear taps at the corners shared by 2x2 texels), thresholded per channel:
//                      bright = max(average - BloomThreshold, 0)     (alpha 1)
//   (2) Blur       the repeated separable blur of section 7.2 (Fig. 30) at quarter size:
//                  pass Copy puts BrightTexture into BlurTexture, then BloomRepeats times
//                  (LoopByCount=BloomRepeats) pass BlurH blurs BlurTexture horizontally into
//                  BlurTempTexture with [1 4 6 4 1] / 16 and pass BlurV blurs BlurTempTexture
//                  vertically back into BlurTexture (taps at texel centres, point sampled;
//                  Clamp addressing: the edge texel repeats). n repeats are a Gaussian of
//                  standard deviation sqrt(n) quarter-size texels = 4 sqrt(n) pixels.
//   (3) Composite  the default target (RenderColorTarget0=;):
//                      rgb = SceneWeight * scene + BloomWeight * bloom,    alpha = scene alpha
//                  with the bloom up-sampled bilinearly from BlurTexture (clamped).
//
// Targets: SceneTexture (A8R8G8B8, full size), DepthBuffer (D24S8), BrightTexture,
// BlurTempTexture and BlurTexture (quarter size, BLOOM_TARGET_FORMAT: A16B16G16R16F unless
// defined otherwise, e.g. -D BLOOM_TARGET_FORMAT=A32B32G32R32F). The quarter size is the
// viewport size / 4 rounded down; the glow lines up exactly when the size divides by 4.
// -D BLOOM_DOWNSAMPLE=2 or 8 makes the bloom targets 1/2 or 1/8 of the size instead (a quality
// knob of `fxc report`): Bright then averages the 2x2 or 8x8 block with 1 or 16 bilinear taps.

#include "include/Quad.fxh"

#ifndef BLOOM_TARGET_FORMAT
#define BLOOM_TARGET_FORMAT A16B16G16R16F
#endif

#ifndef BLOOM_DOWNSAMPLE
#define BLOOM_DOWNSAMPLE 4
#endif
#if BLOOM_DOWNSAMPLE == 2
#define BLOOM_RATIO 0.5
#elif BLOOM_DOWNSAMPLE == 4
#define BLOOM_RATIO 0.25
#elif BLOOM_DOWNSAMPLE == 8
#define BLOOM_RATIO 0.125
#else
#error BLOOM_DOWNSAMPLE must be 2, 4 or 8
#endif

// one more level of expansion, so that the format macro is replaced before Quad.fxh's #PixFmt
#define DECLARE_BLOOM_TEX(TexName, SampName, PixFmt) DECLARE_SIZED_QUAD_TEX(TexName, SampName, PixFmt, BLOOM_RATIO)

float Script : STANDARDSGLOBAL <
    string UIWidget = "none";
    string ScriptClass = "scene";
    string ScriptOrder = "postprocess";
    string ScriptOutput = "color";
    string Script = "Technique=Bloom;";
> = 0.8;

float4 ClearColor <
    string UIName = "Background"; string UIWidget = "Color";
    float UIMin = 0.0; float UIMax = 1.0;
> = { 0.0, 0.0, 0.0, 1.0 };
float ClearDepth < string UIWidget = "None"; > = 1.0;
float2 ViewportPixelSize : VIEWPORTPIXELSIZE < string UIName = "Screen Size"; string UIWidget = "None"; >;

float BloomThreshold <
    string UIName = "Bloom threshold"; string UIWidget = "Slider";
    float UIMin = 0.0; float UIMax = 1.0; float UIStep = 0.01;
> = 0.5;

int BloomRepeats <
    string UIName = "Bloom blur repeats"; string UIWidget = "Slider";
    int UIMin = 0; int UIMax = 16; int UIStep = 1;
> = 4;

float SceneWeight <
    string UIName = "Scene weight"; string UIWidget = "Slider";
    float UIMin = 0.0; float UIMax = 2.0; float UIStep = 0.01;
> = 1.0;

float BloomWeight <
    string UIName = "Bloom weight"; string UIWidget = "Slider";
    float UIMin = 0.0; float UIMax = 8.0; float UIStep = 0.05;
> = 2.5;

DECLARE_QUAD_TEX(SceneTexture, SceneSampler, A8R8G8B8)
DECLARE_QUAD_DEPTH_BUFFER(DepthBuffer, D24S8)
DECLARE_BLOOM_TEX(BrightTexture, BrightSampler, BLOOM_TARGET_FORMAT)
DECLARE_BLOOM_TEX(BlurTempTexture, BlurTempSampler, BLOOM_TARGET_FORMAT)
DECLARE_BLOOM_TEX(BlurTexture, BlurSampler, BLOOM_TARGET_FORMAT)

static float2 FullTexel = 1.0 / ViewportPixelSize;
static float2 QuarterTexel = 1.0 / max(floor(ViewportPixelSize * BLOOM_RATIO), 1.0);  // the target is at least 1x1
static float2 FullOffsets = QUAD_TEXEL_OFFSET * FullTexel;
static float2 QuarterOffsets = QUAD_TEXEL_OFFSET * QuarterTexel;

static const float Binomial5[5] = { 1.0, 4.0, 6.0, 4.0, 1.0 };  // sum 16

// (1) UV is a quarter-size texel centre: the middle of a 4x4 block of scene texels; one full
// texel away in x and y are the four corners shared by its 2x2 sub-blocks, where one bilinear
// tap averages four texels
float4 BrightPS(float2 UV : TEXCOORD0) : COLOR0
{
#if BLOOM_DOWNSAMPLE == 4
    float4 c = tex2D(SceneSampler, UV + FullTexel * float2(-1, -1));
    c += tex2D(SceneSampler, UV + FullTexel * float2(1, -1));
    c += tex2D(SceneSampler, UV + FullTexel * float2(-1, 1));
    c += tex2D(SceneSampler, UV + FullTexel * float2(1, 1));
    return float4(max(c.rgb * 0.25 - BloomThreshold, 0.0), 1.0);
#else
    // the corners shared by 2x2 texels of the block: offsets -n/2+1, -n/2+3, ... n/2-1
    const int m = BLOOM_DOWNSAMPLE / 2;
    float4 c = 0;
    for (int j = 0; j < m; j++)
        for (int i = 0; i < m; i++)
            c += tex2D(SceneSampler, UV + FullTexel * float2(2 * i - m + 1, 2 * j - m + 1));
    return float4(max(c.rgb / (m * m) - BloomThreshold, 0.0), 1.0);
#endif
}

float4 CopyPS(float2 UV : TEXCOORD0, uniform sampler2D Src) : COLOR0
{
    return tex2D(Src, UV);
}

// (2) Dir is (1, 0) for the horizontal pass, (0, 1) for the vertical one
float4 Blur5PS(float2 UV : TEXCOORD0, uniform sampler2D Src, uniform float2 Dir) : COLOR0
{
    float2 d = Dir * QuarterTexel;
    float4 sum = 0;
    for (int i = -2; i <= 2; i++)
        sum += Binomial5[i + 2] * tex2D(Src, UV + d * i);
    return sum / 16.0;
}

// (3)
float4 CompositePS(float2 UV : TEXCOORD0) : COLOR0
{
    float4 scene = tex2D(SceneSamplerPoint, UV);
    float3 bloom = tex2D(BlurSampler, UV).rgb;
    return float4(SceneWeight * scene.rgb + BloomWeight * bloom, scene.a);
}

#define POST_PASS_STATES \
    ZEnable = false; ZWriteEnable = false; AlphaBlendEnable = false; CullMode = None;

technique Bloom <
    string Script =
        "RenderColorTarget0=SceneTexture;"
        "RenderDepthStencilTarget=DepthBuffer;"
        "ClearSetColor=ClearColor;"
        "ClearSetDepth=ClearDepth;"
        "Clear=Color;"
        "Clear=Depth;"
        "ScriptExternal=color;"
        "Pass=Bright;"
        "Pass=Copy;"
        "LoopByCount=BloomRepeats;"
            "Pass=BlurH;"
            "Pass=BlurV;"
        "LoopEnd=;"
        "Pass=Composite;";
> {
    pass Bright < string Script = "RenderColorTarget0=BrightTexture;" "RenderDepthStencilTarget=;" "Draw=Buffer;"; >
    {
        VertexShader = compile vs_3_0 ScreenQuadVS2(QuarterOffsets);
        PixelShader = compile ps_3_0 BrightPS();
        POST_PASS_STATES
    }
    pass Copy < string Script = "RenderColorTarget0=BlurTexture;" "Draw=Buffer;"; >
    {
        VertexShader = compile vs_3_0 ScreenQuadVS2(QuarterOffsets);
        PixelShader = compile ps_3_0 CopyPS(BrightSamplerPoint);
        POST_PASS_STATES
    }
    pass BlurH < string Script = "RenderColorTarget0=BlurTempTexture;" "Draw=Buffer;"; >
    {
        VertexShader = compile vs_3_0 ScreenQuadVS2(QuarterOffsets);
        PixelShader = compile ps_3_0 Blur5PS(BlurSamplerPoint, float2(1, 0));
        POST_PASS_STATES
    }
    pass BlurV < string Script = "RenderColorTarget0=BlurTexture;" "Draw=Buffer;"; >
    {
        VertexShader = compile vs_3_0 ScreenQuadVS2(QuarterOffsets);
        PixelShader = compile ps_3_0 Blur5PS(BlurTempSamplerPoint, float2(0, 1));
        POST_PASS_STATES
    }
    pass Composite < string Script = "RenderColorTarget0=;" "Draw=Buffer;"; >
    {
        VertexShader = compile vs_3_0 ScreenQuadVS2(FullOffsets);
        PixelShader = compile ps_3_0 CompositePS();
        POST_PASS_STATES
    }
}
