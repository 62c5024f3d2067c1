// expect: X3004|X3000
// painted blue: A -> B -> A stops; the leftover names are a syntax error
#define A B
#define B A
#define f(x) f(f(x))
float4 A = f(1);
float4 g;
float4 VS(float4 p : POSITION) : POSITION { return p; }
float4 PS() : COLOR {
return g;
}
technique T { pass P { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); } }
