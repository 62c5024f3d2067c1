"""The D3D effect state tables: which state names exist where, and their enumerated values.

Takes: nothing (data).  Gives: lookups `pass_state(name)`, `sampler_state(name)`,
`state_object_state(kind, name)` returning a `StateInfo` (canonical name, allowed value set or
None for numeric/any, whether it takes an index), and `enum_value(info, text)`.
Names are matched case-insensitively, as D3D's effect compiler does.
"""
from __future__ import annotations

from ._dataclasses import dataclass


@dataclass(frozen=True)
class StateInfo:
    name: str                       # canonical spelling
    values: frozenset | None = None  # lower-cased enumerants, None: number/bool/expression
    indexed: bool = False
    kind: str = "render"            # render | shader | sampler | texture_stage | transform | light | material | d3d10


_BOOL = frozenset({"true", "false", "0", "1"})
_BLEND = frozenset(s.lower() for s in (
    "Zero One SrcColor InvSrcColor SrcAlpha InvSrcAlpha DestAlpha InvDestAlpha DestColor InvDestColor "
    "SrcAlphaSat BothSrcAlpha BothInvSrcAlpha BlendFactor InvBlendFactor SrcColor2 InvSrcColor2").split())
_BLENDOP = frozenset(("add", "subtract", "revsubtract", "min", "max"))
_CMP = frozenset(("never", "less", "equal", "lessequal", "greater", "notequal", "greaterequal", "always"))
_STENCILOP = frozenset(("keep", "zero", "replace", "incrsat", "decrsat", "invert", "incr", "decr"))
_CULL = frozenset(("none", "cw", "ccw"))
_FILL = frozenset(("point", "wireframe", "solid"))
_SHADE = frozenset(("flat", "gouraud", "phong"))
_ZENABLE = frozenset(("true", "false", "0", "1", "usew"))
_FILTER = frozenset(("none", "point", "linear", "anisotropic", "pyramidalquad", "gaussianquad", "convolutionmono"))
_ADDRESS = frozenset(("wrap", "mirror", "clamp", "border", "mirroronce"))
_D3D10_FILTER = frozenset(s.lower() for s in (
    "MIN_MAG_MIP_POINT MIN_MAG_POINT_MIP_LINEAR MIN_POINT_MAG_LINEAR_MIP_POINT MIN_POINT_MAG_MIP_LINEAR "
    "MIN_LINEAR_MAG_MIP_POINT MIN_LINEAR_MAG_POINT_MIP_LINEAR MIN_MAG_LINEAR_MIP_POINT MIN_MAG_MIP_LINEAR "
    "ANISOTROPIC COMPARISON_MIN_MAG_MIP_POINT COMPARISON_MIN_MAG_POINT_MIP_LINEAR "
    "COMPARISON_MIN_POINT_MAG_LINEAR_MIP_POINT COMPARISON_MIN_POINT_MAG_MIP_LINEAR "
    "COMPARISON_MIN_LINEAR_MAG_MIP_POINT COMPARISON_MIN_LINEAR_MAG_POINT_MIP_LINEAR "
    "COMPARISON_MIN_MAG_LINEAR_MIP_POINT COMPARISON_MIN_MAG_MIP_LINEAR COMPARISON_ANISOTROPIC").split())
_D3D10_ADDRESS = _ADDRESS | frozenset(("mirror_once",))
_D3D10_BLEND = frozenset(s.lower() for s in (
    "ZERO ONE SRC_COLOR INV_SRC_COLOR SRC_ALPHA INV_SRC_ALPHA DEST_ALPHA INV_DEST_ALPHA DEST_COLOR "
    "INV_DEST_COLOR SRC_ALPHA_SAT BLEND_FACTOR INV_BLEND_FACTOR SRC1_COLOR INV_SRC1_COLOR SRC1_ALPHA "
    "INV_SRC1_ALPHA").split())
_D3D10_BLENDOP = frozenset(("add", "subtract", "rev_subtract", "min", "max"))
_D3D10_CMP = frozenset(("never", "less", "equal", "less_equal", "greater", "not_equal", "greater_equal", "always"))
_D3D10_STENCILOP = frozenset(("keep", "zero", "replace", "incr_sat", "decr_sat", "invert", "incr", "decr"))
_D3D10_CULL = frozenset(("none", "front", "back"))
_D3D10_FILL = frozenset(("wireframe", "solid"))
_MATSRC = frozenset(("material", "color1", "color2"))
# fixed-function texture stages (legacy, accepted and reflected, not executed by the runtime)
_TOP = frozenset(s.lower() for s in (
    "Disable SelectArg1 SelectArg2 Modulate Modulate2x Modulate4x Add AddSigned AddSigned2x Subtract "
    "AddSmooth BlendDiffuseAlpha BlendTextureAlpha BlendFactorAlpha BlendTextureAlphaPM BlendCurrentAlpha "
    "PreModulate ModulateAlpha_AddColor ModulateColor_AddAlpha ModulateInvAlpha_AddColor "
    "ModulateInvColor_AddAlpha BumpEnvMap BumpEnvMapLuminance DotProduct3 MultiplyAdd Lerp").split())
_TA = frozenset(s.lower() for s in "Diffuse Current Texture TFactor Specular Temp Constant Complement AlphaReplicate".split())
_TTF = frozenset(("disable", "count1", "count2", "count3", "count4", "projected"))
_TCI = frozenset(("passthru", "cameraspacenormal", "cameraspaceposition", "cameraspacereflectionvector", "spheremap"))
_FOG = frozenset(("none", "exp", "exp2", "linear"))
_VBLEND = frozenset(("disable", "1weights", "2weights", "3weights", "tweening", "0weights"))


def _table(kind: str, entries) -> dict[str, StateInfo]:
    out = {}
    for e in entries:
        e = e if isinstance(e, tuple) else (e,)
        name, values, indexed = (e + (None, False)[len(e) - 1:])[:3]
        out[name.lower()] = StateInfo(name, values, indexed, kind)
    return out


PASS_STATES: dict[str, StateInfo] = {}
PASS_STATES.update(_table("render", [
    ("ZEnable", _ZENABLE), ("FillMode", _FILL), ("ShadeMode", _SHADE), ("ZWriteEnable", _BOOL),
    ("AlphaTestEnable", _BOOL), ("LastPixel", _BOOL), ("SrcBlend", _BLEND), ("DestBlend", _BLEND),
    ("CullMode", _CULL), ("ZFunc", _CMP), "AlphaRef", ("AlphaFunc", _CMP), ("DitherEnable", _BOOL),
    ("AlphaBlendEnable", _BOOL), ("FogEnable", _BOOL), ("SpecularEnable", _BOOL), "FogColor",
    ("FogTableMode", _FOG), "FogStart", "FogEnd", "FogDensity", ("RangeFogEnable", _BOOL),
    ("StencilEnable", _BOOL), ("StencilFail", _STENCILOP), ("StencilZFail", _STENCILOP),
    ("StencilPass", _STENCILOP), ("StencilFunc", _CMP), "StencilRef", "StencilMask",
    "StencilWriteMask", "TextureFactor", *[f"Wrap{i}" for i in range(16)], ("Clipping", _BOOL),
    ("Lighting", _BOOL), "Ambient", ("FogVertexMode", _FOG), ("ColorVertex", _BOOL), ("LocalViewer", _BOOL),
    ("NormalizeNormals", _BOOL), ("DiffuseMaterialSource", _MATSRC), ("SpecularMaterialSource", _MATSRC),
    ("AmbientMaterialSource", _MATSRC), ("EmissiveMaterialSource", _MATSRC), ("VertexBlend", _VBLEND),
    "ClipPlaneEnable", "PointSize", "PointSize_Min", ("PointSpriteEnable", _BOOL),
    ("PointScaleEnable", _BOOL), "PointScale_A", "PointScale_B", "PointScale_C",
    ("MultiSampleAntialias", _BOOL), "MultiSampleMask", "PatchEdgeStyle", "DebugMonitorToken",
    "PointSize_Max", ("IndexedVertexBlendEnable", _BOOL), "ColorWriteEnable", "TweenFactor",
    ("BlendOp", _BLENDOP), "PositionDegree", "NormalDegree", ("ScissorTestEnable", _BOOL),
    "SlopeScaleDepthBias", ("AntialiasedLineEnable", _BOOL), "MinTessellationLevel",
    "MaxTessellationLevel", "AdaptiveTess_X", "AdaptiveTess_Y", "AdaptiveTess_Z", "AdaptiveTess_W",
    ("EnableAdaptiveTessellation", _BOOL), ("TwoSidedStencilMode", _BOOL),
    ("CCW_StencilFail", _STENCILOP), ("CCW_StencilZFail", _STENCILOP), ("CCW_StencilPass", _STENCILOP),
    ("CCW_StencilFunc", _CMP), "ColorWriteEnable1", "ColorWriteEnable2", "ColorWriteEnable3",
    "BlendFactor", ("SRGBWriteEnable", _BOOL), "DepthBias", ("SeparateAlphaBlendEnable", _BOOL),
    ("SrcBlendAlpha", _BLEND), ("DestBlendAlpha", _BLEND), ("BlendOpAlpha", _BLENDOP),
]))
PASS_STATES.update(_table("shader", [
    "VertexShader", "PixelShader", "GeometryShader",
    ("VertexShaderConstant", None, True), ("VertexShaderConstantF", None, True),
    ("VertexShaderConstantB", None, True), ("VertexShaderConstantI", None, True),
    ("VertexShaderConstant1", None, True), ("VertexShaderConstant2", None, True),
    ("VertexShaderConstant3", None, True), ("VertexShaderConstant4", None, True),
    ("PixelShaderConstant", None, True), ("PixelShaderConstantF", None, True),
    ("PixelShaderConstantB", None, True), ("PixelShaderConstantI", None, True),
    ("PixelShaderConstant1", None, True), ("PixelShaderConstant2", None, True),
    ("PixelShaderConstant3", None, True), ("PixelShaderConstant4", None, True), "FVF",
]))
PASS_STATES.update(_table("texture_stage", [
    ("ColorOp", _TOP, True), ("AlphaOp", _TOP, True),
    *[(n, _TA, True) for n in "ColorArg0 ColorArg1 ColorArg2 AlphaArg0 AlphaArg1 AlphaArg2 ResultArg".split()],
    *[(n, None, True) for n in ("BumpEnvMat00 BumpEnvMat01 BumpEnvMat10 BumpEnvMat11 BumpEnvLScale "
                               "BumpEnvLOffset Constant Texture Sampler").split()],
    ("TexCoordIndex", None, True), ("TextureTransformFlags", _TTF, True)]))
PASS_STATES.update(_table("transform", [
    ("WorldTransform", None, True), "ViewTransform", "ProjectionTransform",
    ("TextureTransform", None, True), ("ClipPlane", None, True)]))
PASS_STATES.update(_table("light", [
    (n, None, True) for n in (
        "LightType LightDiffuse LightSpecular LightAmbient LightPosition LightDirection LightRange "
        "LightFalloff LightAttenuation0 LightAttenuation1 LightAttenuation2 LightTheta LightPhi "
        "LightEnable").split()]))
PASS_STATES.update(_table("material", [
    "MaterialDiffuse", "MaterialAmbient", "MaterialSpecular", "MaterialEmissive", "MaterialPower"]))

SAMPLER_STATES: dict[str, StateInfo] = _table("sampler", [
    "Texture", ("AddressU", _ADDRESS | _D3D10_ADDRESS), ("AddressV", _ADDRESS | _D3D10_ADDRESS),
    ("AddressW", _ADDRESS | _D3D10_ADDRESS), "BorderColor", ("MagFilter", _FILTER),
    ("MinFilter", _FILTER), ("MipFilter", _FILTER), "MipMapLodBias", "MaxMipLevel", "MaxAnisotropy",
    ("SRGBTexture", _BOOL), "ElementIndex", "DMapOffset",
    # D3D10 spellings, accepted in sampler_state blocks as FX Composer's macros write them
    ("Filter", _D3D10_FILTER), ("ComparisonFunc", _D3D10_CMP | _CMP), "MinLOD", "MaxLOD", "MipLODBias",
])
# Sampler states may also be set from a pass with an index: `AddressU[0] = Clamp;`.
for _k, _v in SAMPLER_STATES.items():
    PASS_STATES.setdefault(_k, StateInfo(_v.name, _v.values, True, "sampler"))

STATE_OBJECT_STATES: dict[str, dict[str, StateInfo]] = {
    "blendstate": _table("d3d10", [
        ("AlphaToCoverageEnable", _BOOL), ("BlendEnable", _BOOL, True), ("SrcBlend", _D3D10_BLEND),
        ("DestBlend", _D3D10_BLEND), ("BlendOp", _D3D10_BLENDOP), ("SrcBlendAlpha", _D3D10_BLEND),
        ("DestBlendAlpha", _D3D10_BLEND), ("BlendOpAlpha", _D3D10_BLENDOP),
        ("RenderTargetWriteMask", None, True)]),
    "depthstencilstate": _table("d3d10", [
        ("DepthEnable", _BOOL), "DepthWriteMask", ("DepthFunc", _D3D10_CMP), ("StencilEnable", _BOOL),
        "StencilReadMask", "StencilWriteMask", ("FrontFaceStencilFail", _D3D10_STENCILOP),
        ("FrontFaceStencilDepthFail", _D3D10_STENCILOP), ("FrontFaceStencilPass", _D3D10_STENCILOP),
        ("FrontFaceStencilFunc", _D3D10_CMP), ("BackFaceStencilFail", _D3D10_STENCILOP),
        ("BackFaceStencilDepthFail", _D3D10_STENCILOP), ("BackFaceStencilPass", _D3D10_STENCILOP),
        ("BackFaceStencilFunc", _D3D10_CMP)]),
    "rasterizerstate": _table("d3d10", [
        ("FillMode", _D3D10_FILL), ("CullMode", _D3D10_CULL), ("FrontCounterClockwise", _BOOL),
        "DepthBias", "DepthBiasClamp", "SlopeScaledDepthBias", ("DepthClipEnable", _BOOL),
        ("ScissorEnable", _BOOL), ("MultisampleEnable", _BOOL), ("AntialiasedLineEnable", _BOOL)]),
    "samplerstate": SAMPLER_STATES,
    "samplercomparisonstate": SAMPLER_STATES,
}

# Identifiers that are values, not variables, on the right of a state assignment.
COLOR_WRITE_BITS = frozenset(("red", "green", "blue", "alpha"))
GENERIC_VALUES = frozenset(("true", "false", "null")) | COLOR_WRITE_BITS | frozenset(
    ("all", "zero", "d3d10_color_write_enable_all"))

D3D10_PASS_CALLS = {
    "setvertexshader": "VertexShader", "setpixelshader": "PixelShader",
    "setgeometryshader": "GeometryShader", "sethullshader": "HullShader",
    "setdomainshader": "DomainShader", "setcomputeshader": "ComputeShader",
    "setblendstate": "BlendState", "setdepthstencilstate": "DepthStencilState",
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
    t = text.lower()
    if t in GENERIC_VALUES:
        return True
    for table in (PASS_STATES, SAMPLER_STATES, *STATE_OBJECT_STATES.values()):
        for info in table.values():
            if info.values and t in info.values:
                return True
    return False
