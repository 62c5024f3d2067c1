#version 330 core

layout(location = 0) out vec4 _fxc_o_COLOR0;
in vec4 _fxc_v_COLOR0;

void main()
{
    _fxc_o_COLOR0 = _fxc_v_COLOR0;
}
