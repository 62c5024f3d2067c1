#version 330 core

uniform float Glow;
uniform sampler2D SceneSampler;
uniform sampler2D BlurVSampler;

in vec2 _fxc_v_TEXCOORD0;
layout(location = 0) out vec4 _fxc_o_COLOR0;

vec4 CompositePS(vec2 UV)
{
    vec4 scene = texture(SceneSampler, UV);
    return vec4((scene.xyz + (Glow * texture(BlurVSampler, UV).xyz)), 1.0);
}

void main()
{
    vec2 _fxc_p0;
    _fxc_p0 = _fxc_v_TEXCOORD0;
    vec4 _fxc_r = CompositePS(_fxc_p0);
    _fxc_o_COLOR0 = _fxc_r;
}
