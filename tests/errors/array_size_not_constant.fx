// EXPECT: X3059
// an array size given by a non-constant uniform
int Count = 4;

float4 PS(float2 uv : TEXCOORD0) : COLOR0
{
    float weights[Count];
    weights[0] = uv.x;
    return weights[0];
}
