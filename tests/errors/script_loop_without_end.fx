// EXPECT: FX2002
// 'LoopByCount' is never closed by a 'LoopEnd'
int Repeats = 3;

float4 PS() : COLOR0 { return 1; }

technique T < string Script = "LoopByCount=Repeats;" "Pass=P0;"; >
{
    pass P0 { PixelShader = compile ps_2_0 PS(); }
}
