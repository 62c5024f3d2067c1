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

struct CommonVertex
{
    vec4 Position;
    vec2 UV;
};

uniform mat4 WorldViewProj;
uniform mat4 RowMajorByPragma;
uniform vec2 _fxc_half_pixel;

layout(location = 0) in vec4 _fxc_a_POSITION0;
layout(location = 2) in vec2 _fxc_a_TEXCOORD0;
out vec2 _fxc_v_TEXCOORD0;

CommonVertex PreprocessorVS(CommonVertex IN)
{
    CommonVertex OUT;
    OUT.Position = (WorldViewProj * (RowMajorByPragma * IN.Position));
    OUT.UV = IN.UV;
    return OUT;
}

void main()
{
    CommonVertex _fxc_p0;
    _fxc_p0 = CommonVertex(vec4(0.0, 0.0, 0.0, 0.0), vec2(0.0, 0.0));
    _fxc_p0.Position = _fxc_a_POSITION0;
    _fxc_p0.UV = _fxc_a_TEXCOORD0;
    CommonVertex _fxc_r = PreprocessorVS(_fxc_p0);
    gl_Position = _fxc_r.Position;
    _fxc_v_TEXCOORD0 = _fxc_r.UV;
    gl_Position.y = -gl_Position.y;
    gl_Position.xy += _fxc_half_pixel * gl_Position.w;
}
