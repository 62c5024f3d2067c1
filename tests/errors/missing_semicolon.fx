// EXPECT: X3000
// missing ';' after a local declaration (the error is at 'return')
float4 PS(float2 uv : TEXCOORD0) : COLOR0
{
    float4 c = float4(uv, 0, 1)
    return c;
}
