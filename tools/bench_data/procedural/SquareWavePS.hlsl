// glslangValidator -D -V -S frag -e SquareWavePS procedural/SquareWavePS.hlsl
// The pixel shader SquareWavePS() of effects/procedural.fx (ps_2_0; SquareWave/p0) as plain HLSL,
// written by tools/make_bench_hlsl.py.

float freq = 5.0;

struct vertexOutput
{
    float4 hposition : POSITION;
    float2 UV : TEXCOORD0;
};

float4 SquareWavePS(vertexOutput IN) : COLOR0
{
    float r = IN.UV.x * freq;
    r = fmod(r, 1);
    r = step(r, 0.5);
    return float4(r.xxx, 1);
}
