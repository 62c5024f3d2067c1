// structs_typedefs.fx -- structs, typedefs and constant buffers (fx_4_0).
// Covers: typedef of scalars/vectors, a const typedef and an array typedef; structs with
// member semantics, member arrays with a semantic (float2 TexCoord[8] : TEXCOORD0),
// interpolation modifiers (linear, centroid, nointerpolation, noperspective), nested
// structs and arrays of structs, a struct global with a brace initializer, cbuffer (with
// and without register()) and tbuffer blocks, (S)0 casts, structs as parameters and
// return values.

typedef float3 Color3;
typedef float4 Color4;
typedef const float ConstScalar;
typedef float Weights4[4];

struct Light
{
    float3 Position;
    Color3 Color;
    float  Range;
};

struct Material
{
    Color4 Diffuse;
    Color3 Specular;
    float  Power;
};

struct Surface
{
    Material Mat;
    Light    Lights[2];
};

cbuffer PerObject
{
    float4x4 WorldViewProj : WorldViewProjection;
    float4x4 World : World;
};

cbuffer PerScene : register(b1)
{
    Light    SceneLights[2];
    Material ObjectMaterial;
    float3   EyePos;
    uint     LightCount;
};

tbuffer Skinning
{
    float4 BoneRows[96];
};

Light DefaultLight = { float3(0, 10, 0), float3(1, 1, 1), 100.0 };
static const Weights4 TapWeights = { 0.1, 0.2, 0.3, 0.4 };

struct VSInput
{
    float3 Position : POSITION;
    float3 Normal   : NORMAL;
    float2 UV       : TEXCOORD0;
    uint   Bone     : BLENDINDICES;
};

struct VSOutput
{
    float4 Position : SV_Position;
    float2 TexCoord[8] : TEXCOORD0;
    linear float3 Normal : TEXCOORD8;
    centroid float3 WorldPos : TEXCOORD9;
    nointerpolation uint Lights : TEXCOORD10;
    noperspective float2 ScreenUV : TEXCOORD11;
};

VSOutput SurfaceVS(VSInput IN)
{
    VSOutput OUT = (VSOutput)0;
    ConstScalar scale = 1.0 + dot(BoneRows[IN.Bone % 96u], float4(0, 0, 0, 0));
    float4 world = mul(float4(IN.Position * scale, 1.0), World);
    OUT.Position = mul(float4(IN.Position * scale, 1.0), WorldViewProj);
    [unroll] for (int i = 0; i < 8; i++)
        OUT.TexCoord[i] = IN.UV * (float)(i + 1);
    OUT.Normal = mul(IN.Normal, (float3x3)World);
    OUT.WorldPos = world.xyz;
    OUT.Lights = min(LightCount, 2u);
    OUT.ScreenUV = OUT.Position.xy / OUT.Position.w * 0.5 + 0.5;
    return OUT;
}

Color3 ShadeLight(Light light, Material mat, float3 P, float3 N)
{
    float3 L = light.Position - P;
    float atten = saturate(1.0 - length(L) / light.Range);
    return light.Color * mat.Diffuse.rgb * saturate(dot(N, normalize(L))) * atten;
}

float4 SurfacePS(VSOutput IN) : SV_Target
{
    Surface s = (Surface)0;
    s.Mat = ObjectMaterial;
    s.Lights[0] = SceneLights[0];
    s.Lights[1] = SceneLights[1];
    float3 N = normalize(IN.Normal);
    Color3 c = ShadeLight(DefaultLight, s.Mat, IN.WorldPos, N) * TapWeights[0];
    for (uint i = 0; i < IN.Lights; i++)
        c += ShadeLight(s.Lights[i], s.Mat, IN.WorldPos, N);
    return float4(c + IN.TexCoord[7].xyx * 0.0 + IN.ScreenUV.xyx * 0.0, s.Mat.Diffuse.a);
}

technique10 Surfaces
{
    pass P0
    {
        SetVertexShader(CompileShader(vs_4_0, SurfaceVS()));
        SetGeometryShader(NULL);
        SetPixelShader(CompileShader(ps_4_0, SurfacePS()));
    }
}
