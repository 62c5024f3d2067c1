// glslangValidator -D -V -S frag -e NormalMappingPS normalmap/NormalMappingPS.hlsl
// The pixel shader NormalMappingPS() of effects/normalmap.fx (ps_3_0; NormalMapping/p0) as plain HLSL,
// written by tools/make_bench_hlsl.py.

float3 ambientLightColor = {0.1, 0.1, 0.1};
float3 lightColor = {1.0, 1.0, 1.0};
float materialKd = 0.9;
float materialKs = 0.4;
float materialShininess = 24.0;
sampler2D colorMap;
sampler2D normalMap;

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

float4 NormalMappingPS(v2f IN) : COLOR0
{
    float3 v = normalize(IN.eyeVec);
    float3 l = normalize(IN.lightVec);
    float3 color = tex2D(colorMap, IN.uv).rgb;
    float3 n = tex2D(normalMap, IN.uv).xyz * 2.0 - 1.0;
    n = normalize(n);
    return float4(phongShading(n, l, -v, color), 1.0);
}
