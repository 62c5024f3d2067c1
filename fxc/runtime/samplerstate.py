"""GL sampler objects configured from a `SamplerDesc` (fxc/effect/sampler_desc.py).

Takes: a `SamplerDesc` (the D3D sampler states of a sampler, described below the runtime so
that the reference backend shares it), whether the bound texture has mip levels, and GL's
maximum anisotropy.  Gives: `configure`, which sets a GL sampler object's parameters: D3D
address modes, filters, border colour, LOD bias and range, anisotropy and comparison as GL
enumerants.  MipFilter on a texture without mips samples level 0 (GL would call the texture
incomplete and return black).
"""

from __future__ import annotations

from ..effect.sampler_desc import SamplerDesc
from . import gl as G

ADDRESS = {
    "wrap": G.REPEAT,
    "mirror": G.MIRRORED_REPEAT,
    "clamp": G.CLAMP_TO_EDGE,
    "border": G.CLAMP_TO_BORDER,
    "mirroronce": G.MIRROR_CLAMP_TO_EDGE,
    "mirror_once": G.MIRROR_CLAMP_TO_EDGE,
}
COMPARE = {
    "never": G.NEVER,
    "less": G.LESS,
    "equal": G.EQUAL,
    "less_equal": G.LEQUAL,
    "lessequal": G.LEQUAL,
    "greater": G.GREATER,
    "not_equal": G.NOTEQUAL,
    "notequal": G.NOTEQUAL,
    "greater_equal": G.GEQUAL,
    "greaterequal": G.GEQUAL,
    "always": G.ALWAYS,
}


def configure(gl: G.GL, sampler_glo: int, desc: SamplerDesc, has_mips: bool, max_aniso: float = 16.0) -> None:
    lin_min = desc.min_filter in ("linear", "anisotropic")
    lin_mag = desc.mag_filter in ("linear", "anisotropic")
    if has_mips and desc.uses_mips:
        min_f = {
            (False, "point"): G.NEAREST_MIPMAP_NEAREST,
            (True, "point"): G.LINEAR_MIPMAP_NEAREST,
            (False, "linear"): G.NEAREST_MIPMAP_LINEAR,
            (True, "linear"): G.LINEAR_MIPMAP_LINEAR,
        }[(lin_min, desc.mip_filter)]
    else:
        min_f = G.LINEAR if lin_min else G.NEAREST
    p = gl.glSamplerParameteri
    p(sampler_glo, G.TEXTURE_MIN_FILTER, min_f)
    p(sampler_glo, G.TEXTURE_MAG_FILTER, G.LINEAR if lin_mag else G.NEAREST)
    for pname, a in zip((G.TEXTURE_WRAP_S, G.TEXTURE_WRAP_T, G.TEXTURE_WRAP_R), desc.address):
        p(sampler_glo, pname, ADDRESS.get(a, G.REPEAT))
    gl.sampler_f4(sampler_glo, G.TEXTURE_BORDER_COLOR, desc.border)
    f = gl.glSamplerParameterf
    f(sampler_glo, G.TEXTURE_LOD_BIAS, float(desc.lod_bias))
    f(sampler_glo, G.TEXTURE_MIN_LOD, float(desc.min_lod))
    # not 0 without mips: GL picks min vs mag filter from the clamped lod, D3D from the
    # unclamped one (a non-mipmap min filter reads level 0 anyway)
    f(sampler_glo, G.TEXTURE_MAX_LOD, float(desc.max_lod))
    f(sampler_glo, G.TEXTURE_MAX_ANISOTROPY, float(min(desc.max_anisotropy, max_aniso)))
    if desc.compare:
        p(sampler_glo, G.TEXTURE_COMPARE_MODE, G.COMPARE_REF_TO_TEXTURE)
        p(sampler_glo, G.TEXTURE_COMPARE_FUNC, COMPARE.get(desc.compare, G.LEQUAL))
