#version 450 core

layout(binding = 0) uniform sampler2D BlurSamplerPoint;

layout(location = 0) in vec2 _fxc_v_TEXCOORD0;
layout(location = 0) out vec4 _fxc_o_COLOR0;

vec4 CopyPS(vec2 UV)
{
    return texture(BlurSamplerPoint, UV);
}

void main()
{
    vec2 _fxc_p0;
    _fxc_p0 = _fxc_v_TEXCOORD0;
    vec4 _fxc_r = CopyPS(_fxc_p0);
    _fxc_o_COLOR0 = _fxc_r;
}
