// EXPECT: X3004
// calling a function that is never declared
float4 PS(float3 n : TEXCOORD0) : COLOR0
{
    float l = Lambert(n, float3(0, 0, 1));
    return float4(l, l, l, 1);
}
