"""The texture memory budget (`Runtime(max_texture_bytes=)`, `--max-texture-bytes`, default
2 GiB; fxc/runtime/texdata.py): a texture file is checked on its header -- the texels it would
decode to, float32 RGBA with its full mip chain -- before anything is decoded, and is the
checker placeholder with a warning FX4002 at the texture's declaration naming the file and the
sizes; a render target is checked in its format's bytes before it is allocated (error FX4005
at its declaration); one effect's textures and targets together stay within twice the budget.

The huge cases run in a subprocess under an address-space limit (so that a regression cannot
take the machine's memory) and a timeout, and assert the child's peak resident memory
(`os.wait4`'s ru_maxrss) stays under 1 GiB: a 16000x16000 PNG of 31 KB, DDS headers of 4 to
8 GiB of texels without their data, a 16384x16384 RGBA32F target (4 GiB)."""
from __future__ import annotations

import os
import resource
import struct
import subprocess
import sys
import threading
import warnings
import zlib

import numpy as np
import pytest

from conftest import ROOT, gl_runtime, missing_tool
from fxc.runtime.images import ImageError, load_texture, save_png

PEAK_BOUND = 1 << 30  # the child's resident memory, bytes
AS_LIMIT = 4 << 30  # the child's address space: a regression fails (MemoryError) instead of eating the machine

TEX_FX = """
texture Tex < string ResourceName = "{name}"; >;
sampler2D Samp = sampler_state {{ texture = <Tex>; MinFilter = Point; MagFilter = Point; }};
float4 VS(float4 p : POSITION, float2 uv : TEXCOORD0, out float2 o : TEXCOORD0) : POSITION {{ o = uv; return p; }}
float4 PS(float2 uv : TEXCOORD0) : COLOR0 {{ return tex2D(Samp, uv); }}
technique T {{ pass P {{ VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); }} }}
"""

CUBE_FX = """
texture Tex < string ResourceName = "{name}"; string ResourceType = "CUBE"; >;
samplerCUBE Samp = sampler_state {{ texture = <Tex>; MinFilter = Point; MagFilter = Point; }};
float4 VS(float4 p : POSITION, float2 uv : TEXCOORD0, out float2 o : TEXCOORD0) : POSITION {{ o = uv; return p; }}
float4 PS(float2 uv : TEXCOORD0) : COLOR0 {{ return texCUBE(Samp, float3(1, uv * 2 - 1)); }}
technique T {{ pass P {{ VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); }} }}
"""

VOLUME_FX = """
texture Tex < string ResourceName = "{name}"; string ResourceType = "3D"; >;
sampler3D Samp = sampler_state {{ texture = <Tex>; MinFilter = Point; MagFilter = Point; }};
float4 VS(float4 p : POSITION, float2 uv : TEXCOORD0, out float2 o : TEXCOORD0) : POSITION {{ o = uv; return p; }}
float4 PS(float2 uv : TEXCOORD0) : COLOR0 {{ return tex3D(Samp, float3(uv, 0.5)); }}
technique T {{ pass P {{ VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); }} }}
"""

TARGET_FX = """texture Big : RENDERCOLORTARGET < int Width = {w}; int Height = {h}; string Format = "{fmt}"; >;
float4 VS(float4 p : POSITION) : POSITION {{ return p; }}
float4 PS() : COLOR {{ return 1; }}
technique T < string Script = "Pass=P;"; > {{
    pass P < string Script = "RenderColorTarget0=Big; Draw=Buffer;"; > {{
        VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); }} }}
"""


# ----------------------------------------------------------------------------- files
def png_of_zeros(width: int, height: int, depth: int = 1, ctype: int = 0) -> bytes:
    """A PNG of all-zero samples, compressed a row at a time (a 16000x16000 1-bit one is 31 KB)."""
    def chunk(t, d):
        return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d))
    channels = {0: 1, 2: 3, 4: 2, 6: 4}[ctype]
    row = b"\0" * (1 + (width * channels * depth + 7) // 8)
    z = zlib.compressobj(9)
    idat = b"".join(z.compress(row) for _ in range(height)) + z.flush()
    ihdr = struct.pack(">IIBBBBB", width, height, depth, ctype, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", idat) + chunk(b"IEND", b"")


def dds_header(width, height, fourcc=b"DXT1", depth=0, caps2=0, mips=0) -> bytes:
    """A DDS header (no data): FourCC format, optional depth (volume), caps2 (cube), mip count."""
    flags = 0x1007 | (0x800000 if depth else 0) | (0x20000 if mips else 0)
    pf = struct.pack("<II4sI4I", 32, 0x4, fourcc, 0, 0, 0, 0, 0)
    head = struct.pack("<7I", 124, flags, height, width, 0, depth, mips) + b"\0" * 44 + pf
    head += struct.pack("<5I", 0x1000, caps2, 0, 0, 0)
    return b"DDS " + head


CUBE_CAPS2 = 0x200 | 0xFC00
VOLUME_CAPS2 = 0x200000


# ----------------------------------------------------------------------------- a bounded child
def run_bounded(args, cwd, timeout=120):
    """Run `args` with the address space limited to AS_LIMIT, killed after `timeout` s ->
    (exit status, stdout, stderr, peak resident bytes of that child alone)."""
    def limit():
        resource.setrlimit(resource.RLIMIT_AS, (AS_LIMIT, AS_LIMIT))

    out_path, err_path = os.path.join(cwd, "stdout.txt"), os.path.join(cwd, "stderr.txt")
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    with open(out_path, "wb") as out, open(err_path, "wb") as err:
        p = subprocess.Popen([sys.executable, "-m", "fxc", *args], stdout=out, stderr=err, cwd=cwd, env=env,
                             preexec_fn=limit)
    timer = threading.Timer(timeout, p.kill)
    timer.start()
    try:
        _, status, usage = os.wait4(p.pid, 0)
    finally:
        timer.cancel()
    p.returncode = os.waitstatus_to_exitcode(status)  # (reaped here: Popen must not wait again)
    with open(out_path, encoding="utf-8", errors="replace") as f:
        stdout = f.read()
    with open(err_path, encoding="utf-8", errors="replace") as f:
        stderr = f.read()
    if "FX4001" in stderr:
        missing_tool("no EGL OpenGL context", "CI must provide Mesa EGL")
    assert p.returncode != -9, f"killed after {timeout} s: {stderr[-2000:]}"
    return p.returncode, stdout, stderr, usage.ru_maxrss * 1024  # (Linux: KiB)


def render_bounded(tmp_path, fx_text, *extra):
    fx = tmp_path / "t.fx"
    fx.write_text(fx_text)
    return run_bounded(["render", str(fx), "--mesh", "quad", "--size", "8x8", "--raw", str(tmp_path / "o.npy"),
                        *extra], str(tmp_path))


def is_placeholder(img: np.ndarray) -> bool:
    """Magenta/black checker texels only (the missing-texture placeholder)."""
    rgb = np.round(img[..., :3] * 255)
    magenta = (rgb == (255, 0, 255)).all(axis=-1)
    black = (rgb == (0, 0, 0)).all(axis=-1)
    return bool((magenta | black).all() and magenta.any())


def test_huge_png_is_refused_from_its_header(tmp_path):
    """16000x16000 is under the 16384 a side limit; it would take 3.8 GiB as float32 RGBA
    (before: 24 GB and the kernel's OOM killer)."""
    (tmp_path / "huge.png").write_bytes(png_of_zeros(16000, 16000))
    assert (tmp_path / "huge.png").stat().st_size < 100_000
    rc, _, err, peak = render_bounded(tmp_path, TEX_FX.format(name="huge.png"))
    assert rc == 0, err
    assert peak < PEAK_BOUND, f"peak {peak / 2**20:.0f} MiB"
    line = next(x for x in err.splitlines() if "FX4002" in x)
    assert line.startswith(f"{tmp_path / 't.fx'}(2,9): warning FX4002: texture 'Tex': "), line
    assert "huge.png: would decode to 16000x16000 1-bit grey PNG = 3.8 GiB as float32 RGBA (5.1 GiB with mips)" in line
    assert "over the texture memory budget of 2 GiB (--max-texture-bytes" in line
    assert "DecompressionBomb" not in err and "Traceback" not in err
    assert is_placeholder(np.load(tmp_path / "o.npy"))


@pytest.mark.parametrize("fx, header, sizes", [
    (TEX_FX, dds_header(16384, 16384), "16384x16384 DDS DXT1 (BC1) = 4 GiB"),
    (CUBE_FX, dds_header(8192, 8192, caps2=CUBE_CAPS2, mips=14), "6 faces of 8192x8192 DDS DXT1 (BC1) = 6 GiB"),
    (VOLUME_FX, dds_header(512, 512, b"DXT1", depth=512, caps2=VOLUME_CAPS2), "512x512x512 DDS DXT1 (BC1) = 2 GiB as float32 RGBA (2.3 GiB with mips)"),
], ids=["2d", "cube", "volume"])
def test_huge_dds_header_is_refused_before_its_data_is_read(tmp_path, fx, header, sizes):
    (tmp_path / "huge.dds").write_bytes(header)  # (no data at all: before, "truncated DDS")
    rc, _, err, peak = render_bounded(tmp_path, fx.format(name="huge.dds"))
    assert rc == 0, err
    assert peak < PEAK_BOUND
    line = next(x for x in err.splitlines() if "FX4002" in x)
    assert "(2,9): warning FX4002: texture 'Tex': " in line and f"huge.dds: would decode to {sizes}" in line, line
    assert "over the texture memory budget of 2 GiB" in line
    assert is_placeholder(np.load(tmp_path / "o.npy"))


def test_huge_render_target_fails_before_it_is_allocated(tmp_path):
    """16384x16384 RGBA32F = 4 GiB: before, 4.2 GB of host memory (a zero-filled copy) and then
    an unlocated 'incomplete framebuffer' error."""
    rc, _, err, peak = render_bounded(tmp_path, TARGET_FX.format(w=16384, h=16384, fmt="A32B32G32R32F"))
    assert rc == 1
    assert peak < PEAK_BOUND, f"peak {peak / 2**20:.0f} MiB"
    first = err.splitlines()[0]
    assert first == (f"{tmp_path / 't.fx'}(1,9): error FX4005: render target 'Big' would be 16384x16384 "
                     "A32B32G32R32F = 4 GiB, over the texture memory budget of 2 GiB (--max-texture-bytes, "
                     "Runtime(max_texture_bytes=))"), err
    assert not (tmp_path / "o.npy").exists()


def test_cli_budget_option(tmp_path):
    """--max-texture-bytes takes N, NK, NM, NG; a 64x64 PNG (85 KiB with mips) is over 64K."""
    img = np.zeros((64, 64, 4), np.float32)
    img[..., 1] = img[..., 3] = 1
    save_png(str(tmp_path / "small.png"), img)
    rc, _, err, _ = render_bounded(tmp_path, TEX_FX.format(name="small.png"), "--max-texture-bytes", "64K")
    assert rc == 0 and "over the texture memory budget of 64 KiB" in err, err
    assert is_placeholder(np.load(tmp_path / "o.npy"))
    rc, _, err, _ = render_bounded(tmp_path, TEX_FX.format(name="small.png"), "--max-texture-bytes", "1M")
    assert rc == 0 and "FX4002" not in err, err
    assert np.allclose(np.load(tmp_path / "o.npy"), (0, 1, 0, 1))
    rc, _, err, _ = run_bounded(["render", str(tmp_path / "t.fx"), "--max-texture-bytes", "lots"], str(tmp_path))
    assert rc == 2 and "--max-texture-bytes" in err and "'lots' is not a byte count" in err, err


def test_byte_count_spellings():
    import argparse

    from fxc.app.cli import _byte_count
    assert _byte_count("1") == 1 and _byte_count("512K") == 512 << 10 and _byte_count("2g") == 2 << 30
    assert _byte_count("512MiB") == _byte_count("512MB") == _byte_count("512M") == 512 << 20
    for bad in ("", "0", "-1", "1.5G", "G", "1X", "1 G B"):
        with pytest.raises(argparse.ArgumentTypeError):
            _byte_count(bad)


# ----------------------------------------------------------------------------- in process
def test_load_texture_checks_the_header_against_the_budget(tmp_path):
    from fxc.runtime.texdata import chain_texels
    p = tmp_path / "a.png"
    save_png(str(p), np.ones((64, 64, 4)))
    need = chain_texels("2d", (64, 64)) * 16  # 87376 bytes: 64 KiB of level 0 and its chain
    assert load_texture(str(p), max_bytes=need).size == (64, 64)
    with pytest.raises(ImageError) as ei:
        load_texture(str(p), max_bytes=need - 1)
    assert str(ei.value) == (f"{p}: would decode to 64x64 RGBA8 PNG = 64 KiB as float32 RGBA (85.3 KiB with mips), "
                             "over the texture memory budget of 85.3 KiB (--max-texture-bytes, Runtime(max_texture_bytes=))")
    # the other readers: 16-bit PNG, Radiance HDR, DDS
    p16 = tmp_path / "b.png"
    p16.write_bytes(png_of_zeros(64, 64, 16, 6))
    with pytest.raises(ImageError, match="64x64 16-bit PNG = 64 KiB"):
        load_texture(str(p16), max_bytes=need - 1)
    hdr = tmp_path / "c.hdr"
    hdr.write_bytes(b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 64 +X 64\n" + b"\0" * 16)
    with pytest.raises(ImageError, match="64x64 Radiance RGBE = 64 KiB"):
        load_texture(str(hdr), max_bytes=need - 1)
    dds = tmp_path / "d.dds"
    dds.write_bytes(dds_header(64, 64))
    with pytest.raises(ImageError, match="64x64 DDS DXT1 .BC1. = 64 KiB"):
        load_texture(str(dds), max_bytes=need - 1)


def test_default_budget_takes_the_largest_d3d9_textures():
    """8192x8192 with its chain (1.33 GiB as float32 RGBA) is in; 16000x16000 is out."""
    from fxc.runtime.texdata import DEFAULT_MAX_TEXTURE_BYTES, chain_texels
    assert DEFAULT_MAX_TEXTURE_BYTES == 2 << 30
    assert chain_texels("2d", (8192, 8192)) * 16 <= DEFAULT_MAX_TEXTURE_BYTES
    assert chain_texels("cube", (4096, 4096)) * 16 <= DEFAULT_MAX_TEXTURE_BYTES
    assert chain_texels("2d", (16000, 16000), mips=False) * 16 > DEFAULT_MAX_TEXTURE_BYTES


def test_pillow_bomb_warning_never_leaks(tmp_path):
    """A header over Pillow's own pixel limit: fxc's message (the sizes), no Pillow warning."""
    p = tmp_path / "bomb.png"
    p.write_bytes(png_of_zeros(20000, 20000))
    with warnings.catch_warnings(record=True) as seen:
        warnings.simplefilter("always")
        with pytest.raises(ImageError) as ei:
            load_texture(str(p))
    assert str(ei.value) == f"{p}: image is 20000x20000, over the limit of 16384 texels a side"
    assert not seen, [str(w.message) for w in seen]


def test_8bit_upload_keeps_values_and_shares_the_loaded_array():
    """The upload converts a band at a time; an 8-bit image stays RGBA8 with its values, and
    the record of what GL holds is the loaded array itself (no second float32 copy)."""
    from fxc.runtime.texdata import TextureData
    rt = gl_runtime(size=(4, 4))
    try:
        codes = np.arange(32 * 32 * 4, dtype=np.uint32).reshape(32, 32, 4) % 256
        img = codes.astype(np.float32) / np.float32(255)
        with rt.bound():
            t = rt.upload_texture(TextureData("2d", [img]), "x", True)
            assert t.fmt.name == "A8R8G8B8" and t.data.levels[0] is img
            assert np.array_equal(np.frombuffer(t.tex.read(), np.uint8).reshape(32, 32, 4), codes)
            half = img.copy()
            half[0, 0, 0] = 0.5  # not k / 255: float32
            t2 = rt.upload_texture(TextureData("2d", [half]), "y", False)
            assert t2.fmt.name == "A32B32G32R32F" and np.array_equal(t2.data.levels[0], half)
            t.release(rt.gl)
            t2.release(rt.gl)
    finally:
        rt.release()


@pytest.fixture(scope="module")
def small_rt():
    r = gl_runtime(size=(8, 8), max_texture_bytes=256 << 10)
    yield r
    r.release()


def test_runtime_budget_for_targets(small_rt, tmp_path):
    """256 KiB budget: a 256x256 RGBA8 target (256 KiB) is in, 257x256 out (FX4005 at the
    texture); a 128x128 RGBA32F with mips (341 KiB) is out."""
    import fxc
    from fxc.diagnostics import FxError

    def render(w, h, fmt, mips=""):
        fx = tmp_path / "t.fx"
        fx.write_text(TARGET_FX.format(w=w, h=h, fmt=fmt).replace(">;", f"{mips}>;", 1))
        eff = fxc.load(str(fx))
        try:
            return small_rt.render(eff, mesh="quad")
        finally:
            small_rt.release_effect(eff)

    render(256, 256, "A8R8G8B8")
    with pytest.raises(FxError) as ei:
        render(257, 256, "A8R8G8B8")
    d = ei.value.diagnostics[0]
    assert d.code == "FX4005" and d.loc.line_col == (1, 9)
    assert d.message == ("render target 'Big' would be 257x256 A8R8G8B8 = 257 KiB, over the texture memory "
                         "budget of 256 KiB (--max-texture-bytes, Runtime(max_texture_bytes=))")
    with pytest.raises(FxError, match=r"128x128 A32B32G32R32F = 341 KiB with mips"):
        render(128, 128, "A32B32G32R32F", " int MipLevels = 0; ")


def test_effect_total_is_twice_the_budget(small_rt, tmp_path):
    """Three 192 KiB targets against a 256 KiB budget: the third takes the effect past 512 KiB."""
    import fxc
    from fxc.diagnostics import FxError
    decl = "".join(f'texture T{i} : RENDERCOLORTARGET < int Width = 256; int Height = 192; >;\n' for i in range(3))
    fx = tmp_path / "t.fx"
    fx.write_text(decl + """float4 VS(float4 p : POSITION) : POSITION { return p; }
float4 PS() : COLOR { return 1; }
technique T < string Script = "RenderColorTarget0=T0; Pass=P; RenderColorTarget0=T1; Pass=P; RenderColorTarget0=T2; Pass=P;"; > {
    pass P < string Script = "Draw=Buffer;"; > { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); } }
""")
    eff = fxc.load(str(fx))
    with pytest.raises(FxError) as ei:
        small_rt.render(eff, mesh="quad")
    small_rt.release_effect(eff)
    d = ei.value.diagnostics[0]
    assert d.code == "FX4005" and d.loc.line_col == (3, 9), str(d)
    assert d.message == ("render target 'T2' (256x192 A8R8G8B8, 192 KiB) would take the textures and targets of "
                         "this effect over 512 KiB (twice the texture memory budget, --max-texture-bytes, "
                         "Runtime(max_texture_bytes=))")


TWO_TEXTURES_FX = """texture Big : RENDERCOLORTARGET < int Width = 256; int Height = 256; >;
texture TexA < string ResourceName = "a.png"; >;
texture TexB < string ResourceName = "a.png"; >;
sampler2D SampA = sampler_state { texture = <TexA>; MinFilter = Point; MagFilter = Point; };
sampler2D SampB = sampler_state { texture = <TexB>; MinFilter = Point; MagFilter = Point; };
float4 VS(float4 p : POSITION, float2 uv : TEXCOORD0, out float2 o : TEXCOORD0) : POSITION { o = uv; return p; }
float4 PS(float2 uv : TEXCOORD0) : COLOR0 { return tex2D(SampA, uv) * tex2D(SampB, uv); }
technique T < string Script = "RenderColorTarget0=Big; Pass=P; RenderColorTarget0=; Pass=P;"; > {
    pass P < string Script = "Draw=Buffer;"; > { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); } }
"""


def test_runtime_budget_for_files_counts_the_effect_total(small_rt, tmp_path):
    """A 96x96 PNG takes 192 KiB (float32 RGBA with mips): under the 256 KiB budget.  Next to
    a 256 KiB target, the effect's second such texture would take it past 512 KiB: refused,
    from the header, by what is left."""
    import fxc
    save_png(str(tmp_path / "a.png"), np.ones((96, 96, 4)))
    fx = tmp_path / "t.fx"
    fx.write_text(TEX_FX.format(name="a.png"))
    eff = fxc.load(str(fx))
    frame = small_rt.render(eff, mesh="quad")
    small_rt.release_effect(eff)
    assert not frame.placeholders and np.allclose(np.asarray(frame), 1)
    fx.write_text(TWO_TEXTURES_FX)
    eff = fxc.load(str(fx))
    frame = small_rt.render(eff, mesh="quad")
    small_rt.release_effect(eff)
    msgs = [d.message for d in frame.diagnostics if d.code == "FX4002"]
    assert len(msgs) == 1 and len(frame.placeholders) == 1, msgs
    assert ("would decode to 96x96 RGBA8 PNG = 144 KiB as float32 RGBA (192 KiB with mips), over the 64 KiB "
            "left to this effect (its textures and targets together: 512 KiB, twice the texture memory budget)") in msgs[0], msgs


def test_runtime_budget_argument():
    import fxc
    from fxc.diagnostics import FxError
    with pytest.raises(TypeError, match="max_texture_bytes must be a whole number of bytes"):
        fxc.Runtime(max_texture_bytes="2G")
    with pytest.raises(ValueError, match="max_texture_bytes must be positive") as ei:
        fxc.Runtime(max_texture_bytes=0)
    assert isinstance(ei.value, FxError) and ei.value.diagnostics[0].code == "FX4006"
