// EXPECT: X3004
// 'Brightnes' is misspelt: no such variable
float Brightness = 1.0;

float4 PS(float2 uv : TEXCOORD0) : COLOR0
{
    return float4(uv * Brightnes, 0, 1);
}
