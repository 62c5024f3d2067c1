#version 450 core

layout(binding = 1) uniform sampler2D ToneSamplerPoint;
layout(binding = 0) uniform sampler2D EdgeSamplerPoint;

layout(location = 0) in vec2 _fxc_v_TEXCOORD0;
layout(location = 0) out vec4 _fxc_o_COLOR0;

vec4 CompositePS(vec2 UV)
{
    vec3 tone = texture(ToneSamplerPoint, UV).xyz;
    float edge = texture(EdgeSamplerPoint, UV).x;
    return vec4((tone * (1.0 - edge)), 1.0);
}

void main()
{
    vec2 _fxc_p0;
    _fxc_p0 = _fxc_v_TEXCOORD0;
    vec4 _fxc_r = CompositePS(_fxc_p0);
    _fxc_o_COLOR0 = _fxc_r;
}
