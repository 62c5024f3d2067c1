// EXPECT: FX1005
// two passes named 'P0' in one technique
float4 PS() : COLOR0 { return 1; }

technique T
{
    pass P0 { PixelShader = compile ps_2_0 PS(); }
    pass P0 { PixelShader = compile ps_2_0 PS(); }
}
