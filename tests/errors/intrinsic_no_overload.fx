// EXPECT: X3013
// tex2D called with only the sampler (no coordinates)
texture Tex;
sampler2D Samp = sampler_state { Texture = <Tex>; };

float4 PS(float2 uv : TEXCOORD0) : COLOR0
{
    return tex2D(Samp);
}
