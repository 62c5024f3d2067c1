// glslangValidator -D -V -S vert -e LightingVS phong/LightingVS.hlsl
// The vertex shader LightingVS() of effects/phong.fx (vs_2_0; Phong/p0, BlinnPhong/p0) as plain HLSL,
// written by tools/make_bench_hlsl.py.

float4x4 matW;
float4x4 matV;
float4x4 matVI;
float4x4 matWV;
float4x4 matWVP;
float3 lightPosition = {-10.0, 10.0, -10.0};

struct a2v
{
    float4 position : POSITION;
    float4 normal : NORMAL;
};

struct v2f
{
    float4 hposition : POSITION;
    float3 normal : TEXCOORD1;
    float3 lightVec : TEXCOORD2;
    float3 eyeVec : TEXCOORD3;
};

v2f LightingVS(a2v IN)
{
    v2f OUT;
    OUT.hposition = mul(IN.position, matWVP);
    OUT.normal = mul(IN.normal.xyz, (float3x3)matWV);
    float3 worldPos = mul(IN.position, matW).xyz;
    float3 eyePos = matVI[3].xyz;
    OUT.eyeVec = mul(eyePos - worldPos, (float3x3)matV);
    OUT.lightVec = mul(lightPosition - worldPos, (float3x3)matV);
    return OUT;
}
