// EXPECT: X3000
// the '{' of an if block is never closed: the file ends inside the function
float4 PS(float2 uv : TEXCOORD0) : COLOR0
{
    float4 c = 0;
    if (uv.x > 0.5)
    {
        c = float4(1, 0, 0, 1);
    return c;
}
