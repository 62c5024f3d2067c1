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

uniform vec2 ViewportSize;
uniform sampler2D gSceneSampler;

in vec2 _fxc_v_TEXCOORD0;
layout(location = 0) out vec4 _fxc_o_COLOR0;

vec4 PS_Blur(vec2 UV)
{
    const int taps = 7;
    vec2 texel = vec2((1.0 / ViewportSize.x), 0.0);
    vec4 sum = vec4(0);
    for (int i = 0; (i < taps); i++)
    {
        sum += texture(gSceneSampler, (UV + (texel * float((i - (taps / 2))))));
    }
    return (sum / float(taps));
}

void main()
{
    vec2 _fxc_p0;
    _fxc_p0 = _fxc_v_TEXCOORD0;
    vec4 _fxc_r = PS_Blur(_fxc_p0);
    _fxc_o_COLOR0 = _fxc_r;
}
