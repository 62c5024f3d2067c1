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

struct VertexOut
{
    vec4 HPosition;
    vec2 UV;
    vec4 Color;
};

uniform mat4 WorldViewProj;
uniform vec4 TintColor;
uniform vec2 _fxc_half_pixel;

layout(location = 0) in vec4 _fxc_a_POSITION0;
layout(location = 2) in vec2 _fxc_a_TEXCOORD0;
out vec2 _fxc_v_TEXCOORD0;
out vec4 _fxc_v_COLOR0;

VertexOut TransformVS(vec4 Position, vec2 UV)
{
    VertexOut OUT;
    OUT.HPosition = (WorldViewProj * Position);
    OUT.UV = UV;
    OUT.Color = TintColor;
    return OUT;
}

void main()
{
    vec4 _fxc_p0;
    vec2 _fxc_p1;
    _fxc_p0 = _fxc_a_POSITION0;
    _fxc_p1 = _fxc_a_TEXCOORD0;
    VertexOut _fxc_r = TransformVS(_fxc_p0, _fxc_p1);
    gl_Position = _fxc_r.HPosition;
    _fxc_v_TEXCOORD0 = _fxc_r.UV;
    _fxc_v_COLOR0 = _fxc_r.Color;
    gl_Position.y = -gl_Position.y;
    gl_Position.xy += _fxc_half_pixel * gl_Position.w;
}
