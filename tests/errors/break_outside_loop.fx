// EXPECT: X3083
// 'break' with no enclosing loop or switch
float4 PS(float2 uv : TEXCOORD0) : COLOR0
{
    float v = uv.x;
    if (v > 0.5)
        break;
    return v;
}
