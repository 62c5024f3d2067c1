// EXPECT: X3000
// the file is cut off in the middle of a function body
float4 PS(float2 uv : TEXCOORD0) : COLOR0
{
    float4 c = float4(uv, 0, 1);
    c.rgb *= 0.5;
    return c