// globals.fx -- global declarations (fx_2_0).
// Covers: storage classes and modifiers (uniform static const extern shared volatile
// row_major column_major); every scalar base type; vectors of several bases and sizes;
// matrices float1x1..float4x4; the vector<T,N> / matrix<T,R,C> templates and bare
// vector / matrix; string globals; arrays; brace initializers (nested, trailing commas);
// semantics, register() bindings, a cbuffer with packoffset(); annotations with typed,
// array and escaped-string values, several per object. A small technique reads some of them.

float4x4 WorldViewProj : WorldViewProjection < string UIWidget = "None"; >;
row_major float4x4 WorldRM : World < string UIWidget = "None"; >;
column_major float4x3 ViewCM : View;

uniform float Time : Time < string UIWidget = "None"; > = 0.0;
extern float Gain <
    string UIName = "Gain";
    string UIWidget = "Slider";
    float UIMin = 0.0;
    float UIMax = 4.0;
    float UIStep = 0.05;
> = 1.5;
static const float PI = 3.14159265;
static float2 HalfPixel = float2(0.5, 0.5);
shared float SharedScale = 1.0;
const float ConstBias = 0.25;

bool    UseTint < string UIName = "Use tint"; > = true;
int     Mode = 2;
uint    Flags = 0x3;
half    Softness = 0.5h;
double  Precise = 1.0;
float1  OneComponent = 1.0;
bool2   Toggles = { true, false };
int3    Steps = { 1, 2, 3, };
uint4   Masks = { 1, 2, 4, 8 };
half2   HalfOffset = { 0.25, 0.75 };
double1 PreciseScale = 2.0;

float3 Tint : Diffuse <
    string UIName = "Tint colour";
    string UIWidget = "Color";
    string UIHelp = "Say \"tint\"\tand a backslash \\ here";
    float2 ViewPortRatio = { 1, 1 };
    int Taps[3] = { 1, 2, 3 };
    bool Hidden = false;
> = { 1.0, 0.9, 0.8 };

float4 Weights4 : register(c10) = { 0.1, 0.2, 0.3, 0.4, };

float1x1 M11 = { 2.0 };
float2x2 M22 = { 1, 0, 0, 1 };
float2x3 M23 = { 1, 2, 3, 4, 5, 6 };
float3x3 M33 = { 1, 0, 0,  0, 1, 0,  0, 0, 1, };
float4x4 M44 = { { 1, 0, 0, 0 }, { 0, 1, 0, 0 }, { 0, 0, 1, 0 }, { 0, 0, 0, 1 } };
vector<float, 4> GenericVec = { 1, 2, 3, 4 };
matrix<float, 4, 4> GenericMat;
vector<int, 2> GenericInt2 = { 3, 4 };
vector PlainVector = { 0, 0, 0, 1 };
matrix PlainMatrix;

string Description = "globals: \"quoted\" and \\ backslash";

float Kernel[5] = { 0.06, 0.24, 0.40, 0.24, 0.06, };
float4 Palette[3] = { float4(1, 0, 0, 1), float4(0, 1, 0, 1), float4(0, 0, 1, 1) };
int2 Pairs[2] = { 1, 2, 3, 4 };

cbuffer FogParameters
{
    float4 FogColor : packoffset(c0) = { 0.5, 0.5, 0.6, 1.0 };
    float  FogStart : packoffset(c1.x);
    float  FogEnd   : packoffset(c1.y);
};

void GlobalsVS(float4 Position : POSITION,
               float2 UV : TEXCOORD0,
               out float4 HPosition : POSITION,
               out float2 OutUV : TEXCOORD0)
{
    float4 world = mul(Position, WorldRM);
    HPosition = mul(Position, WorldViewProj);
    OutUV = mul(UV, M22) + HalfPixel * 0.0 + mul(world, ViewCM).xy * 0.0;
}

float4 GlobalsPS(float2 UV : TEXCOORD0) : COLOR0
{
    volatile float t = Time * Gain * SharedScale;
    float w = 0.0;
    for (int i = 0; i < 5; i++)
        w += Kernel[i];
    float3 c = Palette[2].rgb * (float)Mode * w + ConstBias * Weights4.xyz;
    if (UseTint)
        c *= Tint;
    c = mul(c, M33) * M11._m00;
    float3 row = mul(UV, M23);
    float fog = saturate((t - FogStart) / max(FogEnd - FogStart, 0.001));
    c = lerp(c + row * 0.0, FogColor.rgb, fog) * OneComponent.x * (float)Steps.x;
    return float4(c * sin(PI * 0.5) + GenericVec.xyz * 0.0, 1.0);
}

technique Globals < string Description = "reads a few globals"; >
{
    pass P0
    {
        VertexShader = compile vs_3_0 GlobalsVS();
        PixelShader = compile ps_3_0 GlobalsPS();
    }
}
