// expect: X3504
// was FX9999: fxc/check.py:Checker._e_Index int(inf) (fixed in 7eb8f63)
float4 g;
float4 VS(float4 p : POSITION) : POSITION { return p; }
float4 PS() : COLOR { float a[2] = {1, 2}; return g * a[1e999]; }
technique T { pass P { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); } }
