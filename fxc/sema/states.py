"""The D3D effect state tables: which state names exist where, and their enumerated values.

Takes: nothing (data).  Gives: lookups `pass_state(name)`, `sampler_state(name)`,
`state_object_state(kind, name)` returning a `StateInfo` (canonical name, allowed value set or
None for numeric/any, whether it takes an index), `enum_value(info, value)` /
`canonical_value(info, value)` (an enumerant from its name, C name or number) and
`enum_by_number(table, n)`.
Names are matched case-insensitively, as D3D's effect compiler does.

Records: the record class here is an fxc.records class, its `__slots__` and `__init__`
written in place by tools/build_nodes.py (why not a dataclass: fxc/records.py).
"""

from __future__ import annotations

from ..records import FrozenRecord


class StateInfo(FrozenRecord):
    # name: canonical spelling
    # values: lower-cased enumerants, None: number/bool/expression
    # kind: render | shader | sampler | texture_stage | transform | light | material | d3d10
    # record frozen: name: str, values: frozenset | None = None, indexed: bool = False, kind: str = "render"
    # fmt: off
    __slots__ = ('name', 'values', 'indexed', 'kind')

    def __init__(self, name: str, values: frozenset | None = None, indexed: bool = False,
        kind: str = "render") -> None:
        (self.name, self.values, self.indexed, self.kind) = (name, values, indexed, kind)
    # fmt: on
    # end record


# D3D's enumerations with their numbers (d3d9types.h, d3d10.h): an effect may write an
# enumerant by name (any case: `LessEqual`, `LESSEQUAL`), by its C name with the type's prefix
# (`D3DCMP_LESSEQUAL`, `D3D10_COMPARISON_LESS_EQUAL`) or by its number (`ZFunc = 4;`).  This
# is the one home of those rules: the effect model canonicalises literal values with
# `canonical_value`, the runtime maps numbers that parameters hold with `enum_by_number`.
ENUMS: dict[str, dict[int, str]] = {}


def _enum(table: str, names: str, start: int = 1, codes: dict | None = None) -> frozenset:
    words = [w.lower() for w in names.split()]
    ENUMS[table] = dict(codes) if codes is not None else {start + i: w for i, w in enumerate(words)}
    return frozenset(words)


_BOOL = frozenset({"true", "false", "0", "1"})
_BLEND = _enum(
    "blend",
    "Zero One SrcColor InvSrcColor SrcAlpha InvSrcAlpha DestAlpha InvDestAlpha "
    "DestColor InvDestColor SrcAlphaSat BothSrcAlpha BothInvSrcAlpha BlendFactor "
    "InvBlendFactor SrcColor2 InvSrcColor2",
)
_BLENDOP = _enum("blendop", "Add Subtract RevSubtract Min Max")
_CMP = _enum("cmp", "Never Less Equal LessEqual Greater NotEqual GreaterEqual Always")
_STENCILOP = _enum("stencilop", "Keep Zero Replace IncrSat DecrSat Invert Incr Decr")
_CULL = _enum("cull", "None CW CCW")
_FILL = _enum("fill", "Point Wireframe Solid")
_SHADE = _enum("shade", "Flat Gouraud Phong")
_ZENABLE = _enum("zenable", "true false usew", codes={0: "false", 1: "true", 2: "usew"}) | {"0", "1"}
_FILTER = _enum(
    "filter",
    "None Point Linear Anisotropic PyramidalQuad GaussianQuad ConvolutionMono",
    codes={
        0: "none",
        1: "point",
        2: "linear",
        3: "anisotropic",
        6: "pyramidalquad",
        7: "gaussianquad",
        8: "convolutionmono",
    },
)
_ADDRESS = _enum("address", "Wrap Mirror Clamp Border MirrorOnce")
_D3D10_FILTER_CODES = {
    0x00: "MIN_MAG_MIP_POINT",
    0x01: "MIN_MAG_POINT_MIP_LINEAR",
    0x04: "MIN_POINT_MAG_LINEAR_MIP_POINT",
    0x05: "MIN_POINT_MAG_MIP_LINEAR",
    0x10: "MIN_LINEAR_MAG_MIP_POINT",
    0x11: "MIN_LINEAR_MAG_POINT_MIP_LINEAR",
    0x14: "MIN_MAG_LINEAR_MIP_POINT",
    0x15: "MIN_MAG_MIP_LINEAR",
    0x55: "ANISOTROPIC",
}
_D3D10_FILTER_CODES.update({k | 0x80: "COMPARISON_" + v for k, v in list(_D3D10_FILTER_CODES.items())})
_D3D10_FILTER = _enum(
    "filter10", " ".join(_D3D10_FILTER_CODES.values()), codes={k: v.lower() for k, v in _D3D10_FILTER_CODES.items()}
)
_D3D10_ADDRESS = _enum("address10", "Wrap Mirror Clamp Border Mirror_Once")
_D3D10_BLEND = _enum(
    "blend10",
    "ZERO ONE SRC_COLOR INV_SRC_COLOR SRC_ALPHA INV_SRC_ALPHA DEST_ALPHA "
    "INV_DEST_ALPHA DEST_COLOR INV_DEST_COLOR SRC_ALPHA_SAT BLEND_FACTOR INV_BLEND_FACTOR "
    "SRC1_COLOR INV_SRC1_COLOR SRC1_ALPHA INV_SRC1_ALPHA",
    codes={
        1: "zero",
        2: "one",
        3: "src_color",
        4: "inv_src_color",
        5: "src_alpha",
        6: "inv_src_alpha",
        7: "dest_alpha",
        8: "inv_dest_alpha",
        9: "dest_color",
        10: "inv_dest_color",
        11: "src_alpha_sat",
        14: "blend_factor",
        15: "inv_blend_factor",
        16: "src1_color",
        17: "inv_src1_color",
        18: "src1_alpha",
        19: "inv_src1_alpha",
    },
)
_D3D10_BLENDOP = _enum("blendop10", "add subtract rev_subtract min max")
_D3D10_CMP = _enum("cmp10", "never less equal less_equal greater not_equal greater_equal always")
_D3D10_STENCILOP = _enum("stencilop10", "keep zero replace incr_sat decr_sat invert incr decr")
_D3D10_CULL = _enum("cull10", "none front back")
_D3D10_FILL = _enum("fill10", "wireframe solid", start=2)
_MATSRC = _enum("matsrc", "Material Color1 Color2", start=0)
# fixed-function texture stages (legacy, accepted and reflected, not executed by the runtime)
_TOP = _enum(
    "top",
    "Disable SelectArg1 SelectArg2 Modulate Modulate2x Modulate4x Add AddSigned "
    "AddSigned2x Subtract AddSmooth BlendDiffuseAlpha BlendTextureAlpha BlendFactorAlpha "
    "BlendTextureAlphaPM BlendCurrentAlpha PreModulate ModulateAlpha_AddColor "
    "ModulateColor_AddAlpha ModulateInvAlpha_AddColor ModulateInvColor_AddAlpha BumpEnvMap "
    "BumpEnvMapLuminance DotProduct3 MultiplyAdd Lerp",
)
_TA = _enum(
    "ta",
    "Diffuse Current Texture TFactor Specular Temp Constant Complement AlphaReplicate",
    codes={0: "diffuse", 1: "current", 2: "texture", 3: "tfactor", 4: "specular", 5: "temp", 6: "constant"},
)
_TTF = _enum(
    "ttf",
    "disable count1 count2 count3 count4 projected",
    codes={0: "disable", 1: "count1", 2: "count2", 3: "count3", 4: "count4", 256: "projected"},
)
_TCI = frozenset(("passthru", "cameraspacenormal", "cameraspaceposition", "cameraspacereflectionvector", "spheremap"))
_FOG = _enum("fog", "None Exp Exp2 Linear", start=0)
_VBLEND = _enum(
    "vblend",
    "disable 1weights 2weights 3weights tweening 0weights",
    codes={0: "disable", 1: "1weights", 2: "2weights", 3: "3weights", 255: "tweening", 256: "0weights"},
)
# value sets that accept both the D3D9 and the D3D10 spelling number like their D3D10 type
ENUMS["address_any"] = ENUMS["address"]
ENUMS["cmp_any"] = ENUMS["cmp10"]

# the value set of a state -> its numbering
_NUMBERING = {
    v: k
    for k, v in {
        "blend": _BLEND,
        "blendop": _BLENDOP,
        "cmp": _CMP,
        "stencilop": _STENCILOP,
        "cull": _CULL,
        "fill": _FILL,
        "shade": _SHADE,
        "zenable": _ZENABLE,
        "filter": _FILTER,
        "address": _ADDRESS,
        "filter10": _D3D10_FILTER,
        "address10": _D3D10_ADDRESS,
        "blend10": _D3D10_BLEND,
        "blendop10": _D3D10_BLENDOP,
        "cmp10": _D3D10_CMP,
        "stencilop10": _D3D10_STENCILOP,
        "cull10": _D3D10_CULL,
        "fill10": _D3D10_FILL,
        "matsrc": _MATSRC,
        "top": _TOP,
        "ta": _TA,
        "ttf": _TTF,
        "fog": _FOG,
        "vblend": _VBLEND,
        "address_any": _ADDRESS | _D3D10_ADDRESS,
        "cmp_any": _D3D10_CMP | _CMP,
    }.items()
}

# the C prefixes of the enumerations' names, longest first (`D3DBLENDOP_` before `D3DBLEND_`)
_PREFIXES = tuple(
    sorted(
        (
            p.lower()
            for p in (
                "D3DBLEND_ D3DBLENDOP_ D3DCMP_ D3DSTENCILOP_ D3DCULL_ D3DFILL_ D3DSHADE_ D3DZB_ D3DTEXF_ "
                "D3DTADDRESS_ D3DFOG_ D3DMCS_ D3DVBF_ D3DTOP_ D3DTA_ D3DTTFF_ D3DTSS_TCI_ D3DCOLORWRITEENABLE_ "
                "D3D10_BLEND_OP_ D3D10_BLEND_ D3D10_COMPARISON_ D3D10_STENCIL_OP_ D3D10_CULL_ D3D10_FILL_ "
                "D3D10_FILTER_ D3D10_TEXTURE_ADDRESS_ D3D10_DEPTH_WRITE_MASK_ D3D10_COLOR_WRITE_ENABLE_ "
                "D3D11_BLEND_OP_ D3D11_BLEND_ D3D11_COMPARISON_ D3D11_STENCIL_OP_ D3D11_CULL_ D3D11_FILL_ "
                "D3D11_FILTER_ D3D11_TEXTURE_ADDRESS_ D3D11_DEPTH_WRITE_MASK_ D3D11_COLOR_WRITE_ENABLE_"
            ).split()
        ),
        key=len,
        reverse=True,
    )
)


def strip_prefix(text: str) -> str:
    """`d3dcmp_lessequal` -> `lessequal` (lower-case input); other text unchanged."""
    if text.startswith("d3d"):
        for p in _PREFIXES:
            if text.startswith(p) and len(text) > len(p):
                return text[len(p) :]
    return text


def enum_by_number(table: str, n) -> str | None:
    """The enumerant numbered `n` in `table` (a key of ENUMS), None when there is none."""
    if isinstance(n, bool) or not isinstance(n, (int, float)) or n != n or abs(n) == float("inf"):
        return None
    if float(n) != int(n):
        return None
    return ENUMS.get(table, {}).get(int(n))


def enum_value(info: StateInfo | None, value) -> str | None:
    """The canonical (lower-case) enumerant a literal value of state `info` means: a name in
    any case, with or without its C prefix, or a number.  None when it means none (or the state
    takes no enumerants)."""
    if info is None or info.values is None:
        return None
    if isinstance(value, str):
        t = value.strip().lower()
        t = strip_prefix(t)
        if t in info.values:
            return t
        if t.isdigit():
            value = int(t)
        else:
            return None
    table = _NUMBERING.get(info.values)
    return enum_by_number(table, value) if table is not None else None


BOOL_VALUES = _BOOL


def numbered(info: StateInfo | None) -> bool:
    """Whether the enumerants of state `info` have D3D numbers (so a number can be checked)."""
    return info is not None and info.values in _NUMBERING


def canonical_value(info: StateInfo | None, value):
    """A state's literal value as the effect model stores it: enumerants canonical (see
    `enum_value`), anything else unchanged.  Bool states keep their numbers."""
    if info is None or info.values is None or info.values is _BOOL:
        return value
    if isinstance(value, (str, int, float)):
        e = enum_value(info, value)
        if e is not None:
            return e
    return value


def _table(kind: str, entries) -> dict[str, StateInfo]:
    out = {}
    for e in entries:
        e = e if isinstance(e, tuple) else (e,)
        name, values, indexed = (e + (None, False)[len(e) - 1 :])[:3]
        out[name.lower()] = StateInfo(name, values, indexed, kind)
    return out


PASS_STATES: dict[str, StateInfo] = {}
PASS_STATES.update(
    _table(
        "render",
        [
            ("ZEnable", _ZENABLE),
            ("FillMode", _FILL),
            ("ShadeMode", _SHADE),
            ("ZWriteEnable", _BOOL),
            ("AlphaTestEnable", _BOOL),
            ("LastPixel", _BOOL),
            ("SrcBlend", _BLEND),
            ("DestBlend", _BLEND),
            ("CullMode", _CULL),
            ("ZFunc", _CMP),
            "AlphaRef",
            ("AlphaFunc", _CMP),
            ("DitherEnable", _BOOL),
            ("AlphaBlendEnable", _BOOL),
            ("FogEnable", _BOOL),
            ("SpecularEnable", _BOOL),
            "FogColor",
            ("FogTableMode", _FOG),
            "FogStart",
            "FogEnd",
            "FogDensity",
            ("RangeFogEnable", _BOOL),
            ("StencilEnable", _BOOL),
            ("StencilFail", _STENCILOP),
            ("StencilZFail", _STENCILOP),
            ("StencilPass", _STENCILOP),
            ("StencilFunc", _CMP),
            "StencilRef",
            "StencilMask",
            "StencilWriteMask",
            "TextureFactor",
            *[f"Wrap{i}" for i in range(16)],
            ("Clipping", _BOOL),
            ("Lighting", _BOOL),
            "Ambient",
            ("FogVertexMode", _FOG),
            ("ColorVertex", _BOOL),
            ("LocalViewer", _BOOL),
            ("NormalizeNormals", _BOOL),
            ("DiffuseMaterialSource", _MATSRC),
            ("SpecularMaterialSource", _MATSRC),
            ("AmbientMaterialSource", _MATSRC),
            ("EmissiveMaterialSource", _MATSRC),
            ("VertexBlend", _VBLEND),
            "ClipPlaneEnable",
            "PointSize",
            "PointSize_Min",
            ("PointSpriteEnable", _BOOL),
            ("PointScaleEnable", _BOOL),
            "PointScale_A",
            "PointScale_B",
            "PointScale_C",
            ("MultiSampleAntialias", _BOOL),
            "MultiSampleMask",
            "PatchEdgeStyle",
            "DebugMonitorToken",
            "PointSize_Max",
            ("IndexedVertexBlendEnable", _BOOL),
            "ColorWriteEnable",
            "TweenFactor",
            ("BlendOp", _BLENDOP),
            "PositionDegree",
            "NormalDegree",
            ("ScissorTestEnable", _BOOL),
            "SlopeScaleDepthBias",
            ("AntialiasedLineEnable", _BOOL),
            "MinTessellationLevel",
            "MaxTessellationLevel",
            "AdaptiveTess_X",
            "AdaptiveTess_Y",
            "AdaptiveTess_Z",
            "AdaptiveTess_W",
            ("EnableAdaptiveTessellation", _BOOL),
            ("TwoSidedStencilMode", _BOOL),
            ("CCW_StencilFail", _STENCILOP),
            ("CCW_StencilZFail", _STENCILOP),
            ("CCW_StencilPass", _STENCILOP),
            ("CCW_StencilFunc", _CMP),
            "ColorWriteEnable1",
            "ColorWriteEnable2",
            "ColorWriteEnable3",
            "BlendFactor",
            ("SRGBWriteEnable", _BOOL),
            "DepthBias",
            ("SeparateAlphaBlendEnable", _BOOL),
            ("SrcBlendAlpha", _BLEND),
            ("DestBlendAlpha", _BLEND),
            ("BlendOpAlpha", _BLENDOP),
        ],
    )
)
PASS_STATES.update(
    _table(
        "shader",
        [
            "VertexShader",
            "PixelShader",
            "GeometryShader",
            ("VertexShaderConstant", None, True),
            ("VertexShaderConstantF", None, True),
            ("VertexShaderConstantB", None, True),
            ("VertexShaderConstantI", None, True),
            ("VertexShaderConstant1", None, True),
            ("VertexShaderConstant2", None, True),
            ("VertexShaderConstant3", None, True),
            ("VertexShaderConstant4", None, True),
            ("PixelShaderConstant", None, True),
            ("PixelShaderConstantF", None, True),
            ("PixelShaderConstantB", None, True),
            ("PixelShaderConstantI", None, True),
            ("PixelShaderConstant1", None, True),
            ("PixelShaderConstant2", None, True),
            ("PixelShaderConstant3", None, True),
            ("PixelShaderConstant4", None, True),
            "FVF",
        ],
    )
)
PASS_STATES.update(
    _table(
        "texture_stage",
        [
            ("ColorOp", _TOP, True),
            ("AlphaOp", _TOP, True),
            *[(n, _TA, True) for n in "ColorArg0 ColorArg1 ColorArg2 AlphaArg0 AlphaArg1 AlphaArg2 ResultArg".split()],
            *[
                (n, None, True)
                for n in (
                    "BumpEnvMat00 BumpEnvMat01 BumpEnvMat10 BumpEnvMat11 BumpEnvLScale "
                    "BumpEnvLOffset Constant Texture Sampler"
                ).split()
            ],
            ("TexCoordIndex", None, True),
            ("TextureTransformFlags", _TTF, True),
        ],
    )
)
PASS_STATES.update(
    _table(
        "transform",
        [
            ("WorldTransform", None, True),
            "ViewTransform",
            "ProjectionTransform",
            ("TextureTransform", None, True),
            ("ClipPlane", None, True),
        ],
    )
)
PASS_STATES.update(
    _table(
        "light",
        [
            (n, None, True)
            for n in (
                "LightType LightDiffuse LightSpecular LightAmbient LightPosition LightDirection LightRange "
                "LightFalloff LightAttenuation0 LightAttenuation1 LightAttenuation2 LightTheta LightPhi "
                "LightEnable"
            ).split()
        ],
    )
)
PASS_STATES.update(
    _table("material", ["MaterialDiffuse", "MaterialAmbient", "MaterialSpecular", "MaterialEmissive", "MaterialPower"])
)

SAMPLER_STATES: dict[str, StateInfo] = _table(
    "sampler",
    [
        "Texture",
        ("AddressU", _ADDRESS | _D3D10_ADDRESS),
        ("AddressV", _ADDRESS | _D3D10_ADDRESS),
        ("AddressW", _ADDRESS | _D3D10_ADDRESS),
        "BorderColor",
        ("MagFilter", _FILTER),
        ("MinFilter", _FILTER),
        ("MipFilter", _FILTER),
        "MipMapLodBias",
        "MaxMipLevel",
        "MaxAnisotropy",
        ("SRGBTexture", _BOOL),
        "ElementIndex",
        "DMapOffset",
        # D3D10 spellings, accepted in sampler_state blocks as FX Composer's macros write them
        ("Filter", _D3D10_FILTER),
        ("ComparisonFunc", _D3D10_CMP | _CMP),
        "MinLOD",
        "MaxLOD",
        "MipLODBias",
    ],
)
# Sampler states may also be set from a pass with an index: `AddressU[0] = Clamp;`.
for _k, _v in SAMPLER_STATES.items():
    PASS_STATES.setdefault(_k, StateInfo(_v.name, _v.values, True, "sampler"))

STATE_OBJECT_STATES: dict[str, dict[str, StateInfo]] = {
    "blendstate": _table(
        "d3d10",
        [
            ("AlphaToCoverageEnable", _BOOL),
            ("BlendEnable", _BOOL, True),
            ("SrcBlend", _D3D10_BLEND),
            ("DestBlend", _D3D10_BLEND),
            ("BlendOp", _D3D10_BLENDOP),
            ("SrcBlendAlpha", _D3D10_BLEND),
            ("DestBlendAlpha", _D3D10_BLEND),
            ("BlendOpAlpha", _D3D10_BLENDOP),
            ("RenderTargetWriteMask", None, True),
        ],
    ),
    "depthstencilstate": _table(
        "d3d10",
        [
            ("DepthEnable", _BOOL),
            "DepthWriteMask",
            ("DepthFunc", _D3D10_CMP),
            ("StencilEnable", _BOOL),
            "StencilReadMask",
            "StencilWriteMask",
            ("FrontFaceStencilFail", _D3D10_STENCILOP),
            ("FrontFaceStencilDepthFail", _D3D10_STENCILOP),
            ("FrontFaceStencilPass", _D3D10_STENCILOP),
            ("FrontFaceStencilFunc", _D3D10_CMP),
            ("BackFaceStencilFail", _D3D10_STENCILOP),
            ("BackFaceStencilDepthFail", _D3D10_STENCILOP),
            ("BackFaceStencilPass", _D3D10_STENCILOP),
            ("BackFaceStencilFunc", _D3D10_CMP),
        ],
    ),
    "rasterizerstate": _table(
        "d3d10",
        [
            ("FillMode", _D3D10_FILL),
            ("CullMode", _D3D10_CULL),
            ("FrontCounterClockwise", _BOOL),
            "DepthBias",
            "DepthBiasClamp",
            "SlopeScaledDepthBias",
            ("DepthClipEnable", _BOOL),
            ("ScissorEnable", _BOOL),
            ("MultisampleEnable", _BOOL),
            ("AntialiasedLineEnable", _BOOL),
        ],
    ),
    "samplerstate": SAMPLER_STATES,
    "samplercomparisonstate": SAMPLER_STATES,
}

# Identifiers that are values, not variables, on the right of a state assignment.
COLOR_WRITE_BITS = frozenset(("red", "green", "blue", "alpha"))
GENERIC_VALUES = (
    frozenset(("true", "false", "null")) | COLOR_WRITE_BITS | frozenset(("all", "zero", "d3d10_color_write_enable_all"))
)

D3D10_PASS_CALLS = {
    "setvertexshader": "VertexShader",
    "setpixelshader": "PixelShader",
    "setgeometryshader": "GeometryShader",
    "sethullshader": "HullShader",
    "setdomainshader": "DomainShader",
    "setcomputeshader": "ComputeShader",
    "setblendstate": "BlendState",
    "setdepthstencilstate": "DepthStencilState",
    "setrasterizerstate": "RasterizerState",
}


def pass_state(name: str) -> StateInfo | None:
    return PASS_STATES.get(name.lower())


def sampler_state(name: str) -> StateInfo | None:
    return SAMPLER_STATES.get(name.lower())


def state_object_state(kind: str, name: str) -> StateInfo | None:
    return STATE_OBJECT_STATES.get(kind.lower(), {}).get(name.lower())


def is_enum_value(text: str) -> bool:
    """True when an identifier can only be a state enumerant (no variable needed)."""
    t = strip_prefix(text.lower())
    if t in GENERIC_VALUES:
        return True
    for table in (PASS_STATES, SAMPLER_STATES, *STATE_OBJECT_STATES.values()):
        for info in table.values():
            if info.values and t in info.values:
                return True
    return False
