// EXPECT: X3018
// indexing a scalar float with []
float4 PS(float2 uv : TEXCOORD0) : COLOR0
{
    float v = uv.x;
    return v[0];
}
