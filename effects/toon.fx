// toon.fx -- cartoon (toon) rendering, EFFECTS.md section 8.2 (the paper's Fig. 32-34).
//
// Quantised lighting (Fig. 32, 33). The per-pixel lighting of phong.fx (section 4: N, L, V in
// view space, one point light) is cut into a few flat tones:
//     d    = saturate(N.L)
//     k    = min(floor(d * n), n - 1)                     the tone index, 0 .. n-1 (n tones)
//     tone = n > 1 ? lerp(ShadowTone, 1, k / (n - 1)) : 1
// so n = 2 maps the lighting to 0.7 below N.L = 0.5 and to 1.0 above it (Fig. 33, ShadowTone =
// 0.7), n = 3 gives 0.7 / 0.85 / 1.0 with boundaries at N.L = 1/3 and 2/3, and n = 1 is one
// flat colour (Fig. 32, "1 tone"). The specular term is quantised too, to a hard-edged
// highlight: hi = step(SpecularThreshold, saturate(N.H)^shininess), H = normalize(L + V).
//     rgb = materialColor * lightColor * tone + materialKs * lightColor * hi,   a = 1
// Toon1 / Toon2 / Toon3 fix n through a `uniform` compile argument; ToonEdges takes the
// parameter Tones.
//
// ToonEdges (Fig. 34), three steps driven by the technique Script:
//  1. Geometry (Draw=Geometry, three render targets at once, MRT):
//       NormalTexture  the view-space normal, rgb = normalize(N) * 0.5 + 0.5   (16F)
//       DepthTexture   the linear view depth z_view / DepthRange in rgb          (32F)
//       ToneTexture    the quantised lighting above                              (RGBA8)
//     cleared first to: normal (0, 0, -1) (encoded 0.5, 0.5, 0), depth 1 (nothing nearer than
//     DepthRange), tone = BackgroundColor.
//  2. Edges (Draw=Buffer): the Sobel operator on both maps, at texel centres, point sampling,
//     clamped at the border,
//         Gx = [-1 0 1; -2 0 2; -1 0 1] * f,   Gy = [-1 -2 -1; 0 0 0; 1 2 1] * f
//         gN = sqrt(|Gx(n)|^2 + |Gy(n)|^2) over the decoded normal n = rgb * 2 - 1 (a vector)
//         gD = sqrt(Gx(d)^2 + Gy(d)^2) over the depth map d
//         edge = max(step(NormalEdgeThreshold, gN), step(DepthEdgeThreshold, gD))   (0 or 1)
//     into EdgeTexture (rgb = edge).
//  3. Composite (Draw=Buffer, the default target): rgb = tone * (1 - edge): black outlines.

#include <include\\Quad.fxh>

float Script : STANDARDSGLOBAL <
    string UIWidget = "none";
    string ScriptClass = "object";
    string ScriptOrder = "standard";
    string ScriptOutput = "color";
    string Script = "Technique=ToonEdges;";
> = 0.8;

float4x4 matW   : World               < string UIWidget = "None"; >;
float4x4 matV   : View                < string UIWidget = "None"; >;
float4x4 matVI  : ViewInverse         < string UIWidget = "None"; >;
float4x4 matWV  : WorldView           < string UIWidget = "None"; >;
float4x4 matWVP : WorldViewProjection < string UIWidget = "None"; >;
float2 ViewportPixelSize : VIEWPORTPIXELSIZE < string UIName = "Screen size"; string UIWidget = "None"; >;

float3 lightPosition : Position <
    string UIName = "Light position";
    string Object = "PointLight0";
    string Space = "World";
> = { -10.0, 10.0, -10.0 };

float3 lightColor : Diffuse < string UIName = "Light colour"; string UIWidget = "Color"; >
    = { 1.0, 1.0, 1.0 };

float3 materialColor < string UIName = "Material colour"; string UIWidget = "Color"; >
    = { 0.95, 0.55, 0.15 };

float Tones <
    string UIName = "Tones (ToonEdges)"; string UIWidget = "Slider";
    float UIMin = 1.0; float UIMax = 8.0; float UIStep = 1.0;
> = 3.0;

float ShadowTone <
    string UIName = "Darkest tone"; string UIWidget = "Slider";
    float UIMin = 0.0; float UIMax = 1.0; float UIStep = 0.01;
> = 0.7;

float materialKs <
    string UIName = "Highlight (Ks)"; string UIWidget = "Slider";
    float UIMin = 0.0; float UIMax = 1.0; float UIStep = 0.01;
> = 0.4;

float materialShininess <
    string UIName = "Shininess"; string UIWidget = "Slider";
    float UIMin = 1.0; float UIMax = 128.0; float UIStep = 1.0;
> = 32.0;

float SpecularThreshold <
    string UIName = "Highlight threshold"; string UIWidget = "Slider";
    float UIMin = 0.0; float UIMax = 1.0; float UIStep = 0.01;
> = 0.5;

float DepthRange <
    string UIName = "Depth range (depth map = z / range)"; string UIWidget = "Slider";
    float UIMin = 0.1; float UIMax = 100.0; float UIStep = 0.1;
> = 10.0;

float NormalEdgeThreshold <
    string UIName = "Normal edge threshold"; string UIWidget = "Slider";
    float UIMin = 0.0; float UIMax = 8.0; float UIStep = 0.01;
> = 1.0;

float DepthEdgeThreshold <
    string UIName = "Depth edge threshold"; string UIWidget = "Slider";
    float UIMin = 0.0; float UIMax = 1.0; float UIStep = 0.001;
> = 0.1;

float4 BackgroundColor < string UIName = "Background"; string UIWidget = "Color"; >
    = { 1.0, 1.0, 1.0, 1.0 };
float4 NormalClear < string UIWidget = "None"; > = { 0.5, 0.5, 0.0, 1.0 };
float4 DepthClear < string UIWidget = "None"; > = { 1.0, 1.0, 1.0, 1.0 };
float ClearDepth < string UIWidget = "None"; > = 1.0;

DECLARE_QUAD_TEX(NormalTexture, NormalSampler, A16B16G16R16F)
DECLARE_QUAD_TEX(DepthTexture, DepthSampler, A32B32G32R32F)
DECLARE_QUAD_TEX(ToneTexture, ToneSampler, A8R8G8B8)
DECLARE_QUAD_TEX(EdgeTexture, EdgeSampler, A8R8G8B8)
DECLARE_QUAD_DEPTH_BUFFER(SceneDepth, D24S8)

static float2 TexelSize = 1.0 / ViewportPixelSize;

struct a2v { float4 position : POSITION; float4 normal : NORMAL; };

struct v2f
{
    float4 hposition : POSITION;
    float3 normal    : TEXCOORD1;
    float3 lightVec  : TEXCOORD2;
    float3 eyeVec    : TEXCOORD3;
    float  viewDepth : TEXCOORD4;
};

struct ToonTargets
{
    float4 normal : COLOR0;
    float4 depth  : COLOR1;
    float4 tone   : COLOR2;
};

v2f ToonVS(a2v IN)
{
    v2f OUT;
    OUT.hposition = mul(IN.position, matWVP);
    OUT.normal = mul(IN.normal.xyz, (float3x3)matWV);
    float3 worldPos = mul(IN.position, matW).xyz;
    float3 eyePos = matVI[3].xyz;
    OUT.eyeVec = mul(eyePos - worldPos, (float3x3)matV);
    OUT.lightVec = mul(lightPosition - worldPos, (float3x3)matV);
    OUT.viewDepth = mul(IN.position, matWV).z;
    return OUT;
}

// The tone of a lighting value d in [0, 1] with n tones (n rounded, at least 1).
float ToneOf(float d, float tones)
{
    float n = max(floor(tones + 0.5), 1.0);
    float k = min(floor(saturate(d) * n), n - 1.0);
    return (n > 1.0) ? lerp(ShadowTone, 1.0, k / max(n - 1.0, 1.0)) : 1.0;
}

float3 ToonShade(v2f IN, float tones)
{
    float3 N = normalize(IN.normal);
    float3 L = normalize(IN.lightVec);
    float3 V = normalize(IN.eyeVec);
    float3 H = normalize(L + V);
    float tone = ToneOf(saturate(dot(N, L)), tones);
    float hi = step(SpecularThreshold, pow(saturate(dot(N, H)), materialShininess));
    return materialColor * lightColor * tone + materialKs * lightColor * hi;
}

float4 ToonPS(v2f IN, uniform float tones) : COLOR0
{
    return float4(ToonShade(IN, tones), 1.0);
}

ToonTargets ToonMapsPS(v2f IN)
{
    ToonTargets OUT;
    OUT.normal = float4(normalize(IN.normal) * 0.5 + 0.5, 1.0);
    float d = IN.viewDepth / DepthRange;
    OUT.depth = float4(d, d, d, 1.0);
    OUT.tone = float4(ToonShade(IN, Tones), 1.0);
    return OUT;
}

float3 NormalAt(float2 uv, float dx, float dy)
{
    return tex2D(NormalSamplerPoint, uv + TexelSize * float2(dx, dy)).xyz * 2.0 - 1.0;
}

float DepthAt(float2 uv, float dx, float dy)
{
    return tex2D(DepthSamplerPoint, uv + TexelSize * float2(dx, dy)).x;
}

float4 EdgePS(float2 UV : TEXCOORD0) : COLOR0
{
    float3 n00 = NormalAt(UV, -1, -1), n10 = NormalAt(UV, 0, -1), n20 = NormalAt(UV, 1, -1);
    float3 n01 = NormalAt(UV, -1,  0),                            n21 = NormalAt(UV, 1,  0);
    float3 n02 = NormalAt(UV, -1,  1), n12 = NormalAt(UV, 0,  1), n22 = NormalAt(UV, 1,  1);
    float3 ngx = (n20 + 2.0 * n21 + n22) - (n00 + 2.0 * n01 + n02);
    float3 ngy = (n02 + 2.0 * n12 + n22) - (n00 + 2.0 * n10 + n20);
    float gN = sqrt(dot(ngx, ngx) + dot(ngy, ngy));

    float d00 = DepthAt(UV, -1, -1), d10 = DepthAt(UV, 0, -1), d20 = DepthAt(UV, 1, -1);
    float d01 = DepthAt(UV, -1,  0),                           d21 = DepthAt(UV, 1,  0);
    float d02 = DepthAt(UV, -1,  1), d12 = DepthAt(UV, 0,  1), d22 = DepthAt(UV, 1,  1);
    float dgx = (d20 + 2.0 * d21 + d22) - (d00 + 2.0 * d01 + d02);
    float dgy = (d02 + 2.0 * d12 + d22) - (d00 + 2.0 * d10 + d20);
    float gD = sqrt(dgx * dgx + dgy * dgy);

    float edge = max(step(NormalEdgeThreshold, gN), step(DepthEdgeThreshold, gD));
    return float4(edge, edge, edge, 1.0);
}

float4 CompositePS(float2 UV : TEXCOORD0) : COLOR0
{
    float3 tone = tex2D(ToneSamplerPoint, UV).rgb;
    float edge = tex2D(EdgeSamplerPoint, UV).r;
    return float4(tone * (1.0 - edge), 1.0);
}

technique Toon1 < string Script = "Pass=p0;"; >
{
    pass p0 < string Script = "Draw=Geometry;"; >
    {
        VertexShader = compile vs_3_0 ToonVS();
        PixelShader = compile ps_3_0 ToonPS(1.0);
        ZEnable = true; ZWriteEnable = true; CullMode = None;
    }
}

technique Toon2 < string Script = "Pass=p0;"; >
{
    pass p0 < string Script = "Draw=Geometry;"; >
    {
        VertexShader = compile vs_3_0 ToonVS();
        PixelShader = compile ps_3_0 ToonPS(2.0);
        ZEnable = true; ZWriteEnable = true; CullMode = None;
    }
}

technique Toon3 < string Script = "Pass=p0;"; >
{
    pass p0 < string Script = "Draw=Geometry;"; >
    {
        VertexShader = compile vs_3_0 ToonVS();
        PixelShader = compile ps_3_0 ToonPS(3.0);
        ZEnable = true; ZWriteEnable = true; CullMode = None;
    }
}

technique ToonEdges <
    string Script =
        "RenderColorTarget0=NormalTexture;"
        "RenderDepthStencilTarget=SceneDepth;"
        "ClearSetColor=NormalClear;"
        "ClearSetDepth=ClearDepth;"
        "Clear=Color;"
        "Clear=Depth;"
        "RenderColorTarget0=DepthTexture;"
        "ClearSetColor=DepthClear;"
        "Clear=Color;"
        "RenderColorTarget0=ToneTexture;"
        "ClearSetColor=BackgroundColor;"
        "Clear=Color;"
        "Pass=Maps;"
        "Pass=Edges;"
        "Pass=Composite;";
> {
    pass Maps <
        string Script =
            "RenderColorTarget0=NormalTexture;"
            "RenderColorTarget1=DepthTexture;"
            "RenderColorTarget2=ToneTexture;"
            "RenderDepthStencilTarget=SceneDepth;"
            "Draw=Geometry;";
    > {
        VertexShader = compile vs_3_0 ToonVS();
        PixelShader = compile ps_3_0 ToonMapsPS();
        ZEnable = true; ZWriteEnable = true; CullMode = None; AlphaBlendEnable = false;
    }
    pass Edges <
        string Script =
            "RenderColorTarget0=EdgeTexture;"
            "RenderColorTarget1=;"
            "RenderColorTarget2=;"
            "RenderDepthStencilTarget=;"
            "Draw=Buffer;";
    > {
        VertexShader = compile vs_3_0 ScreenQuadVS2(QUAD_TEXEL_OFFSET * TexelSize);
        PixelShader = compile ps_3_0 EdgePS();
        ZEnable = false; ZWriteEnable = false; CullMode = None;
    }
    pass Composite < string Script = "RenderColorTarget0=;" "Draw=Buffer;"; >
    {
        VertexShader = compile vs_3_0 ScreenQuadVS2(QUAD_TEXEL_OFFSET * TexelSize);
        PixelShader = compile ps_3_0 CompositePS();
        ZEnable = false; ZWriteEnable = false; CullMode = None;
    }
}
