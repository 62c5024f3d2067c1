"""The paper's texture effects (EFFECTS.md sections 5 and 5.1): effects/texture.fx (Point /
Linear sampler states, Fig. 10), effects/multitexture.fx (Eq. 6 Terrain, Eq. 5 WeightedSum),
effects/procedural.fx (the square wave of Fig. 13 and its box-filtered variant), and the
texture assets tools/make_assets.py generates into effects/media/.

Every technique is rendered on the screen-aligned quad (`quad_params`: identity matrices) with
small known textures, and compared per pixel with a float64 numpy transcription of the
formula at the quad's analytic inputs (`quad_inputs`; vs_2_0 / vs_3_0 put the D3D9 pixel centre
at uv = (i / W, j / H)).  Target sizes are odd (61 x 47, 97 x 5) so that u * texture width and
u * freq land on texel / stripe edges only where the test says so.
"""
from __future__ import annotations

import importlib.util
import os

import numpy as np
import pytest

from effects_util import EFFECTS, ROOT, assert_close, load, quad_inputs, quad_params, rgba8, runtime, sample

MEDIA = os.path.join(EFFECTS, "media")
W, H = 61, 47
EPS8 = 1.0 / 255.0


@pytest.fixture(scope="module")
def rt32():
    r = runtime(size=(W, H), format="rgba32f")
    yield r
    r.release()


@pytest.fixture(scope="module")
def rt8():
    r = runtime(size=(W, H), format="rgba8")
    yield r
    r.release()


def _float_tex(seed, h, w):
    """Texel values that are not k/255, so the runtime uploads a 32-bit float texture (exact
    bilinear weights on llvmpipe: errors ~1e-6)."""
    return (np.random.RandomState(seed).random_sample((h, w, 4)) * 0.9 + 0.05 + 1e-4).astype(np.float32)


def _linear_tol(rt) -> float:
    """Tolerance for linearly filtered float textures on a 32F target: llvmpipe computes the
    bilinear weights in float (measured errors ~1e-6), so 1e-5; GPU texture units may round the
    weights to 8 bits (D3D10's minimum subtexel precision): up to 1/512 of a texel step per lerp,
    hence 2/255 there."""
    renderer = str(rt.ctx.info.get("GL_RENDERER", "")).lower()
    return 1e-5 if "llvmpipe" in renderer or "softpipe" in renderer else 2 * EPS8


def _byte_tex(seed, h, w):
    """k/255 texel values: uploaded as an 8-bit (A8R8G8B8) texture."""
    return (np.random.RandomState(seed).randint(0, 256, (h, w, 4)) / 255.0).astype(np.float32)


def _render(rt, eff, tech, **kw):
    frame = rt.render(eff, tech, params={**quad_params(eff), **kw.pop("params", {})}, mesh="quad", **kw)
    assert not [d for d in frame.diagnostics if "FX4002" in str(d)], [str(d) for d in frame.diagnostics]
    return np.asarray(frame, np.float64)


# --------------------------------------------------------------------------------------------
# shared: every shipped effect here is a well-formed object effect
# --------------------------------------------------------------------------------------------

@pytest.mark.parametrize("name,techs", [("texture.fx", ["Point", "Linear"]),
                                        ("multitexture.fx", ["Terrain", "WeightedSum"]),
                                        ("procedural.fx", ["SquareWave", "SquareWaveFiltered"])])
def test_effect_model(name, techs):
    eff = load(name)
    assert [t.name for t in eff.techniques] == techs
    sg = eff.standards_global
    assert sg.script_class == "object" and sg.script_order == "standard"
    assert eff.parameter("Script").annotation("Script") == f"Technique={techs[0]};"
    assert eff.by_semantic("WorldViewProjection") is not None
    for p in eff.parameters:
        if p.type == "float" and p.semantic is None:   # the tweakables
            for a in ("UIName", "UIMin", "UIMax", "UIWidget"):
                assert p.annotation(a) is not None, f"{name}: {p.name} lacks {a}"
            assert p.annotation("UIMin") <= p.default <= p.annotation("UIMax")
    for t in eff.textures:
        assert t.resource_name and os.path.exists(os.path.join(EFFECTS, str(t.resource_name)))


# --------------------------------------------------------------------------------------------
# texture.fx: Point vs Linear (Fig. 10)
# --------------------------------------------------------------------------------------------

def test_point_and_linear_float_texture(rt32):
    eff = load("texture.fx")
    q = quad_inputs(W, H)
    tex = _float_tex(1, 6, 8)     # magnified 61/8 x 47/6: mip level 0, the Mag filter decides
    want_point = sample(tex, q["u"], q["v"], "point", "wrap")
    want_linear = sample(tex, q["u"], q["v"], "linear", "wrap")
    assert np.abs(want_point - want_linear).max() > 0.2   # the two references tell the filters apart
    got = _render(rt32, eff, "Point", textures={"tex1": tex})
    # point sampling jumps at texel edges: u * 8 and v * 6 are whole numbers only in row / column 0
    # (61 and 47 are prime), where float32 interpolation may land on either side
    assert_close(got[1:, 1:], want_point[1:, 1:], 1e-6, "Point")
    got = _render(rt32, eff, "Linear", textures={"tex1": tex})
    assert_close(got, want_linear, _linear_tol(rt32), "Linear")   # continuous: every pixel


def test_point_and_linear_8bit_texture(rt8):
    eff = load("texture.fx")
    q = quad_inputs(W, H)
    tex = _byte_tex(2, 5, 7)
    got = _render(rt8, eff, "Point", textures={"tex1": tex})
    assert_close(got[1:, 1:], rgba8(sample(tex, q["u"], q["v"], "point", "wrap"))[1:, 1:], EPS8 * 0.01, "Point")
    got = _render(rt8, eff, "Linear", textures={"tex1": tex})
    # 1/255 for the RGBA8 output, plus 1/255: llvmpipe filters 8-bit textures at 8-bit
    # precision (which D3D10+ allows)
    assert_close(got, sample(tex, q["u"], q["v"], "linear", "wrap"), 2 * EPS8, "Linear")


def test_default_checker_point_sampled(rt8):
    """No override: the ResourceName media/checker.png, minified 256 -> 61 x 47 with
    MipFilter = None, so the nearest level-0 texel (exact)."""
    from fxc.runtime.images import load_image
    eff = load("texture.fx")
    q = quad_inputs(W, H)
    img = load_image(os.path.join(MEDIA, "checker.png"))
    got = _render(rt8, eff, "Point")
    want = sample(img, q["u"], q["v"], "point", "wrap")
    assert_close(got[1:, 1:], want[1:, 1:], 1e-6, "Point on checker.png")
    assert 0.3 < want[..., 0].mean() < 0.7


# --------------------------------------------------------------------------------------------
# multitexture.fx: Eq. 6 and Eq. 5
# --------------------------------------------------------------------------------------------

def _three_textures():
    t1, t2, t3 = _float_tex(3, 6, 8), _float_tex(4, 5, 7), _float_tex(5, 7, 4)
    t2[..., 3] = np.where(np.arange(7)[None, :] % 3 == 0, 0.0, t2[..., 3])  # some alpha 0 texels
    t3[..., 3] = np.where(np.arange(7)[:, None] % 2 == 0, 1.0 - 1e-4, t3[..., 3])  # some ~opaque
    return t1, t2, t3


def test_terrain_eq6(rt32):
    eff = load("multitexture.fx")
    q = quad_inputs(W, H)
    t1, t2, t3 = _three_textures()
    s1, s2, s3 = (sample(t, q["u"], q["v"], "linear", "wrap") for t in (t1, t2, t3))
    r = s1 + (s2 - s1) * s2[..., 3:]        # lerp(t1, t2, t2.a)
    r = r + (s3 - r) * s3[..., 3:]          # lerp(r, t3, t3.a)
    want = np.concatenate([r[..., :3], s1[..., 3:]], axis=-1)
    got = _render(rt32, eff, "Terrain", textures={"tex1": t1, "tex2": t2, "tex3": t3})
    assert_close(got, want, _linear_tol(rt32), "Terrain")
    # the order of the recurrence matters: compositing t3 first, then t2, is far off
    r2 = s1 + (s3 - s1) * s3[..., 3:]
    r2 = r2 + (s2 - r2) * s2[..., 3:]
    assert np.abs(r2[..., :3] - want[..., :3]).max() > 0.1


@pytest.mark.parametrize("weights", [None, (0.2, 0.5, 0.3), (1.0, 0.0, 0.0)])
def test_weighted_sum_eq5(rt32, weights):
    eff = load("multitexture.fx")
    defaults = tuple(eff.parameter(n).default for n in ("alpha1", "alpha2", "alpha3"))
    assert abs(sum(defaults) - 1.0) < 1e-9 and min(defaults) > 0
    a = defaults if weights is None else weights
    q = quad_inputs(W, H)
    t1, t2, t3 = _three_textures()
    s1, s2, s3 = (sample(t, q["u"], q["v"], "linear", "wrap") for t in (t1, t2, t3))
    want = np.concatenate([a[0] * s1[..., :3] + a[1] * s2[..., :3] + a[2] * s3[..., :3], s1[..., 3:]], axis=-1)
    params = {} if weights is None else dict(zip(("alpha1", "alpha2", "alpha3"), weights))
    got = _render(rt32, eff, "WeightedSum", params=params, textures={"tex1": t1, "tex2": t2, "tex3": t3})
    assert_close(got, want, _linear_tol(rt32), f"WeightedSum {a}")


def test_terrain_with_shipped_media(rt8):
    """The shipped textures: they load (no FX4002, alpha 1 from terrain.png), and an 8 x 6-texel
    window of each, magnified onto the quad, composites per Eq. 6.  Tolerance: 1/255 for the
    RGBA8 output plus 3/255: llvmpipe filters 8-bit textures at 8-bit precision (D3D10+ allows
    it), up to 1/255 per texture, and an error e in t1, t2, t3 and their alphas grows to 3e
    through the two lerps."""
    from fxc.runtime.images import load_image
    eff = load("multitexture.fx")
    frame = rt8.render(eff, "Terrain", params=quad_params(eff), mesh="quad")
    assert not [d for d in frame.diagnostics if "FX4002" in str(d)], [str(d) for d in frame.diagnostics]
    assert np.isfinite(frame).all() and frame[..., 3].min() == 1.0
    full = [load_image(os.path.join(MEDIA, n)) for n in ("terrain.png", "road.png", "mask.png")]
    # a window where both the road's and the area's edges pass
    crops = [np.ascontiguousarray(t[50:56, 128:136]) for t in full]
    assert all(c[..., 3].max() - c[..., 3].min() > 0.7 for c in crops[1:])
    q = quad_inputs(W, H)
    s1, s2, s3 = (sample(t, q["u"], q["v"], "linear", "wrap") for t in crops)
    r = s1 + (s2 - s1) * s2[..., 3:]
    r = r + (s3 - r) * s3[..., 3:]
    got = _render(rt8, eff, "Terrain", textures=dict(zip(("tex1", "tex2", "tex3"), crops)))
    assert_close(got[..., :3], r[..., :3], 4 * EPS8, "Terrain on the media")


# --------------------------------------------------------------------------------------------
# procedural.fx: the square wave (Fig. 12, 13)
# --------------------------------------------------------------------------------------------

SW, SH = 97, 5


@pytest.fixture(scope="module")
def rt_wave():
    r = runtime(size=(SW, SH), format="rgba32f")
    yield r
    r.release()


def _square_wave(u, freq):
    """The paper's shader in float64: step(fmod(u * freq, 1), 0.5); np.fmod truncates like HLSL."""
    r = np.fmod(u * freq, 1.0)
    return (0.5 >= r).astype(np.float64)


@pytest.mark.parametrize("freq", [1, 5, 15, 30])
def test_square_wave_exact(rt_wave, freq):
    eff = load("procedural.fx")
    u = quad_inputs(SW, SH)["u"]
    got = _render(rt_wave, eff, "SquareWave", params={"freq": freq})
    want = _square_wave(u, freq)
    r = np.fmod(u * freq, 1.0)
    # step jumps at r = 0.5 and where r wraps (r = 0 / 1): leave out pixels within 1e-4 of an
    # edge (with W = 97 prime, u * freq = i * freq / 97 is a multiple of 0.5 only at i = 0)
    far = np.minimum(np.abs(r - 0.5), np.minimum(r, 1.0 - r)) > 1e-4
    assert far.mean() > 0.98
    assert np.all(got[..., 0][far] == want[far]), f"freq {freq}"
    assert np.all(got[..., 0] == got[..., 1]) and np.all(got[..., 0] == got[..., 2])
    assert np.all(got[..., 3] == 1.0)
    assert set(np.unique(got[..., :3])) <= {0.0, 1.0}
    # freq stripe pairs: white -> black at u = (k + 0.5) / freq, k = 0 .. freq - 1 (all < 96/97)
    row = got[0, :, 0]
    assert int(np.sum((row[1:] == 0) & (row[:-1] == 1))) == freq


def test_square_wave_default_freq():
    assert load("procedural.fx").parameter("freq").default == 5.0


def test_fmod_truncates_toward_zero(rt_wave):
    """HLSL fmod(x, 1) keeps x's sign: fmod(-0.25, 1) = -0.25 and step(-0.25, 0.5) = 1, so a
    negative freq gives an all-white wave; GLSL's floored mod (0.75 -> 0) would give stripes."""
    eff = load("procedural.fx")
    u = quad_inputs(SW, SH)["u"]
    got = _render(rt_wave, eff, "SquareWave", params={"freq": -5})
    assert np.all(got[..., :3] == 1.0)
    assert np.all(_square_wave(u, -5) == 1.0)
    floored = (0.5 >= np.mod(u * -5, 1.0)).astype(float)
    assert (floored == 0).mean() > 0.4      # the floored-mod reading is really different
    assert np.fmod(-0.25, 1.0) == -0.25 and np.mod(-0.25, 1.0) == 0.75


def _wave_integral(t):
    """S(t) = integral_0^t q(s) ds of the periodic wave q(s) = step(frac(s), 0.5)."""
    t = np.asarray(t, np.float64)
    return 0.5 * np.floor(t) + np.minimum(t - np.floor(t), 0.5)


def _box_filtered(u, freq, w):
    x = u * freq
    return (_wave_integral(x + w / 2) - _wave_integral(x - w / 2)) / w


def test_wave_integral_reference():
    # S is the integral of the wave: check it against a fine Riemann sum (the test's own formula)
    t = np.linspace(-2.3, 7.9, 40001)
    q = (0.5 >= np.mod(t, 1.0)).astype(float)
    num = np.concatenate([[0], np.cumsum((q[1:] + q[:-1]) / 2 * np.diff(t))])
    num -= np.interp(0.0, t, num)
    assert np.abs(num - _wave_integral(t)).max() < 1e-3


@pytest.mark.parametrize("freq", [1, 5, 15, 30, 45, -5])
def test_square_wave_filtered_box(rt_wave, freq):
    """r = (S(x + w/2) - S(x - w/2)) / w with x = u * freq, w = fwidth(x) = |freq| / W on the
    quad (x varies along u only); the periodic wave also for x < 0 (freq -5).  32F target; float32 arithmetic in x (<= 45), divided by w
    (>= 1/97): errors ~1e-5, hence 5e-5."""
    eff = load("procedural.fx")
    u = quad_inputs(SW, SH)["u"]
    got = _render(rt_wave, eff, "SquareWaveFiltered", params={"freq": freq})
    want = _box_filtered(u, freq, abs(freq) / SW)
    assert_close(got[..., 0], want, 5e-5, f"filtered, freq {freq}")
    assert np.all(got[..., 0] == got[..., 2]) and np.all(got[..., 3] == 1.0)
    if freq >= 5:   # the box average differs from the point-sampled wave somewhere
        assert np.abs(want - _square_wave(u, freq)).max() > 0.2


def test_square_wave_filtered_matches_unfiltered_when_magnified():
    """A footprint much smaller than a stripe: the box filter is the wave except at the edges."""
    rt = runtime(size=(400, 2), format="rgba32f")
    try:
        eff = load("procedural.fx")
        u = quad_inputs(400, 2)["u"]
        got = _render(rt, eff, "SquareWaveFiltered", params={"freq": 2})
        want = _box_filtered(u, 2, 2 / 400)
        assert_close(got[..., 0], want, 5e-5, "filtered, freq 2")
        edge = np.abs(want - _square_wave(u, 2)) > 1e-9
        assert 0 < edge[0].sum() <= 8        # only pixels straddling the 4 edges differ
    finally:
        rt.release()


def test_filtered_has_far_less_aliasing(rt_wave):
    """freq 30 on a 32-pixel target (Fig. 13's highest frequency, small): the wave's Fourier
    components are DC and the odd multiples of 30 cycles per image, all above the 16-cycle
    Nyquist limit, so every non-DC component of the rendered row is aliasing (false stripes).
    Its energy: the box-filtered wave has a small fraction of the point-sampled wave's."""
    rt = runtime(size=(32, 2), format="rgba32f")
    try:
        eff = load("procedural.fx")
        energy = {}
        for tech in ("SquareWave", "SquareWaveFiltered"):
            row = _render(rt, eff, tech, params={"freq": 30})[0, :, 0]
            spec = np.abs(np.fft.rfft(row - row.mean())) ** 2
            energy[tech] = spec.sum()
        assert energy["SquareWave"] > 1.0                   # strong false low-frequency stripes
        assert energy["SquareWaveFiltered"] < 0.02 * energy["SquareWave"], energy
    finally:
        rt.release()


# --------------------------------------------------------------------------------------------
# the assets
# --------------------------------------------------------------------------------------------

def _make_assets():
    spec = importlib.util.spec_from_file_location("make_assets", os.path.join(ROOT, "tools", "make_assets.py"))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.fixture(scope="module")
def assets(tmp_path_factory):
    mod = _make_assets()
    out = tmp_path_factory.mktemp("media")
    mod.generate(str(out))
    return mod, out


def _pixels(path):
    from PIL import Image
    with Image.open(path) as im:
        return im.mode, np.asarray(im)


def test_assets_regenerate_pixel_identical(assets):
    # pixels, not bytes: the PNG encoding depends on the zlib/Pillow versions a machine has
    mod, out = assets
    assert sorted(os.listdir(out)) == sorted(mod.NAMES)
    for name in mod.NAMES:
        committed = os.path.join(MEDIA, name)
        assert os.path.exists(committed), f"effects/media/{name} missing: run python tools/make_assets.py"
        m1, p1 = _pixels(committed)
        m2, p2 = _pixels(out / name)
        assert m1 == m2 and np.array_equal(p1, p2), f"{name}: pixels differ from a fresh make_assets run"


def test_asset_contents():
    px = {n: _pixels(os.path.join(MEDIA, n)) for n in
          ("checker.png", "brick.png", "height.png", "normal.png", "terrain.png", "road.png", "mask.png")}
    for name, (_mode, a) in px.items():
        assert a.shape[:2] == (256, 256), name
    assert px["height.png"][0] == "L"
    assert px["terrain.png"][0] == "RGB" and px["brick.png"][0] == "RGB"   # alpha 1 when sampled
    ch = px["checker.png"][1][..., 0].astype(int)
    assert set(np.unique(ch)) == {0, 255}
    y, x = np.mgrid[0:256, 0:256]
    assert np.array_equal(ch == 255, ((x // 8 + y // 8) % 2) == 0)     # 8 x 8-texel squares
    road_a = px["road.png"][1][..., 3]
    assert 0.1 < (road_a == 255).mean() < 0.4 and (road_a == 0).mean() > 0.5
    assert ((road_a > 0) & (road_a < 255)).mean() < 0.03                # only an AA edge between
    mask_a = px["mask.png"][1][..., 3]
    assert (mask_a == 0).mean() > 0.6 and mask_a.max() == 204           # 0.8 inside
    h = px["height.png"][1].astype(float) / 255
    assert h.min() < 0.2 and h.max() > 0.8
    assert np.abs(np.diff(h, axis=1)).max() < 0.25                      # smooth: no cliffs


def test_normal_map_from_height():
    """normal.png = normalize(-s dh/dx, -s dh/dy, 1) * 0.5 + 0.5 from height.png (wrapped central
    differences, dh/dy along +v = down the image, s = 4), alpha = height: decoded within 1/255
    (storage rounding) + 1/255."""
    s = _make_assets().NORMAL_SCALE
    _, h8 = _pixels(os.path.join(MEDIA, "height.png"))
    _, nm = _pixels(os.path.join(MEDIA, "normal.png"))
    h = h8.astype(np.float64) / 255
    dx = (np.roll(h, -1, 1) - np.roll(h, 1, 1)) / 2
    dy = (np.roll(h, -1, 0) - np.roll(h, 1, 0)) / 2
    n = np.stack([-s * dx, -s * dy, np.ones_like(h)], -1)
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    enc = nm[..., :3].astype(np.float64) / 255
    assert np.abs(enc - (n * 0.5 + 0.5)).max() <= EPS8, "normal.png does not follow from height.png"
    dec = enc * 2 - 1
    assert np.array_equal(nm[..., 3], h8)
    assert np.abs(n[..., :2]).max() > 0.3                 # the bricks' bevels really tilt it
    # sign conventions: where the height rises to the right (+u) the normal leans left (-x);
    # where it rises downwards (+v) it leans up (-y)
    rise_x, rise_y = dx > 0.02, dy > 0.02
    assert (dec[..., 0][rise_x] < 0).all() and (dec[..., 1][rise_y] < 0).all()
