// glslangValidator -D -V -S frag -e Box3x3PS blur/Box3x3PS.hlsl
// The pixel shader Box3x3PS() of effects/blur.fx (ps_3_0; Box3x3/Blur) as plain HLSL,
// written by tools/make_bench_hlsl.py.

float2 ViewportPixelSize;
sampler2D SceneSamplerPoint;
static float2 Texel = 1.0 / ViewportPixelSize;

float4 Box3x3PS(float2 UV : TEXCOORD0) : COLOR0
{
    float4 sum = 0;
    for (int j = -1; j <= 1; j++)
        for (int i = -1; i <= 1; i++)
            sum += tex2D(SceneSamplerPoint, UV + Texel * float2(i, j));
    return sum / 9.0;
}
