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
    vec4 Color;
    vec2 UV;
};

uniform mat4 Transform;

layout(location = 0) in vec4 _fxc_a_POSITION0;
layout(location = 12) in vec4 _fxc_a_COLOR0;
layout(location = 2) in vec2 _fxc_a_TEXCOORD0;
out vec4 _fxc_v_COLOR0;
out vec2 _fxc_v_TEXCOORD0;

PS_IN ExprVS(vec4 Pos, vec4 Color, vec2 UV)
{
    PS_IN o = PS_IN(vec4(0.0, 0.0, 0.0, 0.0), vec4(0.0, 0.0, 0.0, 0.0), vec2(0.0, 0.0));
    o.Pos = (Transform * Pos);
    o.Color = Color;
    o.UV = UV;
    return o;
}

void main()
{
    vec4 _fxc_p0;
    vec4 _fxc_p1;
    vec2 _fxc_p2;
    _fxc_p0 = _fxc_a_POSITION0;
    _fxc_p1 = _fxc_a_COLOR0;
    _fxc_p2 = _fxc_a_TEXCOORD0;
    PS_IN _fxc_r = ExprVS(_fxc_p0, _fxc_p1, _fxc_p2);
    gl_Position = _fxc_r.Pos;
    _fxc_v_COLOR0 = _fxc_r.Color;
    _fxc_v_TEXCOORD0 = _fxc_r.UV;
    gl_Position.y = -gl_Position.y;
}
