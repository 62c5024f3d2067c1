#version 330 core

uniform vec2 ViewportPixelSize;
uniform sampler2D SceneSamplerPoint;
vec2 Texel;
const float Binomial3[3] = float[3](1.0, 2.0, 1.0);

in vec2 _fxc_v_TEXCOORD0;
layout(location = 0) out vec4 _fxc_o_COLOR0;

vec4 Gaussian3x3PS(vec2 UV)
{
    vec4 sum = vec4(0);
    for (int j = (-1); (j <= 1); j++)
    {
        for (int i = (-1); (i <= 1); i++)
        {
            sum += ((Binomial3[(j + 1)] * Binomial3[(i + 1)]) * texture(SceneSamplerPoint, (UV + (Texel * vec2(i, j)))));
        }
    }
    return (sum / 16.0);
}

void main()
{
    Texel = (1.0 / ViewportPixelSize);
    vec2 _fxc_p0;
    _fxc_p0 = _fxc_v_TEXCOORD0;
    vec4 _fxc_r = Gaussian3x3PS(_fxc_p0);
    _fxc_o_COLOR0 = _fxc_r;
}
