"""Textures as the effect libraries ship them (issue 14, item 9): DDS cube maps, volume textures
and stored mip chains as D3DX loads them, BC1-7 and the uncompressed DDS formats, Radiance .hdr
and OpenEXR, 16-bit PNG through libpng, and what happens to a texture that is missing or of the
wrong kind (placeholder + warning, `--strict`, the gallery's label).

DDS files are written here byte by byte (tools/make_library_media.py's `dds_bytes`, or by hand
below for the header edge cases); expectations are numpy computations of D3D's rules (face
selection and face coordinates, 5:6:5 expansion, slice order, mip sizes), never the code under
test.
"""
from __future__ import annotations

import importlib.util
import os
import struct
import subprocess
import sys

import numpy as np
import pytest

from conftest import ROOT, gl_runtime

MEDIA = ROOT / "tests" / "in" / "library" / "media"
LIBRARY = ROOT / "tests" / "in" / "library"


def _tool():
    spec = importlib.util.spec_from_file_location("make_library_media",
                                                  os.path.join(ROOT, "tools", "make_library_media.py"))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


M = _tool()
ARGB = dict(bitcount=32, masks=(0xFF0000, 0xFF00, 0xFF, 0xFF000000))


def load(path):
    from fxc.runtime.images import load_texture
    return load_texture(str(path))


def write(tmp_path, name, data: bytes):
    p = tmp_path / name
    p.write_bytes(data)
    return p


def expect_error(path, match):
    from fxc.runtime.images import ImageError
    with pytest.raises(ImageError, match=match) as e:
        load(path)
    assert str(e.value).startswith(f"{path}: ")


def coded(shape_hw, tag):
    """(h, w, 4) texels whose value says where they are: (tag, (x + .5) / w, (y + .5) / h, 1),
    rounded to 8 bits."""
    h, w = shape_hw
    y, x = np.mgrid[0:h, 0:w]
    img = np.stack([np.full((h, w), tag), (x + 0.5) / w, (y + 0.5) / h, np.ones((h, w))], -1)
    return np.round(img * 255) / 255


# ============================================================================================
# the generator and the committed media
# ============================================================================================

def test_generator_reproduces_the_committed_media(tmp_path):
    M.generate(str(tmp_path))
    assert sorted(os.listdir(tmp_path)) == sorted(M.NAMES)
    for name in M.NAMES:
        committed = MEDIA / name
        assert committed.exists(), f"{committed} missing: run python tools/make_library_media.py"
        if name.endswith(".dds"):  # our own writer: the bytes are fixed
            assert committed.read_bytes() == (tmp_path / name).read_bytes(), name
        else:  # the libraries' encoders: the texels are
            a, b = load(committed), load(tmp_path / name)
            assert np.array_equal(a.levels[0], b.levels[0]), name
        assert committed.stat().st_size < 40_000, f"{name} is not small"


def test_committed_media_contents():
    sky = load(MEDIA / "sky_cube.dds")
    assert sky.kind == "cube" and sky.size == (64, 64) and len(sky.levels) == 7 and sky.stored_mips
    assert sky.source_format == "DXT1 (BC1)"
    # +Y (face 2) looks up: blue sky; -Y (face 3) looks down: the floor, no blue cast
    assert sky.levels[0][2, 32, 32, 2] > 0.6 and sky.levels[0][3, 32, 32, 2] < 0.6
    wood = load(MEDIA / "wood_volume.dds")
    assert wood.kind == "3d" and wood.size == (32, 32, 32) and len(wood.levels) == 6
    mips = load(MEDIA / "mip_levels.dds")
    assert mips.kind == "2d" and [a.shape[:2] for a in mips.levels] == [(64 >> i, 64 >> i) for i in range(7)]
    for i, a in enumerate(mips.levels):
        want = M.from565(M.to565(np.array(M.LEVEL_COLOURS[i])))
        assert np.allclose(a[0, 0, :3], want, atol=1e-6), i      # the stored colour of level i
    hdr = load(MEDIA / "studio.hdr").levels[0]
    exr = load(MEDIA / "studio.exr").levels[0]
    assert hdr.max() == 40.0 and exr.max() == 12.0 and hdr.min() > 0    # range kept, no clamping


# ============================================================================================
# DDS: kinds, layouts, mips
# ============================================================================================

def test_dds_cube_has_all_six_faces_in_d3d_order(tmp_path):
    faces = np.stack([coded((4, 4), f / 5) for f in range(6)])
    surfaces = [M.argb8(faces[f]) for f in range(6)]
    d = load(write(tmp_path, "cube.dds", M.dds_bytes("cube", 4, 4, surfaces, **ARGB)))
    assert d.kind == "cube" and d.size == (4, 4) and len(d.levels) == 1 and not d.stored_mips
    assert np.allclose(d.levels[0], faces, atol=1e-7)


def test_dds_cube_with_stored_mips_face_by_face(tmp_path):
    levels = [np.stack([coded((8 >> i, 8 >> i), (f * 4 + i) / 31) for f in range(6)]) for i in range(4)]
    surfaces = [M.argb8(levels[i][f]) for f in range(6) for i in range(4)]   # face-major
    d = load(write(tmp_path, "cubemips.dds", M.dds_bytes("cube", 8, 8, surfaces, mip_count=4, **ARGB)))
    assert d.stored_mips and len(d.levels) == 4
    for i in range(4):
        assert np.allclose(d.levels[i], levels[i], atol=1e-7), i


def test_dds_volume_slices_and_levels(tmp_path):
    levels = [np.stack([coded((max(1, 4 >> i), max(1, 8 >> i)), (z + 8 * i) / 31) for z in range(max(1, 4 >> i))])
              for i in range(4)]                                            # 8 x 4 x 4 -> 1 x 1 x 1
    surfaces = [M.argb8(lv[z]) for lv in levels for z in range(lv.shape[0])]  # level-major
    d = load(write(tmp_path, "vol.dds", M.dds_bytes("3d", 8, 4, surfaces, depth=4, mip_count=4, **ARGB)))
    assert d.kind == "3d" and d.size == (8, 4, 4) and len(d.levels) == 4
    for i in range(4):
        assert np.allclose(d.levels[i], levels[i], atol=1e-7), i


def test_dds_non_power_of_two_blocks_and_incomplete_chain(tmp_path):
    # a 5 x 3 BC1 texture with 2 of its 3 levels stored (5x3 -> 2x1 -> 1x1)
    l0 = np.zeros((3, 5, 3))
    l0[:, :, 0] = 1.0
    l1 = np.zeros((1, 2, 3))
    l1[..., 1] = 1.0
    data = M.dds_bytes("2d", 5, 3, [M.bc1_encode(l0), M.bc1_encode(l1)], fourcc=b"DXT1", mip_count=2)
    d = load(write(tmp_path, "npot.dds", data))
    assert [a.shape for a in d.levels] == [(3, 5, 4), (1, 2, 4)] and d.stored_mips
    assert np.all(d.levels[0][..., 0] == 1) and np.all(d.levels[1][..., 1] == 1)
    from fxc.runtime.texdata import complete_chain
    full = complete_chain(d)
    assert [a.shape for a in full.levels] == [(3, 5, 4), (1, 2, 4), (1, 1, 4)]
    assert np.allclose(full.levels[2][0, 0], (0, 1, 0, 1))   # filtered from the last stored level


def test_dds_mip_count_needs_the_flag_and_is_capped_at_the_full_chain(tmp_path):
    img = M.argb8(coded((2, 2), 0.5))
    base = M.dds_bytes("2d", 2, 2, [img, M.argb8(coded((1, 1), 1.0))], mip_count=2, **ARGB)
    no_flag = bytearray(base)
    struct.pack_into("<I", no_flag, 8, struct.unpack_from("<I", base, 8)[0] & ~0x20000)
    assert len(load(write(tmp_path, "noflag.dds", bytes(no_flag))).levels) == 1   # D3DX9's rule
    extra = bytearray(base + M.argb8(coded((1, 1), 0.2)))
    struct.pack_into("<I", extra, 28, 3)                     # claims 3 levels of a 2x2 texture
    assert len(load(write(tmp_path, "extra.dds", bytes(extra))).levels) == 2


def test_dds_dx10_header_formats_and_kinds(tmp_path):
    rng = np.random.default_rng(4)
    v = rng.standard_normal((2, 3, 4)).astype(np.float16) * 8
    d = load(write(tmp_path, "f16.dds", M.dds_bytes("2d", 3, 2, [v.tobytes()], dx10=(10, 3, 0, 1))))
    assert d.source_format == "DXGI R16G16B16A16_FLOAT" and np.array_equal(d.levels[0], v.astype(np.float32))
    r = rng.standard_normal((2, 3)).astype(np.float32) * 100
    d = load(write(tmp_path, "r32.dds", M.dds_bytes("2d", 3, 2, [r.tobytes()], dx10=(41, 3, 0, 1))))
    assert np.array_equal(d.levels[0][..., 0], r) and np.all(d.levels[0][..., 1:3] == 0) and np.all(d.levels[0][..., 3] == 1)
    faces = [np.full((2, 2, 4), f * 40, np.uint8).tobytes() for f in range(6)]
    d = load(write(tmp_path, "cube10.dds", M.dds_bytes("2d", 2, 2, faces, dx10=(28, 3, 0x4, 1))))
    assert d.kind == "cube" and np.allclose(d.levels[0][:, 0, 0, 0], np.arange(6) * 40 / 255)
    slices = [np.full((2, 2, 4), z * 60, np.uint8).tobytes() for z in range(3)]
    d = load(write(tmp_path, "vol10.dds", M.dds_bytes("3d", 2, 2, slices, depth=3, dx10=(28, 4, 0, 1))))
    assert d.kind == "3d" and d.size == (2, 2, 3)
    row = np.arange(4, dtype=np.uint8).repeat(4).tobytes()
    d = load(write(tmp_path, "one_d.dds", M.dds_bytes("2d", 4, 7, [row], dx10=(28, 2, 0, 1))))
    assert d.size == (4, 1)                                  # a 1D texture is W x 1


def _bits_block(fields) -> bytes:
    """Pack (value, bit count) fields LSB first into 16 bytes (BC6H / BC7 blocks)."""
    acc, pos = 0, 0
    for value, n in fields:
        acc |= (value & ((1 << n) - 1)) << pos
        pos += n
    assert pos == 128
    return acc.to_bytes(16, "little")


def test_dds_bc7_and_bc6h_blocks(tmp_path):
    # BC7 mode 6: one subset, 7-bit RGBA endpoints + a p-bit each; equal endpoints give every
    # texel ((e << 1) | p) / 255
    e = (100, 20, 64, 127)
    bc7 = _bits_block([(1 << 6, 7)] + [(x, 7) for c in e for x in (c, c)] + [(1, 1), (1, 1), (0, 63)])
    d = load(write(tmp_path, "bc7.dds", M.dds_bytes("2d", 4, 4, [bc7], dx10=(98, 3, 0, 1))))
    assert np.allclose(d.levels[0], np.array([(2 * c + 1) / 255 for c in e]), atol=1e-7)
    # BC6H mode 11 (5 mode bits 00011): 10-bit unsigned endpoints, no transform; the value is
    # the half whose bits are unquantize(e) * 31 / 64 (the D3D11 BC6H rules)
    ends = (1000, 600, 200)
    bc6 = _bits_block([(0b00011, 5)] + [(x, 10) for x in ends] + [(x, 10) for x in ends] + [(0, 63)])
    d = load(write(tmp_path, "bc6.dds", M.dds_bytes("2d", 4, 4, [bc6], dx10=(95, 3, 0, 1))))
    unq = [((x << 16) + 0x8000) >> 10 for x in ends]
    want = np.array([(u * 31) >> 6 for u in unq], np.uint16).view(np.float16).astype(np.float32)
    assert want[0] > 1000                                     # far above 1: HDR range
    assert np.array_equal(d.levels[0][..., :3], np.broadcast_to(want, (4, 4, 3)))
    assert np.all(d.levels[0][..., 3] == 1)


def test_dds_bc1_to_bc5_legacy_fourcc(tmp_path):
    # BC2: explicit 4-bit alpha; BC3: interpolated alpha; colour the same BC1 block
    col = M.bc1_encode(np.broadcast_to(np.array([0.0, 1.0, 0.0]), (4, 4, 3)))
    a4 = struct.pack("<Q", sum(((k % 16) << (4 * k)) for k in range(16)))
    d = load(write(tmp_path, "dxt3.dds", M.dds_bytes("2d", 4, 4, [a4 + col], fourcc=b"DXT3")))
    assert np.allclose(d.levels[0][..., 3].ravel(), (np.arange(16) % 16) * 17 / 255)
    a8 = struct.pack("<BB6s", 255, 0, bytes(6))               # index 0 everywhere: alpha 255
    d = load(write(tmp_path, "dxt5.dds", M.dds_bytes("2d", 4, 4, [a8 + col], fourcc=b"DXT5")))
    assert np.all(d.levels[0][..., 3] == 1) and np.all(d.levels[0][..., 1] == 1)
    # BC4 / BC5, unsigned and signed (endpoints 127 / -127 in SNORM: +1 / -1)
    d = load(write(tmp_path, "bc4s.dds", M.dds_bytes("2d", 4, 4, [struct.pack("<bb6s", 127, -127, bytes(6))],
                                                     fourcc=b"BC4S")))
    assert np.all(d.levels[0][..., 0] == 1) and np.all(d.levels[0][..., 1:3] == 0)
    blk = struct.pack("<bb6s", -127, 127, bytes(6))
    d = load(write(tmp_path, "bc5s.dds", M.dds_bytes("2d", 4, 4, [blk + struct.pack("<bb6s", 0, 0, bytes(6))],
                                                     dx10=(84, 3, 0, 1))))
    assert np.all(d.levels[0][..., 0] == -1) and np.all(d.levels[0][..., 1] == 0)
    d = load(write(tmp_path, "ati2.dds", M.dds_bytes("2d", 4, 4, [bytes([200, 50]) + bytes(6) + bytes([10, 5]) + bytes(6)],
                                                     fourcc=b"ATI2")))
    assert np.allclose(d.levels[0][0, 0], (200 / 255, 10 / 255, 0, 1))


@pytest.mark.parametrize("name,bits,masks,pixel,want", [
    ("R5G6B5", 16, (0xF800, 0x07E0, 0x001F, 0), 0xF81F, (1, 0, 1, 1)),
    ("A4R4G4B4", 16, (0x0F00, 0x00F0, 0x000F, 0xF000), 0x8F0F, (1, 0, 1, 8 / 15)),
    ("A1R5G5B5", 16, (0x7C00, 0x03E0, 0x001F, 0x8000), 0x83E0, (0, 1, 0, 1)),
    ("X8R8G8B8", 32, (0xFF0000, 0xFF00, 0xFF, 0), 0x00FF8000, (1, 128 / 255, 0, 1)),
    ("A8B8G8R8", 32, (0xFF, 0xFF00, 0xFF0000, 0xFF000000), 0x80FF0040, (64 / 255, 0, 1, 128 / 255)),
    ("A2B10G10R10", 32, (0x3FF, 0xFFC00, 0x3FF00000, 0xC0000000), 0x400003FF, (1, 0, 0, 1 / 3)),
    ("G16R16", 32, (0xFFFF, 0xFFFF0000, 0, 0), 0xFFFF8000, (32768 / 65535, 1, 0, 1)),
    ("R8G8B8", 24, (0xFF0000, 0xFF00, 0xFF, 0), 0x0080FF, (0, 128 / 255, 1, 1)),
])
def test_dds_mask_formats(tmp_path, name, bits, masks, pixel, want):
    raw = pixel.to_bytes(bits // 8, "little") * 4
    d = load(write(tmp_path, f"{name}.dds", M.dds_bytes("2d", 2, 2, [raw], bitcount=bits, masks=masks)))
    assert d.source_format == name
    assert np.allclose(d.levels[0], np.array(want, np.float32), atol=1e-6)


def _legacy(flags, bits, masks, raw, w=2, h=1):
    pf = struct.pack("<II4sI4I", 32, flags, b"\0\0\0\0", bits, *masks)
    header = struct.pack("<7I", 124, 0x100F, h, w, 0, 0, 0) + b"\0" * 44 + pf + struct.pack("<5I", 0x1000, 0, 0, 0, 0)
    return b"DDS " + header + raw


def test_dds_luminance_alpha_and_signed_formats(tmp_path):
    d = load(write(tmp_path, "a8l8.dds", _legacy(0x20001, 16, (0xFF, 0, 0, 0xFF00), bytes([51, 255, 102, 0]))))
    assert d.source_format == "A8L8"
    assert np.allclose(d.levels[0][0], [(0.2, 0.2, 0.2, 1), (0.4, 0.4, 0.4, 0)])
    d = load(write(tmp_path, "a8.dds", _legacy(0x2, 8, (0, 0, 0, 0xFF), bytes([0, 255]))))
    assert np.allclose(d.levels[0][0], [(0, 0, 0, 0), (0, 0, 0, 1)])
    d = load(write(tmp_path, "v8u8.dds", _legacy(0x80000, 16, (0xFF, 0xFF00, 0, 0), bytes([127, 0x81, 0, 0]))))
    assert d.source_format == "V8U8" and np.allclose(d.levels[0][0], [(1, -1, 0, 1), (0, 0, 0, 1)])


@pytest.mark.parametrize("code,comps,dtype", [(111, 1, np.float16), (112, 2, np.float16), (113, 4, np.float16),
                                              (114, 1, np.float32), (115, 2, np.float32), (116, 4, np.float32),
                                              (36, 4, np.uint16)])
def test_dds_d3dfmt_fourcc_codes(tmp_path, code, comps, dtype):
    rng = np.random.default_rng(code)
    if dtype == np.uint16:
        v = rng.integers(0, 65536, (2, 2, comps)).astype(np.uint16)
        want = v.astype(np.float64) / 65535
    else:
        v = (rng.standard_normal((2, 2, comps)) * 50).astype(dtype)   # far outside [0, 1]: kept
        want = v.astype(np.float32)
    d = load(write(tmp_path, f"f{code}.dds", M.dds_bytes("2d", 2, 2, [v.tobytes()], fourcc=struct.pack("<I", code))))
    got = d.levels[0]
    assert np.allclose(got[..., :comps], want, rtol=0, atol=1e-7)
    assert np.all(got[..., comps:3] == 0) and (comps == 4 or np.all(got[..., 3] == 1))  # D3D10: (R, 0, 0, 1)


def test_dds_packed_float_formats(tmp_path):
    # R11G11B10_FLOAT: r = 1.0 (e 15, m 0), g = 2.5 (e 16, m 0.25 * 64), b = 0.5 (e 14, m 0)
    r, g, b = 15 << 6, (16 << 6) | 16, 14 << 5
    px = struct.pack("<I", r | (g << 11) | (b << 22))
    d = load(write(tmp_path, "r11.dds", M.dds_bytes("2d", 1, 1, [px], dx10=(26, 3, 0, 1))))
    assert np.allclose(d.levels[0][0, 0], (1.0, 2.5, 0.5, 1))
    # R9G9B9E5: mantissas 256, 128, 511 with exponent 17: m * 2^(17 - 24)
    px = struct.pack("<I", 256 | (128 << 9) | (511 << 18) | (17 << 27))
    d = load(write(tmp_path, "e5.dds", M.dds_bytes("2d", 1, 1, [px], dx10=(67, 3, 0, 1))))
    assert np.allclose(d.levels[0][0, 0], (2.0, 1.0, 511 / 128, 1))


def test_dds_malformed_is_image_error(tmp_path):
    good = M.dds_bytes("2d", 8, 8, [bytes(32), bytes(8), bytes(8), bytes(8)], fourcc=b"DXT1", mip_count=4)
    assert len(load(write(tmp_path, "good.dds", good)).levels) == 4
    expect_error(write(tmp_path, "short_mips.dds", good[:-8]), "truncated DDS .the data of level 3")
    bad = bytearray(good)
    struct.pack_into("<I", bad, 4, 100)
    expect_error(write(tmp_path, "size.dds", bytes(bad)), "corrupt DDS header")
    bad = bytearray(good)
    struct.pack_into("<I", bad, 28, 1000)
    expect_error(write(tmp_path, "mips.dds", bytes(bad)), "1000 mip levels")
    partial = bytearray(M.dds_bytes("cube", 4, 4, [bytes(64)] * 6, **ARGB))
    struct.pack_into("<I", partial, 112, 0x200 | 0x400)        # only +X
    expect_error(write(tmp_path, "partial.dds", bytes(partial)), "partial cube map")
    expect_error(write(tmp_path, "dxgi.dds", M.dds_bytes("2d", 4, 4, [bytes(64)], dx10=(1, 3, 0, 1))),
                 "DXGI format 1")
    expect_error(write(tmp_path, "zero.dds", M.dds_bytes("2d", 0, 4, [bytes(64)], **ARGB)), "zero size")
    expect_error(write(tmp_path, "bomb.dds", M.dds_bytes("3d", 4096, 4096, [bytes(64)], depth=4096,
                                                         fourcc=b"DXT1")), "over the limit")
    expect_error(write(tmp_path, "pal.dds", _legacy(0x20, 8, (0, 0, 0, 0), bytes(2))), "palettised")
    expect_error(write(tmp_path, "head.dds", good[:100]), "truncated DDS header")


def test_dds_byte_flips_never_escape_as_other_exceptions(tmp_path):
    from fxc.runtime.images import ImageError
    rng = np.random.default_rng(9)
    sources = [M.dds_bytes("cube", 8, 8, [M.bc1_encode(np.zeros((8, 8, 3)))] * 6, fourcc=b"DXT1"),
               M.dds_bytes("3d", 4, 4, [bytes(64)] * 4, depth=4, mip_count=1, **ARGB),
               M.dds_bytes("2d", 4, 4, [bytes(16)], dx10=(98, 3, 0, 1))]
    p = tmp_path / "flip.dds"
    for k in range(300):
        data = bytearray(sources[k % 3])
        for _ in range(1 + k % 4):
            i = int(rng.integers(4, min(len(data), 160)))
            data[i] = int(rng.integers(0, 256))
        p.write_bytes(bytes(data))
        try:
            d = load(p)
        except ImageError:
            continue
        d.check()


# ============================================================================================
# HDR, EXR, 16-bit PNG
# ============================================================================================

def test_radiance_hdr_keeps_range_and_orientation(tmp_path):
    import imagecodecs
    rng = np.random.default_rng(2)
    img = np.exp2(rng.uniform(-6, 8, (5, 7, 3))).astype(np.float32)
    data = bytes(imagecodecs.rgbe_encode(img))
    got = load(write(tmp_path, "a.hdr", data)).levels[0]
    assert got.shape == (5, 7, 4) and np.all(got[..., 3] == 1)
    assert np.all(np.abs(got[..., :3] - img) <= img.max(axis=-1, keepdims=True) / 128)   # RGBE precision
    assert got.max() > 100
    flipped = data.replace(b"-Y 5 +X 7", b"+Y 5 +X 7")           # bottom row first
    assert np.array_equal(load(write(tmp_path, "b.hdr", flipped)).levels[0], got[::-1])
    expect_error(write(tmp_path, "c.hdr", data.replace(b"-Y 5 +X 7", b"+X 7 -Y 5")), "orientation")
    expect_error(write(tmp_path, "d.hdr", data[:len(data) // 2]), "cannot decode")


def test_openexr_half_and_float(tmp_path):
    import OpenEXR
    rng = np.random.default_rng(3)
    rgba = (rng.standard_normal((4, 6, 4)) * 30).astype(np.float16)
    rgba[0, 0, 0] = np.inf
    p = tmp_path / "a.exr"
    OpenEXR.File({"compression": OpenEXR.PIZ_COMPRESSION, "type": OpenEXR.scanlineimage}, {"RGBA": rgba}).write(str(p))
    d = load(p)
    assert d.source_format == "EXR half"
    assert np.array_equal(d.levels[0], rgba.astype(np.float32))           # negative, > 1, inf: as stored
    y = rng.random((3, 2)).astype(np.float32) * 9
    OpenEXR.File({"compression": OpenEXR.ZIP_COMPRESSION, "type": OpenEXR.scanlineimage}, {"Y": y}).write(str(p))
    d = load(p).levels[0]
    assert np.array_equal(d[..., 0], y) and np.array_equal(d[..., 2], y) and np.all(d[..., 3] == 1)
    data = p.read_bytes()
    expect_error(write(tmp_path, "cut.exr", data[:len(data) // 2]), "cannot decode")


def test_png16_through_libpng_is_exact_both_ways(tmp_path):
    from fxc.runtime.images import load_image, save_png
    rng = np.random.default_rng(6)
    k = rng.integers(0, 65536, (33, 17, 4), dtype=np.uint16)
    img = k.astype(np.float32) / np.float32(65535)
    save_png(str(tmp_path / "a.png"), img, bits=16)
    assert np.array_equal(load_image(str(tmp_path / "a.png")), img)


# ============================================================================================
# the runtime: uploads, sampling, kinds, placeholders
# ============================================================================================

LOOKUP_FX = """
float Script : STANDARDSGLOBAL < string ScriptClass = "scene"; string ScriptOrder = "standard";
    string ScriptOutput = "color"; string Script = "Technique=T;"; > = 0.8;
float4 X[{n}];
{decls}
struct V {{ float4 P : POSITION; float2 UV : TEXCOORD0; }};
V vs(float4 P : POSITION, float2 UV : TEXCOORD0) {{ V o; o.P = P; o.UV = UV; return o; }}
float4 ps(float2 vpos : VPOS) : COLOR {{ float4 x = X[(int)vpos.x]; return {expr}; }}
technique T < string Script = "Pass=p;"; > {{ pass p < string Script = "Draw=Buffer;"; > {{
    VertexShader = compile vs_3_0 vs(); PixelShader = compile ps_3_0 ps(); ZEnable = false; }} }}
"""


@pytest.fixture(scope="module")
def rt32():
    r = gl_runtime(size=(8, 1), format="rgba32f")
    yield r
    r.release()


def lookup(rt, folder, decls, expr, X, textures=None, reference=False, strict=False):
    """Evaluate `expr` (of float4 x = X[pixel]) for each row of X in an effect written into
    `folder` (so its ResourceNames resolve there); returns (N, 4) float64 and the Frame."""
    import fxc
    X = np.asarray(X, np.float64)
    path = folder / "lookup.fx"
    path.write_text(LOOKUP_FX.format(n=len(X), decls=decls, expr=expr))
    eff = fxc.load(str(path))
    try:
        frame = rt.render(eff, params={"X": X.astype(np.float32)}, size=(len(X), 1), textures=textures or {},
                          reference=reference, strict=strict)
    finally:
        rt.release_effect(eff)
    return np.asarray(frame, np.float64)[0], frame


CUBE_DECLS = """texture TC < string ResourceName = "cube.dds"; string ResourceType = "CUBE"; >;
samplerCUBE SC = sampler_state { Texture = <TC>; MinFilter = Point; MagFilter = Point; MipFilter = None; };"""


def d3d_cube_texel(d, size):
    """D3D's face selection (major axis) and face coordinates -> (face, column, row)."""
    x, y, z = d
    ax = np.abs(d)
    k = int(np.argmax(ax))
    if k == 0:
        face, s, t = (0, -z / ax[0], -y / ax[0]) if x > 0 else (1, z / ax[0], -y / ax[0])
    elif k == 1:
        face, s, t = (2, x / ax[1], z / ax[1]) if y > 0 else (3, x / ax[1], -z / ax[1])
    else:
        face, s, t = (4, x / ax[2], -y / ax[2]) if z > 0 else (5, -x / ax[2], -y / ax[2])
    u, v = (s + 1) / 2, (t + 1) / 2
    return face, min(int(np.floor(u * size)), size - 1), min(int(np.floor(v * size)), size - 1)


def test_cube_map_faces_and_orientation_match_d3d(rt32, tmp_path):
    S = 4
    faces = np.stack([coded((S, S), f / 5) for f in range(6)])
    (tmp_path / "cube.dds").write_bytes(M.dds_bytes("cube", S, S, [M.argb8(f) for f in faces], **ARGB))
    rng = np.random.default_rng(12)
    dirs = []
    while len(dirs) < 48:                                      # clear of ties and texel edges
        d = rng.standard_normal(3)
        a = np.sort(np.abs(d))
        f, i, j = d3d_cube_texel(d, S)
        k = int(np.argmax(np.abs(d)))
        uv = (np.delete(d, k) / abs(d[k]) + 1) / 2 * S
        if a[2] - a[1] > 0.05 and np.all(np.abs(uv - np.round(uv)) > 0.05):
            dirs.append(d)
    X = np.concatenate([np.array(dirs), np.zeros((len(dirs), 1))], 1)
    out, frame = lookup(rt32, tmp_path, CUBE_DECLS, "texCUBE(SC, x.xyz)", X, reference=True)
    want = np.array([faces[f, j, i] for f, i, j in (d3d_cube_texel(d, S) for d in dirs)])
    assert np.allclose(out, want, atol=1e-6)
    assert frame.reference.errors[0].max_abs < 1e-6, frame.reference.table()   # the reference agrees


VOL_DECLS = """texture TV < string ResourceName = "vol.dds"; string ResourceType = "VOLUME"; >;
sampler3D SV = sampler_state { Texture = <TV>; MinFilter = Point; MagFilter = Point; MipFilter = Point;
    AddressU = Clamp; AddressV = Clamp; AddressW = Clamp; };"""


def test_volume_texture_slices_and_stored_levels(rt32, tmp_path):
    # 4 x 2 x 3 texels, level 0 coded by position, level 1 (2 x 1 x 1) one stored colour
    l0 = np.stack([coded((2, 4), z / 2) for z in range(3)])
    l1 = np.full((1, 1, 2, 4), (0.2, 0.4, 0.6, 1.0))
    surfaces = [M.argb8(l0[z]) for z in range(3)] + [M.argb8(l1[0])]
    (tmp_path / "vol.dds").write_bytes(M.dds_bytes("3d", 4, 2, surfaces, depth=3, mip_count=2, **ARGB))
    rng = np.random.default_rng(5)
    uvw = (rng.integers(0, 24, (40, 3)) + 0.5) / 24.0            # never on a texel edge
    X = np.concatenate([uvw, np.zeros((40, 1))], 1)
    out, frame = lookup(rt32, tmp_path, VOL_DECLS, "tex3Dlod(SV, float4(x.xyz, 0))", X, reference=True)
    idx = np.floor(uvw * [4, 2, 3]).astype(int)
    want = l0[idx[:, 2], idx[:, 1], idx[:, 0]]
    assert np.allclose(out, np.round(want * 255) / 255, atol=1e-6)
    assert frame.reference.errors[0].max_abs < 1e-6, frame.reference.table()
    out, _ = lookup(rt32, tmp_path, VOL_DECLS, "tex3Dlod(SV, float4(x.xyz, 1))", X)
    assert np.allclose(out, np.round(np.array([0.2, 0.4, 0.6, 1.0]) * 255) / 255, atol=1e-6)   # stored level 1


def test_deep_volume_through_a_2d_sampler_is_its_first_slice_with_its_2d_chain(rt32, tmp_path):
    # 4 x 4 x 16 with a full stored chain (5 levels, set by the depth): a 2D sampler reads the
    # first slice of each level, 3 levels of a 4 x 4 chain (the deeper levels have no 2D place)
    levels = [np.stack([coded((max(1, 4 >> i),) * 2, (z + 10 * i) / 64) for z in range(max(1, 16 >> i))])
              for i in range(5)]
    surfaces = [M.argb8(sl) for lv in levels for sl in lv]
    (tmp_path / "vol.dds").write_bytes(M.dds_bytes("3d", 4, 4, surfaces, depth=16, mip_count=5, **ARGB))
    decls = """texture TV < string ResourceName = "vol.dds"; >;
sampler2D S2 = sampler_state { Texture = <TV>; MinFilter = Point; MagFilter = Point; MipFilter = Point; };"""
    X = [[0.6, 0.3, 0, lod] for lod in range(3)]
    out, frame = lookup(rt32, tmp_path, decls, "tex2Dlod(S2, float4(x.xy, 0, x.w))", X)
    for lod in range(3):
        sl = levels[lod][0]
        n = sl.shape[0]
        assert np.allclose(out[lod], np.round(sl[int(0.3 * n), int(0.6 * n)] * 255) / 255, atol=1e-6), lod
    assert not [d for d in frame.diagnostics if d.severity == "error"]


MIP_DECLS = """texture TM < string ResourceName = "mips.dds"; >;
sampler2D SM = sampler_state { Texture = <TM>; MinFilter = Point; MagFilter = Point; MipFilter = Point; };"""


def test_stored_mips_are_uploaded_not_regenerated(rt32, tmp_path):
    (tmp_path / "mips.dds").write_bytes((MEDIA / "mip_levels.dds").read_bytes())
    X = [[0.3, 0.55, 0, lod] for lod in range(7)]
    out, frame = lookup(rt32, tmp_path, MIP_DECLS, "tex2Dlod(SM, float4(x.xy, 0, x.w))", X, reference=True)
    for lod in range(7):
        stored = load(MEDIA / "mip_levels.dds").levels[lod]
        h, w = stored.shape[:2]
        assert np.allclose(out[lod], stored[int(0.55 * h), int(0.3 * w)], atol=1e-6), lod
    assert np.allclose(out[1, :3], M.from565(M.to565(np.array(M.LEVEL_COLOURS[1]))), atol=1e-6)  # orange, not red
    assert frame.reference.errors[0].max_abs < 1e-6, frame.reference.table()
    # MipLevels = 1: level 0 only (a stored chain is dropped, nothing is generated)
    one = MIP_DECLS.replace('"mips.dds"; >', '"mips.dds"; int MipLevels = 1; >')
    out, _ = lookup(rt32, tmp_path, one, "tex2Dlod(SM, float4(x.xy, 0, x.w))", X[:3])
    assert np.allclose(out, out[0]) and out[0, 0] == 1.0


def test_incomplete_npot_chain_is_completed_from_the_last_stored_level(rt32, tmp_path):
    l0 = np.broadcast_to(np.array([1.0, 0.0, 0.0]), (3, 5, 3))
    l1 = np.broadcast_to(np.array([0.0, 1.0, 0.0]), (1, 2, 3))
    (tmp_path / "mips.dds").write_bytes(M.dds_bytes("2d", 5, 3, [M.bc1_encode(l0), M.bc1_encode(l1)],
                                                    fourcc=b"DXT1", mip_count=2))
    out, frame = lookup(rt32, tmp_path, MIP_DECLS, "tex2Dlod(SM, float4(0.5, 0.5, 0, x.w))",
                        [[0, 0, 0, 0], [0, 0, 0, 1], [0, 0, 0, 2], [0, 0, 0, 5]], reference=True)
    assert np.allclose(out, [(1, 0, 0, 1), (0, 1, 0, 1), (0, 1, 0, 1), (0, 1, 0, 1)], atol=1e-6)
    assert frame.reference.errors[0].max_abs < 1e-6


HDR_DECLS = """texture TH < string ResourceName = "a.hdr"; >;
sampler2D SH = sampler_state { Texture = <TH>; MinFilter = Point; MagFilter = Point; MipFilter = None; };"""


def test_hdr_texture_keeps_its_range_in_a_float_target(rt32, tmp_path):
    (tmp_path / "a.hdr").write_bytes((MEDIA / "studio.hdr").read_bytes())
    img = load(MEDIA / "studio.hdr").levels[0]
    pts = [(45, 11), (3, 3), (15, 10)]                           # the lamp, the room, the window
    X = [[(x + 0.5) / 64, (y + 0.5) / 32, 0, 0] for x, y in pts]
    out, _ = lookup(rt32, tmp_path, HDR_DECLS, "tex2D(SH, x.xy)", X)
    assert np.array_equal(out, np.array([img[y, x] for x, y in pts], np.float64))
    assert out[0, 0] == 40.0


def test_a_2d_image_for_a_cube_sampler_warns_and_uses_the_placeholder(rt32, tmp_path):
    from fxc.runtime.images import save_png
    save_png(str(tmp_path / "flat.png"), np.full((4, 4, 4), 0.5, np.float32))
    decls = CUBE_DECLS.replace("cube.dds", "flat.png")
    out, frame = lookup(rt32, tmp_path, decls, "texCUBE(SC, x.xyz)", [[1, 0.1, 0.1, 0]])
    assert "TC" in frame.placeholders and "not a cube map" in frame.placeholders["TC"]
    assert any(d.code == "FX4002" and "not a cube map" in d.message for d in frame.diagnostics)
    assert np.allclose(out[0], (1, 0, 1, 1))                    # the magenta checker
    # a 6:1 strip (+X -X +Y -Y +Z -Z) gives the faces
    strip = np.concatenate([np.full((2, 2, 4), (f / 5, 0, 0, 1), np.float32) for f in range(6)], 1)
    save_png(str(tmp_path / "strip.png"), strip)
    X = [[1, 0, 0, 0], [-1, 0, 0, 0], [0, 1, 0, 0], [0, -1, 0, 0], [0, 0, 1, 0], [0, 0, -1, 0]]
    out, frame = lookup(rt32, tmp_path, CUBE_DECLS.replace("cube.dds", "strip.png"), "texCUBE(SC, x.xyz)", X)
    assert not frame.placeholders
    assert np.allclose(out[:, 0], np.round(np.arange(6) / 5 * 255) / 255, atol=1e-6)


def test_d3dx_kind_conversions(rt32, tmp_path):
    faces = np.stack([coded((2, 2), f / 5) for f in range(6)])
    (tmp_path / "cube.dds").write_bytes(M.dds_bytes("cube", 2, 2, [M.argb8(f) for f in faces], **ARGB))
    # a 2D sampler reads the cube's first face (+X), as D3DXCreateTextureFromFile loads it
    decls = """texture T2 < string ResourceName = "cube.dds"; >;
sampler2D S2 = sampler_state { Texture = <T2>; MinFilter = Point; MagFilter = Point; };"""
    out, frame = lookup(rt32, tmp_path, decls, "tex2D(S2, x.xy)", [[0.25, 0.75, 0, 0]])
    assert not frame.placeholders and np.allclose(out[0], faces[0, 1, 0], atol=1e-6)
    # a 2D image read by a 3D sampler is a volume one slice deep (D3DXCreateVolumeTextureFromFile)
    from fxc.runtime.images import save_png
    save_png(str(tmp_path / "vol.dds.png"), faces[3])
    decls = VOL_DECLS.replace("vol.dds", "vol.dds.png")
    out, frame = lookup(rt32, tmp_path, decls, "tex3Dlod(SV, float4(x.xyz, 0))", [[0.75, 0.25, 0.9, 0]])
    assert not frame.placeholders and np.allclose(out[0], faces[3, 0, 1], atol=1e-6)


def test_texture_overrides_take_faces_and_slices(rt32, tmp_path):
    faces = np.stack([np.full((2, 2, 4), (f / 5, 1 - f / 5, 0.5, 1)) for f in range(6)]).astype(np.float32)
    out, frame = lookup(rt32, tmp_path, CUBE_DECLS, "texCUBE(SC, x.xyz)", [[0, 0, -1, 0]], textures={"TC": faces})
    assert not frame.placeholders and np.allclose(out[0], faces[5, 0, 0])
    from fxc.runtime.texdata import TextureData
    data = TextureData("3d", [np.full((2, 2, 2, 4), 7.5, np.float32)])             # a record as is
    out, _ = lookup(rt32, tmp_path, VOL_DECLS, "tex3Dlod(SV, float4(x.xyz, 0))", [[0.5, 0.5, 0.5, 0]],
                    textures={"TV": data})
    assert np.allclose(out[0], 7.5)


def test_missing_texture_is_a_placeholder_and_strict_makes_it_an_error(rt32, tmp_path):
    from fxc.diagnostics import FxError
    decls = MIP_DECLS.replace("mips.dds", "nowhere.dds")
    out, frame = lookup(rt32, tmp_path, decls, "tex2Dlod(SM, float4(x.xy, 0, 0))", [[0.01, 0.01, 0, 0]])
    assert set(frame.placeholders) == {"TM"} and "not found" in frame.placeholders["TM"]
    assert np.allclose(out[0], (1, 0, 1, 1))
    with pytest.raises(FxError) as e:
        lookup(rt32, tmp_path, decls, "tex2D(SM, x.xy)", [[0.01, 0.01, 0, 0]], strict=True)
    d = e.value.diagnostics[0]
    assert d.severity == "error" and d.code == "FX4002" and "--strict" in d.message
    assert "lookup.fx(" in d.render()                         # located at the texture's declaration


def test_cli_render_strict(tmp_path):
    fx = tmp_path / "m.fx"
    fx.write_text(LOOKUP_FX.format(n=1, decls=MIP_DECLS.replace("mips.dds", "gone.dds"), expr="tex2D(SM, x.xy)"))
    cmd = [sys.executable, "-m", "fxc", "render", str(fx), "--size", "4x4", "-o", str(tmp_path / "o.png")]
    r = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
    if "FX4001" in r.stderr:
        gl_runtime()                                           # skip / fail as the other GL tests
    assert r.returncode == 0 and "warning FX4002" in r.stderr and (tmp_path / "o.png").exists()
    (tmp_path / "o.png").unlink()
    r = subprocess.run(cmd + ["--strict"], capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 1 and "error FX4002" in r.stderr and "gone.dds" in r.stderr
    assert not (tmp_path / "o.png").exists() and "Traceback" not in r.stderr


def test_gallery_labels_placeholder_renders(tmp_path):
    from PIL import Image

    from fxc.app.gallery import run_gallery
    from fxc.runtime.images import MARK_COLOUR
    effects = tmp_path / "fx"
    effects.mkdir()
    (effects / "bare.fx").write_text(LOOKUP_FX.format(n=1, decls=MIP_DECLS.replace("mips.dds", "gone.dds"),
                                                      expr="tex2D(SM, x.xy) + x"))
    (effects / "fine.fx").write_text(LOOKUP_FX.format(n=1, decls="", expr="float4(0.2, 0.5, x.z, 1)"))
    out = tmp_path / "g"
    log = open(tmp_path / "log.txt", "w")
    try:
        gl_runtime().release()
        status = run_gallery(str(out), size=(16, 16), frames=1, effects_dir=str(effects), log=log)
    finally:
        log.close()
    text = (tmp_path / "log.txt").read_text()
    assert status == 0, text
    assert "2 of 2 rendered, 0 failed, 1 with placeholder textures, into" in text
    with Image.open(out / "bare-T-torus.png") as im:
        assert "gone.dds" in im.info.get("fxc-placeholder-textures", "")
    with Image.open(out / "fine-T-torus.png") as im:
        assert "fxc-placeholder-textures" not in im.info
    html = (out / "index.html").read_text()
    assert html.count('<figure class="placeholder">') == 1 and "placeholder texture TM" in html
    sheet = np.asarray(Image.open(out / "contact_sheet.png").convert("RGB"))
    mark = np.round(np.array(MARK_COLOUR[:3]) * 255)
    cell = 128                                                 # cells are at least 128 pixels
    strip_bare = sheet[cell + 2, 2].astype(float)              # files sorted: bare first, then fine
    strip_fine = sheet[cell + 2, cell + 2].astype(float)
    assert np.allclose(strip_bare, mark, atol=1) and not np.allclose(strip_fine, mark, atol=1)
    # --strict: the placeholder render fails, the other renders
    log = open(tmp_path / "log2.txt", "w")
    try:
        status = run_gallery(str(tmp_path / "g2"), size=(16, 16), frames=1, effects_dir=str(effects), log=log,
                             strict=True)
    finally:
        log.close()
    text = (tmp_path / "log2.txt").read_text()
    assert status == 1 and "error FX4002" in text and "1 of 2 rendered" in text


# ============================================================================================
# the library files of this item: GL against the float64 reference
# ============================================================================================

@pytest.mark.parametrize("name,technique", [("env_reflect.fx", "Reflect"), ("env_reflect.fx", "Glossy"),
                                            ("volume_wood.fx", "RenderWood"), ("volume_wood.fx", "RenderWoodLod1"),
                                            ("mip_viewer.fx", "LodBands"), ("mip_viewer.fx", "BiasRamp"),
                                            ("hdr_tonemap.fx", "Reinhard"), ("hdr_tonemap.fx", "BloomEXR")])
def test_library_texture_effects_agree_with_the_reference(name, technique):
    import fxc
    from fxc.back.reference_intrinsics import SampledTexture
    rt = gl_runtime(size=(64, 64))
    old = SampledTexture.lod_log2
    SampledTexture.lod_log2 = "llvmpipe"          # llvmpipe's piecewise-linear lod (module docstring)
    try:
        eff = fxc.load(str(LIBRARY / name))
        frame = rt.render(eff, technique, reference=True, strict=True)
    finally:
        SampledTexture.lod_log2 = old
        rt.release()
    for e in frame.reference.errors:
        # 8-bit textures are filtered at 8-bit precision by llvmpipe (max ~0.007 measured)
        assert e.source == "reference" and e.rms < 2e-3 and e.max_abs < 0.01, frame.reference.table()


def test_placeholders_of_the_scene_under_a_post_process_count(tmp_path):
    import fxc
    from fxc.diagnostics import FxError
    scene = tmp_path / "scene.fx"
    scene.write_text(LOOKUP_FX.format(n=1, decls=MIP_DECLS.replace("mips.dds", "lost.dds"),
                                      expr="tex2Dlod(SM, float4(0.5, 0.5, 0, 0))"))
    rt = gl_runtime(size=(8, 8))
    try:
        post, under = fxc.load(str(LIBRARY / "post_invert.fx")), fxc.load(str(scene))
        frame = rt.render(post, input=under)
        assert set(frame.placeholders) == {"TM"}
        with pytest.raises(FxError) as e:
            rt.render(post, input=under, strict=True)
        assert "scene.fx(" in e.value.diagnostics[0].render()
    finally:
        rt.release()
