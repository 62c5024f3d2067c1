// procedural.fx -- a procedural texture: a square wave along s (EFFECTS.md section 5.1, the
// paper's Fig. 12 and Fig. 13). No image: the colour is computed from the texture coordinate.
//
// SquareWave          the paper's pixel shader, exactly:
//                         r = UV.x * freq;  r = fmod(r, 1);  r = step(r, 0.5);
//                         return float4(r.xxx, 1);
//                     step(a, x) is (x >= a), so step(r, 0.5) is 1 (white) where r <= 0.5 and 0
//                     (black) elsewhere: freq white/black stripe pairs across u in [0, 1]
//                     (Fig. 13: freq = 1, 5, 15, 30). HLSL fmod truncates toward zero
//                     (fmod(-0.25, 1) = -0.25, then step(-0.25, 0.5) = 1), so where UV.x * freq
//                     is negative the wave is all white (GLSL's floored mod would give stripes).
//                     Point-sampled: it aliases once a stripe is narrower than a pixel.
// SquareWaveFiltered  the same wave band-limited inside the procedure (the paper: "the filters
//                     must be implemented in the procedure"): the box filter over the pixel
//                     footprint. With x = UV.x * freq and w = fwidth(x) = |ddx(x)| + |ddy(x)|
//                     (the footprint's width in x),
//                         r = (S(x + w/2) - S(x - w/2)) / w
//                     where S is the integral from 0 of the periodic wave q(t) = step(frac(t), 0.5)
//                     (SquareWave's value wherever x >= 0):
//                         S(t) = 0.5 * floor(t) + min(frac(t), 0.5).
//                     S(k + t) = k/2 + S(t) for whole k, so x is first reduced to c = frac(x)
//                     (same result; float32 keeps its precision for large x):
//                         r = (S(c + w/2) - S(c - w/2)) / w.
//                     Where w <= 1e-4 (no footprint to speak of) it returns q(x). It filters the
//                     periodic wave also where x < 0, rather than SquareWave's all-white fmod
//                     artefact, so the column at u = 0, whose footprint reaches below 0, is grey
//                     like every other edge.

float Script : STANDARDSGLOBAL <
    string UIWidget = "none";
    string ScriptClass = "object";
    string ScriptOrder = "standard";
    string ScriptOutput = "color";
    string Script = "Technique=SquareWave;";
> = 0.8;

float4x4 matWVP : WorldViewProjection < string UIWidget = "None"; >;

float freq <
    string UIName = "Frequency (stripes along s)"; string UIWidget = "Slider";
    float UIMin = 0.0; float UIMax = 50.0; float UIStep = 1.0;
> = 5.0;

struct a2v
{
    float4 position : POSITION;
    float2 UV       : TEXCOORD0;
};

struct vertexOutput
{
    float4 hposition : POSITION;
    float2 UV        : TEXCOORD0;
};

vertexOutput ProceduralVS(a2v IN)
{
    vertexOutput OUT;
    OUT.hposition = mul(IN.position, matWVP);
    OUT.UV = IN.UV;
    return OUT;
}

float4 SquareWavePS(vertexOutput IN) : COLOR0
{
    float r = IN.UV.x * freq;
    r = fmod(r, 1);
    r = step(r, 0.5);
    return float4(r.xxx, 1);
}

// the integral of step(frac(t), 0.5) from 0 to t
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

technique SquareWave < string Script = "Pass=p0;"; >
{
    pass p0 < string Script = "Draw=Geometry;"; >
    {
        VertexShader = compile vs_2_0 ProceduralVS();
        PixelShader = compile ps_2_0 SquareWavePS();
        ZEnable = true; ZWriteEnable = true; CullMode = None;
    }
}

technique SquareWaveFiltered < string Script = "Pass=p0;"; >
{
    pass p0 < string Script = "Draw=Geometry;"; >
    {
        VertexShader = compile vs_3_0 ProceduralVS();
        PixelShader = compile ps_3_0 SquareWaveFilteredPS();
        ZEnable = true; ZWriteEnable = true; CullMode = None;
    }
}
