// glslangValidator -D -V -S vert -e ToonVS toon/ToonVS.hlsl
// The vertex shader ToonVS() of effects/toon.fx (vs_3_0; Toon1/p0, Toon2/p0, Toon3/p0, ToonEdges/Maps) as plain HLSL,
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
    float viewDepth : TEXCOORD4;
};

v2f ToonVS(a2v IN)
{
    v2f OUT;
    OUT.hposition = mul(IN.position, matWVP);
    OUT.normal = mul(IN.normal.xyz, (float3x3)matWV);
    float3 worldPos = mul(IN.position, matW).xyz;
    float3 eyePos = matVI[3].xyz;
    OUT.eyeVec = mul(eyePos - worldPos, (float3x3)matV);
    OUT.lightVec = mul(lightPosition - worldPos, (float3x3)matV);
    OUT.viewDepth = mul(IN.position, matWV).z;
    return OUT;
}
