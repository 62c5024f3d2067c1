// parallax.fx -- parallax (offset) mapping [Kaneko 01] and parallax occlusion mapping
// [Tatarchuk 06]: the height-field techniques of the paper's section 6 on top of the tangent-
// space normal mapping of section 6.1 (see normalmap.fx for the vertex shader, the paper's
// code: eyeVec = mul(vertexPos - eyePos, tangentMap) points from the eye to the surface,
// lightVec = mul(lightPosition - vertexPos, tangentMap)).
//
// Both techniques move the texture coordinate toward where the eye ray really meets the
// height field, then light that point like normal mapping does (colour and normal read at the
// moved coordinate; rgb = phongShading(n, l, V, color) with the Phong model of phong.fx).
// V = -normalize(eyeVec) is the tangent-space direction from the surface to the eye; its xy
// are along +u (TANGENT) and +v (BINORMAL), so V.xy / V.z is the texture-space drift of the
// eye ray per unit of height. h(uv) is the height map's red channel (1 = high). At grazing
// angles V.z is clamped: Vz = max(V.z, 0.1), so the offsets stay bounded (Vz = V.z elsewhere).
//
// ParallaxMapping (Kaneko's offset mapping, one height read):
//     uv' = uv + (h(uv) * HeightScale + HeightBias) * V.xy / Vz
// ParallaxOcclusion (Tatarchuk: linear ray march, then the intersection of the last segment):
// the polygon is the top of a height field HeightScale deep (height 1 at the polygon, 0 at
// the bottom); the eye ray enters at uv and, at depth d (0..1), is over
//     uv(d) = uv - d * HeightScale * V.xy / Vz.
// With N = POMSteps it is sampled at d_i = i / N, i = 0, 1, ... (ray height r_i = 1 - d_i)
// until the first i with h(uv(d_i)) >= r_i (at the latest i = N, where r = 0); between that
// sample and the one before it, both height profiles are taken as linear and the crossing is
//     t = (r_prev - h_prev) / ((r_prev - h_prev) + (h_i - r_i))     (t = 0 when i = 0)
//     uv' = lerp(uv(d_prev), uv(d_i), t)
// The march (and the final colour and normal reads) use tex2Dgrad with the gradients of the
// unmoved uv, so it is valid in a dynamic loop and mip-maps like the surface. (With HeightBias = -HeightScale the offset
// mapping is the first-order version of the same height field.)
// Texture coordinates are TEXCOORD0 * UVTile (the textures repeat UVTile times over the mesh).

float Script : STANDARDSGLOBAL <
    string UIWidget = "none";
    string ScriptClass = "object";
    string ScriptOrder = "standard";
    string ScriptOutput = "color";
    string Script = "Technique=ParallaxMapping;";
> = 0.8;

float4x4 matW   : World               < string UIWidget = "None"; >;
float4x4 matVI  : ViewInverse         < string UIWidget = "None"; >;
float4x4 matWVP : WorldViewProjection < string UIWidget = "None"; >;

float3 ambientLightColor : Ambient <
    string UIName = "Ambient light"; string UIWidget = "Color";
    float UIMin = 0.0; float UIMax = 1.0;
> = { 0.1, 0.1, 0.1 };

float3 lightPosition : Position <
    string UIName = "Light position";
    string Object = "PointLight0";
    string Space = "World";
> = { -10.0, 10.0, -10.0 };

float3 lightColor : Diffuse <
    string UIName = "Light colour"; string UIWidget = "Color";
    float UIMin = 0.0; float UIMax = 1.0;
> = { 1.0, 1.0, 1.0 };

float materialKd <
    string UIName = "Diffuse (Kd)"; string UIWidget = "Slider";
    float UIMin = 0.0; float UIMax = 1.0; float UIStep = 0.01;
> = 0.9;

float materialKs <
    string UIName = "Specular (Ks)"; string UIWidget = "Slider";
    float UIMin = 0.0; float UIMax = 1.0; float UIStep = 0.01;
> = 0.4;

float materialShininess <
    string UIName = "Shininess"; string UIWidget = "Slider";
    float UIMin = 1.0; float UIMax = 128.0; float UIStep = 1.0;
> = 24.0;

float2 UVTile <
    string UIName = "Texture tiling (u, v)"; string UIWidget = "Slider";
    float UIMin = 0.25; float UIMax = 16.0; float UIStep = 0.25;
> = { 4.0, 2.0 };

float HeightScale <
    string UIName = "Height scale (texture units)"; string UIWidget = "Slider";
    float UIMin = 0.0; float UIMax = 0.2; float UIStep = 0.005;
> = 0.05;

float HeightBias <
    string UIName = "Height bias (offset mapping)"; string UIWidget = "Slider";
    float UIMin = -0.2; float UIMax = 0.2; float UIStep = 0.005;
> = -0.025;

int POMSteps <
    string UIName = "Ray-march steps (occlusion)"; string UIWidget = "Slider";
    int UIMin = 4; int UIMax = 128; int UIStep = 4;
> = 32;

texture colorTexture : DIFFUSE <
    string UIName = "Colour texture";
    string ResourceName = "media/brick.png";
    string ResourceType = "2D";
>;

texture normalTexture : NORMAL <
    string UIName = "Normal map (tangent space, rgb = n * 0.5 + 0.5, green = +v)";
    string ResourceName = "media/normal.png";
    string ResourceType = "2D";
>;

texture heightTexture <
    string UIName = "Height map (red channel, 1 = high)";
    string ResourceName = "media/height.png";
    string ResourceType = "2D";
>;

sampler2D colorMap = sampler_state {
    Texture = <colorTexture>;
    MinFilter = Linear; MagFilter = Linear; MipFilter = Linear;
    AddressU = Wrap; AddressV = Wrap;
};

sampler2D normalMap = sampler_state {
    Texture = <normalTexture>;
    MinFilter = Linear; MagFilter = Linear; MipFilter = Linear;
    AddressU = Wrap; AddressV = Wrap;
};

sampler2D heightMap = sampler_state {
    Texture = <heightTexture>;
    MinFilter = Linear; MagFilter = Linear; MipFilter = Linear;
    AddressU = Wrap; AddressV = Wrap;
};

struct a2v
{
    float4 position : POSITION;
    float3 normal   : NORMAL;
    float2 uv       : TEXCOORD0;
    float3 tangent  : TANGENT;
    float3 binormal : BINORMAL;
};

struct v2f
{
    float4 hposition : POSITION;
    float2 uv        : TEXCOORD0;
    float3 eyeVec    : TEXCOORD1;   // tangent space, eye -> surface (the paper's sign)
    float3 lightVec  : TEXCOORD2;   // tangent space, surface -> light
};

// Phong (section 4): n, l, v unit; v points from the surface to the eye.
float3 phongShading(float3 n, float3 l, float3 v, float3 color)
{
    float3 r = reflect(-l, n);
    float diff = saturate(dot(n, l));
    float spec = pow(saturate(dot(v, r)), materialShininess);
    return spec * materialKs * lightColor
         + color * (ambientLightColor + diff * materialKd * lightColor);
}

v2f TangentSpaceVS(a2v IN)
{
    v2f OUT;
    OUT.hposition = mul(IN.position, matWVP);
    OUT.uv = IN.uv * UVTile;
    // Tangent space (tangent, binormal, normal)
    float3x3 tangentMap = float3x3(IN.tangent, IN.binormal, IN.normal);
    tangentMap = transpose(mul(tangentMap, (float3x3)matW));
    // View and light vectors
    float3 vertexPos = mul(IN.position, matW).xyz;
    float3 eyeVec = vertexPos - matVI[3].xyz;
    OUT.eyeVec = mul(eyeVec, tangentMap);
    float3 lightVec = lightPosition - vertexPos;
    OUT.lightVec = mul(lightVec, tangentMap);
    return OUT;
}

// Lights the point at texture coordinate uv like normal mapping (section 6.1).
float3 normalMapShading(float2 uv, float3 l, float3 v)
{
    float3 color = tex2D(colorMap, uv).rgb;
    float3 n = normalize(tex2D(normalMap, uv).xyz * 2.0 - 1.0);
    return phongShading(n, l, v, color);
}

// The same with explicit gradients (those of the unmoved uv: the marched uv jumps between
// steps, and its own derivatives would pick wrong mip levels along the jumps).
float3 normalMapShadingGrad(float2 uv, float2 dx, float2 dy, float3 l, float3 v)
{
    float3 color = tex2Dgrad(colorMap, uv, dx, dy).rgb;
    float3 n = normalize(tex2Dgrad(normalMap, uv, dx, dy).xyz * 2.0 - 1.0);
    return phongShading(n, l, v, color);
}

float4 ParallaxPS(v2f IN) : COLOR0
{
    float3 V = -normalize(IN.eyeVec);            // surface -> eye
    float3 l = normalize(IN.lightVec);
    float2 drift = V.xy / max(V.z, 0.1);
    float h = tex2D(heightMap, IN.uv).r;
    float2 uv = IN.uv + (h * HeightScale + HeightBias) * drift;
    return float4(normalMapShading(uv, l, V), 1.0);
}

float4 ParallaxOcclusionPS(v2f IN) : COLOR0
{
    float3 V = -normalize(IN.eyeVec);            // surface -> eye
    float3 l = normalize(IN.lightVec);
    float2 dx = ddx(IN.uv);
    float2 dy = ddy(IN.uv);
    float2 uvStep = -V.xy / max(V.z, 0.1) * HeightScale / POMSteps;   // uv per depth step
    float stepDepth = 1.0 / POMSteps;
    float2 uvCur = IN.uv;
    float rayCur = 1.0;
    float hCur = tex2Dgrad(heightMap, uvCur, dx, dy).r;
    float2 uvPrev = uvCur;
    float rayPrev = rayCur;
    float hPrev = hCur;
    for (int i = 1; i <= POMSteps; i++)
    {
        if (hCur >= rayCur)
            break;
        uvPrev = uvCur;
        rayPrev = rayCur;
        hPrev = hCur;
        uvCur = IN.uv + i * uvStep;
        rayCur = 1.0 - i * stepDepth;
        hCur = tex2Dgrad(heightMap, uvCur, dx, dy).r;
    }
    // The crossing of the ray and the linearised height field on the last segment
    float above = rayPrev - hPrev;               // > 0 (0 when the first sample hit)
    float below = hCur - rayCur;                 // >= 0
    float t = above / max(above + below, 1e-6);
    float2 uv = lerp(uvPrev, uvCur, t);
    return float4(normalMapShadingGrad(uv, dx, dy, l, V), 1.0);
}

technique ParallaxMapping < string Script = "Pass=p0;"; >
{
    pass p0 < string Script = "Draw=Geometry;"; >
    {
        VertexShader = compile vs_3_0 TangentSpaceVS();
        PixelShader = compile ps_3_0 ParallaxPS();
        ZEnable = true; ZWriteEnable = true; CullMode = None;
    }
}

technique ParallaxOcclusion < string Script = "Pass=p0;"; >
{
    pass p0 < string Script = "Draw=Geometry;"; >
    {
        VertexShader = compile vs_3_0 TangentSpaceVS();
        PixelShader = compile ps_3_0 ParallaxOcclusionPS();
        ZEnable = true; ZWriteEnable = true; CullMode = None;
    }
}
