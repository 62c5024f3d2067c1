#version 300 es
precision highp float;
precision highp int;
precision highp sampler2D;
precision highp sampler3D;
precision highp samplerCube;
precision highp sampler2DArray;
precision highp sampler2DShadow;
precision highp samplerCubeShadow;
precision highp sampler2DArrayShadow;

struct Light
{
    vec3 Position;
    vec3 Color;
    float Range;
};

struct Material
{
    vec4 Diffuse;
};

struct VSOutput
{
    vec4 Position;
    vec2 TexCoord[8];
    vec3 Normal;
    vec3 WorldPos;
    uint Lights;
    vec2 ScreenUV;
};

struct Surface
{
    Material Mat;
    Light Lights[2];
};

uniform Light SceneLights[2];
uniform Material ObjectMaterial;
uniform Light DefaultLight;
const float TapWeights[4] = float[4](0.1, 0.2, 0.3, 0.4);

in vec2 _fxc_v_TEXCOORD0;
in vec2 _fxc_v_TEXCOORD1;
in vec2 _fxc_v_TEXCOORD2;
in vec2 _fxc_v_TEXCOORD3;
in vec2 _fxc_v_TEXCOORD4;
in vec2 _fxc_v_TEXCOORD5;
in vec2 _fxc_v_TEXCOORD6;
in vec2 _fxc_v_TEXCOORD7;
in vec3 _fxc_v_TEXCOORD8;
centroid in vec3 _fxc_v_TEXCOORD9;
flat in uint _fxc_v_TEXCOORD10;
in vec2 _fxc_v_TEXCOORD11;
layout(location = 0) out vec4 _fxc_o_SV_TARGET0;

vec3 ShadeLight(Light light, Material mat, vec3 P, vec3 N);

vec3 ShadeLight(Light light, Material mat, vec3 P, vec3 N)
{
    vec3 L = (light.Position - P);
    float atten = clamp((1.0 - (length(L) / light.Range)), 0.0, 1.0);
    return (((light.Color * mat.Diffuse.xyz) * clamp(dot(N, normalize(L)), 0.0, 1.0)) * atten);
}

vec4 SurfacePS(VSOutput IN)
{
    Surface s = Surface(Material(vec4(0.0, 0.0, 0.0, 0.0)), Light[2](Light(vec3(0.0, 0.0, 0.0), vec3(0.0, 0.0, 0.0), 0.0), Light(vec3(0.0, 0.0, 0.0), vec3(0.0, 0.0, 0.0), 0.0)));
    s.Mat = ObjectMaterial;
    s.Lights[0] = SceneLights[0];
    s.Lights[1] = SceneLights[1];
    vec3 N = normalize(IN.Normal);
    vec3 c = (ShadeLight(DefaultLight, s.Mat, IN.WorldPos, N) * TapWeights[0]);
    for (uint i = uint(0); (i < IN.Lights); i++)
    {
        c += ShadeLight(s.Lights[i], s.Mat, IN.WorldPos, N);
    }
    return vec4(((c + (IN.TexCoord[7].xyx * 0.0)) + (IN.ScreenUV.xyx * 0.0)), s.Mat.Diffuse.w);
}

void main()
{
    VSOutput _fxc_p0;
    _fxc_p0 = VSOutput(vec4(0.0, 0.0, 0.0, 0.0), vec2[8](vec2(0.0, 0.0), vec2(0.0, 0.0), vec2(0.0, 0.0), vec2(0.0, 0.0), vec2(0.0, 0.0), vec2(0.0, 0.0), vec2(0.0, 0.0), vec2(0.0, 0.0)), vec3(0.0, 0.0, 0.0), vec3(0.0, 0.0, 0.0), 0u, vec2(0.0, 0.0));
    _fxc_p0.TexCoord[0] = _fxc_v_TEXCOORD0;
    _fxc_p0.TexCoord[1] = _fxc_v_TEXCOORD1;
    _fxc_p0.TexCoord[2] = _fxc_v_TEXCOORD2;
    _fxc_p0.TexCoord[3] = _fxc_v_TEXCOORD3;
    _fxc_p0.TexCoord[4] = _fxc_v_TEXCOORD4;
    _fxc_p0.TexCoord[5] = _fxc_v_TEXCOORD5;
    _fxc_p0.TexCoord[6] = _fxc_v_TEXCOORD6;
    _fxc_p0.TexCoord[7] = _fxc_v_TEXCOORD7;
    _fxc_p0.Normal = _fxc_v_TEXCOORD8;
    _fxc_p0.WorldPos = _fxc_v_TEXCOORD9;
    _fxc_p0.Lights = _fxc_v_TEXCOORD10;
    _fxc_p0.ScreenUV = _fxc_v_TEXCOORD11;
    vec4 _fxc_r = SurfacePS(_fxc_p0);
    _fxc_o_SV_TARGET0 = _fxc_r;
}
