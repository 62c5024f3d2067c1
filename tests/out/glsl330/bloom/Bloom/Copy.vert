#version 330 core

struct QuadVertexOutput
{
    vec4 Position;
    vec2 UV;
};

uniform vec2 ViewportPixelSize;
vec2 QuarterTexel;
vec2 QuarterOffsets;
uniform vec2 _fxc_half_pixel;

layout(location = 0) in vec4 _fxc_a_POSITION0;
layout(location = 2) in vec2 _fxc_a_TEXCOORD0;
out vec2 _fxc_v_TEXCOORD0;

QuadVertexOutput ScreenQuadVS2(vec4 Position, vec2 UV)
{
    vec2 TexelOffsets = QuarterOffsets;
    QuadVertexOutput OUT;
    OUT.Position = Position;
    OUT.UV = (UV + TexelOffsets);
    return OUT;
}

void main()
{
    QuarterTexel = (1.0 / max(floor((ViewportPixelSize * 0.25)), vec2(1.0)));
    QuarterOffsets = (0.5 * QuarterTexel);
    vec4 _fxc_p0;
    vec2 _fxc_p1;
    _fxc_p0 = _fxc_a_POSITION0;
    _fxc_p1 = _fxc_a_TEXCOORD0;
    QuadVertexOutput _fxc_r = ScreenQuadVS2(_fxc_p0, _fxc_p1);
    gl_Position = _fxc_r.Position;
    _fxc_v_TEXCOORD0 = _fxc_r.UV;
    gl_Position.y = -gl_Position.y;
    gl_Position.xy += _fxc_half_pixel * gl_Position.w;
}
