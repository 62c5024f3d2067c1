"""DDS files as D3DX loads them -> `TextureData` (fxc/runtime/texdata.py).

Takes: the bytes of a .dds file.  Gives: a `TextureData` with every face (cube maps), every
slice (volume textures) and every stored mip level, decoded to float32 RGBA, row 0 the top.
Anything malformed, truncated or unsupported raises `errors.ImageError` and nothing else.

What is read:
* The DDS_HEADER (124 bytes after ``"DDS "``) and, for FourCC ``DX10``, the DDS_HEADER_DXT10
  extension.  Kind: DDSCAPS2_CUBEMAP -> cube (all six faces required: D3D9 cube textures have
  six; D3DX skips missing faces, D3D10+ loaders refuse them; a partial cube map is an error
  here), DDSCAPS2_VOLUME / DDSD_DEPTH (or DX10 TEXTURE3D) -> 3d, else 2d (a 1D texture is W x 1;
  of a DX10 texture array only element 0 is read, as D3D9 has no arrays).
* Mip levels: ``dwMipMapCount`` when DDSD_MIPMAPCOUNT is set (D3DX9's rule), else one level;
  each level max(1, size >> i), block-compressed levels padded to whole 4x4 blocks (sizes need
  not be powers of two).  More levels than a full chain are read only up to the full chain.
* Layout: 2d = the levels in order; cube = face by face (+X -X +Y -Y +Z -Z), each with its
  levels; 3d = level by level, each level its slices.
* Formats (values decoded as D3D samples them; missing colour channels read 0 and missing
  alpha 1 -- the D3D10 rule the runtime uses for render targets too, fxc/runtime/formats.py):
  - FourCC DXT1 (BC1, 1-bit alpha), DXT2/DXT3 (BC2), DXT4/DXT5 (BC3), ATI1/BC4U (BC4 -> R),
    BC4S, ATI2/BC5U (BC5 -> RG), BC5S; DXGI BC1-BC7 (UNORM, SNORM and _SRGB; BC6H_UF16 /
    SF16 keep their half-float range), decoded on the CPU by imagecodecs (bcdec).  Signed BC4
    and BC5 are decoded through the unsigned decoder with biased endpoints (the interpolation
    is affine, so the palette is the same up to the decoder's rounding, < 0.5 / 127).
  - D3DFMT codes as FourCC: 36 A16B16G16R16, 110 Q16W16V16U16, 111 R16F, 112 G16R16F,
    113 A16B16G16R16F, 114 R32F, 115 G32R32F, 116 A32B32G32R32F.
  - Bit masks (DDPF_RGB / LUMINANCE / ALPHA / BUMPDUDV, 8/16/24/32 bits): A8R8G8B8, X8R8G8B8,
    A8B8G8R8, X8B8G8R8, R8G8B8, R5G6B5, X1R5G5B5, A1R5G5B5, A4R4G4B4, X4R4G4B4, R3G3B2,
    A8R3G3B2, A2B10G10R10, A2R10G10B10, G16R16, L8, A8L8, A4L4, L16, A8, and the signed
    V8U8, Q8W8V8U8, V16U16 -- any masks, read generically.  Luminance samples as (L, L, L, A).
  - DXGI uncompressed: R32G32B32A32/R32G32B32/R32G32/R32 FLOAT, R16G16B16A16/R16G16/R16
    FLOAT, UNORM and SNORM, R8G8B8A8/R8G8/R8 UNORM and SNORM (+ _SRGB), A8_UNORM,
    B8G8R8A8/B8G8R8X8 (+ _SRGB), B5G6R5, B5G5R5A1, B4G4R4A4, R10G10B10A2_UNORM,
    R11G11B10_FLOAT, R9G9B9E5_SHAREDEXP.
  - sRGB formats are read as their UNORM values (no colour management, as `images`).
  - Refused with a message: palettised, YUV, typeless and integer DXGI formats, anything else.
"""

from __future__ import annotations

import struct
from typing import NamedTuple

import numpy as np

from .errors import ImageError
from .texdata import TextureData, full_chain_length

MAGIC = b"DDS "
_DDSD_MIPMAPCOUNT, _DDSD_DEPTH = 0x20000, 0x800000
_PF_ALPHAPIXELS, _PF_ALPHA, _PF_FOURCC, _PF_PAL8 = 0x1, 0x2, 0x4, 0x20
_PF_RGB, _PF_YUV, _PF_LUMINANCE, _PF_BUMPDUDV = 0x40, 0x200, 0x20000, 0x80000
_CAPS2_CUBEMAP, _CAPS2_ALLFACES, _CAPS2_VOLUME = 0x200, 0xFC00, 0x200000
_MAX_LEVELS = 32  # dwMipMapCount beyond this is garbage


class _Fmt:
    """How one DDS pixel format is stored and decoded.

    block: bytes per 4x4 block (block-compressed), or 0; bpp: bits per pixel (uncompressed);
    decode(buf, w, h) -> (h, w, 4) float32, buf holding exactly one w x h surface."""

    def __init__(self, name, decode, block=0, bpp=0):
        self.name, self.decode, self.block, self.bpp = name, decode, block, bpp

    def surface_bytes(self, w: int, h: int) -> int:
        if self.block:
            return max(1, (w + 3) // 4) * max(1, (h + 3) // 4) * self.block
        return ((w * self.bpp + 7) // 8) * h


# ---------------------------------------------------------------------------- decoders
def _rgba(h, w, r=None, g=None, b=None, a=None) -> np.ndarray:
    out = np.zeros((h, w, 4), np.float32)
    for i, c in enumerate((r, g, b)):
        if c is not None:
            out[..., i] = c
    out[..., 3] = 1.0 if a is None else a
    return out


def _bc(n: int, signed: bool = False):
    """Block-compressed BCn through imagecodecs (bcdec)."""
    channels = {1: 4, 2: 4, 3: 4, 4: 1, 5: 2, 6: 3, 7: 4}[n]

    def decode(buf, w, h):
        import imagecodecs

        bw, bh = max(1, (w + 3) // 4), max(1, (h + 3) // 4)
        data = buf
        if signed and n in (4, 5):
            # SNORM endpoints biased to UNORM (v + 128 == v ^ 0x80 for int8): the same order
            # decides the palette mode and the palette is affine in the endpoints.
            blocks = np.frombuffer(buf, np.uint8).reshape(-1, 8).copy()
            blocks[:, :2] ^= 0x80
            data = blocks.tobytes()
        fmt = -6 if (n == 6 and signed) else n
        shape = (4 * bh, 4 * bw) if channels == 1 else (4 * bh, 4 * bw, channels)
        px = np.asarray(imagecodecs.bcn_decode(data, fmt, shape=shape))[:h, :w]
        if px.ndim == 2:
            px = px[..., None]
        if n == 6:
            return _rgba(h, w, *px.astype(np.float32).transpose(2, 0, 1))
        v = px.astype(np.float32)
        if signed and n in (4, 5):
            v = np.maximum((v - np.float32(128)) / np.float32(127), np.float32(-1))
        else:
            v /= np.float32(255)
        if n in (4, 5):  # D3D10: BC4 samples (R, 0, 0, 1), BC5 (R, G, 0, 1)
            return _rgba(h, w, *v.transpose(2, 0, 1))
        return np.ascontiguousarray(v)

    return decode


def _masks(bpp: int, masks, signed: bool = False, luminance: bool = False):
    """Uncompressed pixels read through their channel bit masks (R, G, B, A)."""
    nbytes = bpp // 8

    def channel(px, mask):
        if not mask:
            return None
        shift = (mask & -mask).bit_length() - 1
        bits = bin(mask).count("1")
        v = ((px & np.uint64(mask)) >> np.uint64(shift)).astype(np.int64)
        if signed:
            v = np.where(v >= 1 << (bits - 1), v - (1 << bits), v)
            return np.maximum(v.astype(np.float32) / np.float32((1 << (bits - 1)) - 1), np.float32(-1))
        return (v.astype(np.float64) / ((1 << bits) - 1)).astype(np.float32)

    def decode(buf, w, h):
        raw = np.frombuffer(buf, np.uint8).reshape(h, w, nbytes).astype(np.uint64)
        px = np.zeros((h, w), np.uint64)
        for i in range(nbytes):  # little-endian pixels
            px |= raw[..., i] << np.uint64(8 * i)
        r, g, b, a = (channel(px, m) for m in masks)
        if luminance:
            return _rgba(h, w, r, r, r, a)
        return _rgba(h, w, r, g, b, a)

    return decode


def _typed(dtype, count: int, kind: str, places=(0, 1, 2, 3)):
    """count components of a numpy dtype per pixel, stored at RGBA `places`; kind "float",
    "unorm" or "snorm"."""
    dt = np.dtype(dtype).newbyteorder("<")

    def decode(buf, w, h):
        v = np.frombuffer(buf, dt).reshape(h, w, count)
        if kind == "float":
            f = v.astype(np.float32)
        elif kind == "unorm":
            f = (v.astype(np.float64) / np.iinfo(dt).max).astype(np.float32)
        else:
            m = np.iinfo(dt).max
            f = np.maximum(v.astype(np.float64) / m, -1.0).astype(np.float32)
        ch = [None] * 4
        for i, p in enumerate(places[:count]):
            ch[p] = f[..., i]
        return _rgba(h, w, *ch)

    return decode


def _small_float(v, mbits: int) -> np.ndarray:
    """Unsigned float with a 5-bit exponent (bias 15) and `mbits` mantissa bits (R11G11B10)."""
    e = (v >> mbits) & 31
    m = (v & ((1 << mbits) - 1)).astype(np.float64)
    out = np.where(e == 0, np.ldexp(m / (1 << mbits), -14), np.ldexp(1.0 + m / (1 << mbits), e.astype(np.int64) - 15))
    out = np.where(e == 31, np.where(m == 0, np.inf, np.nan), out)
    return out.astype(np.float32)


def _packed(kind: str):
    def decode(buf, w, h):
        v = np.frombuffer(buf, "<u4").reshape(h, w).astype(np.int64)
        if kind == "r11g11b10":
            return _rgba(
                h, w, _small_float(v & 0x7FF, 6), _small_float((v >> 11) & 0x7FF, 6), _small_float((v >> 22) & 0x3FF, 5)
            )
        # r9g9b9e5: mantissas * 2^(E - 15 - 9)
        scale = np.ldexp(1.0, ((v >> 27) & 31) - 24)
        return _rgba(h, w, *[((v >> s) & 511) * scale for s in (0, 9, 18)])

    return decode


def _m(bpp, r, g, b, a, **kw):
    return _Fmt("", _masks(bpp, (r, g, b, a), **kw), bpp=bpp)


def _t(dtype, count, kind, places=(0, 1, 2, 3)):
    return _Fmt("", _typed(dtype, count, kind, places), bpp=8 * np.dtype(dtype).itemsize * count)


def _named(name, f: _Fmt) -> _Fmt:
    f.name = name
    return f


_FOURCC = {
    b"DXT1": _Fmt("DXT1 (BC1)", _bc(1), 8),
    b"DXT2": _Fmt("DXT2 (BC2)", _bc(2), 16),
    b"DXT3": _Fmt("DXT3 (BC2)", _bc(2), 16),
    b"DXT4": _Fmt("DXT4 (BC3)", _bc(3), 16),
    b"DXT5": _Fmt("DXT5 (BC3)", _bc(3), 16),
    b"ATI1": _Fmt("ATI1 (BC4)", _bc(4), 8),
    b"BC4U": _Fmt("BC4U", _bc(4), 8),
    b"BC4S": _Fmt("BC4S", _bc(4, True), 8),
    b"ATI2": _Fmt("ATI2 (BC5)", _bc(5), 16),
    b"BC5U": _Fmt("BC5U", _bc(5), 16),
    b"BC5S": _Fmt("BC5S", _bc(5, True), 16),
}
_D3DFMT = {
    36: _named("A16B16G16R16", _t(np.uint16, 4, "unorm")),
    110: _named("Q16W16V16U16", _t(np.int16, 4, "snorm")),
    111: _named("R16F", _t(np.float16, 1, "float")),
    112: _named("G16R16F", _t(np.float16, 2, "float")),
    113: _named("A16B16G16R16F", _t(np.float16, 4, "float")),
    114: _named("R32F", _t(np.float32, 1, "float")),
    115: _named("G32R32F", _t(np.float32, 2, "float")),
    116: _named("A32B32G32R32F", _t(np.float32, 4, "float")),
}
_DXGI = {
    2: ("R32G32B32A32_FLOAT", _t(np.float32, 4, "float")),
    6: ("R32G32B32_FLOAT", _t(np.float32, 3, "float")),
    10: ("R16G16B16A16_FLOAT", _t(np.float16, 4, "float")),
    11: ("R16G16B16A16_UNORM", _t(np.uint16, 4, "unorm")),
    13: ("R16G16B16A16_SNORM", _t(np.int16, 4, "snorm")),
    16: ("R32G32_FLOAT", _t(np.float32, 2, "float")),
    24: ("R10G10B10A2_UNORM", _m(32, 0x3FF, 0xFFC00, 0x3FF00000, 0xC0000000)),
    26: ("R11G11B10_FLOAT", _Fmt("", _packed("r11g11b10"), bpp=32)),
    28: ("R8G8B8A8_UNORM", _t(np.uint8, 4, "unorm")),
    29: ("R8G8B8A8_UNORM_SRGB", _t(np.uint8, 4, "unorm")),
    31: ("R8G8B8A8_SNORM", _t(np.int8, 4, "snorm")),
    34: ("R16G16_FLOAT", _t(np.float16, 2, "float")),
    35: ("R16G16_UNORM", _t(np.uint16, 2, "unorm")),
    37: ("R16G16_SNORM", _t(np.int16, 2, "snorm")),
    41: ("R32_FLOAT", _t(np.float32, 1, "float")),
    49: ("R8G8_UNORM", _t(np.uint8, 2, "unorm")),
    51: ("R8G8_SNORM", _t(np.int8, 2, "snorm")),
    54: ("R16_FLOAT", _t(np.float16, 1, "float")),
    56: ("R16_UNORM", _t(np.uint16, 1, "unorm")),
    58: ("R16_SNORM", _t(np.int16, 1, "snorm")),
    61: ("R8_UNORM", _t(np.uint8, 1, "unorm")),
    63: ("R8_SNORM", _t(np.int8, 1, "snorm")),
    65: ("A8_UNORM", _t(np.uint8, 1, "unorm", (3,))),
    67: ("R9G9B9E5_SHAREDEXP", _Fmt("", _packed("r9g9b9e5"), bpp=32)),
    71: ("BC1_UNORM", _Fmt("", _bc(1), 8)),
    72: ("BC1_UNORM_SRGB", _Fmt("", _bc(1), 8)),
    74: ("BC2_UNORM", _Fmt("", _bc(2), 16)),
    75: ("BC2_UNORM_SRGB", _Fmt("", _bc(2), 16)),
    77: ("BC3_UNORM", _Fmt("", _bc(3), 16)),
    78: ("BC3_UNORM_SRGB", _Fmt("", _bc(3), 16)),
    80: ("BC4_UNORM", _Fmt("", _bc(4), 8)),
    81: ("BC4_SNORM", _Fmt("", _bc(4, True), 8)),
    83: ("BC5_UNORM", _Fmt("", _bc(5), 16)),
    84: ("BC5_SNORM", _Fmt("", _bc(5, True), 16)),
    85: ("B5G6R5_UNORM", _m(16, 0xF800, 0x07E0, 0x001F, 0)),
    86: ("B5G5R5A1_UNORM", _m(16, 0x7C00, 0x03E0, 0x001F, 0x8000)),
    87: ("B8G8R8A8_UNORM", _m(32, 0xFF0000, 0xFF00, 0xFF, 0xFF000000)),
    88: ("B8G8R8X8_UNORM", _m(32, 0xFF0000, 0xFF00, 0xFF, 0)),
    91: ("B8G8R8A8_UNORM_SRGB", _m(32, 0xFF0000, 0xFF00, 0xFF, 0xFF000000)),
    93: ("B8G8R8X8_UNORM_SRGB", _m(32, 0xFF0000, 0xFF00, 0xFF, 0)),
    95: ("BC6H_UF16", _Fmt("", _bc(6), 16)),
    96: ("BC6H_SF16", _Fmt("", _bc(6, True), 16)),
    98: ("BC7_UNORM", _Fmt("", _bc(7), 16)),
    99: ("BC7_UNORM_SRGB", _Fmt("", _bc(7), 16)),
    115: ("B4G4R4A4_UNORM", _m(16, 0x0F00, 0x00F0, 0x000F, 0xF000)),
}
# names of legacy mask formats, for messages: (bits, R, G, B, A) -> D3DFMT name
_MASK_NAMES = {
    (32, 0xFF0000, 0xFF00, 0xFF, 0xFF000000): "A8R8G8B8",
    (32, 0xFF0000, 0xFF00, 0xFF, 0): "X8R8G8B8",
    (32, 0xFF, 0xFF00, 0xFF0000, 0xFF000000): "A8B8G8R8",
    (32, 0xFF, 0xFF00, 0xFF0000, 0): "X8B8G8R8",
    (24, 0xFF0000, 0xFF00, 0xFF, 0): "R8G8B8",
    (16, 0xF800, 0x07E0, 0x001F, 0): "R5G6B5",
    (16, 0x7C00, 0x03E0, 0x001F, 0): "X1R5G5B5",
    (16, 0x7C00, 0x03E0, 0x001F, 0x8000): "A1R5G5B5",
    (16, 0x0F00, 0x00F0, 0x000F, 0xF000): "A4R4G4B4",
    (16, 0x0F00, 0x00F0, 0x000F, 0): "X4R4G4B4",
    (8, 0xE0, 0x1C, 0x03, 0): "R3G3B2",
    (16, 0xE0, 0x1C, 0x03, 0xFF00): "A8R3G3B2",
    (32, 0x3FF, 0xFFC00, 0x3FF00000, 0xC0000000): "A2B10G10R10",
    (32, 0x3FF00000, 0xFFC00, 0x3FF, 0xC0000000): "A2R10G10B10",
    (32, 0xFFFF, 0xFFFF0000, 0, 0): "G16R16",
    (8, 0xFF, 0, 0, 0): "L8",
    (16, 0xFF, 0, 0, 0xFF00): "A8L8",
    (8, 0x0F, 0, 0, 0xF0): "A4L4",
    (16, 0xFFFF, 0, 0, 0): "L16",
    (8, 0, 0, 0, 0xFF): "A8",
}
_SIGNED_NAMES = {
    (16, 0xFF, 0xFF00, 0, 0): "V8U8",
    (32, 0xFF, 0xFF00, 0xFF0000, 0xFF000000): "Q8W8V8U8",
    (32, 0xFFFF, 0xFFFF0000, 0, 0): "V16U16",
}


def _fourcc_text(code: bytes) -> str:
    if all(32 <= c < 127 for c in code):
        return repr(code.decode("ascii"))
    return str(struct.unpack("<I", code)[0])


def _pixel_format(path, pf) -> _Fmt:
    _, flags, fourcc, bits, rm, gm, bm, am = pf
    if flags & _PF_FOURCC:
        f = _FOURCC.get(fourcc)
        if f is None:
            f = _D3DFMT.get(struct.unpack("<I", fourcc)[0])
        if f is None:
            raise ImageError(path, f"unsupported DDS format (FourCC {_fourcc_text(fourcc)})")
        return f
    if flags & _PF_PAL8:
        raise ImageError(path, "unsupported DDS format (palettised P8)")
    if flags & _PF_YUV:
        raise ImageError(path, "unsupported DDS format (YUV)")
    if bits not in (8, 16, 24, 32):
        raise ImageError(path, f"unsupported DDS pixel size ({bits} bits)")
    if not flags & (_PF_ALPHAPIXELS | _PF_ALPHA):
        am = 0
    if flags & _PF_BUMPDUDV:
        name = _SIGNED_NAMES.get((bits, rm, gm, bm, am), f"signed {bits}-bit")
        f = _m(bits, rm, gm, bm, am, signed=True)
    elif flags & _PF_LUMINANCE:
        name = _MASK_NAMES.get((bits, rm, 0, 0, am), f"luminance {bits}-bit")
        f = _m(bits, rm, 0, 0, am, luminance=True)
    elif flags & (_PF_RGB | _PF_ALPHA):
        name = _MASK_NAMES.get((bits, rm, gm, bm, am), f"RGB {bits}-bit")
        f = _m(bits, rm, gm, bm, am)
    else:
        raise ImageError(path, f"unsupported DDS pixel format (flags {flags:#x})")
    if not (rm | gm | bm | am) or any(m >> bits for m in (rm, gm, bm, am)):
        raise ImageError(path, f"bad DDS channel masks for {bits}-bit pixels")
    return _named(name, f)


class Header(NamedTuple):
    """What a DDS header says: kind ("2d" | "cube" | "3d"), size ((w, h) or (w, h, d)), the
    mip levels stored, the pixel format and where the data starts."""

    kind: str
    size: tuple
    stored: int
    fmt: _Fmt
    offset: int


def read_header(data: bytes, path, max_size: int = 16384) -> Header:
    """The header of a .dds file (its first 148 bytes suffice), checked (magic, sizes,
    format, the `max_size` limit); ImageError on anything wrong.  Nothing is decoded: the
    caller checks its memory budget before reading the rest."""
    if len(data) < 128 or data[:4] != MAGIC:
        raise ImageError(path, "truncated DDS header" if data[:4] == MAGIC else "not a DDS file")
    size, flags, height, width, _pitch, depth, mips = struct.unpack_from("<7I", data, 4)
    pf = struct.unpack_from("<II4s5I", data, 76)
    caps2 = struct.unpack_from("<I", data, 112)[0]
    if size != 124 or pf[0] != 32:
        raise ImageError(path, f"corrupt DDS header (sizes {size} and {pf[0]}, expected 124 and 32)")
    offset = 128
    if pf[1] & _PF_FOURCC and pf[2] == b"DX10":
        if len(data) < 148:
            raise ImageError(path, "truncated DDS header (DX10 extension)")
        dxgi, dim, misc, array_size, _ = struct.unpack_from("<5I", data, 128)
        offset = 148
        entry = _DXGI.get(dxgi)
        if entry is None:
            raise ImageError(path, f"unsupported DDS format (DXGI format {dxgi})")
        fmt = _named("DXGI " + entry[0], entry[1])
        if dim == 4:
            kind = "3d"
        elif dim in (2, 3):
            kind = "cube" if misc & 0x4 else "2d"
            if dim == 2:
                height = 1
        else:
            raise ImageError(path, f"corrupt DDS header (DX10 resource dimension {dim})")
        if array_size == 0:
            raise ImageError(path, "corrupt DDS header (DX10 array size 0)")
    else:
        fmt = _pixel_format(path, pf)
        kind = "2d"
        if caps2 & _CAPS2_CUBEMAP:
            kind = "cube"
            if caps2 & _CAPS2_ALLFACES != _CAPS2_ALLFACES:
                raise ImageError(path, "partial cube map (not all six faces stored); fxc needs all six")
        elif caps2 & _CAPS2_VOLUME or (flags & _DDSD_DEPTH and depth > 1):
            kind = "3d"
    if kind != "3d":
        depth = 1
    if width < 1 or height < 1 or depth < 1:
        raise ImageError(path, f"image has zero size ({width}x{height}" + (f"x{depth})" if kind == "3d" else ")"))
    if max(width, height, depth) > max_size or width * height * depth > max_size * max_size:
        raise ImageError(
            path,
            f"image is {width}x{height}"
            + (f"x{depth}" if kind == "3d" else "")
            + f", over the limit of {max_size} texels a side",
        )
    stored = mips if flags & _DDSD_MIPMAPCOUNT and mips > 0 else 1
    if stored > _MAX_LEVELS:
        raise ImageError(path, f"corrupt DDS header ({stored} mip levels)")
    return Header(kind, (width, height, depth) if kind == "3d" else (width, height), stored, fmt, offset)


def decode_dds(data: bytes, path, max_size: int = 16384) -> TextureData:
    """A .dds file's bytes -> TextureData (module docstring); ImageError on anything wrong."""
    kind, _, stored, fmt, offset = hdr = read_header(data, path, max_size)
    width, height = hdr.size[0], hdr.size[1]
    depth = hdr.size[2] if kind == "3d" else 1
    full = full_chain_length(width, height, depth)
    read = min(stored, full)

    def dims(i):
        return max(1, width >> i), max(1, height >> i), max(1, depth >> i)

    def surface(pos, w, h, what):
        n = fmt.surface_bytes(w, h)
        if pos + n > len(data):
            raise ImageError(path, f"truncated DDS (the data of {what} is missing)")
        return data[pos : pos + n], pos + n

    def decode(buf, w, h):
        try:
            out = fmt.decode(buf, w, h)
        except (ValueError, RuntimeError) as e:  # imagecodecs' errors for bad blocks
            raise ImageError(path, f"cannot decode {fmt.name} data: {e}") from None
        return np.ascontiguousarray(out, np.float32)

    pos = offset
    levels = []
    # faces and slices are decoded into their level's array (no second copy by np.stack)
    if kind == "cube":
        levels = [np.empty((6, dims(i)[1], dims(i)[0], 4), np.float32) for i in range(read)]
        for f in range(6):
            for i in range(stored):
                w, h, _ = dims(i)
                buf, pos = surface(pos, w, h, f"face {f} level {i}")
                if i < read:
                    levels[i][f] = decode(buf, w, h)
    elif kind == "3d":
        for i in range(read):
            w, h, d = dims(i)
            level = np.empty((d, h, w, 4), np.float32)
            for z in range(d):
                buf, pos = surface(pos, w, h, f"level {i} slice {z}")
                level[z] = decode(buf, w, h)
            levels.append(level)
    else:
        for i in range(read):
            w, h, _ = dims(i)
            buf, pos = surface(pos, w, h, f"level {i}")
            levels.append(decode(buf, w, h))
    levels = [np.ascontiguousarray(a, np.float32) for a in levels]
    return TextureData(kind, levels, read > 1, fmt.name).check()
