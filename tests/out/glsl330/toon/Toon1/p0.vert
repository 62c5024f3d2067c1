#version 330 core

struct v2f
{
    vec4 hposition;
    vec3 normal;
    vec3 lightVec;
    vec3 eyeVec;
    float viewDepth;
};

struct a2v
{
    vec4 position;
    vec4 normal;
};

uniform mat4 matW;
uniform mat4 matV;
uniform mat4 matVI;
uniform mat4 matWV;
uniform mat4 matWVP;
uniform vec3 lightPosition;
uniform vec2 _fxc_half_pixel;

layout(location = 0) in vec4 _fxc_a_POSITION0;
layout(location = 1) in vec4 _fxc_a_NORMAL0;
out vec3 _fxc_v_TEXCOORD1;
out vec3 _fxc_v_TEXCOORD2;
out vec3 _fxc_v_TEXCOORD3;

v2f ToonVS(a2v IN)
{
    v2f OUT;
    OUT.hposition = (matWVP * IN.position);
    OUT.normal = (mat3(matWV) * IN.normal.xyz);
    vec3 worldPos = (matW * IN.position).xyz;
    vec3 eyePos = matVI[3].xyz;
    OUT.eyeVec = (mat3(matV) * (eyePos - worldPos));
    OUT.lightVec = (mat3(matV) * (lightPosition - worldPos));
    OUT.viewDepth = (matWV * IN.position).z;
    return OUT;
}

void main()
{
    a2v _fxc_p0;
    _fxc_p0 = a2v(vec4(0.0, 0.0, 0.0, 0.0), vec4(0.0, 0.0, 0.0, 0.0));
    _fxc_p0.position = _fxc_a_POSITION0;
    _fxc_p0.normal = _fxc_a_NORMAL0;
    v2f _fxc_r = ToonVS(_fxc_p0);
    gl_Position = _fxc_r.hposition;
    _fxc_v_TEXCOORD1 = _fxc_r.normal;
    _fxc_v_TEXCOORD2 = _fxc_r.lightVec;
    _fxc_v_TEXCOORD3 = _fxc_r.eyeVec;
    gl_Position.y = -gl_Position.y;
    gl_Position.xy += _fxc_half_pixel * gl_Position.w;
}
