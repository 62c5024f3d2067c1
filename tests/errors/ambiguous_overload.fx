// EXPECT: X3067
// both overloads need one int->float conversion: the call is ambiguous
float Mix(int a, float b) { return a + b; }
float Mix(float a, int b) { return a - b; }

float4 PS(float2 uv : TEXCOORD0) : COLOR0
{
    int i = (int)(uv.x * 4);
    int j = (int)(uv.y * 4);
    return Mix(i, j);
}
