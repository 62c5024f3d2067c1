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

uniform vec2 ViewportPixelSize;
uniform sampler2D BlurTempSamplerPoint;
vec2 Texel;

in vec2 _fxc_v_TEXCOORD0;
layout(location = 0) out vec4 _fxc_o_COLOR0;

vec4 Blur3PS(vec2 UV)
{
    const vec2 Dir = vec2(0.0, 1.0);
    vec2 d = (Dir * Texel);
    return (((texture(BlurTempSamplerPoint, (UV - d)) + (2.0 * texture(BlurTempSamplerPoint, UV))) + texture(BlurTempSamplerPoint, (UV + d))) / 4.0);
}

void main()
{
    Texel = (1.0 / ViewportPixelSize);
    vec2 _fxc_p0;
    _fxc_p0 = _fxc_v_TEXCOORD0;
    vec4 _fxc_r = Blur3PS(_fxc_p0);
    _fxc_o_COLOR0 = _fxc_r;
}
