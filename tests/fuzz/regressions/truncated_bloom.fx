// expect: X3000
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

#include "include/Quad.fxh"

#ifndef BLOOM_TARGET_FORMAT
#define BLOOM_TARGET_FORMAT A16B16G16R16F
#endif

// one more level of expansion, so that the format macro is replaced before Quad.fxh's #PixFmt
#define DECLARE_BLOOM_TEX(TexName, SampName, PixFmt) DECLARE_SIZED_QUAD_TEX(TexName, SampName, PixFmt, 0.25)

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
DECLARE_BLOOM_TEX(BrightTexture, BrightSampler, BLOOM_TARGET_FO