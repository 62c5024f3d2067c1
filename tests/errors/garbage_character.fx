// EXPECT: X3000
// a stray '@' character in an expression
float4 PS(float2 uv : TEXCOORD0) : COLOR0
{
    float v = uv.x @ uv.y;
    return float4(v, v, v, 1);
}
