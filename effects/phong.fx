// phong.fx -- per-pixel Phong lighting (the paper's effect "Lighting", EFFECTS.md section 4),
// with a Blinn-Phong variant as a second technique.
// Globals are bound by semantic; one point light, positioned in world space. The vertex
// shader moves the normal, the light vector and the eye vector to view space; the pixel
// shader evaluates
//     rgb = spec*Ks*lightColor + materialColor*(ambientLightColor + diff*Kd*lightColor)
// with diff = saturate(N.L) and spec = saturate(V.R)^shininess, R = reflect(-L, N)
// (Phong) or spec = saturate(N.H)^shininess, H = normalize(L + V) (Blinn-Phong); a = 1.
// Normals and directions use the matrices' upper 3x3, so NORMAL's w (0 or 1) does not matter.

float Script : STANDARDSGLOBAL <
    string UIWidget = "none";
    string ScriptClass = "object";
    string ScriptOrder = "standard";
    string ScriptOutput = "color";
    string Script = "Technique=Phong;";
> = 0.8;

float4x4 matW   : World               < string UIWidget = "None"; >;
float4x4 matV   : View                < string UIWidget = "None"; >;
float4x4 matVI  : ViewInverse         < string UIWidget = "None"; >;
float4x4 matWV  : WorldView           < string UIWidget = "None"; >;
float4x4 matWVP : WorldViewProjection < string UIWidget = "None"; >;

float3 ambientLightColor : Ambient < string UIName = "Ambient light"; string UIWidget = "Color"; >
    = { 0.1, 0.1, 0.1 };

float3 lightPosition : Position <
    string UIName = "Light position";
    string Object = "PointLight0";
    string Space = "World";
> = { -10.0, 10.0, -10.0 };

float3 lightColor : Diffuse < string UIName = "Light colour"; string UIWidget = "Color"; >
    = { 1.0, 1.0, 1.0 };

float3 materialColor < string UIName = "Material colour"; string UIWidget = "Color"; >
    = { 0.8, 0.3, 0.2 };

float materialKd <
    string UIName = "Diffuse (Kd)"; string UIWidget = "Slider";
    float UIMin = 0.0; float UIMax = 1.0; float UIStep = 0.01;
> = 0.8;

float materialKs <
    string UIName = "Specular (Ks)"; string UIWidget = "Slider";
    float UIMin = 0.0; float UIMax = 1.0; float UIStep = 0.01;
> = 0.5;

float materialShininess <
    string UIName = "Shininess"; string UIWidget = "Slider";
    float UIMin = 1.0; float UIMax = 128.0; float UIStep = 1.0;
> = 32.0;

struct a2v { float4 position : POSITION; float4 normal : NORMAL; };

struct v2f
{
    float4 hposition : POSITION;
    float3 normal    : TEXCOORD1;
    float3 lightVec  : TEXCOORD2;
    float3 eyeVec    : TEXCOORD3;
};

v2f LightingVS(a2v IN)
{
    v2f OUT;
    OUT.hposition = mul(IN.position, matWVP);
    OUT.normal = mul(IN.normal.xyz, (float3x3)matWV);
    float3 worldPos = mul(IN.position, matW).xyz;
    float3 eyePos = matVI[3].xyz;
    OUT.eyeVec = mul(eyePos - worldPos, (float3x3)matV);
    OUT.lightVec = mul(lightPosition - worldPos, (float3x3)matV);
    return OUT;
}

float4 LightingPS(v2f IN) : COLOR0
{
    float3 N = normalize(IN.normal);
    float3 L = normalize(IN.lightVec);
    float3 V = normalize(IN.eyeVec);
    float3 R = reflect(-L, N);
    float diff = saturate(dot(N, L));
    float spec = pow(saturate(dot(V, R)), materialShininess);
    float3 rgb = spec * materialKs * lightColor
               + materialColor * (ambientLightColor + diff * materialKd * lightColor);
    return float4(rgb, 1.0);
}

float4 BlinnPS(v2f IN) : COLOR0
{
    float3 N = normalize(IN.normal);
    float3 L = normalize(IN.lightVec);
    float3 V = normalize(IN.eyeVec);
    float3 H = normalize(L + V);
    float diff = saturate(dot(N, L));
    float spec = pow(saturate(dot(N, H)), materialShininess);
    float3 rgb = spec * materialKs * lightColor
               + materialColor * (ambientLightColor + diff * materialKd * lightColor);
    return float4(rgb, 1.0);
}

technique Phong < string Script = "Pass=p0;"; >
{
    pass p0 < string Script = "Draw=Geometry;"; >
    {
        VertexShader = compile vs_2_0 LightingVS();
        PixelShader = compile ps_2_0 LightingPS();
        ZEnable = true; ZWriteEnable = true; CullMode = None;
    }
}

technique BlinnPhong < string Script = "Pass=p0;"; >
{
    pass p0 < string Script = "Draw=Geometry;"; >
    {
        VertexShader = compile vs_2_0 LightingVS();
        PixelShader = compile ps_2_0 BlinnPS();
        ZEnable = true; ZWriteEnable = true; CullMode = None;
    }
}
