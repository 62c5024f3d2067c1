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

struct PS_IN
{
    vec4 Pos;
    vec3 Normal;
    vec2 UV;
};

struct VS_IN
{
    vec3 Pos;
    vec3 Normal;
    vec2 UV;
};

uniform mat4 WorldViewProj;

layout(location = 0) in vec3 _fxc_a_POSITION0;
layout(location = 1) in vec3 _fxc_a_NORMAL0;
layout(location = 2) in vec2 _fxc_a_TEXCOORD0;
out vec2 _fxc_v_TEXCOORD0;

PS_IN VS(VS_IN i)
{
    PS_IN o;
    o.Pos = (WorldViewProj * vec4(i.Pos, 1.0));
    o.Normal = i.Normal;
    o.UV = i.UV;
    return o;
}

void main()
{
    VS_IN _fxc_p0;
    _fxc_p0 = VS_IN(vec3(0.0, 0.0, 0.0), vec3(0.0, 0.0, 0.0), vec2(0.0, 0.0));
    _fxc_p0.Pos = _fxc_a_POSITION0;
    _fxc_p0.Normal = _fxc_a_NORMAL0;
    _fxc_p0.UV = _fxc_a_TEXCOORD0;
    PS_IN _fxc_r = VS(_fxc_p0);
    gl_Position = _fxc_r.Pos;
    _fxc_v_TEXCOORD0 = _fxc_r.UV;
    gl_Position.y = -gl_Position.y;
}
