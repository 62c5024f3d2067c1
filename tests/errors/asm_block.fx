// EXPECT: X3000
// an inline asm { } block: assembly shaders are not supported
float4x4 WorldViewProj : WorldViewProjection;

technique T
{
    pass P0
    {
        VertexShader = asm { vs_1_1 dcl_position v0 m4x4 oPos, v0, c0 };
    }
}
