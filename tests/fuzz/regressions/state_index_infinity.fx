// expect: FX1004
// was FX9999: fxc/effect.py:EffectBuilder.state_value int(inf) (fixed in 7eb8f63)
BlendState A { BlendEnable[1e999] = TRUE; };
float4 g;
float4 VS(float4 p : POSITION) : POSITION { return p; }
float4 PS() : COLOR { return g; }
technique T { pass P { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); } }
