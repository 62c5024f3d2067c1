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
    vec3 Normal;
    vec4 ProjUV;
};

uniform sampler2D DiffuseSampler;
uniform sampler2D RampSampler;
uniform sampler2D DetailSampler;
uniform sampler3D NoiseSampler;
uniform samplerCube EnvSampler;
uniform sampler2D BorderSampler;
uniform sampler2D StateSampler;

in vec2 _fxc_v_TEXCOORD0;
in vec3 _fxc_v_TEXCOORD1;
in vec4 _fxc_v_TEXCOORD2;
layout(location = 0) out vec4 _fxc_o_COLOR0;

vec4 _fxc_tex1Dlod(sampler2D s, vec4 c) { return textureLod(s, vec2(c.x, 0.5), c.w); }
vec4 _fxc_tex2Dbias(sampler2D s, vec4 c) { return texture(s, c.xy, c.w); }
vec4 _fxc_tex2Dlod(sampler2D s, vec4 c) { return textureLod(s, c.xy, c.w); }
vec4 _fxc_tex2Dproj(sampler2D s, vec4 c) { return textureProj(s, c); }
vec4 _fxc_tex3Dbias(sampler3D s, vec4 c) { return texture(s, c.xyz, c.w); }
vec4 _fxc_texCUBEbias(samplerCube s, vec4 c) { return texture(s, c.xyz, c.w); }
vec4 _fxc_texCUBElod(samplerCube s, vec4 c) { return textureLod(s, c.xyz, c.w); }

vec4 AllLookupsPS(PixelIn IN)
{
    vec4 base = texture(DiffuseSampler, IN.UV);
    vec4 ramp = texture(RampSampler, vec2(base.y, 0.5));
    vec4 detail = textureGrad(DetailSampler, (IN.UV * 8.0), dFdx((IN.UV * 8.0)), dFdy((IN.UV * 8.0)));
    vec4 noise = texture(NoiseSampler, vec3(IN.UV, 0.5));
    vec4 env = texture(EnvSampler, normalize(IN.Normal));
    vec4 lod = _fxc_tex2Dlod(BorderSampler, vec4(IN.UV, 0, 2));
    vec4 bias = _fxc_tex2Dbias(DiffuseSampler, vec4(IN.UV, 0, (-1)));
    vec4 proj = _fxc_tex2Dproj(StateSampler, IN.ProjUV);
    vec4 grad = textureGrad(DetailSampler, IN.UV, dFdx(IN.UV), dFdy(IN.UV));
    vec4 more = ((((_fxc_tex1Dlod(RampSampler, vec4(base.x, 0, 0, 0)) + _fxc_tex3Dbias(NoiseSampler, vec4(IN.UV, 0.25, 1))) + _fxc_texCUBElod(EnvSampler, vec4(IN.Normal, 1))) + _fxc_texCUBEbias(EnvSampler, vec4(IN.Normal, 0.5))) + textureGrad(BorderSampler, IN.UV, vec2(0, 0), vec2(0, 0)));
    vec4 c = ((((base * ramp) * detail) + (noise * 0.1)) + (env * 0.2));
    return (c + (((((lod + bias) + proj) + grad) + more) * 0.05));
}

void main()
{
    PixelIn _fxc_p0;
    _fxc_p0 = PixelIn(vec2(0.0, 0.0), vec3(0.0, 0.0, 0.0), vec4(0.0, 0.0, 0.0, 0.0));
    _fxc_p0.UV = _fxc_v_TEXCOORD0;
    _fxc_p0.Normal = _fxc_v_TEXCOORD1;
    _fxc_p0.ProjUV = _fxc_v_TEXCOORD2;
    vec4 _fxc_r = AllLookupsPS(_fxc_p0);
    _fxc_o_COLOR0 = _fxc_r;
}
