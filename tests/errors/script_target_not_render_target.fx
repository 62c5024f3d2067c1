// EXPECT: FX2003
// RenderColorTarget0 names a texture without the RENDERCOLORTARGET semantic
texture Diffuse < string ResourceName = "default_color.dds"; >;

float4 PS() : COLOR0 { return 1; }

technique T < string Script = "RenderColorTarget0=Diffuse;" "Pass=P0;"; >
{
    pass P0 { PixelShader = compile ps_2_0 PS(); }
}
