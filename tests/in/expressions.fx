// expressions.fx -- expression forms (fx_4_0; integer bit operations need shader model 4).
// Covers: C operator precedence mixed in single expressions (arithmetic, shifts, relational,
// equality, bitwise, logical, ternary), unary + - ! ~, casts to vectors / scalars / structs
// ((float3)x, (int)x, (Pair)0), constructors from mixed pieces (float4(v.xyz, 1)),
// swizzles on vectors (read, write, rgba set) and matrices (._m00_m11, ._11_22, M[i]),
// scalar and vector ?:, the comma operator, every compound assignment, prefix and postfix
// ++ / --, method calls on objects, integer % << >> & | ^ ~, hex and unsigned literals, and
// float literal forms (1. .5 1e-3 2.5E+2 1.0f 1.0h).

struct Pair { float a; float b; };

float4x4 Transform : World;
float3x3 Rotation;
int Bits = 0x0F;
uint Mask = 0xFFu;
float Weights[4] = { 0.1, 0.2, 0.3, 0.4 };

Texture2D Tex;
SamplerState Samp { Filter = MIN_MAG_MIP_LINEAR; };

struct PS_IN { float4 Pos : SV_Position; float4 Color : COLOR0; float2 UV : TEXCOORD0; };

PS_IN ExprVS(float4 Pos : POSITION, float4 Color : COLOR0, float2 UV : TEXCOORD0)
{
    PS_IN o = (PS_IN)0;
    o.Pos = mul(Pos, Transform);
    o.Color = Color;
    o.UV = UV;
    return o;
}

float4 ExprPS(PS_IN i) : SV_Target
{
    float x = i.UV.x, y = i.UV.y;
    bool b = x + y * 2.0 - x / (y + 1.0) * 3.0 > 0.5 && y < 0.75 || !(x == y);
    float p = b ? -x : +y;

    int ia = 7, ib = 3;
    int ic = ia % ib + (ia << 2) - (ib >> 1) & 0xFF | ia ^ ~ib;
    int id = ia + 1 << 2 >> 1;
    uint u = Mask & 0x0Fu | (1u << 4);
    u <<= 2; u >>= 1; u &= 0xFFu; u |= 0x1u; u ^= 0x3u; u %= 7u;
    ia += 1; ia -= 2; ia *= 3; ia /= 2; ia %= 4;
    int pre = ++ia;
    int post = ib++;
    --ia;
    ib--;

    float3 v3 = (float3)i.Color;
    Pair pr = (Pair)0;
    pr.a = (float)ia;
    pr.b = (float)(int)(x * 10.0);
    float4 c4 = float4(v3.xyz, 1);
    float4 c5 = float4(i.UV, 0, 1);
    float2x2 m2 = float2x2(1, 2, 3, 4);

    float2 diag = Transform._m00_m11;
    float2 diag2 = Transform._11_22 + m2._m01_m10;
    float3 row = Transform[1].xyz + Rotation[2];
    float4 sw = c4.wzyx;
    c4.xz = float2(1, 2);
    c4.rgb *= sw.bgr;
    c5.ga = c5.rr;

    float t = x > y ? x : y;
    float3 tv = (v3 > 0.5) ? v3 : 1 - v3;
    float q = (x += 1.0, x * 2.0);

    float lits = 1. + .5 + 1e-3 + 2.5E+2 + 1.0f + 1.0h + 0x10 + 3u;
    float w = Weights[ia & 3] + Weights[(uint)ic % 4u];

    float width, height;
    Tex.GetDimensions(width, height);
    float4 texel = Tex.Sample(Samp, i.UV + 0.5 / float2(width, height));

    c4 += texel * 0.5;
    c4 -= 0.1;
    c4 /= 2.0;
    float misc = p + t + q + lits * 0.0 + w + pr.a * pr.b + (float)(id + pre + post + ic + (int)u)
               + diag.x + diag2.y + row.z + (float)Bits;
    return float4(c4.rgb * tv + c5.rgb * 0.0, saturate(misc * 0.01));
}

technique10 Expressions
{
    pass P0
    {
        SetVertexShader(CompileShader(vs_4_0, ExprVS()));
        SetGeometryShader(NULL);
        SetPixelShader(CompileShader(ps_4_0, ExprPS()));
    }
}
