// statements.fx -- every statement form (fx_2_0, shader model 3).
// Covers: blocks and nested blocks, declarations with several declarators (arrays and
// initializers mixed), const and static locals, expression statements, if / else-if / else
// chains, for (with empty clauses too), while, do-while, switch with stacked case labels
// (the fallthrough HLSL allows), default, break, continue, return (early and final),
// discard, and the empty statement.

float4x4 WorldViewProj : WorldViewProjection;
float Cutoff = 0.1;
int Steps = 3;

float Classify(float x)
{
    if (x < 0.0)
        return -1.0;
    else if (x < 0.25)
        return 0.25;
    else if (x < 0.5)
    {
        return 0.5;
    }
    else
    {
        return 1.0;
    }
}

float Pick(int which)
{
    float r;
    switch (which)
    {
    case 0:
        r = 0.1;
        break;
    case 1:
    case 2:
        r = 0.5;
        break;
    case 3:
        return 0.75;
    default:
        r = 1.0;
        break;
    }
    return r;
}

float4 StatementsVS(float4 Position : POSITION, float2 InUV : TEXCOORD0, out float2 UV : TEXCOORD0) : POSITION
{
    UV = InUV;
    return mul(Position, WorldViewProj);
}

float4 StatementsPS(float2 UV : TEXCOORD0) : COLOR0
{
    float a = UV.x, b = UV.y, c[2] = { 0.0, 1.0 }, d;
    int i, j = 0;
    const float half_ = 0.5;
    static float bias = 0.01;
    ;
    d = a * b;
    {
        float inner = d + bias;
        {
            d = inner;
        }
    }

    if (a < Cutoff)
        discard;

    float sum = 0.0;
    for (i = 0; i < 8; i++)
    {
        if (i == 2)
            continue;
        if (i > 5)
            break;
        sum += c[i % 2] * half_;
    }

    int k = 0;
    for (; k < 4;)
    {
        k++;
    }

    while (j < 4)
    {
        j += 1;
        if (j == 1)
            continue;
        sum += 0.125;
    }

    int n = 0;
    do
    {
        sum *= 0.95;
        n++;
    } while (n < Steps && n < 8);

    sum += Classify(d - 0.3) + Pick(k) + Pick(j % 3);
    if (sum > 100.0)
        return float4(1, 0, 0, 1);
    return float4(sum.xxx * 0.1, 1.0);
}

technique Statements
{
    pass P0
    {
        VertexShader = compile vs_3_0 StatementsVS();
        PixelShader = compile ps_3_0 StatementsPS();
    }
}
