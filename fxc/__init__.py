"""fxc: HLSL effect files (.fx) to GLSL / SPIR-V, and a ModernGL runtime.

The compile path imports only the standard library and lark; numpy and moderngl are imported
lazily by the stages that need them.
"""
__version__ = "0.1.0"
