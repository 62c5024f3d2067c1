// glslangValidator -D -V -S frag -e LightingPS phong/LightingPS.hlsl
// The pixel shader LightingPS() of effects/phong.fx (ps_2_0; Phong/p0) as plain HLSL,
// written by tools/make_bench_hlsl.py.

float3 ambientLightColor = {0.1, 0.1, 0.1};
float3 lightColor = {1.0, 1.0, 1.0};
float3 materialColor = {0.8, 0.3, 0.2};
float materialKd = 0.8;
float materialKs = 0.5;
float materialShininess = 32.0;

struct v2f
{
    float4 hposition : POSITION;
    float3 normal : TEXCOORD1;
    float3 lightVec : TEXCOORD2;
    float3 eyeVec : TEXCOORD3;
};

float4 LightingPS(v2f IN) : COLOR0
{
    float3 N = normalize(IN.normal);
    float3 L = normalize(IN.lightVec);
    float3 V = normalize(IN.eyeVec);
    float3 R = reflect(-L, N);
    float diff = saturate(dot(N, L));
    float spec = pow(saturate(dot(V, R)), materialShininess);
    float3 rgb = spec * materialKs * lightColor + materialColor * (ambientLightColor + diff * materialKd * lightColor);
    return float4(rgb, 1.0);
}
