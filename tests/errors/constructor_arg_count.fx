// EXPECT: X3014
// float4(1, 2, 3) supplies only three components
float4 PS() : COLOR0
{
    return float4(1, 2, 3);
}
