// glslangValidator -D -V -S vert -e TangentSpaceVS parallax/TangentSpaceVS.hlsl
// The vertex shader TangentSpaceVS() of effects/parallax.fx (vs_3_0; ParallaxMapping/p0, ParallaxOcclusion/p0) as plain HLSL,
// written by tools/make_bench_hlsl.py.

float4x4 matW;
float4x4 matVI;
float4x4 matWVP;
float3 lightPosition = {-10.0, 10.0, -10.0};
float2 UVTile = {4.0, 2.0};

struct a2v
{
    float4 position : POSITION;
    float3 normal : NORMAL;
    float2 uv : TEXCOORD0;
    float3 tangent : TANGENT;
    float3 binormal : BINORMAL;
};

struct v2f
{
    float4 hposition : POSITION;
    float2 uv : TEXCOORD0;
    float3 eyeVec : TEXCOORD1;
    float3 lightVec : TEXCOORD2;
};

v2f TangentSpaceVS(a2v IN)
{
    v2f OUT;
    OUT.hposition = mul(IN.position, matWVP);
    OUT.uv = IN.uv * UVTile;
    float3x3 tangentMap = float3x3(IN.tangent, IN.binormal, IN.normal);
    tangentMap = transpose(mul(tangentMap, (float3x3)matW));
    float3 vertexPos = mul(IN.position, matW).xyz;
    float3 eyeVec = vertexPos - matVI[3].xyz;
    OUT.eyeVec = mul(eyeVec, tangentMap);
    float3 lightVec = lightPosition - vertexPos;
    OUT.lightVec = mul(lightVec, tangentMap);
    return OUT;
}
