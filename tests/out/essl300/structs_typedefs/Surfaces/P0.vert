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

struct VSOutput
{
    vec4 Position;
    vec2 TexCoord[8];
    vec3 Normal;
    vec3 WorldPos;
    uint Lights;
    vec2 ScreenUV;
};

struct VSInput
{
    vec3 Position;
    vec3 Normal;
    vec2 UV;
    uint Bone;
};

uniform mat4 WorldViewProj;
uniform mat4 World;
uniform uint LightCount;
uniform vec4 BoneRows[96];

layout(location = 0) in vec3 _fxc_a_POSITION0;
layout(location = 1) in vec3 _fxc_a_NORMAL0;
layout(location = 2) in vec2 _fxc_a_TEXCOORD0;
layout(location = 15) in uint _fxc_a_BLENDINDICES0;
out vec2 _fxc_v_TEXCOORD0;
out vec2 _fxc_v_TEXCOORD1;
out vec2 _fxc_v_TEXCOORD2;
out vec2 _fxc_v_TEXCOORD3;
out vec2 _fxc_v_TEXCOORD4;
out vec2 _fxc_v_TEXCOORD5;
out vec2 _fxc_v_TEXCOORD6;
out vec2 _fxc_v_TEXCOORD7;
out vec3 _fxc_v_TEXCOORD8;
centroid out vec3 _fxc_v_TEXCOORD9;
flat out uint _fxc_v_TEXCOORD10;
out vec2 _fxc_v_TEXCOORD11;

VSOutput SurfaceVS(VSInput IN)
{
    VSOutput OUT = VSOutput(vec4(0.0, 0.0, 0.0, 0.0), vec2[8](vec2(0.0, 0.0), vec2(0.0, 0.0), vec2(0.0, 0.0), vec2(0.0, 0.0), vec2(0.0, 0.0), vec2(0.0, 0.0), vec2(0.0, 0.0), vec2(0.0, 0.0)), vec3(0.0, 0.0, 0.0), vec3(0.0, 0.0, 0.0), 0u, vec2(0.0, 0.0));
    float scale = (1.0 + dot(BoneRows[(IN.Bone % 96u)], vec4(0, 0, 0, 0)));
    vec4 world = (World * vec4((IN.Position * scale), 1.0));
    OUT.Position = (WorldViewProj * vec4((IN.Position * scale), 1.0));
    for (int i = 0; (i < 8); i++)
    {
        OUT.TexCoord[i] = (IN.UV * float((i + 1)));
    }
    OUT.Normal = (mat3(World) * IN.Normal);
    OUT.WorldPos = world.xyz;
    OUT.Lights = min(LightCount, 2u);
    OUT.ScreenUV = (((OUT.Position.xy / OUT.Position.w) * 0.5) + 0.5);
    return OUT;
}

void main()
{
    VSInput _fxc_p0;
    _fxc_p0 = VSInput(vec3(0.0, 0.0, 0.0), vec3(0.0, 0.0, 0.0), vec2(0.0, 0.0), 0u);
    _fxc_p0.Position = _fxc_a_POSITION0;
    _fxc_p0.Normal = _fxc_a_NORMAL0;
    _fxc_p0.UV = _fxc_a_TEXCOORD0;
    _fxc_p0.Bone = _fxc_a_BLENDINDICES0;
    VSOutput _fxc_r = SurfaceVS(_fxc_p0);
    gl_Position = _fxc_r.Position;
    _fxc_v_TEXCOORD0 = _fxc_r.TexCoord[0];
    _fxc_v_TEXCOORD1 = _fxc_r.TexCoord[1];
    _fxc_v_TEXCOORD2 = _fxc_r.TexCoord[2];
    _fxc_v_TEXCOORD3 = _fxc_r.TexCoord[3];
    _fxc_v_TEXCOORD4 = _fxc_r.TexCoord[4];
    _fxc_v_TEXCOORD5 = _fxc_r.TexCoord[5];
    _fxc_v_TEXCOORD6 = _fxc_r.TexCoord[6];
    _fxc_v_TEXCOORD7 = _fxc_r.TexCoord[7];
    _fxc_v_TEXCOORD8 = _fxc_r.Normal;
    _fxc_v_TEXCOORD9 = _fxc_r.WorldPos;
    _fxc_v_TEXCOORD10 = _fxc_r.Lights;
    _fxc_v_TEXCOORD11 = _fxc_r.ScreenUV;
    gl_Position.y = -gl_Position.y;
}
