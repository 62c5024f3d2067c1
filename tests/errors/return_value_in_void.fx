// EXPECT: X3084
// a void function returns a value
void Clamp01(inout float x)
{
    x = saturate(x);
    return x;
}
