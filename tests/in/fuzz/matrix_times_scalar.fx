// fuzz_diff: glsl disagreement
// float2x2 *= 2.0 and float3x3 * y.w were GLSL matrix products (mat * mat(splat)); HLSL: component-wise
// FUZZ-DATA: {"x": [[1.934295892715454, 3.539602279663086, 3.3785998821258545, 1.5], [-2.0075788497924805, 1.0, 1.5, -0.9539366364479065], [-1.0, -1.0, 1.0, 34.01285934448242], [0.5, 3.0, 1.0, 0.0], [-1.0, -42.7703742980957, -0.5, 5.020604133605957], [-2.3617639541625977, 24.40216827392578, 50.39893341064453, -0.5], [1.0, -0.5, 3.0, 0.7678316235542297], [-3.47182035446167, 2.0, -1.473655104637146, 1.6373530626296997]], "y": [[0.0, -18.221559524536133, -2.0, -1.0705242156982422], [-3.927372932434082, 1.0, 3.6351559162139893, -1.0], [56.58161163330078, -0.5, -1.9928483963012695, 0.7181069850921631], [-1.0616222620010376, 0.25, -52.328975677490234, 3.0], [1.0, -2.0, -0.5, 0.5], [1.7690802812576294, 1.5, 0.0, 3.0], [-0.7528958320617676, 3.0, 2.0, -0.6259417533874512], [0.0, -1.3265177011489868, 3.0, 16.69110870361328]], "expect": [[0.0, -36.443119049072266, -3.789229954320035, -1.6057863235473633], [-7.854745864868164, 2.0, -1.0, 0.9539366364479065], [113.16322326660156, -1.0, -0.7181069850921631, 24.42487187823008], [-2.123244524002075, 0.5, 9.0, 0.0], [2.0, -4.0, -21.38518714904785, 2.5103020668029785], [3.538160562515259, 3.0, 73.20650482177734, -1.5], [-1.5057916641235352, 6.0, 0.3129708766937256, -0.4806178727538679], [0.0, -2.6530354022979736, 33.38221740722656, 27.329237954546443]], "tol": [[7.888609522407858e-31, 4.3443583389464455e-06, 4.5171141164040873e-07, 1.9142464715699832e-07], [9.363586758969746e-07, 2.384185795456517e-07, 1.1920928977282585e-07, 1.1371810891923332e-07], [1.3490107474015294e-05, 1.1920928977282585e-07, 8.5605023673742e-08, 2.9116716293960746e-06], [2.531104717203291e-07, 5.960464488641293e-08, 1.0728836079554327e-06, 7.888609522407858e-31], [2.384185795456517e-07, 4.768371590913034e-07, 2.549312971696957e-06, 2.992513264988399e-07], [4.21781607759666e-07, 3.5762786931847756e-07, 8.726895446555029e-06, 1.7881393465923878e-07], [1.7950435482600816e-07, 7.152557386369551e-07, 3.730903593023768e-08, 5.7294115263114986e-08], [7.888609522407858e-31, 3.1626646605010476e-07, 3.979470428157543e-06, 3.2578990465940377e-06]], "skip": []}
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
    float2x2 v1 = float2x2(x.xy, y.xy);
    v1 *= 2.0;
    float3x3 v2 = (float3x3(x.xyz, y.xyz, x.wzy) * y.w);
    return float4(v1[1], v2._m01, v2._m20);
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
