"""The library's texture-shader effects (tests/in/library/tx_*.fx): every texel of every mip
level of each generated texture against a float64 numpy transcription of the same HLSL
function, evaluated at D3DX's texel centres and stored as A8R8G8B8 (D3DX's rounding).

The fxc side is the runtime's own fill (the levels it uploads), which computes in D3DX's
float32 arithmetic (test_texture_shaders.py reads uploaded levels back through GL).  Tolerance: float32 rounding
(~6e-8 relative per operation) moves a value across an 8-bit rounding step only where it lies
that close to one, so every code is within 1/255 of numpy's and at most 1% of a chain's values
differ at all (a value exactly on a step, like 0.7 * 255 = 178.5, is the typical case).  `noise` is fxc's Perlin noise (`perlin_noise`, tested against a scalar transcription
in test_texture_shaders.py).
"""
from __future__ import annotations

import numpy as np
import pytest

from conftest import ROOT, gl_runtime

LIB = ROOT / "tests" / "in" / "library"


def effect(name):
    import fxc
    return fxc.load(str(LIB / name))


def levels_of(eff, texture, values=None):
    from fxc.back.reference import compile_texture_shader_reference
    from fxc.runtime import formats as F
    from fxc.runtime import texture_fill as TF
    ts = next(t for t in eff.textures if t.name == texture).texture_shader
    ref = compile_texture_shader_reference(eff, ts)
    assert ref is not None
    return ts, TF.store_levels(TF.fill(ref, ts, values or {}), F.lookup("A8R8G8B8"))


def grid(w, h):
    """Pos (u, v) and PSize of every texel centre, (h, w) arrays, row 0 at the top."""
    v, u = np.meshgrid((np.arange(h) + 0.5) / h, (np.arange(w) + 0.5) / w, indexing="ij")
    return u, v, 1.0 / w, 1.0 / h


def unorm8(v):
    return np.floor(np.clip(np.nan_to_num(v, nan=0.0), 0, 1) * 255 + 0.5) / 255


def agree(got: list, want: list):
    """Every 8-bit code within 1 of numpy's, and equal on all but 1% of the chain's values (the
    float32 arithmetic rounds differently where a value sits on a rounding step)."""
    diffs = [np.abs(g - w).ravel() for g, w in zip(got, want)]
    assert len(got) == len(want) and all(g.shape == w.shape for g, w in zip(got, want))
    d = np.concatenate(diffs)
    assert d.max() <= 1 / 255 + 1e-6, [float(x.max()) for x in diffs]  # 1e-6: k / 255 held in float32
    assert (d > 1e-6).mean() <= 0.01, (d > 1e-6).mean()


def check_levels(got, want_fn, sizes):
    assert [g.shape[:2] for g in got] == [(h, w) for w, h in sizes]
    agree(got, [unorm8(want_fn(*grid(w, h))) for w, h in sizes])


def rgba(r, g, b, a=1.0):
    return np.stack(np.broadcast_arrays(r, g, b, a), axis=-1)


def chain(w, h):
    out = [(w, h)]
    while out[-1] != (1, 1):
        out.append((max(1, out[-1][0] // 2), max(1, out[-1][1] // 2)))
    return out


def smoothstep(a, b, x):
    t = np.clip((x - a) / (b - a), 0, 1)
    return t * t * (3 - 2 * t)


# ---------------------------------------------------------------------------- tx_stripes.fx
def stripes(balance):
    def integral(x):
        return np.floor(x) * balance + np.minimum(x - np.floor(x), balance)

    def f(u, v, sx, sy):
        on = (integral(u + 0.5 * sx) - integral(u - 0.5 * sx)) / sx
        return rgba(on, on, on)
    return f


def test_stripes_texels():
    ts, got = levels_of(effect("tx_stripes.fx"), "gStripeTex")
    assert (ts.width, ts.height, ts.levels, ts.reads) == (64, 4, 7, ["gBalance"])
    check_levels(got, stripes(0.35), chain(64, 4))
    # each level is the exact box filter of the wave over its texels: the coarsest is the duty
    assert abs(got[-1][0, 0, 0] - unorm8(0.35)) < 1e-12
    _, other = levels_of(effect("tx_stripes.fx"), "gStripeTex", {"gBalance": np.array([0.7])})
    check_levels(other, stripes(0.7), chain(64, 4))


def test_stripes_levels_as_the_runtime_uploads_them():
    eff = effect("tx_stripes.fx")
    rt = gl_runtime(size=(32, 32))
    try:
        frame = rt.render(eff, mesh="sphere")
        assert not frame.diagnostics and not frame.placeholders
        t = rt._state(eff).textures["gStripeTex"]
        held = [np.asarray(a, np.float64) for a in t.data.levels]
        assert t.tex_kind == "2d" and t.level_count == 7
    finally:
        rt.release()
    check_levels(held, stripes(0.35), chain(64, 4))


# ---------------------------------------------------------------------------- tx_noise_marble.fx
def test_noise_marble_texels():
    from fxc.back.reference_intrinsics import perlin_noise

    def f(u, v, sx, sy, scale=6.0):
        t = np.zeros_like(u)
        amp = 0.5
        p = np.stack([u, v], axis=-1) * scale
        for _ in range(4):
            t += amp * np.abs(perlin_noise(p.reshape(-1, 2)).reshape(u.shape))
            p = p * 2
            amp *= 0.5
        return rgba(t, t, t)

    ts, got = levels_of(effect("tx_noise_marble.fx"), "gTurbulenceTex")
    assert (ts.width, ts.height, ts.levels, ts.reads) == (64, 64, 7, ["gNoiseScale"])
    check_levels(got, f, chain(64, 64))
    assert got[0][..., 0].std() > 0.03  # not flat: real noise


# ---------------------------------------------------------------------------- tx_color_curve.fx
def test_color_curve_texels():
    def f(u, v, sx, sy, contrast=0.8, warmth=0.6):
        x = (u - 0.5 * sx) / (1 - sx)
        s = x + (x * x * (3 - 2 * x) - x) * contrast
        gamma = (1 - 0.35 * warmth, 1.0, 1 + 0.35 * warmth)
        return rgba(s ** gamma[0], s ** gamma[1], s ** gamma[2])

    ts, got = levels_of(effect("tx_color_curve.fx"), "gCurveTex")
    assert (ts.width, ts.height, ts.levels, ts.reads) == (256, 1, 1, ["gContrast", "gWarmth"])
    check_levels(got, f, [(256, 1)])
    assert got[0][0, 0, 0] == 0.0 and got[0][0, -1, 0] == 1.0  # the table's ends are exact


# ---------------------------------------------------------------------------- tx_halftone.fx
def test_halftone_texels():
    def f(u, v, sx, sy, softness=0.25):
        r2 = (u - 0.5) ** 2 + (v - 0.5) ** 2
        covered = np.minimum(np.pi * r2, 1.0)
        t = covered + (np.sqrt(r2 * 2) - covered) * softness
        return rgba(t, t, t)

    ts, got = levels_of(effect("tx_halftone.fx"), "gDotTex")
    assert (ts.width, ts.height, ts.levels, ts.reads) == (32, 32, 6, ["gDotSoftness"])
    check_levels(got, f, chain(32, 32))


# ---------------------------------------------------------------------------- tx_spot_cookie.fx
def test_spot_cookie_texels():
    def coverage(x, w, lo, hi):
        return (np.clip(x + 0.5 * w, lo, hi) - np.clip(x - 0.5 * w, lo, hi)) / w

    def f(u, v, sx, sy, bar=0.06, edge=0.08):
        dx, dy = u * 2 - 1, v * 2 - 1
        r = np.sqrt(dx * dx + dy * dy)
        w = max(edge, sx * 2)
        disc = 1 - smoothstep(1 - w, 1, r)
        bars = np.maximum(coverage(dx, sx * 2, -bar, bar), coverage(dy, sy * 2, -bar, bar))
        light = disc * (1 - bars)
        return rgba(light, light, light)

    ts, got = levels_of(effect("tx_spot_cookie.fx"), "gCookieTex")
    assert (ts.width, ts.height, ts.levels, ts.reads) == (64, 64, 7, ["gBarWidth", "gEdge"])
    check_levels(got, f, chain(64, 64))


@pytest.mark.parametrize("name", ["tx_stripes.fx", "tx_noise_marble.fx", "tx_color_curve.fx", "tx_halftone.fx",
                                  "tx_spot_cookie.fx", "tx_cube_sky.fx", "tx_volume_wood.fx"])
def test_library_texture_shader_functions_stay_out_of_the_glsl(name):
    from fxc.back.glsl import compile_effect
    eff = effect(name)
    (ts,) = [t.texture_shader for t in eff.textures if t.texture_shader is not None]
    for pp in compile_effect(eff).values():
        assert ts.function not in pp.fragment and ts.function not in pp.vertex
        assert any(ts.function in f for f in pp.report["texture_shader_functions"])


# ---------------------------------------------------------------------------- tx_cube_sky.fx
D3D_FACES = [lambda u, v: (1 + 0 * u, -v, -u), lambda u, v: (-1 + 0 * u, -v, u), lambda u, v: (u, 1 + 0 * u, v),
             lambda u, v: (u, -1 + 0 * u, -v), lambda u, v: (u, -v, 1 + 0 * u), lambda u, v: (-u, -v, -1 + 0 * u)]


def test_cube_sky_texels():
    zenith, horizon, ground = np.array([0.15, 0.35, 0.85]), np.array([0.85, 0.9, 1.0]), np.array([0.45, 0.3, 0.2])
    sun = np.array([-0.4, 0.6, -0.7]) / np.linalg.norm([-0.4, 0.6, -0.7])

    def sky(pos):
        d = pos / np.linalg.norm(pos, axis=-1, keepdims=True)
        y = d[..., 1:2]
        c_sky = horizon + (zenith - horizon) * np.clip(y, 0, 1) ** 0.6
        c_sky = c_sky + smoothstep(0.985, 0.995, d @ sun)[..., None] * np.array([1.0, 0.9, 0.6])
        g = d[..., [0, 2]] / np.maximum(-y, 1e-3)
        f = np.abs(g - np.floor(g) - 0.5)
        grout = smoothstep(0.44, 0.48, np.maximum(f[..., 0], f[..., 1]))[..., None]
        c_ground = ground * (1 - 0.6 * grout)
        below = horizon * 0.8 + (c_ground - horizon * 0.8) * np.clip(-y * 6, 0, 1)
        c = np.where(y >= 0, c_sky, below)
        return np.concatenate([np.clip(c, 0, 1), np.ones_like(y)], axis=-1)

    ts, got = levels_of(effect("tx_cube_sky.fx"), "gSkyCube")
    assert (ts.kind, ts.width, ts.levels, ts.reads) == ("cube", 64, 7, ["gGround", "gHorizon", "gSunDir", "gZenith"])
    want = []
    for lv in got:
        s = lv.shape[1]
        c = (np.arange(s) + 0.5) / s * 2 - 1
        v, u = np.meshgrid(c, c, indexing="ij")
        want.append(unorm8(np.stack([sky(np.stack(D3D_FACES[f](u, v), axis=-1)) for f in range(6)])))
    agree(got, want)
    top, bottom = got[0][2], got[0][3]  # +Y is sky, -Y is the tiled ground
    assert top[..., 2].mean() > 0.7 and bottom[..., 0].mean() < 0.5


# ---------------------------------------------------------------------------- tx_volume_wood.fx
def test_volume_wood_texels():
    from fxc.back.reference_intrinsics import perlin_noise

    def volume(d, h, w, scale=3.0):
        z, y, x = np.meshgrid((np.arange(d) + 0.5) / d, (np.arange(h) + 0.5) / h, (np.arange(w) + 0.5) / w,
                              indexing="ij")
        p = np.stack([x, y, z], axis=-1).reshape(-1, 3) * scale
        n = np.zeros((p.shape[0], 4))
        i = 1
        while i < 8:
            for ch, off in enumerate((0.0, 1.7, 3.1, 5.3)):
                n[:, ch] += perlin_noise((p + off) * i) / i
            i += i
        return (n * 0.5 + 0.5).reshape(d, h, w, 4)

    ts, got = levels_of(effect("tx_volume_wood.fx"), "gNoiseVolume")
    assert (ts.kind, ts.width, ts.height, ts.depth, ts.levels) == ("3d", 16, 16, 16, 5)
    agree(got, [unorm8(volume(*lv.shape[:3])) for lv in got])
    assert got[0].std() > 0.05
