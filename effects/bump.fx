// bump.fx -- bump mapping [Blinn 78] from a height map, lit in tangent space (the paper's
// section 6.1, Figures 17-19): the normal is perturbed per pixel from the height map's
// neighbours instead of being read from a normal map.
//
// Per vertex, as the paper's normal-mapping code (see normalmap.fx):
//     tangentMap = transpose(mul(float3x3(tangent, binormal, normal), (float3x3)matW))
//     eyeVec     = mul(vertexPos - eyePos, tangentMap)     (eye -> surface, the paper's sign)
//     lightVec   = mul(lightPosition - vertexPos, tangentMap)
// Per pixel, with texel = 1 / HeightMapSize and h(uv) the height map's red channel:
//     h0 = h(uv), hu = h(uv + float2(texel, 0)), hv = h(uv + float2(0, texel))
//     n  = normalize(float3(-(hu - h0) * BumpScale, -(hv - h0) * BumpScale, 1))
// i.e. the normal of the tangent-space surface (u, v, BumpScale * texel * h(u, v)) from forward
// differences along +u (TANGENT) and +v (BINORMAL, down the image): a height rising toward +u
// tilts n toward -u. BumpScale is the slope given by a height step of 1 over one texel.
//     v = normalize(eyeVec); l = normalize(lightVec); color = tex2D(colorMap, uv).rgb
//     rgb = phongShading(n, l, -v, color)
// phongShading is the Phong model of phong.fx (section 4, Eq. 1-3) with the texture colour as
// the material colour:
//     rgb = spec*Ks*lightColor + color*(ambientLightColor + diff*Kd*lightColor)
//     diff = saturate(N.L), spec = saturate(V.R)^shininess, R = reflect(-L, N); a = 1.
// Texture coordinates are TEXCOORD0 * UVTile (the textures repeat UVTile times over the mesh).

float Script : STANDARDSGLOBAL <
    string UIWidget = "none";
    string ScriptClass = "object";
    string ScriptOrder = "standard";
    string ScriptOutput = "color";
    string Script = "Technique=BumpMapping;";
> = 0.8;

float4x4 matW   : World               < string UIWidget = "None"; >;
float4x4 matVI  : ViewInverse         < string UIWidget = "None"; >;
float4x4 matWVP : WorldViewProjection < string UIWidget = "None"; >;

float3 ambientLightColor : Ambient <
    string UIName = "Ambient light"; string UIWidget = "Color";
    float UIMin = 0.0; float UIMax = 1.0;
> = { 0.1, 0.1, 0.1 };

float3 lightPosition : Position <
    string UIName = "Light position";
    string Object = "PointLight0";
    string Space = "World";
> = { -10.0, 10.0, -10.0 };

float3 lightColor : Diffuse <
    string UIName = "Light colour"; string UIWidget = "Color";
    float UIMin = 0.0; float UIMax = 1.0;
> = { 1.0, 1.0, 1.0 };

float materialKd <
    string UIName = "Diffuse (Kd)"; string UIWidget = "Slider";
    float UIMin = 0.0; float UIMax = 1.0; float UIStep = 0.01;
> = 0.9;

float materialKs <
    string UIName = "Specular (Ks)"; string UIWidget = "Slider";
    float UIMin = 0.0; float UIMax = 1.0; float UIStep = 0.01;
> = 0.4;

float materialShininess <
    string UIName = "Shininess"; string UIWidget = "Slider";
    float UIMin = 1.0; float UIMax = 128.0; float UIStep = 1.0;
> = 24.0;

float2 UVTile <
    string UIName = "Texture tiling (u, v)"; string UIWidget = "Slider";
    float UIMin = 0.25; float UIMax = 16.0; float UIStep = 0.25;
> = { 4.0, 2.0 };

float BumpScale <
    string UIName = "Bump scale (slope per texel of height)"; string UIWidget = "Slider";
    float UIMin = 0.0; float UIMax = 64.0; float UIStep = 0.5;
> = 6.0;

float HeightMapSize <
    string UIName = "Height map size (texels)"; string UIWidget = "Slider";
    float UIMin = 16.0; float UIMax = 4096.0; float UIStep = 16.0;
> = 256.0;

texture colorTexture : DIFFUSE <
    string UIName = "Colour texture";
    string ResourceName = "media/brick.png";
    string ResourceType = "2D";
>;

texture heightTexture <
    string UIName = "Height map (red channel, 1 = high)";
    string ResourceName = "media/height.png";
    string ResourceType = "2D";
>;

sampler2D colorMap = sampler_state {
    Texture = <colorTexture>;
    MinFilter = Linear; MagFilter = Linear; MipFilter = Linear;
    AddressU = Wrap; AddressV = Wrap;
};

sampler2D heightMap = sampler_state {
    Texture = <heightTexture>;
    MinFilter = Linear; MagFilter = Linear; MipFilter = Linear;
    AddressU = Wrap; AddressV = Wrap;
};

struct a2v
{
    float4 position : POSITION;
    float3 normal   : NORMAL;
    float2 uv       : TEXCOORD0;
    float3 tangent  : TANGENT;
    float3 binormal : BINORMAL;
};

struct v2f
{
    float4 hposition : POSITION;
    float2 uv        : TEXCOORD0;
    float3 eyeVec    : TEXCOORD1;   // tangent space, eye -> surface (the paper's sign)
    float3 lightVec  : TEXCOORD2;   // tangent space, surface -> light
};

// Phong (section 4): n, l, v unit; v points from the surface to the eye.
float3 phongShading(float3 n, float3 l, float3 v, float3 color)
{
    float3 r = reflect(-l, n);
    float diff = saturate(dot(n, l));
    float spec = pow(saturate(dot(v, r)), materialShininess);
    return spec * materialKs * lightColor
         + color * (ambientLightColor + diff * materialKd * lightColor);
}

v2f TangentSpaceVS(a2v IN)
{
    v2f OUT;
    OUT.hposition = mul(IN.position, matWVP);
    OUT.uv = IN.uv * UVTile;
    // Tangent space (tangent, binormal, normal)
    float3x3 tangentMap = float3x3(IN.tangent, IN.binormal, IN.normal);
    tangentMap = transpose(mul(tangentMap, (float3x3)matW));
    // View and light vectors
    float3 vertexPos = mul(IN.position, matW).xyz;
    float3 eyeVec = vertexPos - matVI[3].xyz;
    OUT.eyeVec = mul(eyeVec, tangentMap);
    float3 lightVec = lightPosition - vertexPos;
    OUT.lightVec = mul(lightVec, tangentMap);
    return OUT;
}

float4 BumpMappingPS(v2f IN) : COLOR0
{
    // View and light vectors
    float3 v = normalize(IN.eyeVec);
    float3 l = normalize(IN.lightVec);
    // The perturbed normal from the height map's neighbours
    float texel = 1.0 / HeightMapSize;
    float h0 = tex2D(heightMap, IN.uv).r;
    float hu = tex2D(heightMap, IN.uv + float2(texel, 0.0)).r;
    float hv = tex2D(heightMap, IN.uv + float2(0.0, texel)).r;
    float3 n = normalize(float3(-(hu - h0) * BumpScale, -(hv - h0) * BumpScale, 1.0));
    float3 color = tex2D(colorMap, IN.uv).rgb;
    return float4(phongShading(n, l, -v, color), 1.0);
}

technique BumpMapping < string Script = "Pass=p0;"; >
{
    pass p0 < string Script = "Draw=Geometry;"; >
    {
        VertexShader = compile vs_3_0 TangentSpaceVS();
        PixelShader = compile ps_3_0 BumpMappingPS();
        ZEnable = true; ZWriteEnable = true; CullMode = None;
    }
}
