// expect: rendered   (fuzz seed 7 input 18802: anisotropic reads of missing textures took 3.4 s per 8x8 frame on llvmpipe; placeholders now have mips)
// textures_samplers.fx -- D3D9 textures and samplers (fx_2_0).
// Covers: texture, texture1D/2D/3D/CUBE with ResourceName / ResourceType annotations, a
// typed Texture2D<float4> declaration, sampler / sampler1D / sampler2D / sampler3D /
// samplerCUBE objects, sampler_state blocks (Texture = <t> and Texture = (t), filters,
// address modes, BorderColor from a constructor, LOD bias, anisotropy), the SamplerState
// keyword in place of sampler_state (allowed by the D3D9 sampler syntax), and the tex1D /
// tex2D / tex3D / texCUBE families with lod, bias, proj and grad variants.

float4x4 WorldViewProj : WorldViewProjection;

texture DiffuseTex : DIFFUSE <
    string ResourceName = "default_color.dds";
    string ResourceType = "2D";
    string UIName = "Diffuse texture";
>;
texture1D RampTex < string ResourceName = "ramp.dds"; string ResourceType = "1D"; >;
texture2D DetailTex < string ResourceName = "detail.dds"; string ResourceType = "2D"; >;
texture3D NoiseVolume < string ResourceName = "noise_volume.dds"; string ResourceType = "3D"; >;
textureCUBE EnvCube : ENVIRONMENT <
    string ResourceName = "default_reflection.dds";
    string ResourceType = "Cube";
>;
Texture2D<float4> TypedTex;

sampler DiffuseSampler = sampler_state {
    Texture = <DiffuseTex>;
    MinFilter = Linear; MagFilter = Linear; MipFilter = Linear;
    AddressU = Wrap; AddressV = Wrap;
};
sampler1D RampSampler = sampler_state {
    Texture = (RampTex);
    MinFilter = Point; MagFilter = Point; MipFilter = None;
    AddressU = Clamp;
};
sampler2D DetailSampler = sampler_state {
    texture = <DetailTex>;
    MinFilter = Anisotropic; MagFilter = Linear; MipFilter = Linear;
    MaxAnisotropy = 8;
    MipMapLodBias = -0.5;
    AddressU = Mirror; AddressV = Mirror;
};
sampler3D NoiseSampler = sampler_state {
    Texture = <NoiseVolume>;
    MinFilter = Linear; MagFilter = Linear; MipFilter = Linear;
    AddressU = Wrap; AddressV = Wrap; AddressW = Wrap;
};
samplerCUBE EnvSampler = sampler_state {
    Texture = <EnvCube>;
    MinFilter = Linear; MagFilter = Linear; MipFilter = Linear;
    AddressU = Clamp; AddressV = Clamp; AddressW = Clamp;
};
sampler2D BorderSampler = sampler_state {
    Texture = <DiffuseTex>;
    MinFilter = Point; MagFilter = Point; MipFilter = None;
    AddressU = Border; AddressV = Border;
    BorderColor = float4(0, 0, 0, 0);
};
sampler2D StateSampler = SamplerState {
    Texture = <DetailTex>;
    MinFilter = Linear; MagFilter = Linear;
    AddressU = Clamp; AddressV = Clamp;
    SRGBTexture = false;
};

struct VertexIn  { float4 Position : POSITION; float3 Normal : NORMAL; float2 UV : TEXCOORD0; };
struct VertexOut { float4 HPosition : POSITION; float2 UV : TEXCOORD0; float3 Normal : TEXCOORD1;
                   float4 ProjUV : TEXCOORD2; };
struct PixelIn   { float2 UV : TEXCOORD0; float3 Normal : TEXCOORD1; float4 ProjUV : TEXCOORD2; };

VertexOut TexVS(VertexIn IN)
{
    VertexOut OUT;
    OUT.HPosition = mul(IN.Position, WorldViewProj);
    OUT.UV = IN.UV;
    OUT.Normal = IN.Normal;
    OUT.ProjUV = float4(OUT.HPosition.xy * float2(0.5, -0.5) + 0.5 * OUT.HPosition.w,
                        OUT.HPosition.zw);
    return OUT;
}

float4 AllLookupsPS(PixelIn IN) : COLOR0
{
    float4 base   = tex2D(DiffuseSampler, IN.UV);
    float4 ramp   = tex1D(RampSampler, base.g);
    float4 detail = tex2D(DetailSampler, IN.UV * 8.0, ddx(IN.UV * 8.0), ddy(IN.UV * 8.0));
    float4 noise  = tex3D(NoiseSampler, float3(IN.UV, 0.5));
    float4 env    = texCUBE(EnvSampler, normalize(IN.Normal));
    float4 lod    = tex2Dlod(BorderSampler, float4(IN.UV, 0, 2));
    float4 bias   = tex2Dbias(DiffuseSampler, float4(IN.UV, 0, -1));
    float4 proj   = tex2Dproj(StateSampler, IN.ProjUV);
    float4 grad   = tex2Dgrad(DetailSampler, IN.UV, ddx(IN.UV), ddy(IN.UV));
    float4 more   = tex1Dlod(RampSampler, float4(base.r, 0, 0, 0))
                  + tex3Dbias(NoiseSampler, float4(IN.UV, 0.25, 1))
                  + texCUBElod(EnvSampler, float4(IN.Normal, 1))
                  + texCUBEbias(EnvSampler, float4(IN.Normal, 0.5))
                  + tex2Dgrad(BorderSampler, IN.UV, float2(0, 0), float2(0, 0));
    float4 c = base * ramp * detail + noise * 0.1 + env * 0.2;
    return c + (lod + bias + proj + grad + more) * 0.05;
}

float4 SimplePS(PixelIn IN) : COLOR0
{
    float4 c = tex2D(DiffuseSampler, IN.UV);
    c.rgb *= tex2Dproj(StateSampler, IN.ProjUV).rgb;
    return c * tex2Dbias(DetailSampler, float4(IN.UV, 0, 0.5));
}

technique AllLookups
{
    pass P0
    {
        VertexShader = compile vs_3_0 TexVS();
        PixelShader = compile ps_3_0 AllLookupsPS();
    }
}

technique Simple
{
    pass P0
    {
        VertexShader = compile vs_2_0 TexVS();
        PixelShader = compile ps_2_0 SimplePS();
    }
}
