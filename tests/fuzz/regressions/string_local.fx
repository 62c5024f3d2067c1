// expect: glsl:FX3001
// was FX3001 without a location from fxc/backends/glsl.py (fixed in 7eb8f63)
float4 g;
float4 VS(float4 p : POSITION) : POSITION { return p; }
float4 PS() : COLOR {
string s = "x";
return g;
}
technique T { pass P { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); } }
