// functions.fx -- function declarations (fx_2_0).
// Covers: parameter qualifiers in / out / inout / uniform, parameter semantics, default
// parameter values, return semantics (: COLOR0, : POSITION), void functions, prototypes
// declared before a later definition, overloads by parameter type and count, the
// attributes [unroll], [unroll(4)], [loop], [branch], [flatten], and uniform entry-point
// parameters bound by compile arguments. No recursion (HLSL forbids it).

float4x4 WorldViewProj : WorldViewProjection;
float3 LightDir < string UIName = "Light direction"; > = { 0.577, -0.577, 0.577 };
float Threshold = 0.5;
texture DiffuseTex;
sampler2D DiffuseSampler = sampler_state { Texture = <DiffuseTex>; MinFilter = Linear; MagFilter = Linear; };

// prototypes: used before their definitions below
float4 Tonemap(float4 c);
float Luma(float3 c);

// overloads: same name, different parameter types / counts
float  Luma(float4 c) { return Luma(c.rgb) * c.a; }
float  Scale(float x, float s) { return x * s; }
float2 Scale(float2 x, float s) { return x * s; }
float3 Scale(float3 x, float3 s) { return x * s; }
float  Scale(float x) { return x * 2.0; }

float Luma(float3 c)
{
    return dot(c, float3(0.299, 0.587, 0.114));
}

float4 Tonemap(float4 c)
{
    return float4(c.rgb / (1.0 + c.rgb), c.a);
}

float Lambert(float3 n, float3 l, float wrap = 0.0, float power = 1.0)
{
    return pow(saturate((dot(n, l) + wrap) / (1.0 + wrap)), power);
}

void Decompose(in float4 c, out float3 rgb, out float alpha)
{
    rgb = c.rgb;
    alpha = c.a;
}

void Accumulate(inout float3 sum, in float3 value, uniform float weight)
{
    sum += value * weight;
}

void FunctionsVS(in float4 Position : POSITION,
                 in float3 Normal : NORMAL,
                 in float2 UV : TEXCOORD0,
                 out float4 HPosition : POSITION,
                 out float2 OutUV : TEXCOORD0,
                 out float3 OutNormal : TEXCOORD1)
{
    HPosition = mul(Position, WorldViewProj);
    OutUV = Scale(UV, 1.0);
    OutNormal = Normal;
}

float4 FunctionsPS(float2 UV : TEXCOORD0,
                   float3 Normal : TEXCOORD1,
                   uniform int Mode,
                   uniform bool UseTonemap = true) : COLOR0
{
    float4 texel = tex2D(DiffuseSampler, UV);
    float3 rgb;
    float alpha;
    Decompose(texel, rgb, alpha);

    float3 sum = 0;
    [unroll] for (int i = 0; i < 3; i++)
        Accumulate(sum, rgb, 0.25);
    [unroll(4)] for (int j = 0; j < 4; j++)
        sum += Scale(rgb, float3(0.1, 0.1, 0.1));
    [loop] for (int k = 0; k < Mode; k++)
        sum *= 0.9;

    float direct = Lambert(normalize(Normal), -LightDir);
    float wrapped = Lambert(normalize(Normal), -LightDir, 0.5);
    [branch] if (Luma(sum) > Threshold)
        sum *= direct;
    else
        sum *= wrapped;
    [flatten] if (Mode > 1)
        sum = Scale(sum, float3(1, 1, 1)) + Scale(Luma(texel)) * 0.0;

    float4 c = float4(sum, alpha);
    return UseTonemap ? Tonemap(c) : c;
}

technique Default
{
    pass P0
    {
        VertexShader = compile vs_3_0 FunctionsVS();
        PixelShader = compile ps_3_0 FunctionsPS(2);
    }
}

technique NoTonemap
{
    pass P0
    {
        VertexShader = compile vs_3_0 FunctionsVS();
        PixelShader = compile ps_3_0 FunctionsPS(3, false);
    }
}
