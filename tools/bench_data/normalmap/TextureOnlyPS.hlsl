// glslangValidator -D -V -S frag -e TextureOnlyPS normalmap/TextureOnlyPS.hlsl
// The pixel shader TextureOnlyPS() of effects/normalmap.fx (ps_3_0; TextureOnly/p0) as plain HLSL,
// written by tools/make_bench_hlsl.py.

sampler2D colorMap;

struct v2f
{
    float4 hposition : POSITION;
    float2 uv : TEXCOORD0;
    float3 eyeVec : TEXCOORD1;
    float3 lightVec : TEXCOORD2;
};

float4 TextureOnlyPS(v2f IN) : COLOR0
{
    return float4(tex2D(colorMap, IN.uv).rgb, 1.0);
}
