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

uniform float Opacity;
uniform sampler2D _fxc_DiffuseMap_LinearWrap;

in vec2 _fxc_v_TEXCOORD0;
layout(location = 0) out vec4 _fxc_o_SV_TARGET0;

vec4 FadePS(PS_IN i)
{
    vec4 c = texture(_fxc_DiffuseMap_LinearWrap, i.UV);
    return vec4(c.xyz, (c.w * Opacity));
}

void main()
{
    PS_IN _fxc_p0;
    _fxc_p0 = PS_IN(vec4(0.0, 0.0, 0.0, 0.0), vec3(0.0, 0.0, 0.0), vec2(0.0, 0.0));
    _fxc_p0.UV = _fxc_v_TEXCOORD0;
    vec4 _fxc_r = FadePS(_fxc_p0);
    _fxc_o_SV_TARGET0 = _fxc_r;
}
