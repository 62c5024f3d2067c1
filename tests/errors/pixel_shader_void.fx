// EXPECT: FX1002
// the pixel shader returns void and writes no colour
void PS(float2 uv : TEXCOORD0)
{
}

technique T
{
    pass P0
    {
        PixelShader = compile ps_2_0 PS();
    }
}
