#version 330 core

struct vertex2fragment
{
    vec4 hposition;
    vec2 UV;
};

uniform sampler2D tex1PointSampler;

in vec2 _fxc_v_TEXCOORD0;
layout(location = 0) out vec4 _fxc_o_COLOR0;

vec4 PointPS(vertex2fragment IN)
{
    return texture(tex1PointSampler, IN.UV);
}

void main()
{
    vertex2fragment _fxc_p0;
    _fxc_p0 = vertex2fragment(vec4(0.0, 0.0, 0.0, 0.0), vec2(0.0, 0.0));
    _fxc_p0.UV = _fxc_v_TEXCOORD0;
    vec4 _fxc_r = PointPS(_fxc_p0);
    _fxc_o_COLOR0 = _fxc_r;
}
