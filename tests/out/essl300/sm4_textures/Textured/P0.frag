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

struct PS_IN
{
    vec4 Pos;
    vec3 Normal;
    vec2 UV;
};

uniform sampler2D _fxc_DetailMap_LinearWrap;
uniform sampler2D _fxc_DetailMap_PointClamp;
uniform sampler2D _fxc_DiffuseMap;
uniform sampler2D _fxc_DiffuseMap_LinearWrap;
uniform samplerCube _fxc_EnvMap_LinearWrap;
uniform int _fxc_levels_DiffuseMap;

in vec3 _fxc_v_NORMAL0;
in vec2 _fxc_v_TEXCOORD0;
layout(location = 0) out vec4 _fxc_o_SV_TARGET0;

vec4 _fxc_load2D(sampler2D s, ivec3 l) { return texelFetch(s, l.xy, l.z); }

vec4 PS(PS_IN i)
{
    vec4 c = texture(_fxc_DiffuseMap_LinearWrap, i.UV);
    vec4 d = textureLod(_fxc_DetailMap_PointClamp, (i.UV * 4.0), float(0));
    vec4 b = texture(_fxc_DetailMap_LinearWrap, i.UV, (-0.5));
    vec4 g = textureGrad(_fxc_DiffuseMap_LinearWrap, i.UV, dFdx(i.UV), dFdy(i.UV));
    vec3 e = texture(_fxc_EnvMap_LinearWrap, normalize(i.Normal)).xyz;
    uint width;
    uint height;
    uint levels;
    width = uint(textureSize(_fxc_DiffuseMap, int(uint(0))).x), height = uint(textureSize(_fxc_DiffuseMap, int(uint(0))).y), levels = uint(_fxc_levels_DiffuseMap);
    ivec3 texel = ivec3(i.Pos.xy, 0);
    vec4 exact = _fxc_load2D(_fxc_DiffuseMap, texel);
    vec4 left = texelFetchOffset(_fxc_DiffuseMap, texel.xy, texel.z, ivec2((-1), 0));
    float texelArea = (1.0 / (float(width) * float(height)));
    vec3 rgb = (((c.xyz * d.xyz) + (e * 0.25)) + ((exact.xyz - left.xyz) * texelArea));
    return vec4((rgb + ((b.xyz + g.xyz) * 0.1)), ((c.w * float(levels)) / max(float(levels), 1.0)));
}

void main()
{
    PS_IN _fxc_p0;
    _fxc_p0 = PS_IN(vec4(0.0, 0.0, 0.0, 0.0), vec3(0.0, 0.0, 0.0), vec2(0.0, 0.0));
    _fxc_p0.Pos = gl_FragCoord;
    _fxc_p0.Normal = _fxc_v_NORMAL0;
    _fxc_p0.UV = _fxc_v_TEXCOORD0;
    vec4 _fxc_r = PS(_fxc_p0);
    _fxc_o_SV_TARGET0 = _fxc_r;
}
