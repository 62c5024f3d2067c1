#version 450 core

layout(location = 1) uniform vec2 ViewportPixelSize;
layout(location = 0) uniform float BlurWidth;
layout(binding = 0) uniform sampler2D SceneSampler;

layout(location = 0) in vec2 _fxc_v_TEXCOORD0;
layout(location = 0) out vec4 _fxc_o_COLOR0;

vec4 BlurPS(vec2 UV)
{
    const vec2 Direction = vec2(1.0, 0.0);
    vec2 stepUV = ((Direction * BlurWidth) / ViewportPixelSize);
    vec4 sum = (texture(SceneSampler, UV) * 0.227027);
    sum += (texture(SceneSampler, (UV + (stepUV * 1.3846154))) * 0.3162162);
    sum += (texture(SceneSampler, (UV - (stepUV * 1.3846154))) * 0.3162162);
    sum += (texture(SceneSampler, (UV + (stepUV * 3.2307692))) * 0.0702703);
    sum += (texture(SceneSampler, (UV - (stepUV * 3.2307692))) * 0.0702703);
    return sum;
}

void main()
{
    vec2 _fxc_p0;
    _fxc_p0 = _fxc_v_TEXCOORD0;
    vec4 _fxc_r = BlurPS(_fxc_p0);
    _fxc_o_COLOR0 = _fxc_r;
}
