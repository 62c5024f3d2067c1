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

struct PixelIn
{
    vec2 UV;
    vec4 ProjUV;
};

uniform sampler2D DiffuseSampler;
uniform sampler2D DetailSampler;
uniform sampler2D StateSampler;

in vec2 _fxc_v_TEXCOORD0;
in vec4 _fxc_v_TEXCOORD2;
layout(location = 0) out vec4 _fxc_o_COLOR0;

vec4 _fxc_tex2Dbias(sampler2D s, vec4 c) { return texture(s, c.xy, c.w); }
vec4 _fxc_tex2Dproj(sampler2D s, vec4 c) { return textureProj(s, c); }

vec4 SimplePS(PixelIn IN)
{
    vec4 c = texture(DiffuseSampler, IN.UV);
    c.xyz *= _fxc_tex2Dproj(StateSampler, IN.ProjUV).xyz;
    return (c * _fxc_tex2Dbias(DetailSampler, vec4(IN.UV, 0, 0.5)));
}

void main()
{
    PixelIn _fxc_p0;
    _fxc_p0 = PixelIn(vec2(0.0, 0.0), vec4(0.0, 0.0, 0.0, 0.0));
    _fxc_p0.UV = _fxc_v_TEXCOORD0;
    _fxc_p0.ProjUV = _fxc_v_TEXCOORD2;
    vec4 _fxc_r = SimplePS(_fxc_p0);
    _fxc_o_COLOR0 = _fxc_r;
}
