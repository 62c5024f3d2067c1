#version 450 core

layout(location = 22) uniform float Time;
layout(location = 4) uniform float Gain;
layout(location = 20) uniform float SharedScale;
layout(location = 0) uniform float ConstBias;
layout(location = 24) uniform int _fxc_b_UseTint;
bool UseTint;
layout(location = 15) uniform int Mode;
layout(location = 16) uniform float OneComponent;
layout(location = 21) uniform ivec3 Steps;
layout(location = 23) uniform vec3 Tint;
layout(location = 26) uniform vec4 Weights4;
layout(location = 11) uniform float M11;
layout(location = 13) uniform mat2x3 M23;
layout(location = 14) uniform mat3 M33;
layout(location = 5) uniform vec4 GenericVec;
layout(location = 6) uniform float Kernel[5];
layout(location = 17) uniform vec4 Palette[3];
layout(location = 1) uniform vec4 FogColor;
layout(location = 3) uniform float FogStart;
layout(location = 2) uniform float FogEnd;
const float PI = 3.14159265;

layout(location = 0) in vec2 _fxc_v_TEXCOORD0;
layout(location = 0) out vec4 _fxc_o_COLOR0;

vec4 GlobalsPS(vec2 UV)
{
    float t = ((Time * Gain) * SharedScale);
    float w = 0.0;
    for (int i = 0; (i < 5); i++)
    {
        w += Kernel[i];
    }
    vec3 c = (((Palette[2].xyz * float(Mode)) * w) + (ConstBias * Weights4.xyz));
    if (UseTint)
    {
        c *= Tint;
    }
    c = ((M33 * c) * M11);
    vec3 row = (M23 * UV);
    float fog = clamp(((t - FogStart) / max((FogEnd - FogStart), 0.001)), 0.0, 1.0);
    c = ((mix((c + (row * 0.0)), FogColor.xyz, vec3(fog)) * OneComponent) * float(Steps.x));
    return vec4(((c * sin((PI * 0.5))) + (GenericVec.xyz * 0.0)), 1.0);
}

void main()
{
    UseTint = bool(_fxc_b_UseTint);
    vec2 _fxc_p0;
    _fxc_p0 = _fxc_v_TEXCOORD0;
    vec4 _fxc_r = GlobalsPS(_fxc_p0);
    _fxc_o_COLOR0 = _fxc_r;
}
