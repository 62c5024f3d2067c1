// fuzz_diff: spirv disagreement
// round() of halves: HLSL (and the reference) round to even; the GLSL backend emitted round(), whose halves GLSL leaves to the implementation: glslang folded round(-3.5) to -3 and round(0.5) to 1; now roundEven
// FUZZ-DATA: {"x": [[0.5, -0.5, 1.5, -2.5], [0.5, -0.5, 1.5, -2.5], [0.5, -0.5, 1.5, -2.5], [0.5, -0.5, 1.5, -2.5], [2.5, 3.5, -3.5, 0.25], [2.5, 3.5, -3.5, 0.25], [2.5, 3.5, -3.5, 0.25], [2.5, 3.5, -3.5, 0.25]], "y": [[1.0, 0.75, -1.25, 4.5], [1.0, 0.75, -1.25, 4.5], [1.0, 0.75, -1.25, 4.5], [1.0, 0.75, -1.25, 4.5], [1.0, 0.75, -1.25, 4.5], [1.0, 0.75, -1.25, 4.5], [1.0, 0.75, -1.25, 4.5], [1.0, 0.75, -1.25, 4.5]], "expect": [[0.0, -4.0, 18.0, -16.0], [0.0, -4.0, 18.0, -16.0], [0.0, -4.0, 18.0, -16.0], [0.0, -4.0, 18.0, -16.0], [16.0, 28.0, -30.0, 0.0], [16.0, 28.0, -30.0, 0.0], [16.0, 28.0, -30.0, 0.0], [16.0, 28.0, -30.0, 0.0]], "tol": [[7.888609992605599e-31, 4.768371590913034e-07, 4.053115852276079e-06, 3.814697272730427e-06], [7.888609992605599e-31, 4.768371590913034e-07, 4.053115852276079e-06, 3.814697272730427e-06], [7.888609992605599e-31, 4.768371590913034e-07, 4.053115852276079e-06, 3.814697272730427e-06], [7.888609992605599e-31, 4.768371590913034e-07, 4.053115852276079e-06, 3.814697272730427e-06], [3.814697272730427e-06, 8.106231704552158e-06, 7.867813125006506e-06, 7.888609992605599e-31], [3.814697272730427e-06, 8.106231704552158e-06, 7.867813125006506e-06, 7.888609992605599e-31], [3.814697272730427e-06, 8.106231704552158e-06, 7.867813125006506e-06, 7.888609992605599e-31], [3.814697272730427e-06, 8.106231704552158e-06, 7.867813125006506e-06, 7.888609992605599e-31]], "skip": []}
float Script : STANDARDSGLOBAL < string ScriptClass = "scene"; string ScriptOrder = "postprocess";
    string ScriptOutput = "color"; string Script = "Technique=Main;"; > = 0.8;
texture XTex < string ResourceType = "2D"; >;
texture YTex < string ResourceType = "2D"; >;
sampler2D XS = sampler_state { Texture = <XTex>; MinFilter = Point; MagFilter = Point; MipFilter = None;
    AddressU = Clamp; AddressV = Clamp; };
sampler2D YS = sampler_state { Texture = <YTex>; MinFilter = Point; MagFilter = Point; MipFilter = None;
    AddressU = Clamp; AddressV = Clamp; };
float2 VPS_ : ViewportPixelSize;
struct VO { float4 Pos : POSITION; float2 UV : TEXCOORD0; };
VO QuadVS(float3 p : POSITION, float2 uv : TEXCOORD0) { VO o; o.Pos = float4(p, 1); o.UV = uv + 0.5 / VPS_; return o; }
float4 case_0(float4 x, float4 y)
{
    float4 v1 = round(float4(0.5, (-3.5), 2.5, (-0.5)));
    return (v1 + (round(x.xyzw) * 8.0));
}

float4 PS(float2 uv : TEXCOORD0) : COLOR0
{
    float4 x = tex2D(XS, uv);
    float4 y = tex2D(YS, uv);
    float c = floor(uv.x * VPS_.x);
    float4 r = 0;
    if (c == 0.0) r = case_0(x, y);
    return r;
}
technique Main < string Script = "Pass=P;"; > { pass P < string Script = "Draw=Buffer;"; > {
    VertexShader = compile vs_3_0 QuadVS(); PixelShader = compile ps_3_0 PS(); ZEnable = false; CullMode = None; } }
