#version 450 core

layout(binding = 0) uniform sampler2D gSceneSampler;

layout(location = 1) in vec2 _fxc_v_TEXCOORD0;
layout(location = 0) in vec4 _fxc_v_COLOR0;
layout(location = 0) out vec4 _fxc_o_COLOR0;

vec4 TintPS(vec2 UV, vec4 Color)
{
    return (texture(gSceneSampler, UV) * Color);
}

void main()
{
    vec2 _fxc_p0;
    vec4 _fxc_p1;
    _fxc_p0 = _fxc_v_TEXCOORD0;
    _fxc_p1 = _fxc_v_COLOR0;
    vec4 _fxc_r = TintPS(_fxc_p0, _fxc_p1);
    _fxc_o_COLOR0 = _fxc_r;
}
