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

uniform float alpha1;
uniform float alpha2;
uniform float alpha3;
uniform sampler2D tex1Sampler;
uniform sampler2D tex2Sampler;
uniform sampler2D tex3Sampler;

in vec2 _fxc_v_TEXCOORD0;
layout(location = 0) out vec4 _fxc_o_COLOR0;

vec4 WeightedSumPS(vertex2fragment IN)
{
    vec4 texel1 = texture(tex1Sampler, IN.UV);
    vec4 texel2 = texture(tex2Sampler, IN.UV);
    vec4 texel3 = texture(tex3Sampler, IN.UV);
    vec3 result = (((texel1.xyz * alpha1) + (texel2.xyz * alpha2)) + (texel3.xyz * alpha3));
    return vec4(result, texel1.w);
}

void main()
{
    vertex2fragment _fxc_p0;
    _fxc_p0 = vertex2fragment(vec4(0.0, 0.0, 0.0, 0.0), vec2(0.0, 0.0));
    _fxc_p0.UV = _fxc_v_TEXCOORD0;
    vec4 _fxc_r = WeightedSumPS(_fxc_p0);
    _fxc_o_COLOR0 = _fxc_r;
}
