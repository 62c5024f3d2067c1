"""Texture shaders: procedural textures named by annotations (D3DX `tx_1_0`).

Takes: a `texture` parameter's annotations and the checked `Program`.  Gives: a
`TextureShader` record (fxc.effect.model) for a texture the host fills by evaluating an HLSL function
at every texel centre of every mip level (D3DXFillTextureTX / D3DXFillVolumeTextureTX /
D3DXFillCubeTextureTX), or None with located FX1010 warnings.

The annotation convention is the DirectX SDK EffectEdit's, which FX Composer and the NVIDIA
shader library follow (names compared without case):

    texture T < string function = "make_tex";   // the HLSL function (required)
                string target = "tx_1_0";       // only tx_1_0 (and tx_1_1) exist; default tx_1_0
                string TextureType = "VOLUME";  // or `type`: "2D" (default), "VOLUME"/"3D", "CUBE"
                int width = 64; int height = 64; int depth = 64; >;   // each defaults to 64

A cube map is `width` texels a side.  Without a type annotation, `ResourceType` or the declared
`texture3D` / `textureCUBE` type gives the kind.  The function takes a POSITION input (the texel
centre: float2 for 2D, float3 for volume and cube) and optionally a PSIZE input (the texel's
size), in any order, and returns a colour (float4, or fewer components, semantic COLOR or none).
It may call other functions and read uniform parameters, statics and constants, but not sample
textures (tx_1_0 has no texture instructions).

Microsoft's fxc compiles an effect without looking at annotations, so every problem here is a
warning (`fxc check` exits 0, as fxc.exe does); the runtime then uses a checker placeholder.
"""

from __future__ import annotations

from .. import types as T
from ..front.syntax import ast as A
from ..sema import uses as reach_ast

DEFAULT_SIZE = 64  # EffectEdit's size for a missing width / height / depth
MAX_SIDE = 16384  # D3D10's 2D limit (the runtime also checks GL_MAX_TEXTURE_SIZE)
MAX_VOLUME_SIDE = 2048  # D3D10's 3D limit
MAX_TEXELS = 1 << 24  # level 0, all faces: 4096^2, 256^3, six 1672^2 faces (CPU evaluation)
KINDS = {"2d": "2d", "texture": "2d", "volume": "3d", "3d": "3d", "cube": "cube", "cubemap": "cube"}


def _ann(decl_anns: list, *names):
    """The last annotation (syntax node) with one of `names` (any case), or None."""
    want = {n.lower() for n in names}
    found = None
    for a in decl_anns:
        if a.name.lower() in want:
            found = a
    return found


def _string(a) -> str | None:
    return a.value.value if a is not None and isinstance(a.value, A.StringLiteral) else None


def has_function_annotation(decl_anns: list) -> bool:
    return _ann(decl_anns, "function") is not None


def build(builder, sym, decl_anns: list, anns: dict, mip_levels: int | None):
    """The `TextureShader` of texture parameter `sym`, or None (warnings in builder.d).
    `mip_levels`: the MipLevels annotation (None or 0: the full chain)."""
    from .model import EntryPoint, TextureShader

    d = builder.d
    fa = _ann(decl_anns, "function")
    name = _string(fa)
    where = fa.value.span if fa is not None else sym.span
    tex = sym.name
    if not name:
        d.warning(
            "FX1010",
            f"texture '{tex}': the 'function' annotation must be a string naming the texture shader function",
            where,
        )
        return None
    ok = True
    # -- kind ---------------------------------------------------------------------------
    ta = _ann(decl_anns, "TextureType", "type")
    kind = None
    if ta is not None:
        text = _string(ta)
        kind = KINDS.get((text or "").strip().lower())
        if kind is None:
            d.warning(
                "FX1010",
                f'texture \'{tex}\': {ta.name} {text!r} is not one of "2D", "VOLUME", "CUBE"; a 2D texture is made',
                ta.value.span,
            )
            kind = "2d"
    if kind is None:
        rt = _string(_ann(decl_anns, "ResourceType"))
        kind = KINDS.get((rt or "").strip().lower())
    if kind is None:
        dim = sym.type.dim if isinstance(sym.type, T.TextureType) else ""
        kind = {"3D": "3d", "CUBE": "cube"}.get(dim, "2d")
    # -- target -------------------------------------------------------------------------
    tg = _ann(decl_anns, "target")
    target = "tx_1_0"
    if tg is not None:
        text = _string(tg)
        if text is not None and text.lower() in ("tx_1_0", "tx_1_1"):
            target = text.lower()
        else:
            d.warning(
                "FX1010",
                f"texture '{tex}': target {text!r} is not a texture shader profile; tx_1_0 is used",
                tg.value.span,
            )
    # -- size ---------------------------------------------------------------------------
    size = {}
    for axis in ("width", "height", "depth"):
        a = _ann(decl_anns, axis)
        if a is None:
            size[axis] = DEFAULT_SIZE
            continue
        v = anns[a.name].value if a.name in anns else None
        if isinstance(v, list) and len(v) == 1:
            v = v[0]
        if (
            isinstance(v, bool)
            or not isinstance(v, (int, float))
            or v != v
            or v in (float("inf"), float("-inf"))
            or v != int(v)
            or v < 1
        ):
            d.warning(
                "FX1010",
                f"texture '{tex}': {a.name} must be a whole number of texels, at least 1 (got {v!r})",
                a.value.span,
            )
            ok = False
            continue
        size[axis] = int(v)
    if not ok:
        return None
    w, h, dep = size["width"], size["height"], size["depth"]
    if kind == "2d":
        dep = 1
    elif kind == "cube":
        h, dep = w, 1
    side = MAX_VOLUME_SIDE if kind == "3d" else MAX_SIDE
    texels = w * h * dep * (6 if kind == "cube" else 1)
    if max(w, h, dep) > side or texels > MAX_TEXELS:
        shape = f"{w}x{h}" + (f"x{dep}" if kind == "3d" else " x 6 faces" if kind == "cube" else "")
        d.warning(
            "FX1010",
            f"texture '{tex}': a {shape} texture shader texture is too big (at most {side} "
            f"texels a side and {MAX_TEXELS} texels in all); it is not generated",
            (_ann(decl_anns, "width") or fa).value.span,
        )
        return None
    # -- function -----------------------------------------------------------------------
    defined = [f for f in builder.p.function(name) if f.defined]
    if not defined:
        d.warning("FX1010", f"texture '{tex}': texture shader function '{name}' is not defined", where)
        return None
    reasons = [(f, _signature_problem(f, kind)) for f in defined]
    fn = next((f for f, why in reasons if why is None), None)
    if fn is None:
        f, why = reasons[0]
        d.warning(
            "FX1010",
            f"texture '{tex}': '{name}' cannot be a texture shader: {why}",
            f.decl.name_span or f.decl.span,
            [d.note(f"named by texture '{tex}' here", where)],
        )
        return None
    entry = EntryPoint("texture", target, fn.name, [], fn.signature(), fn)
    reach = reach_ast.compute(builder.p, {"texture": entry})
    funcs = reach.functions.get("texture", set())
    globs = reach.globals.get("texture", set())
    sampled = sorted(
        g.name
        for g in globs
        if reach_ast.global_kind(g) == "sampler"
        or isinstance(g.type.elem if isinstance(g.type, T.Array) else g.type, T.TextureType)
    )
    if sampled:
        d.warning(
            "FX1010",
            f"texture '{tex}': texture shader '{name}' reads '{sampled[0]}': tx_1_0 texture "
            "shaders cannot sample textures",
            fn.decl.name_span or fn.decl.span,
            [d.note(f"named by texture '{tex}' here", where)],
        )
        return None
    reads = sorted(
        g.name for g in globs if g.storage in ("global", "cbuffer") and reach_ast.global_kind(g) == "uniform"
    )
    levels = full_chain(w, h, dep)
    if mip_levels is not None and mip_levels >= 1:
        levels = min(levels, mip_levels)
    return TextureShader(
        fn.name, kind, w, h, dep, target, levels, reads, sorted(f.signature() for f in funcs), entry, frozenset(funcs)
    )


def full_chain(w: int, h: int, d: int = 1) -> int:
    """The number of mip levels down to 1x1(x1): floor(log2(max side)) + 1 (D3D's rule)."""
    n = max(w, h, d)
    return n.bit_length()


def _float_vector(t) -> bool:
    return isinstance(t, (T.Scalar, T.Vector)) and t.kind in (T.FLOAT, T.HALF, T.DOUBLE) and t.size <= 4


def _signature_problem(f, kind: str) -> str | None:
    """Why function `f` does not fit D3DX's texture shader signature, or None."""
    want = "float3" if kind in ("3d", "cube") else "float2"
    seen = set()
    for p in f.params:
        if p.is_uniform:
            continue
        sem = (p.semantic or "").upper()
        if sem in ("POSITION0", "PSIZE0"):
            sem = sem[:-1]
        if p.is_out:
            return f"parameter '{p.name}' is an output (texture shaders take only POSITION and PSIZE inputs)"
        if sem not in ("POSITION", "PSIZE"):
            return (
                f"parameter '{p.name}' has {'semantic ' + p.semantic if p.semantic else 'no semantic'}; "
                f"the inputs are '{want} Pos : POSITION' and '{want} PSize : PSIZE'"
            )
        if sem in seen:
            return f"two {sem} parameters"
        seen.add(sem)
        if not _float_vector(p.type):
            return f"parameter '{p.name}' is {p.type.name()}, not a float vector ({want})"
    if "POSITION" not in seen:
        return f"it has no POSITION input ('{want} Pos : POSITION')"
    sem = (f.semantic or "").upper()
    if not _float_vector(f.ret):
        return f"it returns {f.ret.name()}, not a colour (float4 ... : COLOR)"
    if sem not in ("", "COLOR", "COLOR0"):
        return f"its result has semantic {f.semantic}, not COLOR"
    return None
