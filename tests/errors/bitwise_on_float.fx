// EXPECT: X3082
// '&' applied to float operands
float4 PS(float2 uv : TEXCOORD0) : COLOR0
{
    float m = uv.x & uv.y;
    return float4(m, m, m, 1);
}
