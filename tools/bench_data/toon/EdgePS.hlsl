// glslangValidator -D -V -S frag -e EdgePS toon/EdgePS.hlsl
// The pixel shader EdgePS() of effects/toon.fx (ps_3_0; ToonEdges/Edges) as plain HLSL,
// written by tools/make_bench_hlsl.py.

float2 ViewportPixelSize;
float NormalEdgeThreshold = 1.0;
float DepthEdgeThreshold = 0.1;
sampler2D NormalSamplerPoint;
sampler2D DepthSamplerPoint;
static float2 TexelSize = 1.0 / ViewportPixelSize;

float3 NormalAt(float2 uv, float dx, float dy)
{
    return tex2D(NormalSamplerPoint, uv + TexelSize * float2(dx, dy)).xyz * 2.0 - 1.0;
}

float DepthAt(float2 uv, float dx, float dy)
{
    return tex2D(DepthSamplerPoint, uv + TexelSize * float2(dx, dy)).x;
}

float4 EdgePS(float2 UV : TEXCOORD0) : COLOR0
{
    float3 n00 = NormalAt(UV, -1, -1), n10 = NormalAt(UV, 0, -1), n20 = NormalAt(UV, 1, -1);
    float3 n01 = NormalAt(UV, -1, 0), n21 = NormalAt(UV, 1, 0);
    float3 n02 = NormalAt(UV, -1, 1), n12 = NormalAt(UV, 0, 1), n22 = NormalAt(UV, 1, 1);
    float3 ngx = n20 + 2.0 * n21 + n22 - (n00 + 2.0 * n01 + n02);
    float3 ngy = n02 + 2.0 * n12 + n22 - (n00 + 2.0 * n10 + n20);
    float gN = sqrt(dot(ngx, ngx) + dot(ngy, ngy));
    float d00 = DepthAt(UV, -1, -1), d10 = DepthAt(UV, 0, -1), d20 = DepthAt(UV, 1, -1);
    float d01 = DepthAt(UV, -1, 0), d21 = DepthAt(UV, 1, 0);
    float d02 = DepthAt(UV, -1, 1), d12 = DepthAt(UV, 0, 1), d22 = DepthAt(UV, 1, 1);
    float dgx = d20 + 2.0 * d21 + d22 - (d00 + 2.0 * d01 + d02);
    float dgy = d02 + 2.0 * d12 + d22 - (d00 + 2.0 * d10 + d20);
    float gD = sqrt(dgx * dgx + dgy * dgy);
    float edge = max(step(NormalEdgeThreshold, gN), step(DepthEdgeThreshold, gD));
    return float4(edge, edge, edge, 1.0);
}
