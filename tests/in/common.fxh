// common.fxh -- shared declarations included by preprocessor.fx (test corpus header).
#ifndef COMMON_FXH
#define COMMON_FXH 1

#define COMMON_VERSION 110
#define SATURATE3(v) clamp((v), float3(0, 0, 0), float3(1, 1, 1))

float4x4 WorldViewProj : WorldViewProjection;

struct CommonVertex
{
    float4 Position : POSITION;
    float2 UV : TEXCOORD0;
};

float3 CommonGamma(float3 c, float g)
{
    return pow(SATURATE3(c), 1.0 / g);
}

#endif // COMMON_FXH
