// glslangValidator -D -V -S frag -e ToonMapsPS toon/ToonMapsPS.hlsl
// The pixel shader ToonMapsPS() of effects/toon.fx (ps_3_0; ToonEdges/Maps) as plain HLSL,
// written by tools/make_bench_hlsl.py.

float3 lightColor = {1.0, 1.0, 1.0};
float3 materialColor = {0.95, 0.55, 0.15};
float Tones = 3.0;
float ShadowTone = 0.7;
float materialKs = 0.4;
float materialShininess = 32.0;
float SpecularThreshold = 0.5;
float DepthRange = 10.0;

struct v2f
{
    float4 hposition : POSITION;
    float3 normal : TEXCOORD1;
    float3 lightVec : TEXCOORD2;
    float3 eyeVec : TEXCOORD3;
    float viewDepth : TEXCOORD4;
};

struct ToonTargets
{
    float4 normal : COLOR0;
    float4 depth : COLOR1;
    float4 tone : COLOR2;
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

ToonTargets ToonMapsPS(v2f IN)
{
    ToonTargets OUT;
    OUT.normal = float4(normalize(IN.normal) * 0.5 + 0.5, 1.0);
    float d = IN.viewDepth / DepthRange;
    OUT.depth = float4(d, d, d, 1.0);
    OUT.tone = float4(ToonShade(IN, Tones), 1.0);
    return OUT;
}
