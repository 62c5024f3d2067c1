#version 450 core

layout(binding = 0) uniform sampler2D SceneSamplerPoint;
const mat3 RGBtoYIQ = mat3(0.299, 0.587, 0.114, 0.595716, (-0.274453), (-0.321263), 0.211456, (-0.522591), 0.311135);

layout(location = 0) in vec2 _fxc_v_TEXCOORD0;
layout(location = 0) out vec4 _fxc_o_COLOR0;

vec4 Scene(vec2 UV);

vec4 Scene(vec2 UV)
{
    return texture(SceneSamplerPoint, UV);
}

vec4 GreyYIQPS(vec2 UV)
{
    vec4 c = Scene(UV);
    float y = dot(RGBtoYIQ[0], c.xyz);
    return vec4(clamp(vec3(y), 0.0, 1.0), c.w);
}

void main()
{
    vec2 _fxc_p0;
    _fxc_p0 = _fxc_v_TEXCOORD0;
    vec4 _fxc_r = GreyYIQPS(_fxc_p0);
    _fxc_o_COLOR0 = _fxc_r;
}
