#version 450 core

layout(location = 0) uniform vec2 ViewportPixelSize;
layout(binding = 0) uniform sampler2D SceneSamplerPoint;
vec2 Texel;

layout(location = 0) in vec2 _fxc_v_TEXCOORD0;
layout(location = 0) out vec4 _fxc_o_COLOR0;

vec4 Box3x3PS(vec2 UV)
{
    vec4 sum = vec4(0);
    for (int j = (-1); (j <= 1); j++)
    {
        for (int i = (-1); (i <= 1); i++)
        {
            sum += texture(SceneSamplerPoint, (UV + (Texel * vec2(i, j))));
        }
    }
    return (sum / 9.0);
}

void main()
{
    Texel = (1.0 / ViewportPixelSize);
    vec2 _fxc_p0;
    _fxc_p0 = _fxc_v_TEXCOORD0;
    vec4 _fxc_r = Box3x3PS(_fxc_p0);
    _fxc_o_COLOR0 = _fxc_r;
}
