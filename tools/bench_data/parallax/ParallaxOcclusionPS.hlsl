// glslangValidator -D -V -S frag -e ParallaxOcclusionPS parallax/ParallaxOcclusionPS.hlsl
// The pixel shader ParallaxOcclusionPS() of effects/parallax.fx (ps_3_0; ParallaxOcclusion/p0) as plain HLSL,
// written by tools/make_bench_hlsl.py.

float3 ambientLightColor = {0.1, 0.1, 0.1};
float3 lightColor = {1.0, 1.0, 1.0};
float materialKd = 0.9;
float materialKs = 0.4;
float materialShininess = 24.0;
float HeightScale = 0.05;
int POMSteps = 32;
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

float3 normalMapShadingGrad(float2 uv, float2 dx, float2 dy, float3 l, float3 v)
{
    float3 color = tex2Dgrad(colorMap, uv, dx, dy).rgb;
    float3 n = normalize(tex2Dgrad(normalMap, uv, dx, dy).xyz * 2.0 - 1.0);
    return phongShading(n, l, v, color);
}

float4 ParallaxOcclusionPS(v2f IN) : COLOR0
{
    float3 V = -normalize(IN.eyeVec);
    float3 l = normalize(IN.lightVec);
    float2 dx = ddx(IN.uv);
    float2 dy = ddy(IN.uv);
    float2 uvStep = -V.xy / max(V.z, 0.1) * HeightScale / POMSteps;
    float stepDepth = 1.0 / POMSteps;
    float2 uvCur = IN.uv;
    float rayCur = 1.0;
    float hCur = tex2Dgrad(heightMap, uvCur, dx, dy).r;
    float2 uvPrev = uvCur;
    float rayPrev = rayCur;
    float hPrev = hCur;
    for (int i = 1; i <= POMSteps; i++) {
        if (hCur >= rayCur)
            break;
        uvPrev = uvCur;
        rayPrev = rayCur;
        hPrev = hCur;
        uvCur = IN.uv + i * uvStep;
        rayCur = 1.0 - i * stepDepth;
        hCur = tex2Dgrad(heightMap, uvCur, dx, dy).r;
    }
    float above = rayPrev - hPrev;
    float below = hCur - rayCur;
    float t = above / max(above + below, 1e-6);
    float2 uv = lerp(uvPrev, uvCur, t);
    return float4(normalMapShadingGrad(uv, dx, dy, l, V), 1.0);
}
