// EXPECT: X3018
// '.z' of a float2 is out of range
float4 PS(float2 uv : TEXCOORD0) : COLOR0
{
    float z = uv.z;
    return float4(uv, z, 1);
}
