// EXPECT: X3013
// a two-parameter user function called with three arguments
float Lambert(float3 n, float3 l)
{
    return saturate(dot(n, l));
}

float4 PS(float3 n : TEXCOORD0) : COLOR0
{
    float d = Lambert(n, float3(0, 0, 1), 2.0);
    return float4(d, d, d, 1);
}
