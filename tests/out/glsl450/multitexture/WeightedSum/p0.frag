#version 450 core

struct vertex2fragment
{
    vec4 hposition;
    vec2 UV;
};

layout(location = 0) uniform float alpha1;
layout(location = 1) uniform float alpha2;
layout(location = 2) uniform float alpha3;
layout(binding = 0) uniform sampler2D tex1Sampler;
layout(binding = 1) uniform sampler2D tex2Sampler;
layout(binding = 2) uniform sampler2D tex3Sampler;

layout(location = 0) in vec2 _fxc_v_TEXCOORD0;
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
