"""Sampler states (D3D9 `sampler_state` and D3D10 `SamplerState`) -> `SamplerDesc`.

Takes: the `states` of a sampler as the GLSL reflection lists them (name, index, value; or
`StateValue`s of the effect model), and whether the sampler is a D3D10 object (whose defaults
differ).  Gives: `SamplerDesc`, a hashable description of how the sampler filters, addresses
and compares, in D3D's terms: what the runtime caches GL sampler objects by
(fxc/runtime/samplerstate.py configures them) and what the reference backend samples with.

Defaults: D3D9 sampler registers start at AddressU/V/W = Wrap, Min/Mag = Point, MipFilter =
None; D3D10 sampler objects at MIN_MAG_MIP_LINEAR and Clamp.  Anisotropic is linear with GL's
max anisotropy (`MaxAnisotropy`, default 1 in D3D9 / 16 in D3D10).  `MaxMipLevel` (D3D9: the
most detailed level used) maps to GL's minimum LOD.  Enumerants may be names or their D3D
numbers (`MinFilter = 2;` is Linear); a value that is neither (a parameter reference such as
`MagFilter = gFilter;`) leaves that state at its default.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..sema import states as S


@dataclass(frozen=True)
class SamplerDesc:
    min_filter: str = "point"  # point | linear | anisotropic
    mag_filter: str = "point"
    mip_filter: str = "none"  # none | point | linear
    address: tuple = ("wrap", "wrap", "wrap")
    border: tuple = (0.0, 0.0, 0.0, 0.0)
    max_anisotropy: float = 1.0
    lod_bias: float = 0.0
    min_lod: float = -1000.0
    max_lod: float = 1000.0
    compare: str | None = None

    @property
    def uses_mips(self) -> bool:
        return self.mip_filter != "none"

    @property
    def linear(self) -> bool:
        return "linear" in (self.min_filter, self.mag_filter) or "anisotropic" in (self.min_filter, self.mag_filter)


def _num(v, default=0.0) -> float:
    try:
        if isinstance(v, (list, tuple)):
            v = v[0]
        return float(int(v, 0)) if isinstance(v, str) else float(v)
    except (TypeError, ValueError):
        return default


def _border(v) -> tuple:
    if isinstance(v, (list, tuple)):
        c = [_num(x) for x in v] + [0.0] * 4
        return tuple(c[:4])
    n = int(_num(v)) & 0xFFFFFFFF  # D3DCOLOR 0xAARRGGBB
    return ((n >> 16 & 255) / 255.0, (n >> 8 & 255) / 255.0, (n & 255) / 255.0, (n >> 24 & 255) / 255.0)


# D3D numbers of the enumerants (`MinFilter = 2;` is Linear): fxc.sema.states.ENUMS
_FILTER_NUM = S.ENUMS["filter"]
_ADDRESS_NUM = S.ENUMS["address"]
_COMPARE_NUM = S.ENUMS["cmp10"]


def _enumerant(v, numbers: dict) -> str | None:
    """A state's enumerant in lower case (from its name or its D3D number), None when the value
    is none of these (a parameter reference, which keeps the state at its default)."""
    if isinstance(v, (list, tuple)) and len(v) == 1:
        v = v[0]
    if isinstance(v, str):
        t = S.strip_prefix(v.strip().lower())
        return numbers.get(int(t)) if t.isdigit() else t
    if isinstance(v, (int, float)) and not isinstance(v, bool) and float(v).is_integer():
        return numbers.get(int(v))
    return None


def _d3d10_filter_number(n: int) -> tuple[str, str, str]:
    """D3D10_FILTER as a number: bit 0 mip linear, bit 2 mag linear, bit 4 min linear, 0x55
    anisotropic, 0x80 comparison."""
    if n & 0x40:
        return "anisotropic", "anisotropic", "linear"
    lin = lambda bit: "linear" if n & bit else "point"  # noqa: E731
    return lin(0x10), lin(0x4), lin(0x1)


def _d3d10_filter(name: str) -> tuple[str, str, str]:
    n = name.lower().replace("comparison_", "")
    if "anisotropic" in n:
        return "anisotropic", "anisotropic", "linear"
    parts = {"min": "point", "mag": "point", "mip": "point"}
    # MIN_MAG_MIP_LINEAR, MIN_POINT_MAG_LINEAR_MIP_POINT, MIN_LINEAR_MAG_MIP_POINT ...
    tokens = n.split("_")
    pending = []
    for t in tokens:
        if t in ("min", "mag", "mip"):
            pending.append(t)
        elif t in ("point", "linear"):
            for p in pending:
                parts[p] = t
            pending = []
    return parts["min"], parts["mag"], parts["mip"]


def describe(states, d3d10: bool = False) -> SamplerDesc:
    if d3d10:
        mn, mg, mp = "linear", "linear", "linear"
        addr = ["clamp", "clamp", "clamp"]
        aniso = 16.0
    else:
        mn, mg, mp = "point", "point", "none"
        addr = ["wrap", "wrap", "wrap"]
        aniso = 1.0
    border, bias, min_lod, max_lod, cmp = (0.0, 0.0, 0.0, 0.0), 0.0, -1000.0, 1000.0, None
    explicit_aniso = False
    for st in states:
        name = st["name"].lower() if isinstance(st, dict) else st.name.lower()
        v = st["value"] if isinstance(st, dict) else st.value
        if name in ("minfilter", "magfilter", "mipfilter"):
            e = _enumerant(v, _FILTER_NUM)
            if e is not None:
                if name == "minfilter":
                    mn = e
                elif name == "magfilter":
                    mg = e
                else:
                    mp = e
        elif name == "filter":
            if isinstance(v, str) and not v.strip().isdigit():
                mn, mg, mp = _d3d10_filter(v)
            elif isinstance(v, (int, float, str)) and not isinstance(v, bool) and float(v).is_integer():
                mn, mg, mp = _d3d10_filter_number(int(float(v)))
        elif name in ("addressu", "addressv", "addressw"):
            e = _enumerant(v, _ADDRESS_NUM)
            if e is not None:
                addr["uvw".index(name[-1])] = e
        elif name == "bordercolor":
            border = _border(v)
        elif name == "maxanisotropy":
            aniso, explicit_aniso = max(1.0, _num(v, 1.0)), True
        elif name in ("mipmaplodbias", "miplodbias"):
            bias = _num(v)
        elif name == "maxmiplevel":
            min_lod = max(min_lod, _num(v))
        elif name == "minlod":
            min_lod = _num(v, -1000.0)
        elif name == "maxlod":
            max_lod = _num(v, 1000.0)
        elif name == "comparisonfunc":
            cmp = _enumerant(v, _COMPARE_NUM) or cmp
    norm = {"none": "point", "gaussianquad": "linear", "pyramidalquad": "linear", "convolutionmono": "linear"}
    mn, mg = norm.get(mn, mn), norm.get(mg, mg)
    if mp not in ("none", "point", "linear"):
        mp = "linear"
    if "anisotropic" not in (mn, mg) and not explicit_aniso:
        aniso = 1.0
    return SamplerDesc(mn, mg, mp, tuple(addr), border, aniso, bias, min_lod, max_lod, cmp)
