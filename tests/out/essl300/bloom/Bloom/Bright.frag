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

uniform vec2 ViewportPixelSize;
uniform float BloomThreshold;
uniform sampler2D SceneSampler;
vec2 FullTexel;

in vec2 _fxc_v_TEXCOORD0;
layout(location = 0) out vec4 _fxc_o_COLOR0;

vec4 BrightPS(vec2 UV)
{
    vec4 c = texture(SceneSampler, (UV + (FullTexel * vec2((-1), (-1)))));
    c += texture(SceneSampler, (UV + (FullTexel * vec2(1, (-1)))));
    c += texture(SceneSampler, (UV + (FullTexel * vec2((-1), 1))));
    c += texture(SceneSampler, (UV + (FullTexel * vec2(1, 1))));
    return vec4(max(((c.xyz * 0.25) - BloomThreshold), vec3(0.0)), 1.0);
}

void main()
{
    FullTexel = (1.0 / ViewportPixelSize);
    vec2 _fxc_p0;
    _fxc_p0 = _fxc_v_TEXCOORD0;
    vec4 _fxc_r = BrightPS(_fxc_p0);
    _fxc_o_COLOR0 = _fxc_r;
}
