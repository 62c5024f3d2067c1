// EXPECT: FX1003
// two compile arguments for a shader with one uniform parameter
float4 BlurPS(float2 uv : TEXCOORD0, uniform int taps) : COLOR0
{
    return float4(uv, taps, 1);
}

technique T
{
    pass P0
    {
        PixelShader = compile ps_2_0 BlurPS(5, 7);
    }
}
