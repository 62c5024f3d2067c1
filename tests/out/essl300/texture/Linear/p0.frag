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

uniform sampler2D tex1LinearSampler;

in vec2 _fxc_v_TEXCOORD0;
layout(location = 0) out vec4 _fxc_o_COLOR0;

vec4 LinearPS(vertex2fragment IN)
{
    return texture(tex1LinearSampler, IN.UV);
}

void main()
{
    vertex2fragment _fxc_p0;
    _fxc_p0 = vertex2fragment(vec4(0.0, 0.0, 0.0, 0.0), vec2(0.0, 0.0));
    _fxc_p0.UV = _fxc_v_TEXCOORD0;
    vec4 _fxc_r = LinearPS(_fxc_p0);
    _fxc_o_COLOR0 = _fxc_r;
}
