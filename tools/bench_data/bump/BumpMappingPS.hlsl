// glslangValidator -D -V -S frag -e BumpMappingPS bump/BumpMappingPS.hlsl
// The pixel shader BumpMappingPS() of effects/bump.fx (ps_3_0; BumpMapping/p0) as plain HLSL,
// written by tools/make_bench_hlsl.py.

float3 ambientLightColor = {0.1, 0.1, 0.1};
float3 lightColor = {1.0, 1.0, 1.0};
float materialKd = 0.9;
float materialKs = 0.4;
float materialShininess = 24.0;
float BumpScale = 6.0;
float HeightMapSize = 256.0;
sampler2D colorMap;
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

float4 BumpMappingPS(v2f IN) : COLOR0
{
    float3 v = normalize(IN.eyeVec);
    float3 l = normalize(IN.lightVec);
    float texel = 1.0 / HeightMapSize;
    float h0 = tex2D(heightMap, IN.uv).r;
    float hu = tex2D(heightMap, IN.uv + float2(texel, 0.0)).r;
    float hv = tex2D(heightMap, IN.uv + float2(0.0, texel)).r;
    float3 n = normalize(float3(-(hu - h0) * BumpScale, -(hv - h0) * BumpScale, 1.0));
    float3 color = tex2D(colorMap, IN.uv).rgb;
    return float4(phongShading(n, l, -v, color), 1.0);
}
