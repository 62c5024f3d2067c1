#version 450 core

layout(location = 0) uniform float Brightness;
layout(location = 1) uniform float Contrast;
layout(binding = 0) uniform sampler2D SceneSamplerPoint;

layout(location = 0) in vec2 _fxc_v_TEXCOORD0;
layout(location = 0) out vec4 _fxc_o_COLOR0;

vec4 Scene(vec2 UV);

vec4 Scene(vec2 UV)
{
    return texture(SceneSamplerPoint, UV);
}

vec4 BrightnessContrastPS(vec2 UV)
{
    vec4 c = Scene(UV);
    vec3 f = (((c.xyz - 0.5) * Contrast) + 0.5);
    f = (f + Brightness);
    return vec4(clamp(f, 0.0, 1.0), c.w);
}

void main()
{
    vec2 _fxc_p0;
    _fxc_p0 = _fxc_v_TEXCOORD0;
    vec4 _fxc_r = BrightnessContrastPS(_fxc_p0);
    _fxc_o_COLOR0 = _fxc_r;
}
