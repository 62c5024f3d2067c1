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
layout(location = 1) in vec3 _fxc_a_NORMAL0;
layout(location = 2) in vec2 _fxc_a_TEXCOORD0;
out vec2 _fxc_v_TEXCOORD0;
out vec3 _fxc_v_TEXCOORD1;

vec2 Scale_2(vec2 x, float s);

vec2 Scale_2(vec2 x, float s)
{
    return (x * s);
}

void FunctionsVS(vec4 Position, vec3 Normal, vec2 UV, out vec4 HPosition, out vec2 OutUV, out vec3 OutNormal)
{
    HPosition = (WorldViewProj * Position);
    OutUV = Scale_2(UV, 1.0);
    OutNormal = Normal;
}

void main()
{
    vec4 _fxc_p0;
    vec3 _fxc_p1;
    vec2 _fxc_p2;
    vec4 _fxc_p3;
    vec2 _fxc_p4;
    vec3 _fxc_p5;
    _fxc_p0 = _fxc_a_POSITION0;
    _fxc_p1 = _fxc_a_NORMAL0;
    _fxc_p2 = _fxc_a_TEXCOORD0;
    FunctionsVS(_fxc_p0, _fxc_p1, _fxc_p2, _fxc_p3, _fxc_p4, _fxc_p5);
    gl_Position = _fxc_p3;
    _fxc_v_TEXCOORD0 = _fxc_p4;
    _fxc_v_TEXCOORD1 = _fxc_p5;
    gl_Position.y = -gl_Position.y;
    gl_Position.xy += _fxc_half_pixel * gl_Position.w;
}
