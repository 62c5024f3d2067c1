// glslangValidator -D -V -S frag -e ParallaxPS parallax/ParallaxPS.hlsl
// The pixel shader ParallaxPS() of effects/parallax.fx (ps_3_0; ParallaxMapping/p0) as plain HLSL,
// written by tools/make_bench_hlsl.py.

float3 ambientLightColor = {0.1, 0.1, 0.1};
float3 lightColor = {1.0, 1.0, 1.0};
float materialKd = 0.9;
float materialKs = 0.4;
float materialShininess = 24.0;
float HeightScale = 0.05;
float HeightBias = -0.025;
sampler2D colorMap;
sampler2D normalMap;
sampler2D heightMap;

struct v2f
{
    float4 hposition : POSITION;
    float2 uv : TEXCOORD0;
    float3 eyeVec : TEXCOORD1;
    float3 lightVec : TEXCOORD2;
};

float3 phongShading(float3 n, float3 l, float3 v, float3 color)
{
    float3 r = reflect(-l, n);
    float diff = saturate(dot(n, l));
    float spec = pow(saturate(dot(v, r)), materialShininess);
    return spec * materialKs * lightColor + color * (ambientLightColor + diff * materialKd * lightColor);
}

float3 normalMapShading(float2 uv, float3 l, float3 v)
{
    float3 color = tex2D(colorMap, uv).rgb;
    float3 n = normalize(tex2D(normalMap, uv).xyz * 2.0 - 1.0);
    return phongShading(n, l, v, color);
}

float4 ParallaxPS(v2f IN) : COLOR0
{
    float3 V = -normalize(IN.eyeVec);
    float3 l = normalize(IN.lightVec);
    float2 drift = V.xy / max(V.z, 0.1);
    float h = tex2D(heightMap, IN.uv).r;
    float2 uv = IN.uv + (h * HeightScale + HeightBias) * drift;
    return float4(normalMapShading(uv, l, V), 1.0);
}
