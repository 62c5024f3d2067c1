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

struct vertex2fragment
{
    vec4 hposition;
    vec2 UV;
};

struct a2v
{
    vec4 position;
    vec2 UV;
};

uniform mat4 matWVP;
uniform vec2 _fxc_half_pixel;

layout(location = 0) in vec4 _fxc_a_POSITION0;
layout(location = 2) in vec2 _fxc_a_TEXCOORD0;
out vec2 _fxc_v_TEXCOORD0;

vertex2fragment MultitextureVS(a2v IN)
{
    vertex2fragment OUT;
    OUT.hposition = (matWVP * IN.position);
    OUT.UV = IN.UV;
    return OUT;
}

void main()
{
    a2v _fxc_p0;
    _fxc_p0 = a2v(vec4(0.0, 0.0, 0.0, 0.0), vec2(0.0, 0.0));
    _fxc_p0.position = _fxc_a_POSITION0;
    _fxc_p0.UV = _fxc_a_TEXCOORD0;
    vertex2fragment _fxc_r = MultitextureVS(_fxc_p0);
    gl_Position = _fxc_r.hposition;
    _fxc_v_TEXCOORD0 = _fxc_r.UV;
    gl_Position.y = -gl_Position.y;
    gl_Position.xy += _fxc_half_pixel * gl_Position.w;
}
