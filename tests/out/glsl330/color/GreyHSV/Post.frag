#version 330 core

uniform sampler2D SceneSamplerPoint;

in vec2 _fxc_v_TEXCOORD0;
layout(location = 0) out vec4 _fxc_o_COLOR0;

vec4 Scene(vec2 UV);

vec4 Scene(vec2 UV)
{
    return texture(SceneSamplerPoint, UV);
}

vec4 GreyHSVPS(vec2 UV)
{
    vec4 c = Scene(UV);
    float g = max(c.x, max(c.y, c.z));
    return vec4(clamp(vec3(g), 0.0, 1.0), c.w);
}

void main()
{
    vec2 _fxc_p0;
    _fxc_p0 = _fxc_v_TEXCOORD0;
    vec4 _fxc_r = GreyHSVPS(_fxc_p0);
    _fxc_o_COLOR0 = _fxc_r;
}
