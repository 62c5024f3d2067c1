// glslangValidator -D -V -S frag -e SquareWaveFilteredPS procedural/SquareWaveFilteredPS.hlsl
// The pixel shader SquareWaveFilteredPS() of effects/procedural.fx (ps_3_0; SquareWaveFiltered/p0) as plain HLSL,
// written by tools/make_bench_hlsl.py.

float freq = 5.0;

struct vertexOutput
{
    float4 hposition : POSITION;
    float2 UV : TEXCOORD0;
};

float SquareWaveIntegral(float t)
{
    return 0.5 * floor(t) + min(frac(t), 0.5);
}

float4 SquareWaveFilteredPS(vertexOutput IN) : COLOR0
{
    float x = IN.UV.x * freq;
    float w = fwidth(x);
    float c = frac(x);
    float box = (SquareWaveIntegral(c + 0.5 * w) - SquareWaveIntegral(c - 0.5 * w)) / max(w, 1e-4);
    float r = w > 1e-4 ? box : step(c, 0.5);
    return float4(r.xxx, 1);
}
