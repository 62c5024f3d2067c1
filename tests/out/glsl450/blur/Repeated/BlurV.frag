#version 450 core

layout(location = 0) uniform vec2 ViewportPixelSize;
layout(binding = 0) uniform sampler2D BlurTempSamplerPoint;
vec2 Texel;

layout(location = 0) in vec2 _fxc_v_TEXCOORD0;
layout(location = 0) out vec4 _fxc_o_COLOR0;

vec4 Blur3PS(vec2 UV)
{
    const vec2 Dir = vec2(0.0, 1.0);
    vec2 d = (Dir * Texel);
    return (((texture(BlurTempSamplerPoint, (UV - d)) + (2.0 * texture(BlurTempSamplerPoint, UV))) + texture(BlurTempSamplerPoint, (UV + d))) / 4.0);
}

void main()
{
    Texel = (1.0 / ViewportPixelSize);
    vec2 _fxc_p0;
    _fxc_p0 = _fxc_v_TEXCOORD0;
    vec4 _fxc_r = Blur3PS(_fxc_p0);
    _fxc_o_COLOR0 = _fxc_r;
}
