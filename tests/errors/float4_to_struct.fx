// EXPECT: X3017
// assigning a float4 to a struct variable
struct Surface
{
    float4 Color;
    float  Gloss;
};

float4 PS(float4 c : COLOR0) : COLOR0
{
    Surface s;
    s = c;
    return s.Color;
}
