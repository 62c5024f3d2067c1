// multitexture.fx -- multitexturing (EFFECTS.md section 5, the paper's Eq. 5, Eq. 6, Fig. 11).
// Several textures read at the same coordinate and combined per pixel. Three textures, the
// paper's terrain example: tex1 = terrain (grass and earth, alpha 1), tex2 = a road (alpha 1 on
// the road, 0 elsewhere), tex3 = an inaccessible area of the map (alpha marks the area).
//
// Terrain      Eq. 6, the alpha-compositing recurrence
//                  MT_1 = T_1,   MT_n = T_n * a(T_n) + MT_(n-1) * (1 - a(T_n))
//              a convex combination, so it is a lerp (the paper's pixel shader):
//                  r = lerp(t1, t2, t2.a);  r = lerp(r, t3, t3.a);  return float4(r.rgb, t1.a);
// WeightedSum  Eq. 5, a fixed weighted sum
//                  MT(coord) = sum_i T_i(coord) * alpha_i
//              with the weights alpha1..alpha3 as UI parameters (defaults sum to 1, so the
//              result stays in range); rgb = sum, alpha = t1.a as in Terrain.
// All three samplers filter linearly (trilinear with mips) and wrap.

float Script : STANDARDSGLOBAL <
    string UIWidget = "none";
    string ScriptClass = "object";
    string ScriptOrder = "standard";
    string ScriptOutput = "color";
    string Script = "Technique=Terrain;";
> = 0.8;

float4x4 matWVP : WorldViewProjection < string UIWidget = "None"; >;

texture tex1 : DIFFUSE <
    string ResourceName = "media/terrain.png";
    string ResourceType = "2D";
    string UIName = "Terrain (tex1)";
>;

texture tex2 <
    string ResourceName = "media/road.png";
    string ResourceType = "2D";
    string UIName = "Road (tex2)";
>;

texture tex3 <
    string ResourceName = "media/mask.png";
    string ResourceType = "2D";
    string UIName = "Inaccessible area (tex3)";
>;

float alpha1 <
    string UIName = "Weight of tex1 (Eq. 5)"; string UIWidget = "Slider";
    float UIMin = 0.0; float UIMax = 1.0; float UIStep = 0.01;
> = 0.6;

float alpha2 <
    string UIName = "Weight of tex2 (Eq. 5)"; string UIWidget = "Slider";
    float UIMin = 0.0; float UIMax = 1.0; float UIStep = 0.01;
> = 0.25;

float alpha3 <
    string UIName = "Weight of tex3 (Eq. 5)"; string UIWidget = "Slider";
    float UIMin = 0.0; float UIMax = 1.0; float UIStep = 0.01;
> = 0.15;

sampler2D tex1Sampler = sampler_state {
    Texture = <tex1>;
    MinFilter = Linear; MipFilter = Linear; MagFilter = Linear;
    AddressU = Wrap; AddressV = Wrap;
};

sampler2D tex2Sampler = sampler_state {
    Texture = <tex2>;
    MinFilter = Linear; MipFilter = Linear; MagFilter = Linear;
    AddressU = Wrap; AddressV = Wrap;
};

sampler2D tex3Sampler = sampler_state {
    Texture = <tex3>;
    MinFilter = Linear; MipFilter = Linear; MagFilter = Linear;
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

vertex2fragment MultitextureVS(a2v IN)
{
    vertex2fragment OUT;
    OUT.hposition = mul(IN.position, matWVP);
    OUT.UV = IN.UV;
    return OUT;
}

// Eq. 6
float4 TerrainPS(vertex2fragment IN) : COLOR0
{
    // read the 3 texels
    float4 texel1 = tex2D(tex1Sampler, IN.UV);
    float4 texel2 = tex2D(tex2Sampler, IN.UV);
    float4 texel3 = tex2D(tex3Sampler, IN.UV);
    // combine them by their alpha channels
    float4 result = lerp(texel1, texel2, texel2.a);
    result = lerp(result, texel3, texel3.a);
    return float4(result.rgb, texel1.a);
}

// Eq. 5
float4 WeightedSumPS(vertex2fragment IN) : COLOR0
{
    float4 texel1 = tex2D(tex1Sampler, IN.UV);
    float4 texel2 = tex2D(tex2Sampler, IN.UV);
    float4 texel3 = tex2D(tex3Sampler, IN.UV);
    float3 result = texel1.rgb * alpha1 + texel2.rgb * alpha2 + texel3.rgb * alpha3;
    return float4(result, texel1.a);
}

technique Terrain < string Script = "Pass=p0;"; >
{
    pass p0 < string Script = "Draw=Geometry;"; >
    {
        VertexShader = compile vs_2_0 MultitextureVS();
        PixelShader = compile ps_2_0 TerrainPS();
        ZEnable = true; ZWriteEnable = true; CullMode = None;
    }
}

technique WeightedSum < string Script = "Pass=p0;"; >
{
    pass p0 < string Script = "Draw=Geometry;"; >
    {
        VertexShader = compile vs_2_0 MultitextureVS();
        PixelShader = compile ps_2_0 WeightedSumPS();
        ZEnable = true; ZWriteEnable = true; CullMode = None;
    }
}
