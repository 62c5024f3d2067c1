// EXPECT: X3083
// 'continue' with no enclosing loop
float4 PS(float2 uv : TEXCOORD0) : COLOR0
{
    float v = uv.x;
    if (v < 0.5)
        continue;
    return v;
}
