#version 330 core

struct v2f
{
    vec4 hposition;
    vec2 uv;
    vec3 eyeVec;
    vec3 lightVec;
};

uniform sampler2D colorMap;

in vec2 _fxc_v_TEXCOORD0;
layout(location = 0) out vec4 _fxc_o_COLOR0;

vec4 TextureOnlyPS(v2f IN)
{
    return vec4(texture(colorMap, IN.uv).xyz, 1.0);
}

void main()
{
    v2f _fxc_p0;
    _fxc_p0 = v2f(vec4(0.0, 0.0, 0.0, 0.0), vec2(0.0, 0.0), vec3(0.0, 0.0, 0.0), vec3(0.0, 0.0, 0.0));
    _fxc_p0.uv = _fxc_v_TEXCOORD0;
    vec4 _fxc_r = TextureOnlyPS(_fxc_p0);
    _fxc_o_COLOR0 = _fxc_r;
}
