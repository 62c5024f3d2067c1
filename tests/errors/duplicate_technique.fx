// EXPECT: FX1005
// two techniques named 'Main'
float4 PS() : COLOR0 { return 1; }

technique Main { pass P0 { PixelShader = compile ps_2_0 PS(); } }
technique Main { pass P0 { PixelShader = compile ps_2_0 PS(); } }
