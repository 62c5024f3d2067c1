// EXPECT: FX1004
// 'ZTestEnable' is no D3D9 render state (ZEnable is)
float4 PS() : COLOR0 { return 1; }

technique T
{
    pass P0
    {
        PixelShader = compile ps_2_0 PS();
        ZTestEnable = true;
    }
}
