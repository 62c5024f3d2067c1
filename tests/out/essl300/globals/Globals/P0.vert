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
uniform mat4 WorldRM;
uniform mat4x3 ViewCM;
uniform mat2 M22;
vec2 HalfPixel;
uniform vec2 _fxc_half_pixel;

layout(location = 0) in vec4 _fxc_a_POSITION0;
layout(location = 2) in vec2 _fxc_a_TEXCOORD0;
out vec2 _fxc_v_TEXCOORD0;

void GlobalsVS(vec4 Position, vec2 UV, out vec4 HPosition, out vec2 OutUV)
{
    vec4 world = (WorldRM * Position);
    HPosition = (WorldViewProj * Position);
    OutUV = (((M22 * UV) + (HalfPixel * 0.0)) + ((ViewCM * world).xy * 0.0));
}

void main()
{
    HalfPixel = vec2(0.5, 0.5);
    vec4 _fxc_p0;
    vec2 _fxc_p1;
    vec4 _fxc_p2;
    vec2 _fxc_p3;
    _fxc_p0 = _fxc_a_POSITION0;
    _fxc_p1 = _fxc_a_TEXCOORD0;
    GlobalsVS(_fxc_p0, _fxc_p1, _fxc_p2, _fxc_p3);
    gl_Position = _fxc_p2;
    _fxc_v_TEXCOORD0 = _fxc_p3;
    gl_Position.y = -gl_Position.y;
    gl_Position.xy += _fxc_half_pixel * gl_Position.w;
}
