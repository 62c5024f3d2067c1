"""Generate the textures of the effect library (tests/in/library/media/), or into a folder given.

    python tools/make_library_media.py [OUT_DIR]

DDS files are written by the small writer here (`dds_bytes`: the legacy DDS_HEADER, optionally
the DX10 extension), so their bytes are fixed; the .hdr and .exr go through imagecodecs and
OpenEXR.  Row 0 is the top of every image (D3D v = 0).

    sky_cube.dds      DXT1 (BC1) cube map, 64x64 faces, the full stored mip chain (7 levels),
                      faces +X -X +Y -Y +Z -Z: a sky (horizon to zenith), a sun towards
                      (+0.5, +0.6, -0.6) and a checkered floor below the horizon, each face
                      texel at the direction D3D assigns it (`face_direction`).  Levels 1..6
                      are box averages of level 0, encoded again.  env_reflect.fx.
    wood_volume.dds   DXT1 (BC1) volume texture 32x32x32 with the full stored mip chain (6
                      levels, each slice its own blocks): wood rings around a tilted axis,
                      bent by wrapped value noise.  volume_wood.fx.
    mip_levels.dds    DXT1 2D texture 64x64, 7 stored levels, each a checker of 2x2-texel
                      squares in its own colour (`LEVEL_COLOURS`, level 0 red ... level 6
                      magenta, squares at full and 60 % brightness): sampled per level it
                      shows which stored level was read, so regenerated mips would show.
                      mip_viewer.fx.
    studio.hdr        Radiance RGBE, 64x32: a dim room (0.02 .. 0.4), a window (about 3 .. 6)
                      and a lamp (up to 40).  hdr_tonemap.fx.
    studio.exr        OpenEXR, half-float RGBA, ZIP, 64x32: a night scene with neon bars
                      (up to 12) over a dark gradient.  hdr_tonemap.fx.

BC1 blocks are encoded by a bounding-box fit (endpoints the block's per-channel minimum and
maximum in 5:6:5, each texel the nearest of the four palette colours), always in 4-colour mode
(c0 > c1; a flat block uses c0 with index 0).  Determinism: numpy's legacy `RandomState`
streams and only +, -, *, /, sqrt, floor and comparisons (correctly rounded in IEEE float64),
so every run gives the same texels; tests/test_library_textures.py regenerates the files and
compares (DDS bytes; decoded texels of the .hdr and .exr, whose encoders belong to the
libraries).
"""
from __future__ import annotations

import os
import struct
import sys

import numpy as np

NAMES = ("sky_cube.dds", "wood_volume.dds", "mip_levels.dds", "studio.hdr", "studio.exr")
DEFAULT_OUT = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                           "tests", "in", "library", "media")
LEVEL_COLOURS = ((1.0, 0.0, 0.0), (1.0, 0.5, 0.0), (1.0, 1.0, 0.0), (0.0, 1.0, 0.0),
                 (0.0, 1.0, 1.0), (0.0, 0.0, 1.0), (1.0, 0.0, 1.0))
SUN = np.array([0.5, 0.6, -0.6]) / np.sqrt(0.25 + 0.36 + 0.36)


# ------------------------------------------------------------------------------ DDS writer
_DDSD = 0x1 | 0x2 | 0x4 | 0x1000            # CAPS | HEIGHT | WIDTH | PIXELFORMAT
_DDSD_MIPMAPCOUNT, _DDSD_DEPTH, _DDSD_LINEARSIZE, _DDSD_PITCH = 0x20000, 0x800000, 0x80000, 0x8
_CAPS_COMPLEX, _CAPS_TEXTURE, _CAPS_MIPMAP = 0x8, 0x1000, 0x400000
_CAPS2_CUBE, _CAPS2_VOLUME = 0x200 | 0xFC00, 0x200000


def dds_bytes(kind: str, width: int, height: int, surfaces: list, fourcc: bytes = b"",
              bitcount: int = 0, masks=(0, 0, 0, 0), depth: int = 1, mip_count: int = 1,
              dx10: tuple | None = None) -> bytes:
    """A DDS file: `surfaces` are the already-encoded surface bytes in file order (2d: the
    levels; cube: face by face, each with its levels; 3d: level by level, each its slices).
    FourCC formats (`fourcc`, e.g. b"DXT1") or uncompressed masks (`bitcount`, `masks` R, G,
    B, A; alpha flag when the alpha mask is set); `dx10` = (dxgi_format, resource_dimension,
    misc_flag, array_size) adds the DX10 header (FourCC "DX10")."""
    flags = _DDSD | (_DDSD_MIPMAPCOUNT if mip_count > 1 else 0) | (_DDSD_DEPTH if kind == "3d" else 0)
    caps = _CAPS_TEXTURE | ((_CAPS_COMPLEX | _CAPS_MIPMAP) if mip_count > 1 else 0) | \
        (_CAPS_COMPLEX if kind in ("cube", "3d") else 0)
    caps2 = _CAPS2_CUBE if kind == "cube" else _CAPS2_VOLUME if kind == "3d" else 0
    if dx10 is not None:
        fourcc = b"DX10"
    if fourcc:
        pf = struct.pack("<II4sI4I", 32, 0x4, fourcc, 0, 0, 0, 0, 0)
        flags |= _DDSD_LINEARSIZE
        pitch = len(surfaces[0])
    else:
        pf_flags = 0x40 | (0x1 if masks[3] else 0)
        pf = struct.pack("<II4sI4I", 32, pf_flags, b"\0\0\0\0", bitcount, *masks)
        flags |= _DDSD_PITCH
        pitch = (width * bitcount + 7) // 8
    header = struct.pack("<7I", 124, flags, height, width, pitch, depth if kind == "3d" else 0, mip_count)
    header += b"\0" * 44 + pf + struct.pack("<5I", caps, caps2, 0, 0, 0)
    assert len(header) == 124
    ext = struct.pack("<5I", *dx10, 0) if dx10 is not None else b""
    return b"DDS " + header + ext + b"".join(surfaces)


def to565(rgb: np.ndarray) -> np.ndarray:
    """float RGB in [0, 1] (..., 3) -> 5:6:5 words, rounded to nearest."""
    r = np.floor(np.clip(rgb[..., 0], 0, 1) * 31 + 0.5).astype(np.uint32)
    g = np.floor(np.clip(rgb[..., 1], 0, 1) * 63 + 0.5).astype(np.uint32)
    b = np.floor(np.clip(rgb[..., 2], 0, 1) * 31 + 0.5).astype(np.uint32)
    return (r << 11) | (g << 5) | b


def from565(c: np.ndarray) -> np.ndarray:
    """5:6:5 words -> float RGB as a BC1 decoder expands them (bit replication to 8 bits)."""
    c = np.asarray(c, np.uint32)
    r, g, b = (c >> 11) & 31, (c >> 5) & 63, c & 31
    return np.stack([((r << 3) | (r >> 2)), ((g << 2) | (g >> 4)), ((b << 3) | (b >> 2))], -1) / 255.0


def bc1_encode(img: np.ndarray) -> bytes:
    """(h, w, 3) float RGB -> BC1 blocks (module docstring); sizes padded to whole blocks by
    repeating the last row / column."""
    h, w = img.shape[:2]
    bh, bw = max(1, (h + 3) // 4), max(1, (w + 3) // 4)
    ys = np.minimum(np.arange(4 * bh), h - 1)
    xs = np.minimum(np.arange(4 * bw), w - 1)
    pad = img[ys][:, xs]
    out = []
    for by in range(bh):
        for bx in range(bw):
            blk = pad[4 * by:4 * by + 4, 4 * bx:4 * bx + 4].reshape(16, 3)
            hi, lo = to565(blk.max(axis=0)), to565(blk.min(axis=0))
            if hi < lo:
                hi, lo = lo, hi
            if hi == lo:
                out.append(struct.pack("<HHI", int(hi), int(lo), 0))
                continue
            c0, c1 = from565(hi), from565(lo)
            pal = np.stack([c0, c1, (2 * c0 + c1) / 3, (c0 + 2 * c1) / 3])
            d = ((blk[:, None, :] - pal[None]) ** 2).sum(-1)
            idx = np.argmin(d, axis=1)
            bits = 0
            for i in range(16):
                bits |= int(idx[i]) << (2 * i)
            out.append(struct.pack("<HHI", int(hi), int(lo), bits))
    return b"".join(out)


def argb8(img: np.ndarray) -> bytes:
    """(..., 4) float RGBA -> A8R8G8B8 pixels (little-endian B, G, R, A bytes)."""
    q = np.floor(np.clip(img, 0, 1) * 255 + 0.5).astype(np.uint8)
    return np.ascontiguousarray(q[..., [2, 1, 0, 3]]).tobytes()


def box_down(img: np.ndarray, axes) -> np.ndarray:
    """Half size along `axes` (each max(1, n // 2)) by averaging texel pairs."""
    for a in axes:
        n = img.shape[a]
        if n > 1:
            img = (np.take(img, np.arange(0, n - 1, 2), axis=a) + np.take(img, np.arange(1, n, 2), axis=a)) / 2
    return img


def chain(level0: np.ndarray, axes) -> list:
    levels = [level0]
    while any(levels[-1].shape[a] > 1 for a in axes):
        levels.append(box_down(levels[-1], axes))
    return levels


# ------------------------------------------------------------------------------ contents
def face_direction(face: int, size: int) -> np.ndarray:
    """(size, size, 3) direction of each texel centre of cube face `face` (D3D order +X -X +Y
    -Y +Z -Z; s right, t down: +X (1, -t, -s), -X (-1, -t, s), +Y (s, 1, t), -Y (s, -1, -t),
    +Z (s, -t, 1), -Z (-s, -t, -1) with s, t in [-1, 1]), not normalised."""
    c = (np.arange(size) + 0.5) / size * 2 - 1
    t, s = np.meshgrid(c, c, indexing="ij")
    one = np.ones_like(s)
    return np.stack({0: (one, -t, -s), 1: (-one, -t, s), 2: (s, one, t), 3: (s, -one, -t),
                     4: (s, -t, one), 5: (-s, -t, -one)}[face], -1)


def sky(d: np.ndarray) -> np.ndarray:
    """Sky colour of directions d (..., 3)."""
    n = d / np.sqrt((d * d).sum(-1))[..., None]
    e = n[..., 1]
    horizon, zenith = np.array([0.85, 0.78, 0.65]), np.array([0.12, 0.32, 0.78])
    up = np.clip(e, 0, 1)[..., None]
    col = horizon + (zenith - horizon) * np.sqrt(up)
    sun = (n * SUN).sum(-1)
    col = np.where((sun > 0.97)[..., None], np.array([1.0, 0.95, 0.6]), col)
    # the floor: the plane y = -1 seen from the centre, 2x2 tiles
    below = e < -0.02
    px = n[..., 0] / np.where(below, -e, 1.0)
    pz = n[..., 2] / np.where(below, -e, 1.0)
    tile = (np.floor(px * 1.5) + np.floor(pz * 1.5)) % 2
    fade = np.clip(-e * 4, 0, 1)[..., None]
    ground = np.where((tile == 0)[..., None], np.array([0.55, 0.5, 0.42]), np.array([0.18, 0.16, 0.14]))
    ground = horizon * 0.6 + (ground - horizon * 0.6) * fade
    return np.where(below[..., None], ground, np.where((e < 0)[..., None], horizon * 0.6, col))


def sky_cube(size: int = 64) -> list:
    """Levels of the sky cube map: (6, s, s, 3) each."""
    faces = np.stack([sky(face_direction(f, size)) for f in range(6)])
    return chain(faces, (1, 2))


def value_noise3(n: int, cells: int, seed: int) -> np.ndarray:
    """(n, n, n) wrapped value noise in [0, 1): a random lattice of cells^3, trilinear."""
    lat = np.random.RandomState(seed).random_sample((cells, cells, cells))
    c = (np.arange(n) + 0.5) / n * cells
    i0 = np.floor(c).astype(int)
    f = c - i0
    f = f * f * (3 - 2 * f)
    i1 = (i0 + 1) % cells
    i0 %= cells
    out = np.zeros((n, n, n))
    for iz, wz in ((i0, 1 - f), (i1, f)):
        for iy, wy in ((i0, 1 - f), (i1, f)):
            for ix, wx in ((i0, 1 - f), (i1, f)):
                out += (lat[iz][:, iy][:, :, ix] * wz[:, None, None] * wy[None, :, None] * wx[None, None, :])
    return out


def wood_volume(n: int = 32) -> list:
    """Levels of the wood volume, (d, h, w, 4) each (slice z = w axis, row y = v, column x = u):
    rings around an axis through the centre tilted off v, bent by value noise."""
    c = (np.arange(n) + 0.5) / n - 0.5
    z, y, x = np.meshgrid(c, c, c, indexing="ij")
    ax = np.array([0.35, 1.0, 0.25]) / np.sqrt(0.35 ** 2 + 1.0 + 0.25 ** 2)
    along = x * ax[0] + y * ax[1] + z * ax[2]
    dx, dy, dz = x - along * ax[0], y - along * ax[1], z - along * ax[2]
    r = np.sqrt(dx * dx + dy * dy + dz * dz) * 6.0 + value_noise3(n, 8, 11) * 0.6 + along * 0.4
    ring = r - np.floor(r)
    ring = ring * ring
    light, dark = np.array([0.86, 0.64, 0.38]), np.array([0.42, 0.22, 0.09])
    rgb = dark + (light - dark) * ring[..., None]
    rgba = np.concatenate([rgb, np.ones(rgb.shape[:-1] + (1,))], -1)
    return chain(rgba, (0, 1, 2))


def mip_levels(size: int = 64) -> list:
    """Levels of the mip viewer texture, (h, w, 3) each."""
    levels = []
    for i in range(size.bit_length()):
        s = max(1, size >> i)
        yy, xx = np.meshgrid(np.arange(s), np.arange(s), indexing="ij")
        odd = ((yy // 2 + xx // 2) % 2 == 1)[..., None]
        col = np.array(LEVEL_COLOURS[i % len(LEVEL_COLOURS)])
        levels.append(np.where(odd, col * 0.6, col))
    return levels


def studio_hdr(w: int = 64, h: int = 32) -> np.ndarray:
    """(h, w, 3) float32 radiance: room gradient, a window, a lamp."""
    yy, xx = np.meshgrid((np.arange(h) + 0.5) / h, (np.arange(w) + 0.5) / w, indexing="ij")
    img = np.stack([0.02 + 0.38 * xx * (1 - yy), 0.02 + 0.3 * (1 - yy), 0.03 + 0.25 * yy * xx], -1)
    win = (xx > 0.1) & (xx < 0.4) & (yy > 0.15) & (yy < 0.6)
    img[win] = np.stack([3.0 + 3.0 * yy[win], 3.2 + 2.5 * yy[win], 4.0 + 2.0 * yy[win]], -1)
    lamp = (xx - 0.72) ** 2 * 4 + (yy - 0.35) ** 2 < 0.012
    img[lamp] = (40.0, 34.0, 22.0)
    return img.astype(np.float32)


def studio_exr(w: int = 64, h: int = 32) -> np.ndarray:
    """(h, w, 4) float16 radiance: dark gradient with neon bars, alpha 1."""
    yy, xx = np.meshgrid((np.arange(h) + 0.5) / h, (np.arange(w) + 0.5) / w, indexing="ij")
    img = np.stack([0.01 + 0.05 * yy, 0.01 + 0.02 * xx, 0.04 + 0.1 * yy, np.ones_like(xx)], -1)
    bar1 = (np.abs(yy - 0.3) < 0.06) & (xx > 0.1) & (xx < 0.9)
    bar2 = (np.abs(xx - 0.3 - 0.4 * yy) < 0.05) & (yy > 0.45)
    img[bar1] = (12.0, 1.5, 8.0, 1.0)
    img[bar2] = (0.8, 9.0, 11.0, 1.0)
    return img.astype(np.float16)


# ------------------------------------------------------------------------------ files
def write_sky_cube(path):
    levels = sky_cube()
    surfaces = [bc1_encode(levels[i][f]) for f in range(6) for i in range(len(levels))]
    _write(path, dds_bytes("cube", 64, 64, surfaces, fourcc=b"DXT1", mip_count=len(levels)))


def write_wood_volume(path):
    levels = wood_volume()
    surfaces = [bc1_encode(lv[z, ..., :3]) for lv in levels for z in range(lv.shape[0])]
    _write(path, dds_bytes("3d", 32, 32, surfaces, fourcc=b"DXT1", depth=32, mip_count=len(levels)))


def write_mip_levels(path):
    levels = mip_levels()
    _write(path, dds_bytes("2d", 64, 64, [bc1_encode(lv) for lv in levels], fourcc=b"DXT1", mip_count=len(levels)))


def write_studio_hdr(path):
    import imagecodecs
    _write(path, bytes(imagecodecs.rgbe_encode(studio_hdr())))


def write_studio_exr(path):
    import OpenEXR
    header = {"compression": OpenEXR.ZIP_COMPRESSION, "type": OpenEXR.scanlineimage}
    OpenEXR.File(header, {"RGBA": studio_exr()}).write(os.fspath(path))


def _write(path, data: bytes):
    with open(path, "wb") as f:
        f.write(data)


WRITERS = {"sky_cube.dds": write_sky_cube, "wood_volume.dds": write_wood_volume,
           "mip_levels.dds": write_mip_levels, "studio.hdr": write_studio_hdr, "studio.exr": write_studio_exr}


def generate(out_dir: str = DEFAULT_OUT) -> list:
    os.makedirs(out_dir, exist_ok=True)
    written = []
    for name in NAMES:
        path = os.path.join(out_dir, name)
        WRITERS[name](path)
        written.append(path)
    return written


def main(argv: list[str] | None = None) -> int:
    import argparse

    ap = argparse.ArgumentParser(description="Write the effect library's generated media (DDS, HDR, EXR).")
    ap.add_argument("out_dir", nargs="?", default=DEFAULT_OUT, help=f"output folder (default {DEFAULT_OUT})")
    args = ap.parse_args(argv)
    for p in generate(args.out_dir):
        print(f"{p}: {os.path.getsize(p)} bytes")
    return 0


if __name__ == "__main__":
    sys.exit(main())
