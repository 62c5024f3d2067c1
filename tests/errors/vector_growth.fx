// EXPECT: X3017
// a float3 cannot grow into a float4 implicitly
float3 Tint = { 1, 0.5, 0.25 };

float4 PS() : COLOR0
{
    float4 c = Tint;
    return c;
}
