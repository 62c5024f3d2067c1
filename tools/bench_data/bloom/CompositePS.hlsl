// glslangValidator -D -V -S frag -e CompositePS bloom/CompositePS.hlsl
// The pixel shader CompositePS() of effects/bloom.fx (ps_3_0; Bloom/Composite) as plain HLSL,
// written by tools/make_bench_hlsl.py.

float SceneWeight = 1.0;
float BloomWeight = 2.5;
sampler2D SceneSamplerPoint;
sampler2D BlurSampler;

float4 CompositePS(float2 UV : TEXCOORD0) : COLOR0
{
    float4 scene = tex2D(SceneSamplerPoint, UV);
    float3 bloom = tex2D(BlurSampler, UV).rgb;
    return float4(SceneWeight * scene.rgb + BloomWeight * bloom, scene.a);
}
