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
uniform sampler2D BlurSamplerPoint;
vec2 QuarterTexel;
const float Binomial5[5] = float[5](1.0, 4.0, 6.0, 4.0, 1.0);

in vec2 _fxc_v_TEXCOORD0;
layout(location = 0) out vec4 _fxc_o_COLOR0;

vec4 Blur5PS(vec2 UV)
{
    const vec2 Dir = vec2(1.0, 0.0);
    vec2 d = (Dir * QuarterTexel);
    vec4 sum = vec4(0);
    for (int i = (-2); (i <= 2); i++)
    {
        sum += (Binomial5[(i + 2)] * texture(BlurSamplerPoint, (UV + (d * float(i)))));
    }
    return (sum / 16.0);
}

void main()
{
    QuarterTexel = (1.0 / max(floor((ViewportPixelSize * 0.25)), vec2(1.0)));
    vec2 _fxc_p0;
    _fxc_p0 = _fxc_v_TEXCOORD0;
    vec4 _fxc_r = Blur5PS(_fxc_p0);
    _fxc_o_COLOR0 = _fxc_r;
}
