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
uniform float BlurWidth;
uniform sampler2D SceneSampler;

in vec2 _fxc_v_TEXCOORD0;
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
