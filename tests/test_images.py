"""fxc.runtime.images: texture reading, resource lookup, placeholder, output images."""
from __future__ import annotations

import os
import struct
import zlib

import numpy as np
import pytest
from PIL import Image

from fxc.runtime.images import (
    ImageError,
    checker,
    contact_sheet,
    load_image,
    resolve_resource,
    save_image,
    save_png,
    to_rgba8,
)

F255 = np.float32(255)
F65535 = np.float32(65535)
RED = (1.0, 0.0, 0.0, 1.0)


def u8(k):
    return np.float32(k) / F255


def pattern_rgba() -> np.ndarray:
    """A 3 wide x 2 high uint8 RGBA picture: top-left red, everything else distinct."""
    return np.array([[[255, 0, 0, 255], [0, 255, 0, 128], [0, 0, 255, 0]],
                     [[1, 2, 3, 4], [250, 251, 252, 253], [127, 128, 129, 130]]], np.uint8)


# --------------------------------------------------------------------------------------------
# Tiny hand-made files
# --------------------------------------------------------------------------------------------

def png_chunk(ctype: bytes, body: bytes) -> bytes:
    return struct.pack(">I", len(body)) + ctype + body + struct.pack(
        ">I", zlib.crc32(ctype + body) & 0xFFFFFFFF)


def png_file(width, height, depth, ctype, raw: bytes, interlace=0, extra=()) -> bytes:
    """A PNG from already-filtered scanline bytes (filter byte + data per row)."""
    out = [b"\x89PNG\r\n\x1a\n",
           png_chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, depth, ctype, 0, 0,
                                          interlace))]
    out += [png_chunk(t, b) for t, b in extra]
    out += [png_chunk(b"IDAT", zlib.compress(raw)), png_chunk(b"IEND", b"")]
    return b"".join(out)


def rows_filter0(samples: np.ndarray) -> bytes:
    """(h, w, C) uint16 -> scanlines with filter type 0, big-endian samples."""
    h = samples.shape[0]
    data = samples.astype(">u2").reshape(h, -1).view(np.uint8)
    return b"".join(b"\x00" + data[r].tobytes() for r in range(h))


def adam7_raw(samples: np.ndarray) -> bytes:
    out = b""
    for x0, y0, dx, dy in ((0, 0, 8, 8), (4, 0, 8, 8), (0, 4, 4, 8), (2, 0, 4, 4),
                           (0, 2, 2, 4), (1, 0, 2, 2), (0, 1, 1, 2)):
        sub = samples[y0::dy, x0::dx]
        if sub.size:
            out += rows_filter0(sub)
    return out


def read_png16_reference(data: bytes) -> np.ndarray:
    """An independent, slow, obvious 16-bit non-interlaced PNG reader -> (h, w, C) uint16."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat, ihdr = 8, b"", None
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        ctype = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + length]
        (crc,) = struct.unpack(">I", data[pos + 8 + length:pos + 12 + length])
        assert zlib.crc32(ctype + body) & 0xFFFFFFFF == crc
        if ctype == b"IHDR":
            ihdr = struct.unpack(">IIBBBBB", body)
        elif ctype == b"IDAT":
            idat += body
        pos += 12 + length
    w, h, depth, ct, _, _, interlace = ihdr
    assert depth == 16 and interlace == 0
    channels = {0: 1, 2: 3, 4: 2, 6: 4}[ct]
    bpp, stride = 2 * channels, 2 * channels * w
    raw = zlib.decompress(idat)
    prev = [0] * stride
    rows = []
    for r in range(h):
        ft = raw[r * (stride + 1)]
        line = list(raw[r * (stride + 1) + 1:(r + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if ft == 0:
                p = 0
            elif ft == 1:
                p = a
            elif ft == 2:
                p = b
            elif ft == 3:
                p = (a + b) // 2
            else:
                pp = a + b - c
                pa, pb, pc = abs(pp - a), abs(pp - b), abs(pp - c)
                p = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
            line[i] = (line[i] + p) & 255
        rows.append(bytes(line))
        prev = line
    return np.frombuffer(b"".join(rows), ">u2").reshape(h, w, channels).astype(np.uint16)


DDSD = 0x1 | 0x2 | 0x4 | 0x1000          # CAPS | HEIGHT | WIDTH | PIXELFORMAT


def dds_file(width, height, pf_flags, fourcc=b"\0\0\0\0", bitcount=0,
             masks=(0, 0, 0, 0), data=b"") -> bytes:
    pixelformat = struct.pack("<II4sI4I", 32, pf_flags, fourcc, bitcount, *masks)
    header = struct.pack("<7I", 124, DDSD, height, width, 0, 0, 0) + b"\0" * 44 + pixelformat
    header += struct.pack("<5I", 0x1000, 0, 0, 0, 0)
    assert len(header) == 124
    return b"DDS " + header + data


def dxt1_block(c0: int, c1: int, indices) -> bytes:
    """indices: 4 rows of 4 two-bit indices, row 0 = top, texel 0 in the low bits."""
    bits = 0
    for y in range(4):
        for x in range(4):
            bits |= indices[y][x] << (2 * (4 * y + x))
    return struct.pack("<HHI", c0, c1, bits)


R565, G565, B565, W565 = 0xF800, 0x07E0, 0x001F, 0xFFFF


def png16(samples: np.ndarray, filter_type: int | None = None) -> bytes:
    """A 16-bit PNG written by libpng (imagecodecs), with one scanline filter (0-4) or its
    adaptive choice (None)."""
    import imagecodecs
    flt = None if filter_type is None else [imagecodecs.PNG.FILTER.NONE, imagecodecs.PNG.FILTER.SUB,
                                            imagecodecs.PNG.FILTER.UP, imagecodecs.PNG.FILTER.AVG,
                                            imagecodecs.PNG.FILTER.PAETH][filter_type]
    return bytes(imagecodecs.png_encode(np.ascontiguousarray(samples), filter=flt))


# --------------------------------------------------------------------------------------------
# Loading
# --------------------------------------------------------------------------------------------

def test_png_rgba_orientation_and_exact_values(tmp_path):
    p = tmp_path / "a.png"
    Image.fromarray(pattern_rgba(), "RGBA").save(p)
    img = load_image(str(p))
    assert img.dtype == np.float32 and img.shape == (2, 3, 4) and img.flags.c_contiguous
    assert tuple(img[0, 0]) == RED
    assert np.array_equal(img, pattern_rgba().astype(np.float32) / F255)


def test_every_8bit_value_is_k_over_255_exactly(tmp_path):
    p = tmp_path / "ramp.png"
    Image.fromarray(np.arange(256, dtype=np.uint8).reshape(16, 16), "L").save(p)
    img = load_image(p)                                          # a PathLike is fine too
    expect = np.arange(256, dtype=np.float32).reshape(16, 16) / F255
    for ch in range(3):
        assert np.array_equal(img[..., ch], expect)              # grey replicated
    assert np.all(img[..., 3] == 1.0)


def test_png_rgb_alpha_defaults_to_one(tmp_path):
    p = tmp_path / "rgb.png"
    Image.fromarray(pattern_rgba()[..., :3], "RGB").save(p)
    img = load_image(str(p))
    assert np.array_equal(img[..., :3], pattern_rgba()[..., :3] / F255)
    assert np.all(img[..., 3] == 1.0)


def test_png_la(tmp_path):
    p = tmp_path / "la.png"
    la = np.array([[[10, 200], [20, 0]]], np.uint8)
    Image.fromarray(la, "LA").save(p)
    img = load_image(str(p))
    assert img.shape == (1, 2, 4)
    assert tuple(img[0, 0]) == (u8(10), u8(10), u8(10), u8(200))
    assert tuple(img[0, 1]) == (u8(20), u8(20), u8(20), 0.0)


def test_png_palette_with_transparency(tmp_path):
    p = tmp_path / "pal.png"
    im = Image.new("P", (2, 2))
    im.putpalette([255, 0, 0, 0, 255, 0] + [0] * (254 * 3))
    im.putdata([0, 1, 1, 0])
    im.save(p, transparency=1)
    img = load_image(str(p))
    assert tuple(img[0, 0]) == RED
    assert img[0, 1, 3] == 0.0 and img[1, 0, 3] == 0.0 and img[1, 1, 3] == 1.0


def test_png_palette_without_transparency_is_opaque(tmp_path):
    p = tmp_path / "pal.png"
    im = Image.new("P", (2, 1))
    im.putpalette([1, 2, 3, 4, 5, 6] + [0] * (254 * 3))
    im.putdata([1, 0])
    im.save(p)
    img = load_image(str(p))
    assert tuple(img[0, 0]) == (u8(4), u8(5), u8(6), 1.0)
    assert tuple(img[0, 1]) == (u8(1), u8(2), u8(3), 1.0)


def test_png_rgb_colour_key(tmp_path):
    p = tmp_path / "key.png"
    Image.fromarray(np.array([[[255, 0, 255], [1, 2, 3]]], np.uint8), "RGB").save(
        p, transparency=(255, 0, 255))
    img = load_image(str(p))
    assert img[0, 0, 3] == 0.0 and img[0, 1, 3] == 1.0


def test_16bit_grey_png_through_pillow(tmp_path):
    p = tmp_path / "g16.png"
    vals = np.array([[0, 1, 2, 32767], [32768, 65533, 65534, 65535]], np.uint16)
    Image.fromarray(vals).save(p)
    img = load_image(str(p))
    assert np.array_equal(img[..., 0], vals.astype(np.float32) / F65535)
    assert np.array_equal(img[..., 2], img[..., 0]) and np.all(img[..., 3] == 1)


@pytest.mark.parametrize("channels", [1, 2, 3, 4])
@pytest.mark.parametrize("filter_type", [None, 0, 1, 2, 3, 4])
def test_16bit_png_every_colour_type_and_filter_keeps_16_bits(tmp_path, channels, filter_type):
    rng = np.random.default_rng(channels * 10 + (filter_type or 7))
    s = rng.integers(0, 65536, (9, 11, channels), dtype=np.uint16)
    s[2:5] = 40000                                  # smooth rows make the adaptive pick vary
    s[0, 0] = 65535
    p = tmp_path / "c16.png"
    p.write_bytes(png16(s, filter_type))
    assert np.array_equal(read_png16_reference(p.read_bytes()), s)
    img = load_image(str(p))
    v = s.astype(np.float32) / F65535
    if channels == 1:
        expect = np.concatenate([v, v, v, np.ones_like(v)], axis=2)
    elif channels == 2:
        expect = np.concatenate([v[..., :1]] * 3 + [v[..., 1:]], axis=2)
    elif channels == 3:
        expect = np.concatenate([v, np.ones_like(v[..., :1])], axis=2)
    else:
        expect = v
    assert np.array_equal(img, expect)


def test_16bit_png_interlaced_and_colour_key(tmp_path):
    rng = np.random.default_rng(3)
    s = rng.integers(0, 65536, (13, 10, 3), dtype=np.uint16)
    s[0, 0] = (65535, 0, 0)
    s[5, 7] = (1, 2, 3)
    p = tmp_path / "adam7.png"
    p.write_bytes(png_file(10, 13, 16, 2, adam7_raw(s), interlace=1,
                           extra=[(b"tRNS", struct.pack(">3H", 1, 2, 3))]))
    img = load_image(str(p))
    assert np.array_equal(img[..., :3], s.astype(np.float32) / F65535)
    assert tuple(img[0, 0]) == RED
    alpha = np.ones((13, 10), np.float32)
    alpha[5, 7] = 0
    assert np.array_equal(img[..., 3], alpha)


def test_jpeg(tmp_path):
    p = tmp_path / "a.jpg"
    a = np.zeros((16, 16, 3), np.uint8)
    a[:8, :8] = (255, 0, 0)
    Image.fromarray(a, "RGB").save(p, quality=95)
    img = load_image(str(p))
    assert img.shape == (16, 16, 4)
    assert np.allclose(img[1, 1], RED, atol=0.05)
    assert np.allclose(img[14, 14], (0, 0, 0, 1), atol=0.05)
    assert np.all(img[..., 3] == 1.0)


@pytest.mark.parametrize("ext,kwargs", [(".tga", {}),
                                        (".tga", {"compression": "tga_rle"}),
                                        (".tif", {}), (".tif", {"compression": "tiff_lzw"})])
def test_lossless_8bit_formats_round_trip(tmp_path, ext, kwargs):
    p = tmp_path / ("a" + ext)
    Image.fromarray(pattern_rgba(), "RGBA").save(p, **kwargs)
    img = load_image(str(p))
    assert tuple(img[0, 0]) == RED
    assert np.array_equal(img, pattern_rgba() / F255)


def test_tga_top_down_and_bottom_up(tmp_path):
    for orientation in (1, -1):
        p = tmp_path / f"o{orientation}.tga"
        Image.fromarray(pattern_rgba(), "RGBA").save(p, orientation=orientation)
        assert np.array_equal(load_image(str(p)), pattern_rgba() / F255)


@pytest.mark.parametrize("mode", ["RGB", "RGBA"])
def test_bmp(tmp_path, mode):
    # Pillow writes RGBA as a 32-bit BI_RGB BMP, whose fourth byte is unused (X8R8G8B8).
    p = tmp_path / "a.bmp"
    Image.fromarray(pattern_rgba()[..., :len(mode)], mode).save(p)
    img = load_image(str(p))
    assert tuple(img[0, 0]) == RED
    assert np.array_equal(img[..., :3], pattern_rgba()[..., :3] / F255)
    assert np.all(img[..., 3] == 1)


def test_gif_first_frame(tmp_path):
    p = tmp_path / "anim.gif"
    red = Image.new("RGB", (4, 4), (255, 0, 0))
    blue = Image.new("RGB", (4, 4), (0, 0, 255))
    red.save(p, save_all=True, append_images=[blue], duration=100, loop=0)
    img = load_image(str(p))
    assert img.shape == (4, 4, 4)
    assert np.all(img == np.array(RED, np.float32))


def test_tiff_float_kept_as_is(tmp_path):
    p = tmp_path / "f.tif"
    v = np.array([[-1.5, 0.0, 0.25], [1.0, 3.5, 1e-7]], np.float32)
    Image.fromarray(v, "F").save(p)
    img = load_image(str(p))
    assert np.array_equal(img[..., 0], v) and np.array_equal(img[..., 1], v)
    assert np.all(img[..., 3] == 1)


def test_tiff_16bit_grey(tmp_path):
    p = tmp_path / "g16.tif"
    vals = np.array([[0, 12345, 65535]], np.uint16)
    Image.fromarray(vals).save(p)
    assert np.array_equal(load_image(str(p))[..., 0], vals / F65535)


def test_dds_dxt1_blocks_and_orientation(tmp_path):
    # 8x8: top-left block red (texel (0,0) forced red, the rest of that block green),
    # top-right blue, bottom-left white, bottom-right green; 4-colour mode (c0 > c1).
    tl = dxt1_block(R565, G565, [[0, 1, 1, 1], [1, 1, 1, 1], [1, 1, 1, 1], [1, 1, 1, 1]])
    tr = dxt1_block(B565 | 0x20, B565, [[0] * 4] * 4)       # c0 > c1: a hair of green
    bl = dxt1_block(W565, 0, [[0] * 4] * 4)
    br = dxt1_block(G565, 0, [[0] * 4] * 4)
    p = tmp_path / "dxt1.dds"
    p.write_bytes(dds_file(8, 8, 0x4, b"DXT1", data=tl + tr + bl + br))
    img = load_image(str(p))
    assert img.shape == (8, 8, 4)
    assert tuple(img[0, 0]) == RED
    assert tuple(img[0, 1]) == (0.0, 1.0, 0.0, 1.0)
    assert img[0, 5, 2] == 1.0 and img[0, 5, 0] == 0.0
    assert tuple(img[5, 1]) == (1.0, 1.0, 1.0, 1.0)
    assert tuple(img[7, 7]) == (0.0, 1.0, 0.0, 1.0)


def test_dds_dxt1_punch_through_alpha(tmp_path):
    block = dxt1_block(0, R565, [[3, 1, 1, 1]] + [[1] * 4] * 3)   # c0 <= c1: index 3 = clear
    p = tmp_path / "dxt1a.dds"
    p.write_bytes(dds_file(4, 4, 0x4, b"DXT1", data=block))
    img = load_image(str(p))
    assert tuple(img[0, 0]) == (0.0, 0.0, 0.0, 0.0)
    assert tuple(img[0, 1]) == RED


def test_dds_dxt5(tmp_path):
    alpha = struct.pack("<BB", 128, 0) + b"\0" * 6                 # index 0 = alpha0
    p = tmp_path / "dxt5.dds"
    p.write_bytes(dds_file(4, 4, 0x4, b"DXT5", data=alpha + dxt1_block(R565, 0, [[0] * 4] * 4)))
    img = load_image(str(p))
    assert tuple(img[0, 0]) == (1.0, 0.0, 0.0, u8(128))


def test_dds_bc4_samples_as_red(tmp_path):
    p = tmp_path / "bc4.dds"
    p.write_bytes(dds_file(4, 4, 0x4, b"ATI1", data=struct.pack("<BB", 200, 50) + b"\0" * 6))
    img = load_image(str(p))
    assert tuple(img[2, 2]) == (u8(200), 0.0, 0.0, 1.0)


def test_dds_bc5_unsigned_and_signed(tmp_path):
    p = tmp_path / "bc5.dds"
    p.write_bytes(dds_file(4, 4, 0x4, b"ATI2", data=struct.pack("<BB", 200, 50) + b"\0" * 6
                           + struct.pack("<BB", 100, 10) + b"\0" * 6))
    assert tuple(load_image(str(p))[3, 3]) == (u8(200), u8(100), 0.0, 1.0)
    p = tmp_path / "bc5s.dds"
    p.write_bytes(dds_file(4, 4, 0x4, b"BC5S", data=struct.pack("<bb", 127, 0) + b"\0" * 6
                           + struct.pack("<bb", -127, 0) + b"\0" * 6))
    img = load_image(str(p))
    assert tuple(img[0, 0]) == (1.0, -1.0, 0.0, 1.0)


def test_dds_uncompressed_a8r8g8b8(tmp_path):
    bgra = pattern_rgba()[..., [2, 1, 0, 3]]
    p = tmp_path / "argb.dds"
    p.write_bytes(dds_file(3, 2, 0x40 | 0x1, bitcount=32,
                           masks=(0x00FF0000, 0x0000FF00, 0x000000FF, 0xFF000000),
                           data=bgra.tobytes()))
    img = load_image(str(p))
    assert tuple(img[0, 0]) == RED
    assert np.array_equal(img, pattern_rgba() / F255)


def test_dds_l8_samples_as_lll1(tmp_path):
    p = tmp_path / "l8.dds"
    p.write_bytes(dds_file(2, 2, 0x20000, bitcount=8, masks=(0xFF, 0, 0, 0),
                           data=bytes([0, 64, 128, 255])))
    img = load_image(str(p))
    assert tuple(img[0, 1]) == (u8(64), u8(64), u8(64), 1.0)
    assert tuple(img[1, 1]) == (1.0, 1.0, 1.0, 1.0)


def test_dds_unsupported_format_is_image_error(tmp_path):
    p = tmp_path / "uyvy.dds"                                   # a YUV FourCC
    p.write_bytes(dds_file(2, 2, 0x4, b"UYVY", data=b"\0" * 8))
    with pytest.raises(ImageError, match="uyvy.dds: unsupported DDS format .FourCC 'UYVY'"):
        load_image(str(p))


# --------------------------------------------------------------------------------------------
# Load errors: ImageError and nothing else
# --------------------------------------------------------------------------------------------

def expect_image_error(path, **kw) -> ImageError:
    try:
        load_image(str(path), **kw)
    except ImageError as e:
        assert str(e).startswith(f"{path}: "), str(e)
        assert Image.MAX_IMAGE_PIXELS == default_max_pixels
        return e
    pytest.fail(f"no ImageError for {path}")


default_max_pixels = Image.MAX_IMAGE_PIXELS


def test_missing_file_and_directory(tmp_path):
    assert "no such file" in str(expect_image_error(tmp_path / "nope.png"))
    expect_image_error(tmp_path)


@pytest.mark.parametrize("content", [b"", b"garbage bytes, not an image" * 10,
                                     os.urandom(4096), b"\x89PNG\r\n\x1a\n",
                                     b"%!PS-Adobe-3.0 EPSF-3.0\n%%BoundingBox: 0 0 10 10\n",
                                     b"DDS " + b"\xff" * 200, b"BM" + b"\0" * 60])
def test_garbage_is_image_error(tmp_path, content):
    p = tmp_path / "bad.png"
    p.write_bytes(content)
    expect_image_error(p)


def test_truncated_files(tmp_path):
    rng = np.random.default_rng(1)
    noisy = rng.integers(0, 256, (64, 64, 4), dtype=np.uint8)
    for name, kwargs in (("t.png", {}), ("t.jpg", {}), ("t.tga", {}), ("t.bmp", {})):
        p = tmp_path / name
        im = Image.fromarray(noisy, "RGBA")
        (im.convert("RGB") if name.endswith(".jpg") else im).save(p, **kwargs)
        data = p.read_bytes()
        p.write_bytes(data[:len(data) // 2])
        expect_image_error(p)
    p = tmp_path / "t16.png"
    data = png16(rng.integers(0, 65536, (32, 32, 4), dtype=np.uint16))
    for cut in (len(data) // 2, len(data) - 13, 40):   # (all data but IEND libpng reads)
        p.write_bytes(data[:cut])
        expect_image_error(p)
    p = tmp_path / "t.dds"
    p.write_bytes(dds_file(8, 8, 0x4, b"DXT1", data=b"\0" * 10))
    expect_image_error(p)


def test_bad_crc(tmp_path):
    # Pillow checks the CRC of IHDR (not of IDAT); the 16-bit reader checks every chunk.
    for depth, offset in ((8, 29), (16, 29), (16, -20)):     # 29: IHDR's CRC; -20: IDAT data
        data = bytearray(png_file(1, 1, depth, 2 if depth == 16 else 0, b"\0" * 7))
        data[offset] ^= 0xFF
        p = tmp_path / f"crc{depth}_{offset}.png"
        p.write_bytes(bytes(data))
        expect_image_error(p)


def test_zero_size(tmp_path):
    for depth, ctype in ((8, 6), (16, 6), (8, 0)):
        for w, h in ((0, 4), (4, 0), (0, 0)):
            p = tmp_path / f"z{depth}_{ctype}_{w}x{h}.png"
            p.write_bytes(png_file(w, h, depth, ctype, b"\0" * h))
            expect_image_error(p)


def test_oversize_with_small_max_size(tmp_path):
    p = tmp_path / "big.png"
    Image.new("RGBA", (16, 16)).save(p)
    expect_image_error(p, max_size=8)                        # Pillow's pixel guard hits
    p2 = tmp_path / "wide.png"
    Image.new("RGB", (9, 2)).save(p2)
    assert "over the limit" in str(expect_image_error(p2, max_size=8))   # per-side check
    assert load_image(str(p2), max_size=9).shape == (2, 9, 4)
    p3 = tmp_path / "big16.png"
    p3.write_bytes(png16(np.zeros((4, 9, 4), np.uint16)))
    expect_image_error(p3, max_size=8)
    assert load_image(str(p3), max_size=9).shape == (4, 9, 4)


def test_decompression_bomb_is_refused_without_decoding(tmp_path):
    # Headers claiming 100000 x 100000 texels with almost no data.
    for depth, ctype in ((8, 6), (16, 6), (8, 0)):
        p = tmp_path / f"bomb{depth}_{ctype}.png"
        p.write_bytes(png_file(100000, 100000, depth, ctype, b"\0" * 100))
        expect_image_error(p)
    p = tmp_path / "bomb.dds"
    p.write_bytes(dds_file(60000, 60000, 0x4, b"DXT1", data=b"\0" * 64))
    expect_image_error(p)


def test_pillow_guard_is_restored():
    assert Image.MAX_IMAGE_PIXELS == default_max_pixels and Image.MAX_IMAGE_PIXELS is not None


# --------------------------------------------------------------------------------------------
# resolve_resource
# --------------------------------------------------------------------------------------------

@pytest.fixture
def tree(tmp_path):
    fx = tmp_path / "effects"
    (fx / "Textures").mkdir(parents=True)
    (fx / "Textures" / "Stone.png").write_bytes(b"x")
    (fx / "local.dds").write_bytes(b"x")
    (fx / "both.png").write_bytes(b"fx")
    shared = tmp_path / "shared"
    (shared / "env").mkdir(parents=True)
    (shared / "env" / "Sky.dds").write_bytes(b"x")
    (shared / "both.png").write_bytes(b"shared")
    media = tmp_path / "media"
    (media / "textures").mkdir(parents=True)
    (media / "textures" / "default_color.dds").write_bytes(b"x")
    return tmp_path


def same(a, b) -> bool:
    return a is not None and os.path.samefile(a, b)


def test_resolve_backslashes_and_case(tree):
    fx = str(tree / "effects")
    stone = tree / "effects" / "Textures" / "Stone.png"
    assert same(resolve_resource("Textures\\Stone.png", fx), stone)
    assert same(resolve_resource("Textures/Stone.png", fx), stone)
    assert same(resolve_resource("textures\\STONE.PNG", fx), stone)
    assert same(resolve_resource(".\\TEXTURES\\.\\stone.png", fx), stone)
    assert same(resolve_resource("  \"Textures\\Stone.png\"  ", fx), stone)
    found = resolve_resource("textures\\stone.png", fx)
    assert os.path.basename(found) == "Stone.png"            # the real spelling comes back


def test_resolve_parent_and_search_dirs(tree):
    fx, shared = str(tree / "effects"), str(tree / "shared")
    sky = tree / "shared" / "env" / "Sky.dds"
    assert same(resolve_resource("..\\shared\\ENV\\sky.dds", fx), sky)
    assert same(resolve_resource("env\\sky.DDS", fx, [str(tree / "media"), shared]), sky)
    assert same(resolve_resource("env/Sky.dds", fx, shared), sky)     # one dir as a string
    assert same(resolve_resource("both.png", fx, [shared]), tree / "effects" / "both.png")


def test_resolve_absolute(tree):
    stone = tree / "effects" / "Textures" / "Stone.png"
    assert same(resolve_resource(str(stone), "/nonexistent"), stone)
    if os.name != "nt":
        assert same(resolve_resource(str(stone).replace("Stone", "stone"), "/nonexistent"),
                    stone)
    media = str(tree / "media")
    name = "C:\\Program Files\\NVIDIA Corporation\\FX Composer 2\\MEDIA\\textures\\Default_Color.dds"
    assert same(resolve_resource(name, str(tree / "effects"), [media]),
                tree / "media" / "textures" / "default_color.dds")
    assert same(resolve_resource("\\\\server\\share\\textures\\default_color.dds", media),
                tree / "media" / "textures" / "default_color.dds")


def test_resolve_missing(tree):
    fx = str(tree / "effects")
    before = sorted(str(p) for p in tree.rglob("*"))
    assert resolve_resource("nothing.png", fx) is None
    assert resolve_resource("Textures\\Nothing.png", fx, [str(tree / "shared")]) is None
    assert resolve_resource("Textures", fx) is None                  # a folder, not a file
    assert resolve_resource("", fx) is None
    assert resolve_resource("   ", fx) is None
    assert resolve_resource("C:\\elsewhere\\nothing.dds", fx) is None
    assert resolve_resource("x.png", str(tree / "no_such_dir")) is None
    assert sorted(str(p) for p in tree.rglob("*")) == before


# --------------------------------------------------------------------------------------------
# checker, to_rgba8
# --------------------------------------------------------------------------------------------

def test_checker():
    c = checker()
    assert c.shape == (64, 64, 4) and c.dtype == np.float32
    magenta, black = (1.0, 0.0, 1.0, 1.0), (0.0, 0.0, 0.0, 1.0)
    assert tuple(c[0, 0]) == magenta and tuple(c[7, 7]) == magenta
    assert tuple(c[0, 8]) == black and tuple(c[8, 0]) == black
    assert tuple(c[8, 8]) == magenta and tuple(c[63, 63]) == magenta
    assert np.all(c[..., 3] == 1)
    r = checker(40, 24, 8)
    assert r.shape == (24, 40, 4)
    assert tuple(r[0, 0]) == magenta and tuple(r[0, 3]) == black       # 3-texel squares
    assert checker(1, 1, 8).shape == (1, 1, 4)
    two = checker(4, 4, 2, colors=((1, 1, 1), (0, 0, 1, 0.5)))
    assert tuple(two[0, 0]) == (1, 1, 1, 1) and tuple(two[0, 2]) == (0, 0, 1, 0.5)
    with pytest.raises(ValueError):
        checker(0, 4)


def test_to_rgba8_exact_and_rounding():
    k = np.arange(256, dtype=np.float32)
    assert np.array_equal(to_rgba8(k / F255), np.arange(256))
    below = (np.arange(255, dtype=np.float64) + 0.49) / 255
    above = (np.arange(255, dtype=np.float64) + 0.51) / 255
    assert np.array_equal(to_rgba8(below.astype(np.float32)), np.arange(255))
    assert np.array_equal(to_rgba8(above.astype(np.float32)), np.arange(1, 256))
    assert to_rgba8(np.float32([0.5]))[0] == 128                # 127.5 rounds up
    half = np.nextafter(np.float32(0.5 / 255), np.float32(0))
    assert to_rgba8(np.array([half]))[0] == 0
    assert to_rgba8(np.array([np.float32(0.5 / 255)]))[0] == 1  # float32(0.5/255) > 0.5/255


def test_to_rgba8_clamps_nan_inf():
    x = np.array([-1.0, -0.0, 1.0, 1.5, 255.0, np.nan, np.inf, -np.inf], np.float32)
    assert list(to_rgba8(x)) == [0, 0, 255, 255, 255, 0, 255, 0]
    img = np.full((2, 3, 4), 0.25, np.float32)
    out = to_rgba8(img)
    assert out.dtype == np.uint8 and out.shape == (2, 3, 4) and np.all(out == 64)
    assert to_rgba8(np.float16([0.5]))[0] == 128
    with pytest.raises(TypeError):
        to_rgba8(np.array([1, 2], np.uint8))


# --------------------------------------------------------------------------------------------
# Writing
# --------------------------------------------------------------------------------------------

def test_save_png_8bit_round_trip(tmp_path):
    img = pattern_rgba().astype(np.float32) / F255
    p = tmp_path / "o8.png"
    save_png(str(p), img)
    with Image.open(p) as im:
        assert im.mode == "RGBA" and im.size == (3, 2)
        assert np.array_equal(np.asarray(im), pattern_rgba())
    assert np.array_equal(load_image(str(p)), img)


def test_save_png_16bit_round_trip(tmp_path):
    rng = np.random.default_rng(5)
    k = rng.integers(0, 65536, (7, 5, 4), dtype=np.uint16)
    k[0, 0] = (65535, 0, 0, 65535)
    k[1] = np.arange(20, dtype=np.uint16).reshape(5, 4) * 3000
    img = k.astype(np.float32) / F65535
    p = tmp_path / "o16.png"
    save_png(str(p), img, bits=16)
    data = p.read_bytes()
    assert data[24] == 16 and data[25] == 6                   # IHDR: 16-bit RGBA
    assert np.array_equal(read_png16_reference(data), k)     # independent reader
    with Image.open(p) as im:                                 # Pillow reads it (as 8-bit)
        im.load()
        assert im.size == (5, 7)
        assert np.array_equal(np.asarray(im.convert("RGBA")), (k >> 8).astype(np.uint8))
    back = load_image(str(p))
    assert np.array_equal(back, img)
    assert tuple(back[0, 0]) == RED


def test_save_png_shapes_and_errors(tmp_path):
    grey = np.linspace(0, 1, 6, dtype=np.float32).reshape(2, 3)
    save_png(str(tmp_path / "g.png"), grey)
    back = load_image(str(tmp_path / "g.png"))
    assert np.array_equal(back[..., 1], to_rgba8(grey) / F255) and np.all(back[..., 3] == 1)
    save_png(str(tmp_path / "rgb16.png"), np.ones((2, 2, 3), np.float64), bits=16)
    assert np.all(load_image(str(tmp_path / "rgb16.png")) == 1)
    with pytest.raises(ImageError, match="no_dir"):
        save_png(str(tmp_path / "no_dir" / "x.png"), grey)
    with pytest.raises(ImageError, match="no_dir"):
        save_png(str(tmp_path / "no_dir" / "x.png"), grey, bits=16)
    assert not (tmp_path / "no_dir").exists()
    with pytest.raises(ValueError):
        save_png(str(tmp_path / "x.png"), grey, bits=12)
    with pytest.raises(ValueError):
        save_png(str(tmp_path / "x.png"), np.zeros((2, 2, 2), np.float32))


def test_save_image_by_extension(tmp_path):
    img = pattern_rgba().astype(np.float32) / F255
    img[1, 1] = (-0.5, 2.0, np.nan, 0.3)                      # raw floats survive in .npy
    save_image(str(tmp_path / "o.npy"), img)
    raw = np.load(tmp_path / "o.npy")
    assert raw.dtype == np.float32 and np.array_equal(raw, img, equal_nan=True)
    for ext in (".png", ".tga", ".tif", ".bmp"):
        save_image(str(tmp_path / ("o" + ext)), img)
        back = load_image(str(tmp_path / ("o" + ext)))
        expect = to_rgba8(img) / F255
        if ext == ".bmp":
            expect[..., 3] = 1                                # BMP: RGB only
        assert np.array_equal(back, expect), ext
    save_image(str(tmp_path / "o.JPG"), img)
    j = load_image(str(tmp_path / "o.JPG"))
    assert j.shape == (2, 3, 4) and np.all(j[..., 3] == 1)
    with pytest.raises(ImageError, match="o.xyz: "):
        save_image(str(tmp_path / "o.xyz"), img)
    with pytest.raises(ImageError):
        save_image(str(tmp_path / "missing" / "o.jpg"), img)


# --------------------------------------------------------------------------------------------
# contact_sheet
# --------------------------------------------------------------------------------------------

def test_contact_sheet_layout():
    red = np.tile(np.float32(RED), (10, 10, 1))
    sheet = contact_sheet([red] * 5, [f"img{i}" for i in range(5)], columns=4, cell=64,
                          label_height=20)
    assert sheet.shape == (2 * 84, 4 * 64, 4) and sheet.dtype == np.float32
    assert tuple(sheet[32, 32]) == RED                        # image centre
    assert tuple(sheet[84 + 32, 64 + 32]) == tuple(to_rgba8(np.float32([0.12, 0.12, 0.12, 1]))
                                                    / F255)   # empty cell: background
    strip = sheet[64:84, 0:64, 0]
    assert strip.max() > 0.5                                  # some label text drawn
    assert np.all(sheet[84 + 64:, 64:, 0] < 0.2)              # no label for the empty cell


def test_contact_sheet_odd_sizes_and_labels():
    rng = np.random.default_rng(2)
    imgs = [rng.random((1, 1, 4), dtype=np.float32), rng.random((3, 200, 4), dtype=np.float32),
            rng.random((301, 2, 3), dtype=np.float32), np.full((5, 7), np.nan, np.float32),
            checker(17, 9), np.zeros((0, 4, 4), np.float32)]
    labels = ["", "a very long label that cannot possibly fit in a cell this narrow " * 3,
              "ünïcødé → ✓ 漢字", "new\nline\ttab", "x", "empty"]
    for cell, lh, cols in ((37, 11, 3), (1, 1, 1), (256, 20, 4), (9, 0, 10)):
        sheet = contact_sheet(imgs, labels, columns=cols, cell=cell, label_height=lh)
        ncols = min(cols, len(imgs))
        nrows = -(-len(imgs) // ncols)
        assert sheet.shape == (nrows * (cell + lh), ncols * cell, 4)
        assert np.all(np.isfinite(sheet))
    empty = contact_sheet([], [], cell=32, label_height=8)
    assert empty.shape == (40, 32, 4)
    with pytest.raises(ValueError):
        contact_sheet([checker()], [])
