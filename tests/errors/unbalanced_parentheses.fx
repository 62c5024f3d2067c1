// EXPECT: X3000
// one ')' too few in an expression
float Brightness = 1.0;

float4 PS(float2 uv : TEXCOORD0) : COLOR0
{
    float v = saturate((uv.x + uv.y) * Brightness;
    return float4(v, v, v, 1);
}
