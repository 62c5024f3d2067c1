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
    vec3 Normal;
    vec4 ProjUV;
};

struct VertexIn
{
    vec4 Position;
    vec3 Normal;
    vec2 UV;
};

uniform mat4 WorldViewProj;
uniform vec2 _fxc_half_pixel;

layout(location = 0) in vec4 _fxc_a_POSITION0;
layout(location = 1) in vec3 _fxc_a_NORMAL0;
layout(location = 2) in vec2 _fxc_a_TEXCOORD0;
out vec2 _fxc_v_TEXCOORD0;
out vec4 _fxc_v_TEXCOORD2;

VertexOut TexVS(VertexIn IN)
{
    VertexOut OUT;
    OUT.HPosition = (WorldViewProj * IN.Position);
    OUT.UV = IN.UV;
    OUT.Normal = IN.Normal;
    OUT.ProjUV = vec4(((OUT.HPosition.xy * vec2(0.5, (-0.5))) + (0.5 * OUT.HPosition.w)), OUT.HPosition.zw);
    return OUT;
}

void main()
{
    VertexIn _fxc_p0;
    _fxc_p0 = VertexIn(vec4(0.0, 0.0, 0.0, 0.0), vec3(0.0, 0.0, 0.0), vec2(0.0, 0.0));
    _fxc_p0.Position = _fxc_a_POSITION0;
    _fxc_p0.Normal = _fxc_a_NORMAL0;
    _fxc_p0.UV = _fxc_a_TEXCOORD0;
    VertexOut _fxc_r = TexVS(_fxc_p0);
    gl_Position = _fxc_r.HPosition;
    _fxc_v_TEXCOORD0 = _fxc_r.UV;
    _fxc_v_TEXCOORD2 = _fxc_r.ProjUV;
    gl_Position.y = -gl_Position.y;
    gl_Position.xy += _fxc_half_pixel * gl_Position.w;
}
