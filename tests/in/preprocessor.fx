// preprocessor.fx -- preprocessor directives and macros (fx_2_0).
// Covers: #include "..." of a guarded header, object-like and function-like #define used in
// declarations and code, multi-line macros, #undef and redefinition, #if / #elif / #else
// with arithmetic and defined(), #ifdef / #ifndef, nested conditionals, the # (stringize)
// and ## (paste) operators, macros expanding to other macros, and #pragma pack_matrix.

#include "common.fxh"
#pragma pack_matrix(row_major)

#define QUALITY 2
#define TAPS (QUALITY * 2 + 1)
#define SQUARE(x) ((x) * (x))
#define LERP3(a, b, t) lerp((a), (b), (t))
#define CONCAT(a, b) a##b
#define STRINGIZE(x) #x
#define MAKE_PARAM(type, name, value) \
    type CONCAT(g, name) < string UIName = STRINGIZE(name); > = value;

#if QUALITY >= 3
    #define SAMPLE_SCALE 0.125
#elif QUALITY == 2
    #define SAMPLE_SCALE 0.25
#else
    #define SAMPLE_SCALE 1.0
#endif

#if defined(COMMON_FXH) && !defined(NO_TINT) && COMMON_VERSION > 100
    #define USE_TINT 1
#endif

#ifdef USE_TINT
MAKE_PARAM(float3, Tint, float3(1.0, 0.9, 0.8))
#else
static const float3 gTint = float3(1, 1, 1);
#endif

#ifndef GAMMA
    #define GAMMA 2.2
#endif

MAKE_PARAM(float, Exposure, 1.25)
MAKE_PARAM(float, Contrast, 1.1)

#define TEMP_SCALE 3.0
static const float TempScale = TEMP_SCALE;
#undef TEMP_SCALE
#define TEMP_SCALE 4.0

float4x4 RowMajorByPragma : World;
texture SceneTex;
sampler2D SceneSampler = sampler_state { Texture = <SceneTex>; MinFilter = Linear; MagFilter = Linear; };

CommonVertex PreprocessorVS(CommonVertex IN)
{
    CommonVertex OUT;
    OUT.Position = mul(mul(IN.Position, RowMajorByPragma), WorldViewProj);
    OUT.UV = IN.UV;
    return OUT;
}

float4 PreprocessorPS(float2 UV : TEXCOORD0) : COLOR0
{
    float3 sum = 0;
    for (int i = 0; i < TAPS; i++)
        sum += tex2D(SceneSampler, UV + float2(i - TAPS / 2, 0) * 0.001).rgb;
    sum *= 1.0 / TAPS;
#if QUALITY > 1
    #ifdef USE_TINT
    sum *= gTint;
    #endif
    sum = LERP3(sum, SQUARE(sum), SAMPLE_SCALE);
#endif
    float3 c = (sum - 0.5) * gContrast + 0.5;
    c = CommonGamma(c * gExposure * (TempScale / TEMP_SCALE), GAMMA);
    return float4(c, 1.0);
}

technique Preprocessor
{
    pass P0
    {
        VertexShader = compile vs_2_0 PreprocessorVS();
        PixelShader = compile ps_2_0 PreprocessorPS();
    }
}
