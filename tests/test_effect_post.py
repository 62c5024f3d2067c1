"""The shipped post-process effects (EFFECTS.md sections 7, 7.1, 7.2, 8.1) against float64 numpy
transcriptions of the paper's formulas: effects/color.fx (Eq. 7-9), effects/blur.fx (Fig. 28-30)
and effects/bloom.fx (Fig. 31).

Every render draws a known input image at ScriptExternal=color (`input=`): a seeded random image
whose values are exact in 8 bits (k / 255, random alpha too) plus a few bright shapes, 40x32
(divisible by 4 for bloom's quarter-size targets).

Tolerances:
* RGBA8 output: the target rounds once to the nearest 1/255, so |got - float64| <= 0.5/255 plus
  float32 rounding (RGBA8_TOL) with 32-bit intermediates; with the shipped half-float
  intermediates their own error (below) is added to that.
* rgba32f output with 32-bit intermediates (the effects' BLUR_TARGET_FORMAT / BLOOM_TARGET_FORMAT
  defines set to A32B32G32R32F): float32 sums of at most 25 weighted texels in [0, 1], each
  operation rounding by 2^-24 relative, stay far below F32_TOL = 1e-5 (25 * 2^-24 ~ 1.5e-6
  per pass; 2n+1 passes for the repeated blur are still under 2e-5, REPEAT_F32_TOL).
* A16B16G16R16F intermediates (the effects' default): a half float has 10 mantissa bits, a
  spacing of 2^-11 in [0.5, 1); llvmpipe converts float32 to half toward zero (observed: every
  error has the same sign), so a value below 1 loses up to one spacing, HALF = 2^-11, per pass
  that writes a half-float target. Blurs average, so these add up at most pass by pass (the
  repeated blur's 1 + 2n passes: 9 * 2^-11 ~ 1.1/255 for n = 4, which is why its RGBA8 check
  is also run with 32-bit intermediates, within 1/255).
* Blur taps read texel centres through point samplers, so they are exact. Bloom's bright pass
  uses four *bilinear* taps of the 8-bit scene (the prescribed 4x4 box average); linear
  filtering of an 8-bit texture may round to 8 bits (D3D10+ allows it; llvmpipe does), up to
  TAP8 = 1/255. The bloom checks therefore run on an input made of 2x2 blocks of equal texels
  (where a corner tap reads four equal values and is exact: tight checks of every stage), and
  once on the unblocked random image with TAP8 added.
NaN never passes (assert_close checks finiteness first).
"""
from __future__ import annotations

import os

import numpy as np
import pytest

from effects_util import EFFECTS, assert_close, runtime, sample

W, H = 40, 32
RGBA8_TOL = 0.5 / 255 + 1e-6
F32_TOL = 1e-5
REPEAT_F32_TOL = 2e-5
HALF = 2.0 ** -11
TAP8 = 1 / 255

BLUR_F32 = {"BLUR_TARGET_FORMAT": "A32B32G32R32F"}
BLOOM_F32 = {"BLOOM_TARGET_FORMAT": "A32B32G32R32F"}


# ----------------------------------------------------------------------------- fixtures
def _shapes(img):
    """A few bright shapes (rgb only; alpha stays random): a white block, a yellow disc, a thin
    bright line -- edges that blur and glow visibly."""
    img[4:12, 6:18, :3] = 1.0
    yy, xx = np.mgrid[0:H, 0:W]
    disc = (xx - 29.5) ** 2 + (yy - 20.5) ** 2 < 36
    img[disc, 0], img[disc, 1], img[disc, 2] = 1.0, 232 / 255, 64 / 255
    img[26:28, 2:22, :3] = 250 / 255
    return img


def make_input(seed=11, blocks=False):
    """(H, W, 4) float64 with values k / 255 (exact in A8R8G8B8); with `blocks` every aligned
    2x2 block has four equal texels."""
    rng = np.random.default_rng(seed)
    img = _shapes(rng.integers(0, 256, (H, W, 4)).astype(np.float64) / 255)
    if blocks:
        img = img[::2, ::2].repeat(2, 0).repeat(2, 1)
    return img


@pytest.fixture(scope="module")
def rt8():
    r = runtime(size=(W, H), format="rgba8")
    yield r
    r.release()


@pytest.fixture(scope="module")
def rt32():
    r = runtime(size=(W, H), format="rgba32f")
    yield r
    r.release()


_EFFECTS = {}


def effect(name, defines=None):
    import fxc
    key = (name, tuple(sorted((defines or {}).items())))
    if key not in _EFFECTS:
        _EFFECTS[key] = fxc.load(os.path.join(EFFECTS, name), defines=defines)
    return _EFFECTS[key]


def render(rt, name, technique, params=None, img=None, defines=None, keep=False):
    img = make_input() if img is None else img
    f = rt.render(effect(name, defines), technique, params=params or {}, input=img.astype(np.float32),
                  keep_targets=keep)
    assert f.technique == technique
    return f


# ----------------------------------------------------------------------------- color.fx (7.1)
Y_ROW = np.array([0.299, 0.587, 0.114])
RGB2YIQ = np.array([[0.299, 0.587, 0.114],
                    [0.595716, -0.274453, -0.321263],
                    [0.211456, -0.522591, 0.311135]])
YIQ2RGB = np.array([[1.0, 0.9563, 0.6210],
                    [1.0, -0.2721, -0.6474],
                    [1.0, -1.1070, 1.7046]])
COLOR_DEFAULTS = {"Brightness": 0.05, "Contrast": 1.6, "TintColor": (1.0, 0.78, 0.52), "TintAmount": 1.0}


def color_reference(img, technique, p):
    """Eq. 7-9, saturated; alpha from the input."""
    rgb = img[..., :3]
    if technique == "BrightnessContrast":
        f = (rgb - 0.5) * p["Contrast"] + 0.5
        f = f + p["Brightness"]
    elif technique == "GreyAverage":
        f = np.repeat(rgb.sum(-1, keepdims=True) / 3, 3, -1)
    elif technique == "GreyHSV":
        f = np.repeat(rgb.max(-1, keepdims=True), 3, -1)
    elif technique == "GreyYIQ":
        f = np.repeat((rgb @ Y_ROW)[..., None], 3, -1)
    elif technique == "TintYIQ":
        yiq = rgb @ RGB2YIQ.T
        tint = RGB2YIQ @ np.asarray(p["TintColor"], np.float64)
        yiq[..., 1:] = tint[1:] * p["TintAmount"]
        f = yiq @ YIQ2RGB.T
    else:
        raise AssertionError(technique)
    out = img.copy()
    out[..., :3] = np.clip(f, 0, 1)
    return out


COLOR_TECHNIQUES = ["BrightnessContrast", "GreyAverage", "GreyHSV", "GreyYIQ", "TintYIQ"]


def test_color_defaults_and_annotations():
    e = effect("color.fx")
    assert [t.name for t in e.techniques] == COLOR_TECHNIQUES
    sg = e.standards_global
    assert (sg.script_class, sg.script_order, sg.script_output) == ("scene", "postprocess", "color")
    for name, want in COLOR_DEFAULTS.items():
        p = e.parameter(name)
        for a in ("UIName", "UIMin", "UIMax", "UIWidget"):
            assert p.annotation(a) is not None, (name, a)
        assert np.allclose(np.ravel(p.default), want), name
    for t in e.techniques:
        cmds = [(c.name, c.index, c.value) for c in t.script]
        assert cmds[0] == ("RenderColorTarget", 0, "SceneTexture")
        assert ("ScriptExternal", None, "color") in cmds and cmds[-1] == ("Pass", None, "Post")
        last = [(c.name, c.index, c.value) for c in t.passes[-1].script]
        assert last[0] == ("RenderColorTarget", 0, "") and ("Draw", None, "Buffer") in last


@pytest.mark.parametrize("technique", COLOR_TECHNIQUES)
def test_color_technique_matches_eq_7_to_9(rt8, rt32, technique):
    img = make_input()
    want = color_reference(img, technique, COLOR_DEFAULTS)
    f = render(rt8, "color.fx", technique, img=img, keep=True)
    assert np.array_equal(f.targets["SceneTexture"], img.astype(np.float32))
    assert_close(f, want, RGBA8_TOL, f"{technique} rgba8")
    params = {"Brightness": -0.1, "Contrast": 0.7, "TintColor": (0.2, 0.5, 0.9), "TintAmount": 1.4}
    want = color_reference(img, technique, params)
    assert_close(render(rt32, "color.fx", technique, params, img), want, F32_TOL, f"{technique} rgba32f")


def test_contrast_zero_is_flat_grey(rt32):
    img = make_input()
    f = np.asarray(render(rt32, "color.fx", "BrightnessContrast", {"Contrast": 0.0, "Brightness": 0.0}, img))
    assert_close(f[..., :3], 0.5, 1e-7, "contrast 0")
    assert_close(f[..., 3], img[..., 3], 1e-7, "alpha kept")
    f = np.asarray(render(rt32, "color.fx", "BrightnessContrast", {"Contrast": 0.0, "Brightness": -0.25}, img))
    assert_close(f[..., :3], 0.25, 1e-7, "contrast 0, brightness -0.25")


@pytest.mark.parametrize("brightness", [0.2, -0.3])
def test_brightness_shifts(rt32, brightness):
    img = make_input()
    f = np.asarray(render(rt32, "color.fx", "BrightnessContrast", {"Contrast": 1.0, "Brightness": brightness}, img))
    assert_close(f[..., :3], np.clip(img[..., :3] + brightness, 0, 1), F32_TOL, f"brightness {brightness}")
    # and contrast 2 tilts about 0.5: 60/255 -> 0 (clamped), 128/255 -> 0.5 + 1/255, 200/255 -> 1 (clamped)
    flat = np.ones((H, W, 4))
    flat[:, :10, :3], flat[:, 10:20, :3], flat[:, 20:, :3] = 60 / 255, 128 / 255, 200 / 255
    g = np.asarray(render(rt32, "color.fx", "BrightnessContrast", {"Contrast": 2.0, "Brightness": 0.0}, flat))
    assert_close(g[:, :10, :3], 0.0, 1e-6, "dark * contrast 2")
    assert_close(g[:, 10:20, :3], 0.5 + 1 / 255, 1e-6, "mid * contrast 2")
    assert_close(g[:, 20:, :3], 1.0, 1e-6, "light * contrast 2")


def test_tint_without_amount_is_yiq_grey(rt32):
    img = make_input()
    grey = np.asarray(render(rt32, "color.fx", "GreyYIQ", {}, img))
    tint = np.asarray(render(rt32, "color.fx", "TintYIQ", {"TintAmount": 0.0}, img))
    assert_close(tint, grey, 1e-6, "TintAmount 0")
    neutral = np.asarray(render(rt32, "color.fx", "TintYIQ", {"TintColor": (0.4, 0.4, 0.4), "TintAmount": 1.0}, img))
    assert_close(neutral, grey, 1e-6, "grey TintColor has I = Q = 0")
    # a tint really colours: the default sepia makes red > green > blue on mid greys
    sepia = np.asarray(render(rt32, "color.fx", "TintYIQ", {}, img))
    mid = (grey[..., 0] > 0.3) & (grey[..., 0] < 0.7)
    assert mid.sum() > 100
    assert (sepia[mid, 0] > sepia[mid, 1]).all() and (sepia[mid, 1] > sepia[mid, 2]).all()


# ----------------------------------------------------------------------------- blur.fx (7.2)
K3 = np.array([1, 2, 1], np.float64) / 4
K5 = np.array([1, 4, 6, 4, 1], np.float64) / 16


def conv1(img, k, axis):
    """1D convolution along `axis` with clamp (edge) addressing."""
    r = len(k) // 2
    pad = np.pad(img, [(r, r) if a == axis else (0, 0) for a in range(img.ndim)], mode="edge")
    n = img.shape[axis]
    return sum(k[i] * np.take(pad, np.arange(i, i + n), axis=axis) for i in range(len(k)))


def conv2(img, mask):
    """Full 2D mask (odd square) with clamp addressing, tap by tap."""
    r = mask.shape[0] // 2
    pad = np.pad(img, [(r, r), (r, r), (0, 0)], mode="edge")
    out = np.zeros_like(img)
    for j in range(mask.shape[0]):
        for i in range(mask.shape[1]):
            out += mask[j, i] * pad[j:j + H, i:i + W]
    return out


def repeated_reference(img, n):
    out = img.copy()
    for _ in range(n):
        out = conv1(conv1(out, K3, 1), K3, 0)
    return out


BLUR_MASKS = {"Box3x3": np.full((3, 3), 1 / 9), "Gaussian3x3": np.outer(K3, K3), "Gaussian5x5": np.outer(K5, K5)}


def blur_reference(img, technique, repeats=4):
    if technique in BLUR_MASKS:
        return conv2(img, BLUR_MASKS[technique])
    if technique == "Separable":
        return conv1(conv1(img, K5, 1), K5, 0)
    return repeated_reference(img, repeats)


BLUR_TECHNIQUES = ["Box3x3", "Gaussian3x3", "Gaussian5x5", "Separable", "Repeated"]
# error the half-float intermediates may add (Separable: one temp; Repeated: copy + 2 per repeat)
BLUR_HALF = {"Box3x3": 0, "Gaussian3x3": 0, "Gaussian5x5": 0, "Separable": HALF, "Repeated": 9 * HALF}


def test_blur_techniques_and_annotations():
    e = effect("blur.fx")
    assert [t.name for t in e.techniques] == BLUR_TECHNIQUES
    p = e.parameter("BlurRepeats")
    assert int(np.ravel(p.default)[0]) == 4
    for a in ("UIName", "UIMin", "UIMax", "UIWidget"):
        assert p.annotation(a) is not None, a
    fmts = {t.name: t.format for t in e.render_targets}
    assert fmts["SceneTexture"] == "A8R8G8B8"
    assert fmts["BlurTempTexture"] == fmts["BlurTexture"] == "A16B16G16R16F"
    fmts = {t.name: t.format for t in effect("blur.fx", BLUR_F32).render_targets}
    assert fmts["BlurTempTexture"] == fmts["BlurTexture"] == "A32B32G32R32F"


@pytest.mark.parametrize("technique", BLUR_TECHNIQUES)
def test_blur_matches_its_mask(rt8, rt32, technique):
    img = make_input()
    want = blur_reference(img, technique)
    f = render(rt8, "blur.fx", technique, img=img, defines=BLUR_F32)
    assert_close(f, want, RGBA8_TOL, f"{technique} rgba8")
    f = render(rt8, "blur.fx", technique, img=img)
    assert_close(f, want, RGBA8_TOL + BLUR_HALF[technique], f"{technique} rgba8, half-float intermediates")
    tol = REPEAT_F32_TOL if technique == "Repeated" else F32_TOL
    f = render(rt32, "blur.fx", technique, img=img, defines=BLUR_F32)
    assert_close(f, want, tol, f"{technique} rgba32f")
    # a blur really blurs: the sharp edges of the white block are softened
    assert np.abs(np.asarray(f, np.float64) - img).max() > 0.1


def test_separable_equals_the_full_2d_kernel(rt32):
    img = make_input(seed=5)
    sep = render(rt32, "blur.fx", "Separable", img=img, defines=BLUR_F32, keep=True)
    full = render(rt32, "blur.fx", "Gaussian5x5", img=img, defines=BLUR_F32)
    assert_close(sep.targets["BlurTempTexture"], conv1(img, K5, 1), F32_TOL, "horizontal pass")
    assert_close(sep, np.asarray(full), 2e-6, "Separable vs Gaussian5x5")  # only float32 summation order differs


def test_repeated_equals_the_wider_kernel(rt32):
    img = make_input(seed=3)
    n = 5
    f = np.asarray(render(rt32, "blur.fx", "Repeated", {"BlurRepeats": n}, img, defines=BLUR_F32), np.float64)
    # n times [1 2 1]/4 is one binomial mask of 2n + 1 taps per axis ...
    k = np.array([1.0])
    for _ in range(n):
        k = np.convolve(k, K3)
    assert len(k) == 2 * n + 1 and np.isclose(k.sum(), 1)
    # ... exactly where the clamped edge never reached: n pixels in from every border
    inner = np.zeros((H - 2 * n, W - 2 * n, 4))
    for j in range(2 * n + 1):
        for i in range(2 * n + 1):
            inner += k[j] * k[i] * img[j:j + H - 2 * n, i:i + W - 2 * n]
    assert_close(f[n:H - n, n:W - n], inner, REPEAT_F32_TOL, "interior vs the wide kernel")
    # the exact clamped transcription everywhere (and n - 1 repeats would not match)
    assert_close(f, repeated_reference(img, n), REPEAT_F32_TOL, "clamped transcription")
    assert np.abs(f - repeated_reference(img, n - 1)).max() > 0.01


def test_repeated_counts(rt32):
    img = make_input(seed=9)
    zero = render(rt32, "blur.fx", "Repeated", {"BlurRepeats": 0}, img, defines=BLUR_F32)
    assert_close(zero, img, 1e-7, "0 repeats show the frame")
    one = render(rt32, "blur.fx", "Repeated", {"BlurRepeats": 1}, img, defines=BLUR_F32, keep=True)
    g3 = render(rt32, "blur.fx", "Gaussian3x3", img=img, defines=BLUR_F32)
    assert_close(one, np.asarray(g3), 2e-6, "1 repeat = Gaussian3x3")
    assert_close(one.targets["BlurTempTexture"], conv1(img, K3, 1), F32_TOL, "horizontal half of the repeat")
    assert_close(one.targets["BlurTexture"], np.asarray(one), 1e-7, "BlurTexture is shown")


# ----------------------------------------------------------------------------- bloom.fx (8.1)
BLOOM_DEFAULTS = {"BloomThreshold": 0.5, "BloomRepeats": 4, "SceneWeight": 1.0, "BloomWeight": 2.5}


def bloom_reference(img, p):
    """Fig. 31 in float64: bright (4x4 box average at quarter size, thresholded), repeated
    separable [1 4 6 4 1]/16 blur with clamp, composite with bilinear up-sampling."""
    h4, w4 = H // 4, W // 4
    avg = img.reshape(h4, 4, w4, 4, 4).mean(axis=(1, 3))
    bright = np.ones_like(avg)
    bright[..., :3] = np.maximum(avg[..., :3] - p["BloomThreshold"], 0)
    blur, temp = bright.copy(), None
    for _ in range(int(p["BloomRepeats"])):
        temp = conv1(blur, K5, 1)
        blur = conv1(temp, K5, 0)
    u, v = np.meshgrid((np.arange(W) + 0.5) / W, (np.arange(H) + 0.5) / H)
    up = sample(blur, u, v, "linear", "clamp")
    out = img.copy()
    out[..., :3] = p["SceneWeight"] * img[..., :3] + p["BloomWeight"] * up[..., :3]
    return bright, temp, blur, out


def test_bloom_model():
    e = effect("bloom.fx")
    assert [t.name for t in e.techniques] == ["Bloom"]
    for name, want in BLOOM_DEFAULTS.items():
        p = e.parameter(name)
        for a in ("UIName", "UIMin", "UIMax", "UIWidget"):
            assert p.annotation(a) is not None, (name, a)
        assert np.isclose(float(np.ravel(p.default)[0]), want), name
    fmts = {t.name: t.format for t in e.render_targets}
    assert fmts == {"SceneTexture": "A8R8G8B8", "DepthBuffer": "D24S8", "BrightTexture": "A16B16G16R16F",
                    "BlurTempTexture": "A16B16G16R16F", "BlurTexture": "A16B16G16R16F"}
    loop = [(c.name, c.value) for c in e.technique("Bloom").script]
    assert ("LoopByCount", "BloomRepeats") in loop and ("LoopEnd", "") in loop


def _check_bloom(f, img, p, stage_tol, out_tol, rt, eff, clip=False):
    bright, temp, blur, out = bloom_reference(img, p)
    assert set(f.targets) == {"SceneTexture", "BrightTexture", "BlurTempTexture", "BlurTexture"}
    sizes = rt.allocated_targets(eff)
    assert sizes["SceneTexture"] == (W, H)
    assert sizes["BrightTexture"] == sizes["BlurTempTexture"] == sizes["BlurTexture"] == (W // 4, H // 4)
    assert np.array_equal(f.targets["SceneTexture"], img.astype(np.float32))
    repeats = int(p["BloomRepeats"])
    assert_close(f.targets["BrightTexture"], bright, stage_tol(1), "BrightTexture")
    if repeats:
        assert_close(f.targets["BlurTempTexture"], temp, stage_tol(2 * repeats), "BlurTempTexture")
    assert_close(f.targets["BlurTexture"], blur, stage_tol(2 * repeats + 1), "BlurTexture")
    assert_close(f, np.clip(out, 0, 1) if clip else out, out_tol, "composite")
    return bright, blur


def test_bloom_every_stage_32f(rt32):
    """32-bit intermediates and output on the 2x2-block input: every stage is exact up to
    float32 rounding."""
    img = make_input(blocks=True)
    f = render(rt32, "bloom.fx", "Bloom", img=img, defines=BLOOM_F32, keep=True)
    bright, blur = _check_bloom(f, img, BLOOM_DEFAULTS, lambda k: F32_TOL, BLOOM_DEFAULTS["BloomWeight"] * F32_TOL, rt32,
                               effect("bloom.fx", BLOOM_F32))
    assert bright[..., :3].max() > 0.4 and (bright[..., :3] == 0).mean() > 0.3  # the threshold cuts and keeps
    assert (np.asarray(f)[..., :3] - img[..., :3]).max() > 0.3  # the glow adds light


def test_bloom_every_stage_default_formats(rt8):
    """Shipped formats (half-float quarter-size targets) and an RGBA8 output, other parameters;
    then 32-bit intermediates with the RGBA8 output."""
    img = make_input(seed=21, blocks=True)
    p = {"BloomThreshold": 0.3, "BloomRepeats": 2, "SceneWeight": 0.8, "BloomWeight": 1.5}
    f = render(rt8, "bloom.fx", "Bloom", p, img, keep=True)
    # each half-float stage adds at most HALF; the composite scales the bloom's error by BloomWeight
    _check_bloom(f, img, p, lambda k: k * HALF, p["BloomWeight"] * 5 * HALF + RGBA8_TOL, rt8,
                 effect("bloom.fx"), clip=True)
    # the same with 32-bit intermediates: only the output's rounding is left
    f = render(rt8, "bloom.fx", "Bloom", p, img, defines=BLOOM_F32, keep=True)
    _check_bloom(f, img, p, lambda k: F32_TOL, p["BloomWeight"] * F32_TOL + RGBA8_TOL, rt8,
                 effect("bloom.fx", BLOOM_F32), clip=True)


def test_bloom_bilinear_downsample_of_any_image(rt32):
    """The unblocked random image: the four bilinear taps of the 8-bit scene may round to 8 bits
    (TAP8); everything after only averages it (and BloomWeight scales it)."""
    img = make_input(seed=4)
    p = dict(BLOOM_DEFAULTS, BloomRepeats=3)
    f = render(rt32, "bloom.fx", "Bloom", p, img, defines=BLOOM_F32, keep=True)
    _check_bloom(f, img, p, lambda k: TAP8 + F32_TOL, p["BloomWeight"] * (TAP8 + F32_TOL), rt32,
                 effect("bloom.fx", BLOOM_F32))


def test_bloom_parameters(rt32):
    img = make_input(blocks=True)
    # no bloom weight: the scene times SceneWeight
    f = render(rt32, "bloom.fx", "Bloom", {"BloomWeight": 0.0, "SceneWeight": 0.5}, img, defines=BLOOM_F32)
    want = img.copy()
    want[..., :3] *= 0.5
    assert_close(f, want, 1e-7, "BloomWeight 0")
    # a threshold of 1 leaves nothing to glow
    f = render(rt32, "bloom.fx", "Bloom", {"BloomThreshold": 1.0}, img, defines=BLOOM_F32, keep=True)
    assert_close(f.targets["BlurTexture"][..., :3], 0.0, 0.0, "threshold 1")
    assert_close(f, img, 1e-7, "threshold 1 composite")
    # 0 repeats: the glow is the bright pass itself, up-sampled
    p = dict(BLOOM_DEFAULTS, BloomRepeats=0)
    f = render(rt32, "bloom.fx", "Bloom", p, img, defines=BLOOM_F32, keep=True)
    bright, _, blur, out = bloom_reference(img, p)
    assert_close(f.targets["BlurTexture"], bright, F32_TOL, "0 repeats")
    assert_close(f, out, p["BloomWeight"] * F32_TOL, "0 repeats composite")
