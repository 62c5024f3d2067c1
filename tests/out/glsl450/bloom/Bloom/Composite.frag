#version 450 core

layout(location = 1) uniform float SceneWeight;
layout(location = 0) uniform float BloomWeight;
layout(binding = 1) uniform sampler2D SceneSamplerPoint;
layout(binding = 0) uniform sampler2D BlurSampler;

layout(location = 0) in vec2 _fxc_v_TEXCOORD0;
layout(location = 0) out vec4 _fxc_o_COLOR0;

vec4 CompositePS(vec2 UV)
{
    vec4 scene = texture(SceneSamplerPoint, UV);
    vec3 bloom = texture(BlurSampler, UV).xyz;
    return vec4(((SceneWeight * scene.xyz) + (BloomWeight * bloom)), scene.w);
}

void main()
{
    vec2 _fxc_p0;
    _fxc_p0 = _fxc_v_TEXCOORD0;
    vec4 _fxc_r = CompositePS(_fxc_p0);
    _fxc_o_COLOR0 = _fxc_r;
}
