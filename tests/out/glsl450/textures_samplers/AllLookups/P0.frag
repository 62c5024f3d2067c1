#version 450 core

struct PixelIn
{
    vec2 UV;
    vec3 Normal;
    vec4 ProjUV;
};

uniform sampler2D DiffuseSampler;
uniform sampler1D RampSampler;
uniform sampler2D DetailSampler;
uniform sampler3D NoiseSampler;
uniform samplerCube EnvSampler;
uniform sampler2D BorderSampler;
uniform sampler2D StateSampler;

layout(location = 0) in vec2 _fxc_v_TEXCOORD0;
layout(location = 1) in vec3 _fxc_v_TEXCOORD1;
layout(location = 2) in vec4 _fxc_v_TEXCOORD2;
layout(location = 0) out vec4 _fxc_o_COLOR0;

vec4 AllLookupsPS(PixelIn IN)
{
    vec4 base = texture(DiffuseSampler, IN.UV);
    vec4 ramp = texture(RampSampler, base.y);
    vec4 detail = textureGrad(DetailSampler, (IN.UV * 8.0), dFdx((IN.UV * 8.0)), dFdy((IN.UV * 8.0)));
    vec4 noise = texture(NoiseSampler, vec3(IN.UV, 0.5));
    vec4 env = texture(EnvSampler, normalize(IN.Normal));
    vec4 lod = textureLod(BorderSampler, vec4(IN.UV, 0, 2).xy, vec4(IN.UV, 0, 2).w);
    vec4 bias = texture(DiffuseSampler, vec4(IN.UV, 0, (-1)).xy, vec4(IN.UV, 0, (-1)).w);
    vec4 proj = textureProj(StateSampler, IN.ProjUV);
    vec4 grad = textureGrad(DetailSampler, IN.UV, dFdx(IN.UV), dFdy(IN.UV));
    vec4 more = ((((textureLod(RampSampler, vec4(base.x, 0, 0, 0).x, vec4(base.x, 0, 0, 0).w) + texture(NoiseSampler, vec4(IN.UV, 0.25, 1).xyz, vec4(IN.UV, 0.25, 1).w)) + textureLod(EnvSampler, vec4(IN.Normal, 1).xyz, vec4(IN.Normal, 1).w)) + texture(EnvSampler, vec4(IN.Normal, 0.5).xyz, vec4(IN.Normal, 0.5).w)) + textureGrad(BorderSampler, IN.UV, vec2(0, 0), vec2(0, 0)));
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
