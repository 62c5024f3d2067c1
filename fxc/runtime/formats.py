"""D3D surface format names -> GL texture formats.

Takes: a `Format` annotation value as effects write it (`A8R8G8B8`, `D3DFMT_A16B16G16R16F`,
`r32f`, D3D10's `R16G16B16A16_FLOAT` ...; any case, with or without `D3DFMT_` / `DXGI_FORMAT_`).
Gives: a `TargetFormat` (components, ModernGL dtype, swizzle for formats whose missing channels
D3D reads as constants, whether it is a depth-stencil format), or None for an unknown name.

Formats GL has no direct equivalent for are widened, never narrowed: the 16-bit colour formats
(R5G6B5, A1R5G5B5, A4R4G4B4) and A2R10G10B10 become RGBA8; R11G11B10_FLOAT becomes RGBA16F.
Channel order (ARGB vs ABGR) is a memory-layout detail: shaders see .rgba either way.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class TargetFormat:
    name: str  # canonical (as in the table below)
    components: int  # 1..4
    dtype: str  # moderngl: f1 (UNORM8), nu2 (UNORM16), f2 (half), f4 (float)
    swizzle: str = "RGBA"  # what a sampler reads, in moderngl's notation
    depth: bool = False
    float_depth: bool = False
    widened: bool = False  # stored with more precision than D3D's format

    @property
    def bits(self) -> int:
        return {"f1": 8, "nu1": 8, "nu2": 16, "f2": 16, "f4": 32}[self.dtype]

    @property
    def texel_bytes(self) -> int:
        """Bytes GL stores a texel in (a packed depth-stencil: 24/8 or 32F/8 + padding)."""
        if self.depth:
            return 8 if self.float_depth else 4
        return self.components * self.bits // 8


def _f(name, comps, dtype, swizzle="RGBA", **kw):
    return name, TargetFormat(name, comps, dtype, swizzle, **kw)


FORMATS: dict[str, TargetFormat] = dict(
    [
        _f("A8R8G8B8", 4, "f1"),
        _f("A8B8G8R8", 4, "f1"),
        _f("X8R8G8B8", 4, "f1", "RGB1"),
        _f("X8B8G8R8", 4, "f1", "RGB1"),
        _f("R8G8B8", 4, "f1", "RGB1"),
        _f("A2R10G10B10", 4, "f1", widened=False),
        _f("A2B10G10R10", 4, "f1"),
        _f("R5G6B5", 4, "f1", "RGB1", widened=True),
        _f("X1R5G5B5", 4, "f1", "RGB1", widened=True),
        _f("A1R5G5B5", 4, "f1", widened=True),
        _f("A4R4G4B4", 4, "f1", widened=True),
        _f("X4R4G4B4", 4, "f1", "RGB1", widened=True),
        _f("A16B16G16R16", 4, "nu2"),
        _f("G16R16", 2, "nu2", "RG01"),
        _f("L16", 1, "nu2", "RRR1"),
        _f("A16B16G16R16F", 4, "f2"),
        _f("G16R16F", 2, "f2", "RG01"),
        _f("R16F", 1, "f2", "R001"),
        _f("A32B32G32R32F", 4, "f4"),
        _f("G32R32F", 2, "f4", "RG01"),
        _f("R32F", 1, "f4", "R001"),
        _f("L8", 1, "f1", "RRR1"),
        _f("A8", 1, "f1", "000R"),
        _f("A8L8", 2, "f1", "RRRG"),
        _f("G8R8", 2, "f1", "RG01"),
        _f("R8", 1, "f1", "R001"),
        # DXGI (D3D10+) spellings
        _f("R8G8B8A8_UNORM", 4, "f1"),
        _f("B8G8R8A8_UNORM", 4, "f1"),
        _f("B8G8R8X8_UNORM", 4, "f1", "RGB1"),
        _f("R10G10B10A2_UNORM", 4, "f1"),
        _f("R16G16B16A16_UNORM", 4, "nu2"),
        _f("R16G16B16A16_FLOAT", 4, "f2"),
        _f("R32G32B32A32_FLOAT", 4, "f4"),
        _f("R11G11B10_FLOAT", 4, "f2", "RGB1", widened=True),
        _f("R16G16_FLOAT", 2, "f2", "RG01"),
        _f("R32G32_FLOAT", 2, "f4", "RG01"),
        _f("R16_FLOAT", 1, "f2", "R001"),
        _f("R32_FLOAT", 1, "f4", "R001"),
        _f("R8_UNORM", 1, "f1", "R001"),
        _f("R8G8_UNORM", 2, "f1", "RG01"),
        _f("R16_UNORM", 1, "nu2", "R001"),
        _f("R16G16_UNORM", 2, "nu2", "RG01"),
        # depth-stencil: a packed 24/8 (or 32F/8) texture; D3D's depth-only formats keep a stencil
        # the effect never sees
        *[
            _f(n, 1, "depth", depth=True)
            for n in (
                "D24S8",
                "D24X8",
                "D16",
                "D32",
                "D15S1",
                "D24X4S4",
                "D16_LOCKABLE",
                "INTZ",
                "D24_UNORM_S8_UINT",
                "D16_UNORM",
            )
        ],
        *[
            _f(n, 1, "depth", depth=True, float_depth=True)
            for n in ("D32F_LOCKABLE", "D24FS8", "D32_FLOAT", "D32_FLOAT_S8X24_UINT")
        ],
    ]
)

# the output (`--format`) choices of the runtime's default target
OUTPUT_FORMATS = {
    "rgba8": FORMATS["A8R8G8B8"],
    "rgba16f": FORMATS["A16B16G16R16F"],
    "rgba32f": FORMATS["A32B32G32R32F"],
}


def lookup(name: str | None) -> TargetFormat | None:
    """The format for an annotation value, or None when unknown.  None/"" -> A8R8G8B8 (the
    FX Composer default for colour targets)."""
    if not name:
        return FORMATS["A8R8G8B8"]
    n = str(name).strip().upper()
    for prefix in ("D3DFMT_", "DXGI_FORMAT_", "FMT_"):
        if n.startswith(prefix):
            n = n[len(prefix) :]
    n = n.replace("-", "_")
    if n in FORMATS:
        return FORMATS[n]
    # spellings without the DXGI suffix underscores ("R16G16B16A16F")
    alias = {
        "R16G16B16A16F": "A16B16G16R16F",
        "R32G32B32A32F": "A32B32G32R32F",
        "RGBA8": "A8R8G8B8",
        "RGBA16F": "A16B16G16R16F",
        "RGBA32F": "A32B32G32R32F",
        "D24S8_UINT": "D24S8",
    }.get(n)
    return FORMATS.get(alias) if alias else None
