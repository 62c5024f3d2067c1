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

uniform float SceneWeight;
uniform float BloomWeight;
uniform sampler2D SceneSamplerPoint;
uniform sampler2D BlurSampler;

in vec2 _fxc_v_TEXCOORD0;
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
