// EXPECT: FX1001
// 'vs_9_9' is no shader profile
float4 VS(float4 p : POSITION) : POSITION { return p; }

technique T
{
    pass P0
    {
        VertexShader = compile vs_9_9 VS();
    }
}
