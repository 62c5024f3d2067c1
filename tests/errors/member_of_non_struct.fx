// EXPECT: X3018
// '.Color' of a float: float has no members
float Gloss = 0.5;

float4 PS() : COLOR0
{
    return Gloss.Color;
}
