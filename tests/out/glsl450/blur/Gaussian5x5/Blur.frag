#version 450 core

layout(location = 0) uniform vec2 ViewportPixelSize;
layout(binding = 0) uniform sampler2D SceneSamplerPoint;
vec2 Texel;
const float Binomial5[5] = float[5](1.0, 4.0, 6.0, 4.0, 1.0);

layout(location = 0) in vec2 _fxc_v_TEXCOORD0;
layout(location = 0) out vec4 _fxc_o_COLOR0;

vec4 Gaussian5x5PS(vec2 UV)
{
    vec4 sum = vec4(0);
    for (int j = (-2); (j <= 2); j++)
    {
        for (int i = (-2); (i <= 2); i++)
        {
            sum += ((Binomial5[(j + 2)] * Binomial5[(i + 2)]) * texture(SceneSamplerPoint, (UV + (Texel * vec2(i, j)))));
        }
    }
    return (sum / 256.0);
}

void main()
{
    Texel = (1.0 / ViewportPixelSize);
    vec2 _fxc_p0;
    _fxc_p0 = _fxc_v_TEXCOORD0;
    vec4 _fxc_r = Gaussian5x5PS(_fxc_p0);
    _fxc_o_COLOR0 = _fxc_r;
}
