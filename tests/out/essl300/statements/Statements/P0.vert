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

uniform mat4 WorldViewProj;
uniform vec2 _fxc_half_pixel;

layout(location = 0) in vec4 _fxc_a_POSITION0;
layout(location = 2) in vec2 _fxc_a_TEXCOORD0;
out vec2 _fxc_v_TEXCOORD0;

vec4 StatementsVS(vec4 Position, vec2 InUV, out vec2 UV)
{
    UV = InUV;
    return (WorldViewProj * Position);
}

void main()
{
    vec4 _fxc_p0;
    vec2 _fxc_p1;
    vec2 _fxc_p2;
    _fxc_p0 = _fxc_a_POSITION0;
    _fxc_p1 = _fxc_a_TEXCOORD0;
    vec4 _fxc_r = StatementsVS(_fxc_p0, _fxc_p1, _fxc_p2);
    _fxc_v_TEXCOORD0 = _fxc_p2;
    gl_Position = _fxc_r;
    gl_Position.y = -gl_Position.y;
    gl_Position.xy += _fxc_half_pixel * gl_Position.w;
}
