// EXPECT: X3206
// warning only: a float4 is implicitly truncated to a float3; the rest is correct
float4 Tint = { 1, 0.5, 0.25, 1 };

float4 PS(float2 uv : TEXCOORD0) : COLOR0
{
    float3 rgb = Tint;
    return float4(rgb * uv.x, 1);
}

technique T { pass P0 { PixelShader = compile ps_2_0 PS(); } }
