// EXPECT: X3501
// the pass compiles 'MainPS', which does not exist
float4 PS() : COLOR0 { return 1; }

technique T
{
    pass P0
    {
        PixelShader = compile ps_2_0 MainPS();
    }
}
