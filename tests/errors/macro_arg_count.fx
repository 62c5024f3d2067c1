// EXPECT: X1504
// a two-parameter macro invoked with one argument
#define MIX(a, b) lerp((a), (b), 0.5)

float4 PS(float4 c : COLOR0) : COLOR0
{
    return MIX(c);
}
