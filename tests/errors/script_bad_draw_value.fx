// EXPECT: FX2002
// 'Draw=Quad;': Draw takes Buffer, Geometry or Scene
float4 PS() : COLOR0 { return 1; }

technique T < string Script = "Pass=P0;"; >
{
    pass P0 < string Script = "Draw=Quad;"; >
    {
        PixelShader = compile ps_2_0 PS();
    }
}
