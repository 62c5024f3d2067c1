// EXPECT: FX2001
// 'Foo=1;' is no SAS Script command
float4 PS() : COLOR0 { return 1; }

technique T < string Script = "Foo=1;" "Pass=P0;"; >
{
    pass P0 { PixelShader = compile ps_2_0 PS(); }
}
