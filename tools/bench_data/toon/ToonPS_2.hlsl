// glslangValidator -D -V -S frag -e ToonPS toon/ToonPS_2.hlsl
// The pixel shader ToonPS(tones = 2.0) of effects/toon.fx (ps_3_0; Toon2/p0) as plain HLSL,
// written by tools/make_bench_hlsl.py.

float3 lightColor = {1.0, 1.0, 1.0};
float3 materialColor = {0.95, 0.55, 0.15};
float ShadowTone = 0.7;
float materialKs = 0.4;
float materialShininess = 32.0;
float SpecularThreshold = 0.5;

struct v2f
{
    float4 hposition : POSITION;
    float3 normal : TEXCOORD1;
    float3 lightVec : TEXCOORD2;
    float3 eyeVec : TEXCOORD3;
    float viewDepth : TEXCOORD4;
};

float ToneOf(float d, float tones)
{
    float n = max(floor(tones + 0.5), 1.0);
    float k = min(floor(saturate(d) * n), n - 1.0);
    return n > 1.0 ? lerp(ShadowTone, 1.0, k / max(n - 1.0, 1.0)) : 1.0;
}

float3 ToonShade(v2f IN, float tones)
{
    float3 N = normalize(IN.normal);
    float3 L = normalize(IN.lightVec);
    float3 V = normalize(IN.eyeVec);
    float3 H = normalize(L + V);
    float tone = ToneOf(saturate(dot(N, L)), tones);
    float hi = step(SpecularThreshold, pow(saturate(dot(N, H)), materialShininess));
    return materialColor * lightColor * tone + materialKs * lightColor * hi;
}

#define tones 2.0
float4 ToonPS(v2f IN) : COLOR0
{
    return float4(ToonShade(IN, tones), 1.0);
}
#undef tones
