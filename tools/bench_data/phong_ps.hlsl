// The pixel shader of effects/phong.fx (technique Phong) as plain HLSL, for comparing
// `fxc compile effects/phong.fx` with `glslangValidator -D -V -S frag -e main` (glslang's HLSL
// front end cannot read effect files: no technique, texture or sampler_state).
float3 ambientLightColor;
float3 lightColor;
float3 materialColor;
float materialKd;
float materialKs;
float materialShininess;

struct v2f
{
    float4 hposition : SV_Position;
    float3 normal    : TEXCOORD1;
    float3 lightVec  : TEXCOORD2;
    float3 eyeVec    : TEXCOORD3;
};

float4 main(v2f IN) : SV_Target0
{
    float3 N = normalize(IN.normal);
    float3 L = normalize(IN.lightVec);
    float3 V = normalize(IN.eyeVec);
    float3 R = reflect(-L, N);
    float diff = saturate(dot(N, L));
    float spec = pow(saturate(dot(V, R)), materialShininess);
    float3 rgb = spec * materialKs * lightColor
               + materialColor * (ambientLightColor + diff * materialKd * lightColor);
    return float4(rgb, 1.0);
}
