#version 450 core

struct vertex2fragment
{
    vec4 hposition;
    vec2 UV;
};

layout(binding = 0) uniform sampler2D tex1Sampler;
layout(binding = 1) uniform sampler2D tex2Sampler;
layout(binding = 2) uniform sampler2D tex3Sampler;

layout(location = 0) in vec2 _fxc_v_TEXCOORD0;
layout(location = 0) out vec4 _fxc_o_COLOR0;

vec4 TerrainPS(vertex2fragment IN)
{
    vec4 texel1 = texture(tex1Sampler, IN.UV);
    vec4 texel2 = texture(tex2Sampler, IN.UV);
    vec4 texel3 = texture(tex3Sampler, IN.UV);
    vec4 result = mix(texel1, texel2, vec4(texel2.w));
    result = mix(result, texel3, vec4(texel3.w));
    return vec4(result.xyz, texel1.w);
}

void main()
{
    vertex2fragment _fxc_p0;
    _fxc_p0 = vertex2fragment(vec4(0.0, 0.0, 0.0, 0.0), vec2(0.0, 0.0));
    _fxc_p0.UV = _fxc_v_TEXCOORD0;
    vec4 _fxc_r = TerrainPS(_fxc_p0);
    _fxc_o_COLOR0 = _fxc_r;
}
