#version 450 core

layout(location = 1) uniform vec2 ViewportPixelSize;
layout(location = 0) uniform float Threshold;
layout(binding = 0) uniform sampler2D SceneSampler;
vec2 FullTexel;

layout(location = 0) in vec2 _fxc_v_TEXCOORD0;
layout(location = 0) out vec4 _fxc_o_COLOR0;

vec4 BrightPS(vec2 UV)
{
    vec2 Step = FullTexel;
    vec4 c = texture(SceneSampler, (UV + (Step * vec2((-1), (-1)))));
    c += texture(SceneSampler, (UV + (Step * vec2(1, (-1)))));
    c += texture(SceneSampler, (UV + (Step * vec2((-1), 1))));
    c += texture(SceneSampler, (UV + (Step * vec2(1, 1))));
    return max(((c * 0.25) - Threshold), vec4(0.0));
}

void main()
{
    FullTexel = (1.0 / ViewportPixelSize);
    vec2 _fxc_p0;
    _fxc_p0 = _fxc_v_TEXCOORD0;
    vec4 _fxc_r = BrightPS(_fxc_p0);
    _fxc_o_COLOR0 = _fxc_r;
}
