// EXPECT: X3018
// '.xg' mixes the xyzw and rgba component sets
float4 PS(float4 c : COLOR0) : COLOR0
{
    float2 v = c.xg;
    return float4(v, 0, 1);
}
