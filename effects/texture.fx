// texture.fx -- texture mapping through a sampler (EFFECTS.md section 5, the paper's Fig. 10).
// A texture is a function T(s, t) -> RGBA (Eq. 4), declared as a `texture` parameter and read
// through a sampler whose sampler_state says how texels are filtered and addressed. The two
// techniques read the same texture, at the mesh's TEXCOORD0, through two sampler states:
//     Point   MinFilter = MagFilter = Point, MipFilter = None: no filtering at all, the nearest
//             texel (blocky when magnified, aliasing -- moire -- when minified);
//     Linear  MinFilter = MagFilter = MipFilter = Linear: bilinear within a mip level and
//             linear between levels (trilinear): smooth edges, grey instead of moire far away.
//     color = tex2D(sampler, UV)
// The default texture is media/checker.png, a high-frequency black/white checker (8 x 8-texel
// squares), where the two filters differ most. Both samplers wrap in u and v.

float Script : STANDARDSGLOBAL <
    string UIWidget = "none";
    string ScriptClass = "object";
    string ScriptOrder = "standard";
    string ScriptOutput = "color";
    string Script = "Technique=Point;";
> = 0.8;

float4x4 matWVP : WorldViewProjection < string UIWidget = "None"; >;

texture tex1 : DIFFUSE <
    string ResourceName = "media/checker.png";
    string ResourceType = "2D";
    string UIName = "Texture";
>;

// Fig. 10 a): no filtering
sampler2D tex1PointSampler = sampler_state {
    Texture = <tex1>;
    MinFilter = Point; MagFilter = Point; MipFilter = None;
    AddressU = Wrap; AddressV = Wrap;
};

// Fig. 10 b): linear filtering (the paper's sampler)
sampler2D tex1LinearSampler = sampler_state {
    Texture = <tex1>;
    MinFilter = Linear; MagFilter = Linear; MipFilter = Linear;
    AddressU = Wrap; AddressV = Wrap;
};

struct a2v
{
    float4 position : POSITION;
    float2 UV       : TEXCOORD0;
};

struct vertex2fragment
{
    float4 hposition : POSITION;
    float2 UV        : TEXCOORD0;
};

vertex2fragment TextureVS(a2v IN)
{
    vertex2fragment OUT;
    OUT.hposition = mul(IN.position, matWVP);
    OUT.UV = IN.UV;
    return OUT;
}

float4 PointPS(vertex2fragment IN) : COLOR0
{
    return tex2D(tex1PointSampler, IN.UV);
}

float4 LinearPS(vertex2fragment IN) : COLOR0
{
    return tex2D(tex1LinearSampler, IN.UV);
}

technique Point < string Script = "Pass=p0;"; >
{
    pass p0 < string Script = "Draw=Geometry;"; >
    {
        VertexShader = compile vs_2_0 TextureVS();
        PixelShader = compile ps_2_0 PointPS();
        ZEnable = true; ZWriteEnable = true; CullMode = None;
    }
}

technique Linear < string Script = "Pass=p0;"; >
{
    pass p0 < string Script = "Draw=Geometry;"; >
    {
        VertexShader = compile vs_2_0 TextureVS();
        PixelShader = compile ps_2_0 LinearPS();
        ZEnable = true; ZWriteEnable = true; CullMode = None;
    }
}
