// EXPECT: X3000
// an unknown type name 'Colour4' (fxc: unrecognized identifier)
Colour4 Tint = { 1, 1, 1, 1 };

float4 PS() : COLOR0
{
    return 1;
}
