// EXPECT: X3003
// a local variable declared twice in the same block
float4 PS(float2 uv : TEXCOORD0) : COLOR0
{
    float v = uv.x;
    float v = uv.y;
    return v;
}
