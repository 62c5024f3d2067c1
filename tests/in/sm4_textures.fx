// sm4_textures.fx -- Direct3D 10 effect syntax (fx_4_0).
// Covers: Texture2D<float4> / Texture2D / TextureCube objects, SamplerState blocks with
// Filter and address modes, the methods Sample, SampleLevel, SampleBias, SampleGrad, Load
// (with and without an offset) and GetDimensions, SV_Position / SV_Target semantics,
// BlendState / DepthStencilState / RasterizerState blocks (indexed members, hex masks),
// a VertexShader variable from CompileShader, and technique10 passes with SetVertexShader,
// SetGeometryShader(NULL), SetPixelShader, SetBlendState, SetDepthStencilState and
// SetRasterizerState.

matrix WorldViewProj : WorldViewProjection;
float  Opacity = 0.5;

Texture2D<float4> DiffuseMap;
Texture2D         DetailMap;
TextureCube       EnvMap;

SamplerState LinearWrap { Filter = MIN_MAG_MIP_LINEAR; AddressU = Wrap; AddressV = Wrap; };
SamplerState PointClamp
{
    Filter = MIN_MAG_MIP_POINT;
    AddressU = Clamp;
    AddressV = Clamp;
    MaxLOD = 4;
};

BlendState NoBlend { BlendEnable[0] = FALSE; };
BlendState AlphaBlend
{
    AlphaToCoverageEnable = FALSE;
    BlendEnable[0] = TRUE;
    SrcBlend = SRC_ALPHA;
    DestBlend = INV_SRC_ALPHA;
    BlendOp = ADD;
    SrcBlendAlpha = ONE;
    DestBlendAlpha = ZERO;
    BlendOpAlpha = ADD;
    RenderTargetWriteMask[0] = 0x0F;
};
DepthStencilState DepthOn  { DepthEnable = TRUE; DepthWriteMask = ALL; DepthFunc = LESS_EQUAL; };
DepthStencilState DepthOff { DepthEnable = FALSE; DepthWriteMask = ZERO; };
RasterizerState   NoCull   { CullMode = NONE; FillMode = SOLID; MultisampleEnable = FALSE; };

struct VS_IN  { float3 Pos : POSITION; float3 Normal : NORMAL; float2 UV : TEXCOORD0; };
struct PS_IN  { float4 Pos : SV_Position; float3 Normal : NORMAL; float2 UV : TEXCOORD0; };

PS_IN VS(VS_IN i)
{
    PS_IN o;
    o.Pos = mul(float4(i.Pos, 1.0), WorldViewProj);
    o.Normal = i.Normal;
    o.UV = i.UV;
    return o;
}

float4 PS(PS_IN i) : SV_Target
{
    float4 c = DiffuseMap.Sample(LinearWrap, i.UV);
    float4 d = DetailMap.SampleLevel(PointClamp, i.UV * 4.0, 0);
    float4 b = DetailMap.SampleBias(LinearWrap, i.UV, -0.5);
    float4 g = DiffuseMap.SampleGrad(LinearWrap, i.UV, ddx(i.UV), ddy(i.UV));
    float3 e = EnvMap.Sample(LinearWrap, normalize(i.Normal)).rgb;

    uint width, height, levels;
    DiffuseMap.GetDimensions(0, width, height, levels);
    int3 texel = int3(i.Pos.xy, 0);
    float4 exact = DiffuseMap.Load(texel);
    float4 left  = DiffuseMap.Load(texel, int2(-1, 0));
    float texelArea = 1.0 / (float(width) * float(height));

    float3 rgb = c.rgb * d.rgb + e * 0.25 + (exact.rgb - left.rgb) * texelArea;
    return float4(rgb + (b.rgb + g.rgb) * 0.1, c.a * (float)levels / max((float)levels, 1.0));
}

float4 FadePS(PS_IN i) : SV_Target
{
    float4 c = DiffuseMap.Sample(LinearWrap, i.UV);
    return float4(c.rgb, c.a * Opacity);
}

VertexShader CompiledVS = CompileShader(vs_4_0, VS());

technique10 Textured
{
    pass P0
    {
        SetVertexShader(CompileShader(vs_4_0, VS()));
        SetGeometryShader(NULL);
        SetPixelShader(CompileShader(ps_4_0, PS()));
        SetBlendState(NoBlend, float4(0.0f, 0.0f, 0.0f, 0.0f), 0xFFFFFFFF);
        SetDepthStencilState(DepthOn, 0);
        SetRasterizerState(NoCull);
    }
}

technique10 Faded
{
    pass Fade
    {
        SetVertexShader(CompiledVS);
        SetGeometryShader(NULL);
        SetPixelShader(CompileShader(ps_4_0, FadePS()));
        SetBlendState(AlphaBlend, float4(0, 0, 0, 0), 0xFFFFFFFF);
        SetDepthStencilState(DepthOff, 0);
        SetRasterizerState(NoCull);
    }
}
