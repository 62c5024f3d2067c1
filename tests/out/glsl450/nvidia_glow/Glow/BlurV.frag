#version 450 core

layout(location = 0) uniform vec2 ViewportPixelSize;
layout(binding = 0) uniform sampler2D BlurHSampler;
vec2 QuarterTexel;

layout(location = 0) in vec2 _fxc_v_TEXCOORD0;
layout(location = 0) out vec4 _fxc_o_COLOR0;

vec4 Blur5PS(vec2 UV)
{
    const vec2 Dir = vec2(0.0, 1.0);
    vec2 d = (Dir * QuarterTexel);
    return (((((texture(BlurHSampler, (UV - (float(2) * d))) + (float(4) * texture(BlurHSampler, (UV - d)))) + (float(6) * texture(BlurHSampler, UV))) + (float(4) * texture(BlurHSampler, (UV + d)))) + texture(BlurHSampler, (UV + (float(2) * d)))) / 16.0);
}

void main()
{
    QuarterTexel = (4.0 / ViewportPixelSize);
    vec2 _fxc_p0;
    _fxc_p0 = _fxc_v_TEXCOORD0;
    vec4 _fxc_r = Blur5PS(_fxc_p0);
    _fxc_o_COLOR0 = _fxc_r;
}
