#version 330 core

uniform vec3 TintColor;
uniform float TintAmount;
uniform sampler2D SceneSamplerPoint;
const mat3 RGBtoYIQ = mat3(0.299, 0.587, 0.114, 0.595716, (-0.274453), (-0.321263), 0.211456, (-0.522591), 0.311135);
const mat3 YIQtoRGB = mat3(1.0, 0.9563, 0.621, 1.0, (-0.2721), (-0.6474), 1.0, (-1.107), 1.7046);

in vec2 _fxc_v_TEXCOORD0;
layout(location = 0) out vec4 _fxc_o_COLOR0;

vec4 Scene(vec2 UV);

vec4 Scene(vec2 UV)
{
    return texture(SceneSamplerPoint, UV);
}

vec4 TintYIQPS(vec2 UV)
{
    vec4 c = Scene(UV);
    vec3 yiq = (c.xyz * RGBtoYIQ);
    vec3 tint = (TintColor * RGBtoYIQ);
    yiq.yz = (tint.yz * TintAmount);
    return vec4(clamp((yiq * YIQtoRGB), 0.0, 1.0), c.w);
}

void main()
{
    vec2 _fxc_p0;
    _fxc_p0 = _fxc_v_TEXCOORD0;
    vec4 _fxc_r = TintYIQPS(_fxc_p0);
    _fxc_o_COLOR0 = _fxc_r;
}
