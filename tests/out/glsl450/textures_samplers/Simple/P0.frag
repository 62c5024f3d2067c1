#version 450 core

struct PixelIn
{
    vec2 UV;
    vec4 ProjUV;
};

layout(binding = 1) uniform sampler2D DiffuseSampler;
layout(binding = 0) uniform sampler2D DetailSampler;
layout(binding = 2) uniform sampler2D StateSampler;

layout(location = 0) in vec2 _fxc_v_TEXCOORD0;
layout(location = 1) in vec4 _fxc_v_TEXCOORD2;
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
