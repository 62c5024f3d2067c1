// techniques_d3d9.fx -- D3D9 techniques, passes and render states (fx_2_0).
// Covers: several techniques, technique and pass annotations, VertexShader/PixelShader =
// compile <profile> f(args), PixelShader = NULL, shader variables (vertexshader v = compile
// ...) used as VertexShader = (v), uniform compile arguments (a sampler and an int literal)
// feeding an unrolled loop, and many D3D9 render states: depth, culling, fill mode, alpha
// blending with blend op, colour write mask with | flags, alpha test, stencil, and indexed
// fixed-function texture-stage states.

float4x4 WorldViewProj : WorldViewProjection;
float2 ViewportSize : VIEWPORTPIXELSIZE < string UIWidget = "None"; >;
float4 TintColor < string UIWidget = "Color"; > = { 1, 1, 1, 0.5 };

texture SceneTex : DIFFUSE < string ResourceName = "default_color.dds"; >;
sampler2D gSceneSampler = sampler_state {
    Texture = <SceneTex>;
    MinFilter = Linear; MagFilter = Linear; MipFilter = Linear;
    AddressU = Clamp; AddressV = Clamp;
};

struct VertexOut { float4 HPosition : POSITION; float2 UV : TEXCOORD0; float4 Color : COLOR0; };

VertexOut TransformVS(float4 Position : POSITION, float2 UV : TEXCOORD0)
{
    VertexOut OUT;
    OUT.HPosition = mul(Position, WorldViewProj);
    OUT.UV = UV;
    OUT.Color = TintColor;
    return OUT;
}

float4 TintPS(float2 UV : TEXCOORD0, float4 Color : COLOR0) : COLOR0
{
    return tex2D(gSceneSampler, UV) * Color;
}

float4 PS_Blur(float2 UV : TEXCOORD0, uniform sampler2D src, uniform int taps) : COLOR0
{
    float2 texel = float2(1.0 / ViewportSize.x, 0.0);
    float4 sum = 0;
    for (int i = 0; i < taps; i++)
        sum += tex2D(src, UV + texel * (float)(i - taps / 2));
    return sum / (float)taps;
}

vertexshader vsTransform = compile vs_3_0 TransformVS();
pixelshader psTint = compile ps_3_0 TintPS();

technique Opaque < string Description = "depth-tested, culled, opaque"; >
{
    pass P0 < string UIName = "main"; >
    {
        VertexShader = compile vs_2_0 TransformVS();
        PixelShader = compile ps_2_0 TintPS();
        ZEnable = true;
        ZWriteEnable = true;
        ZFunc = LessEqual;
        CullMode = CCW;
        FillMode = Solid;
        AlphaBlendEnable = false;
        AlphaTestEnable = false;
        StencilEnable = false;
    }
}

technique Transparent < bool Transparent = true; int Order = 2; >
{
    pass Blend
    {
        VertexShader = (vsTransform);
        PixelShader = (psTint);
        ZEnable = true;
        ZWriteEnable = false;
        CullMode = None;
        AlphaBlendEnable = TRUE;
        BlendOp = Add;
        SrcBlend = SrcAlpha;
        DestBlend = InvSrcAlpha;
        ColorWriteEnable = RED | GREEN | BLUE;
    }
    pass Cutout
    {
        VertexShader = (vsTransform);
        PixelShader = compile ps_3_0 TintPS();
        AlphaTestEnable = true;
        AlphaFunc = Greater;
        AlphaRef = 128;
        AlphaBlendEnable = false;
        ColorWriteEnable = RED | GREEN | BLUE | ALPHA;
        StencilEnable = true;
        StencilFunc = Always;
        StencilPass = Replace;
        StencilRef = 1; StencilMask = 0xFFFFFFFF; StencilWriteMask = 0xFF;
    }
}

technique Blur7
{
    pass Horizontal
    {
        VertexShader = compile vs_2_0 TransformVS();
        PixelShader = compile ps_2_0 PS_Blur(gSceneSampler, 7);
        ZEnable = false; ZWriteEnable = false; CullMode = None;
    }
}

technique FixedFunction
{
    pass P0
    {
        VertexShader = compile vs_2_0 TransformVS();
        PixelShader = NULL;
        Texture[0] = <SceneTex>;
        ColorOp[0] = Modulate; ColorArg1[0] = Texture; ColorArg2[0] = Diffuse;
        AlphaOp[0] = SelectArg1; AlphaArg1[0] = Diffuse;
        ColorOp[1] = Disable;
        MinFilter[0] = Linear; MagFilter[0] = Linear;
        Lighting = false;
    }
}
