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

uniform float Time;
uniform float Gain;
uniform float SharedScale;
uniform float ConstBias;
uniform bool UseTint;
uniform int Mode;
uniform float OneComponent;
uniform ivec3 Steps;
uniform vec3 Tint;
uniform vec4 Weights4;
uniform float M11;
uniform mat2x3 M23;
uniform mat3 M33;
uniform vec4 GenericVec;
uniform float Kernel[5];
uniform vec4 Palette[3];
uniform vec4 FogColor;
uniform float FogStart;
uniform float FogEnd;
const float PI = 3.14159265;

in vec2 _fxc_v_TEXCOORD0;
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
    vec2 _fxc_p0;
    _fxc_p0 = _fxc_v_TEXCOORD0;
    vec4 _fxc_r = GlobalsPS(_fxc_p0);
    _fxc_o_COLOR0 = _fxc_r;
}
