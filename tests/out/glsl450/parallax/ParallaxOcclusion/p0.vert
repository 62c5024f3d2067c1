#version 450 core

struct v2f
{
    vec4 hposition;
    vec2 uv;
    vec3 eyeVec;
    vec3 lightVec;
};

struct a2v
{
    vec4 position;
    vec3 normal;
    vec2 uv;
    vec3 tangent;
    vec3 binormal;
};

layout(location = 7) uniform mat4 matW;
layout(location = 6) uniform mat4 matVI;
layout(location = 8) uniform mat4 matWVP;
layout(location = 5) uniform vec3 lightPosition;
layout(location = 2) uniform vec2 UVTile;
layout(location = 12) uniform vec2 _fxc_half_pixel;

layout(location = 0) in vec4 _fxc_a_POSITION0;
layout(location = 1) in vec3 _fxc_a_NORMAL0;
layout(location = 2) in vec2 _fxc_a_TEXCOORD0;
layout(location = 10) in vec3 _fxc_a_TANGENT0;
layout(location = 11) in vec3 _fxc_a_BINORMAL0;
layout(location = 0) out vec2 _fxc_v_TEXCOORD0;
layout(location = 1) out vec3 _fxc_v_TEXCOORD1;
layout(location = 2) out vec3 _fxc_v_TEXCOORD2;

v2f TangentSpaceVS(a2v IN)
{
    v2f OUT;
    OUT.hposition = (matWVP * IN.position);
    OUT.uv = (IN.uv * UVTile);
    mat3 tangentMap = mat3(IN.tangent, IN.binormal, IN.normal);
    tangentMap = transpose((mat3(matW) * tangentMap));
    vec3 vertexPos = (matW * IN.position).xyz;
    vec3 eyeVec = (vertexPos - matVI[3].xyz);
    OUT.eyeVec = (tangentMap * eyeVec);
    vec3 lightVec = (lightPosition - vertexPos);
    OUT.lightVec = (tangentMap * lightVec);
    return OUT;
}

void main()
{
    a2v _fxc_p0;
    _fxc_p0 = a2v(vec4(0.0, 0.0, 0.0, 0.0), vec3(0.0, 0.0, 0.0), vec2(0.0, 0.0), vec3(0.0, 0.0, 0.0), vec3(0.0, 0.0, 0.0));
    _fxc_p0.position = _fxc_a_POSITION0;
    _fxc_p0.normal = _fxc_a_NORMAL0;
    _fxc_p0.uv = _fxc_a_TEXCOORD0;
    _fxc_p0.tangent = _fxc_a_TANGENT0;
    _fxc_p0.binormal = _fxc_a_BINORMAL0;
    v2f _fxc_r = TangentSpaceVS(_fxc_p0);
    gl_Position = _fxc_r.hposition;
    _fxc_v_TEXCOORD0 = _fxc_r.uv;
    _fxc_v_TEXCOORD1 = _fxc_r.eyeVec;
    _fxc_v_TEXCOORD2 = _fxc_r.lightVec;
    gl_Position.y = -gl_Position.y;
    gl_Position.xy += _fxc_half_pixel * gl_Position.w;
}
