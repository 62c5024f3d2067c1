// fuzz_diff: crash:spirv disagreement
// mul(transpose(float2x3), transpose(float2x2)): Mesa 22.3's SPIR-V front end crashed (SIGSEGV in glLinkProgram) on transpose(Q) * transpose(P) of non-square matrices; emitted as transpose(P * Q)
// FUZZ-DATA: {"x": [[1.0, 0.0, -2.0, 3.0], [-2.0, 0.5, 0.5, -2.0], [3.0, -1.0, 0.6639752388000488, 3.0], [-1.0, 1.0, 1.0, 0.5673094987869263], [1.4560215473175049, 3.0, -1.0208196640014648, -3.4976882934570312], [-1.0, 0.25376197695732117, -0.27518507838249207, -17.717458724975586], [1.0, -2.0472278594970703, 0.20157203078269958, 1.8355623483657837], [0.5, 0.25, -0.5, 1.5]], "y": [[0.5, 0.5842075347900391, -1.4900199174880981, 0.754958987236023], [-0.3503573536872864, 3.5574488639831543, 1.3132176399230957, 2.0], [3.944767475128174, -1.7232357263565063, -0.5, 1.5], [3.0, 0.0, 2.0, -1.0], [1.5, 1.5, 2.0, 2.554238796234131], [-1.7726315259933472, -0.5, -0.9564695954322815, 0.5], [-1.0, -3.9034955501556396, -2.541256904602051, 1.0], [-0.5, -1.4511065483093262, -2.0, 19.83570671081543]], "expect": [[-0.8328001604732975, 2.6423564553260803, -2.3605007802718774, 1.875096072131683], [1.3800569099832103, -4.700714707374573, 2.0452693214608644, 6.626435279846191], [-7.54776424531002, 10.41715121269226, -0.6383821368217468, 8.25], [-2.0, -3.5673094987869263, -2.0, -2.5673094987869263], [7.358477592468262, -5.102572941930703, 5.91204309463501, 0.01576807139463199], [0.40808096528053284, -9.745045125484467, 1.4347043931484222, 17.239223927259445], [1.3622386455535889, 0.8355623483657837, 7.378528114314349, -0.7056945562362671], [-38.945860147476196, 19.83570671081543, 1.9022130966186523, -38.92141342163086]], "tol": [[3.378409619099424e-07, 6.299868727321273e-07, 5.627872430488235e-07, 9.834537352446436e-07], [9.233507292086721e-07, 1.1207377233815994e-06, 1.7400121437900287e-06, 1.579865286872122e-06], [1.799527230112273e-06, 2.483642395042352e-06, 5.630535763685963e-07, 2.324581150570104e-06], [4.768371590913034e-07, 8.505128635004897e-07, 4.768371590913034e-07, 6.12094283954838e-07], [1.75439777521479e-06, 3.0434821496988057e-06, 1.409540916835558e-06, 2.4321525412900646e-06], [3.253342064033718e-07, 2.3233998164262836e-06, 3.420601834823531e-07, 4.338191403528177e-06], [1.5365487257866806e-06, 6.760507473105025e-07, 2.9709439150640844e-06, 1.0435150292206515e-06], [9.631387417562183e-06, 9.458402036553532e-06, 9.30360103580258e-07, 9.63721597121277e-06]], "skip": []}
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
    float3x2 v1 = mul(transpose(float2x3(y.xyzw, y.z, x.x)), transpose(float2x2(y.yzw, x.w)));
    return float4(v1[0], v1[2]);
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
