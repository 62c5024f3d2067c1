// normalmap.fx -- normal mapping in tangent space (the paper's section 6.1, Figures 19-20), and
// the colour texture alone for comparison (Figure 20, right).
//
// Per vertex (the paper's code): the tangent frame as the rows of a matrix, moved to world
// space and transposed, so that mul(worldVector, tangentMap) gives the vector's tangent-space
// coordinates (x along TANGENT = +u, y along BINORMAL = +v, z along NORMAL):
//     tangentMap = transpose(mul(float3x3(tangent, binormal, normal), (float3x3)matW))
//     eyeVec     = mul(vertexPos - eyePos, tangentMap)     eyePos = matVI[3].xyz
//     lightVec   = mul(lightPosition - vertexPos, tangentMap)
// Note the paper's signs: eyeVec points from the eye TO the surface, which is why the pixel
// shader hands -v (the surface-to-eye direction) to the lighting function; lightVec points
// from the surface to the light.
// Per pixel:
//     v = normalize(eyeVec); l = normalize(lightVec)
//     color = tex2D(colorMap, uv).rgb
//     n = normalize(tex2D(normalMap, uv).xyz * 2 - 1)
//     rgb = phongShading(n, l, -v, color)
// The paper expands only n.xy (its map kept z in [0, 1]); our media/normal.png stores all
// three components as n * 0.5 + 0.5 (DirectX convention: green = +v = down the image), so all
// three are expanded, and the result is renormalised (filtering shortens normals).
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
    string Script = "Technique=NormalMapping;";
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

texture colorTexture : DIFFUSE <
    string UIName = "Colour texture";
    string ResourceName = "media/brick.png";
    string ResourceType = "2D";
>;

texture normalTexture : NORMAL <
    string UIName = "Normal map (tangent space, rgb = n * 0.5 + 0.5, green = +v)";
    string ResourceName = "media/normal.png";
    string ResourceType = "2D";
>;

sampler2D colorMap = sampler_state {
    Texture = <colorTexture>;
    MinFilter = Linear; MagFilter = Linear; MipFilter = Linear;
    AddressU = Wrap; AddressV = Wrap;
};

sampler2D normalMap = sampler_state {
    Texture = <normalTexture>;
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

float4 NormalMappingPS(v2f IN) : COLOR0
{
    // View and light vectors
    float3 v = normalize(IN.eyeVec);
    float3 l = normalize(IN.lightVec);
    // Diffuse and normal textures
    float3 color = tex2D(colorMap, IN.uv).rgb;
    float3 n = tex2D(normalMap, IN.uv).xyz * 2.0 - 1.0;
    n = normalize(n);
    return float4(phongShading(n, l, -v, color), 1.0);
}

float4 TextureOnlyPS(v2f IN) : COLOR0
{
    return float4(tex2D(colorMap, IN.uv).rgb, 1.0);
}

technique NormalMapping < string Script = "Pass=p0;"; >
{
    pass p0 < string Script = "Draw=Geometry;"; >
    {
        VertexShader = compile vs_3_0 TangentSpaceVS();
        PixelShader = compile ps_3_0 NormalMappingPS();
        ZEnable = true; ZWriteEnable = true; CullMode = None;
    }
}

technique TextureOnly < string Script = "Pass=p0;"; >
{
    pass p0 < string Script = "Draw=Geometry;"; >
    {
        VertexShader = compile vs_3_0 TangentSpaceVS();
        PixelShader = compile ps_3_0 TextureOnlyPS();
        ZEnable = true; ZWriteEnable = true; CullMode = None;
    }
}
