#version 300 es
precision highp float;
precision highp int;
precision highp sampler2D;
precision highp sampler3D;
precision highp samplerCube;
precision highp sampler2DArray;
precision highp sampler2DShadow;
precision highp samplerCubeShadow;
precision highp sampler2DArrayShadow;

uniform sampler2D ToneSamplerPoint;
uniform sampler2D EdgeSamplerPoint;

in vec2 _fxc_v_TEXCOORD0;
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
