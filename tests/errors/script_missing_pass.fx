// EXPECT: FX2003
// the technique Script runs 'Pass=P1' but the technique has only P0
float4 PS() : COLOR0 { return 1; }

technique T < string Script = "Pass=P0;" "Pass=P1;"; >
{
    pass P0 { PixelShader = compile ps_2_0 PS(); }
}
