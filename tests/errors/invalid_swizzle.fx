// EXPECT: X3018
// '.xyzq': q is no component name
float4 PS(float4 c : COLOR0) : COLOR0
{
    return c.xyzq;
}
