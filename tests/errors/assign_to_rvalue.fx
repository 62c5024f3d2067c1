// EXPECT: X3025
// the left side '(a + b)' is not an l-value
float4 PS(float2 uv : TEXCOORD0) : COLOR0
{
    float a = uv.x;
    float b = uv.y;
    (a + b) = 1.0;
    return a;
}
