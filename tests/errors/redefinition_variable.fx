// EXPECT: X3003
// the global 'Gain' is declared twice
float Gain = 1.0;
float Gain = 2.0;

float4 PS() : COLOR0
{
    return Gain;
}
