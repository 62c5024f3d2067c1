// EXPECT: X3025
// assigning to a local declared const
float4 PS(float2 uv : TEXCOORD0) : COLOR0
{
    const float scale = 2.0;
    scale = uv.x;
    return scale;
}
