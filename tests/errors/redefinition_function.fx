// EXPECT: X3003
// two bodies for the same function signature
float Shade(float3 n, float3 l)
{
    return saturate(dot(n, l));
}

float Shade(float3 n, float3 l)
{
    return dot(n, l) * 0.5 + 0.5;
}
