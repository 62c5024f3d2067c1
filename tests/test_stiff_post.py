"""Stiff cases of the post-process effects (effects/color.fx, blur.fx, bloom.fx): HDR input
above 1 and above the half-float range, NaN and Inf texels (how far they spread), tiny, odd and
maximal target sizes, and the drift of 100 repeated blurs per target format.

Formats decide most outcomes here, so each test says which format holds what:
* the shipped effects draw the input into `SceneTexture`, A8R8G8B8: D3D's UNORM conversion
  saturates (2.0 and 1e5 become 1.0), turns +inf into 1 and NaN into 0 -- nothing extreme gets
  past the first pass (measured on llvmpipe, asserted);
* variants made by text replacement give SceneTexture a float format (A16B16G16R16F,
  A32B32G32R32F) to see what the filters themselves do: a half float saturates 1e5 to 65504 on
  llvmpipe (it converts toward zero; D3D10 rounds to nearest, which would give +inf), NaN and
  Inf pass through;
* blur.fx / bloom.fx intermediates follow BLUR_TARGET_FORMAT / BLOOM_TARGET_FORMAT; the
  Runtime's `format` is only the back buffer's.
NaN never passes a comparison (stiff_util.assert_outcome) unless NaN is the documented result.
"""
from __future__ import annotations

import os

import numpy as np
import pytest
from test_effect_post import K3, K5, conv1

from effects_util import EFFECTS, sample
from stiff_util import assert_outcome, is_llvmpipe, runtime

RGBA8_TOL = 0.5 / 255 + 1e-6
F32_TOL = 1e-5
BLUR_F32 = {"BLUR_TARGET_FORMAT": "A32B32G32R32F"}
BLOOM_F32 = {"BLOOM_TARGET_FORMAT": "A32B32G32R32F"}
SCENE_DECL = "DECLARE_QUAD_TEX(SceneTexture, SceneSampler, A8R8G8B8)"

_CACHE: dict = {}


def effect(name, scene_format=None, defines=None):
    """A shipped effect, optionally with SceneTexture in another format (text replacement)."""
    import fxc
    key = (name, scene_format, tuple(sorted((defines or {}).items())))
    if key not in _CACHE:
        path = os.path.join(EFFECTS, name)
        text = open(path, encoding="utf-8").read()
        if scene_format:
            assert SCENE_DECL in text
            text = text.replace(SCENE_DECL, f"DECLARE_QUAD_TEX(SceneTexture, SceneSampler, {scene_format})")
        _CACHE[key] = fxc.load(path, text=text, defines=defines)
    return _CACHE[key]


def base_image(w, h, seed=5):
    """(h, w, 4) float64, values k / 255 (exact in A8R8G8B8)."""
    rng = np.random.default_rng(seed)
    return rng.integers(0, 256, (h, w, 4)).astype(np.float64) / 255


def repeated(img, n):
    out = img
    for _ in range(n):
        out = conv1(conv1(out, K3, 1), K3, 0)
    return out


@pytest.fixture(scope="module")
def rts():
    made = {}

    def get(fmt, size):
        r = made.get(fmt)
        if r is None:
            r = made[fmt] = runtime(size=size, format=fmt)
        r.size = size
        return r
    yield get
    for r in made.values():
        r.release()


# ----------------------------------------------------------------------------- HDR input
W, H = 40, 32


def hdr_image():
    img = base_image(W, H)
    img[4:12, 4:12, :3] = 2.0
    img[20:26, 24:34, :3] = 1e5
    img[20:26, 24:34, 0] = 7e4  # above 65504 too, in one channel
    return img


@pytest.mark.parametrize("fmt", ["rgba8", "rgba16f", "rgba32f"])
def test_hdr_input_is_saturated_by_the_8bit_scene_target(rts, fmt):
    """2.0 and 1e5 drawn into the shipped A8R8G8B8 SceneTexture become 1.0 (UNORM saturates),
    so BrightnessContrast and the blurs see an image in [0, 1] and match the float64 formula of
    the saturated input, for every output format."""
    rt = rts(fmt, (W, H))
    img = hdr_image()
    clipped = np.clip(img, 0, 1)
    tol = {"rgba8": RGBA8_TOL, "rgba16f": 2.0 ** -11, "rgba32f": F32_TOL}[fmt]
    f = rt.render(effect("color.fx"), "BrightnessContrast", params={"Contrast": 1.5, "Brightness": 0.1},
                  input=img.astype(np.float32), keep_targets=True)
    assert_outcome(f.targets["SceneTexture"], clipped, 1e-7, "SceneTexture")
    want = clipped.copy()
    want[..., :3] = np.clip((clipped[..., :3] - 0.5) * 1.5 + 0.5 + 0.1, 0, 1)
    assert_outcome(f, want, tol, f"BrightnessContrast {fmt}")
    f = rt.render(effect("blur.fx", defines=BLUR_F32), "Gaussian5x5", input=img.astype(np.float32))
    want = conv1(conv1(clipped, K5, 1), K5, 0)
    assert_outcome(f, want, tol + 1e-6, f"Gaussian5x5 {fmt}")


@pytest.mark.parametrize("scene", ["A16B16G16R16F", "A32B32G32R32F"])
def test_hdr_through_float_scene_targets(rts, scene):
    """With a float SceneTexture the HDR values reach the filters.  A32B32G32R32F keeps 2.0 and
    1e5; A16B16G16R16F keeps 2.0 and gives 65504 (the largest half) for 1e5 and 7e4 on llvmpipe
    (asserted there; elsewhere 65504 or +inf).  The blur (32F intermediates, RGBA32F output) is
    then the float64 blur of what the scene target holds, within a relative 1e-6 of values up to
    1e5; BrightnessContrast saturates to [0, 1] whatever comes in (Contrast 0 included: 0.5 +
    Brightness, even at 65504)."""
    rt = rts("rgba32f", (W, H))
    img = hdr_image()
    f = rt.render(effect("blur.fx", scene, BLUR_F32), "Gaussian5x5", input=img.astype(np.float32), keep_targets=True)
    held = f.targets["SceneTexture"].astype(np.float64)
    if scene == "A32B32G32R32F":
        assert_outcome(held, img.astype(np.float32), 0.0, "32F scene")
    else:
        small = img < 65504  # one half-float spacing (2^-10 relative): llvmpipe converts toward zero
        assert_outcome(held[small], img[small], 0.0, "16F scene", rtol=2.0 ** -10)
        big = held[~small]
        assert (big == 65504).all() or not is_llvmpipe(rt), np.unique(big)
        assert ((big == 65504) | (big == np.inf)).all()
    want = conv1(conv1(held, K5, 1), K5, 0)
    assert_outcome(f, want, 1e-5, "blur of HDR", rtol=1e-6)
    assert np.asarray(f).max() > 1e4
    for contrast, brightness in ((1.6, 0.05), (0.0, 0.2)):
        f = rt.render(effect("color.fx", scene), "BrightnessContrast",
                      params={"Contrast": contrast, "Brightness": brightness}, input=img.astype(np.float32))
        want = held.copy()
        want[..., :3] = np.clip((held[..., :3] - 0.5) * contrast + 0.5 + brightness, 0, 1)
        assert_outcome(f, want, F32_TOL, f"BrightnessContrast {contrast} on HDR")


# ----------------------------------------------------------------------------- NaN / Inf texels
NAN_AT, INF_AT, CORNER = (10, 12), (21, 30), (0, 0)


def poisoned():
    img = np.full((H, W, 4), 0.25)
    img[..., 3] = 1.0
    img[NAN_AT][:3] = np.nan
    img[INF_AT][:3] = np.inf
    img[CORNER][:3] = np.nan
    return img


def window(center, r, shape=(H, W)):
    """Mask of the (2r + 1)^2 square around `center`, cut at the image edges (clamp addressing
    cannot move a texel's influence past the border)."""
    m = np.zeros(shape, bool)
    y, x = center
    m[max(0, y - r):y + r + 1, max(0, x - r):x + r + 1] = True
    return m


def test_nan_inf_do_not_pass_the_shipped_scene_target(rts):
    """As shipped (A8R8G8B8 SceneTexture) a NaN texel is stored as 0 and +inf as 1 (D3D10's
    float -> UNORM rules; llvmpipe does the same): every blur and the bloom give finite
    output, equal to the float64 filter of that sanitised image."""
    rt = rts("rgba32f", (W, H))
    img = poisoned()
    clean = np.round(np.nan_to_num(img, nan=0.0, posinf=1.0) * 255) / 255  # 0.25 is stored as 64 / 255
    f = rt.render(effect("blur.fx", defines=BLUR_F32), "Repeated", params={"BlurRepeats": 3},
                  input=img.astype(np.float32), keep_targets=True)
    assert_outcome(f.targets["SceneTexture"], clean, 1e-7, "sanitised scene")
    assert_outcome(f, repeated(clean, 3), 2e-5, "Repeated over the sanitised scene")
    f = rt.render(effect("bloom.fx", defines=BLOOM_F32), "Bloom", input=img.astype(np.float32))
    assert np.isfinite(np.asarray(f)).all()


@pytest.mark.parametrize("technique,radius", [("Box3x3", 1), ("Gaussian3x3", 1), ("Gaussian5x5", 2),
                                              ("Separable", 2), ("Repeated", 3)])
@pytest.mark.parametrize("inter", ["A16B16G16R16F", "A32B32G32R32F"])
def test_nan_inf_spread_exactly_the_kernel_footprint(rts, technique, radius, inter):
    """Float SceneTexture (32F), RGBA32F output: every output pixel whose kernel footprint --
    the (2r + 1)^2 square, r = kernel radius x repeats (Repeated: BlurRepeats = 3, r = 3) --
    covers a NaN texel is NaN, one covering only the +inf texel is +inf, and every other pixel
    is finite and equal to the float64 filter (tap weights are positive, so inf * w + finite
    stays inf; nothing ever subtracts two infinities).  Measured: 9 / 9 / 25 / 25 / 49 pixels
    around an interior texel, 4 / 4 / 9 / 9 / 16 around the corner one, in 16F and 32F
    intermediates alike."""
    rt = rts("rgba32f", (W, H))
    img = poisoned()
    f = np.asarray(rt.render(effect("blur.fx", "A32B32G32R32F", {"BLUR_TARGET_FORMAT": inter}), technique,
                             params={"BlurRepeats": 3}, input=img.astype(np.float32)), np.float64)
    nan_zone = window(NAN_AT, radius) | window(CORNER, radius)
    inf_zone = window(INF_AT, radius) & ~nan_zone
    for c in range(3):
        assert np.array_equal(np.isnan(f[..., c]), nan_zone), (technique, c, np.isnan(f[..., c]).sum())
        assert np.array_equal(np.isinf(f[..., c]), inf_zone), (technique, c, np.isinf(f[..., c]).sum())
        assert (f[inf_zone, c] == np.inf).all()
    assert np.isfinite(f[..., 3]).all()
    assert nan_zone.sum() == (2 * radius + 1) ** 2 + (radius + 1) ** 2
    # outside the footprints: the ordinary result (the flat 0.25 image stays 0.25)
    ok = ~(nan_zone | inf_zone)
    tol = 2.0 ** -11 if inter == "A16B16G16R16F" else 1e-6
    assert_outcome(f[ok, :3], 0.25, tol, "finite elsewhere")


@pytest.mark.parametrize("out_fmt,nan_as,inf_as", [("rgba8", 0.0, 1.0), ("rgba16f", np.nan, np.inf)])
def test_nan_inf_reaching_the_back_buffer(rts, out_fmt, nan_as, inf_as):
    """The same spread written into the back buffer: RGBA8 stores NaN as 0 and +inf as 1 (the
    PNG shows black / white squares of the footprint's size), RGBA16F keeps both."""
    rt = rts(out_fmt, (W, H))
    f = np.asarray(rt.render(effect("blur.fx", "A32B32G32R32F", BLUR_F32), "Box3x3",
                             input=poisoned().astype(np.float32)), np.float64)
    nan_zone = window(NAN_AT, 1) | window(CORNER, 1)
    inf_zone = window(INF_AT, 1)
    assert_outcome(f[nan_zone, 0], nan_as, 0.0, "NaN zone")
    assert_outcome(f[inf_zone, 0], inf_as, 0.0, "inf zone")
    assert_outcome(f[~(nan_zone | inf_zone), 0], 0.25, 2.0 ** -11 + RGBA8_TOL, "elsewhere")


def test_bloom_nan_stays_on_its_pixels(rts):
    """bloom.fx, float SceneTexture: a NaN block reaches the bright pass, where
    max(c * 0.25 - BloomThreshold, 0) drops it (min/max return the non-NaN operand, D3D10's
    rule and llvmpipe's): the glow stays finite and NaN appears only where the scene itself
    is NaN (SceneWeight * scene): exactly the 16 pixels of a 4x4 block, no spread."""
    rt = rts("rgba32f", (W, H))
    img = np.full((H, W, 4), 0.25)
    img[..., 3] = 1
    img[16:20, 28:32, :3] = np.nan
    img[4:8, 4:8, :3] = 1.0  # something to glow
    f = rt.render(effect("bloom.fx", "A32B32G32R32F", BLOOM_F32), "Bloom", params={"BloomRepeats": 2},
                  input=img.astype(np.float32), keep_targets=True)
    for name in ("BrightTexture", "BlurTempTexture", "BlurTexture"):
        assert np.isfinite(f.targets[name]).all(), name
    a = np.asarray(f)
    assert np.array_equal(np.isnan(a[..., 0]), np.isnan(img[..., 0]))
    assert a[..., :3][~np.isnan(a[..., :3])].max() > 1.0  # and the glow is there


def test_bloom_inf_texel(rts):
    """bloom.fx, float SceneTexture, one +inf texel.  The bright pass averages four bilinear
    taps; llvmpipe filters as v0 + w * (v1 - v0), which is NaN when the inf texel is v0 and inf
    when it is v1, so whether the inf survives depends on where it sits in the 2x2 footprint of
    its tap (GL leaves filtering of infinities undefined; so does D3D).  Asserted: (a) at
    (21, 30) it is dropped on llvmpipe (the tap's NaN meets the threshold's max): the
    composite is +inf at that one pixel only; (b) at (9, 13) it survives: BrightTexture texel
    (2, 3) is +inf, the quarter-size blur spreads it over the (4n + 1)^2 square (r = 2 taps x
    n = 2 repeats, cut at the edges: 7 x 8 = 56 texels), and the bilinear up-sampling of two
    inf texels is again NaN: NaN everywhere the up-sampled footprint reaches (1020 of 1280
    pixels on llvmpipe), never outside it."""
    rt = rts("rgba32f", (W, H))
    eff = effect("bloom.fx", "A32B32G32R32F", BLOOM_F32)
    base = np.full((H, W, 4), 0.25)
    base[..., 3] = 1
    img = base.copy()
    img[21, 30, :3] = np.inf
    f = rt.render(eff, "Bloom", params={"BloomRepeats": 2}, input=img.astype(np.float32), keep_targets=True)
    a = np.asarray(f)[..., 0]
    assert np.isfinite(f.targets["BlurTexture"]).all() or not is_llvmpipe(rt)
    if is_llvmpipe(rt):
        assert np.isinf(a).sum() == 1 and a[21, 30] == np.inf and not np.isnan(a).any()
    img = base.copy()
    img[9, 13, :3] = np.inf
    f = rt.render(eff, "Bloom", params={"BloomRepeats": 2}, input=img.astype(np.float32), keep_targets=True)
    a = np.asarray(f)[..., 0]
    blur = f.targets["BlurTexture"][..., 0]
    h4, w4 = H // 4, W // 4
    foot = window((2, 3), 4, (h4, w4))
    assert (~np.isfinite(blur) <= foot).all()  # never outside the quarter-size footprint
    # a full-size pixel reads the two quarter texels around it per axis (bilinear, clamped)
    qx = np.clip(np.floor((np.arange(W) + 0.5) / 4 - 0.5).astype(int), 0, w4 - 1)
    qy = np.clip(np.floor((np.arange(H) + 0.5) / 4 - 0.5).astype(int), 0, h4 - 1)
    reach = np.zeros((H, W), bool)
    for dy in (0, 1):
        for dx in (0, 1):
            reach |= foot[np.clip(qy + dy, 0, h4 - 1)][:, np.clip(qx + dx, 0, w4 - 1)]
    assert (~np.isfinite(a) <= (reach | (img[..., 0] == np.inf))).all()
    if is_llvmpipe(rt):
        assert np.isinf(blur).sum() == 56 and np.array_equal(np.isinf(blur), foot)
        assert np.isnan(a).sum() == 1020


# ----------------------------------------------------------------------------- sizes
def bloom_reference(img, p):
    """bloom.fx in float64 at any size: quarter targets max(1, size // 4); Bright's four bilinear
    taps at quarter texel centres +- one full texel; the separable [1 4 6 4 1] / 16 blur with
    clamp; the composite's bilinear up-sampling (clamped) at full-size texel centres."""
    h, w = img.shape[:2]
    h4, w4 = max(1, h // 4), max(1, w // 4)
    U, V = np.meshgrid((np.arange(w4) + 0.5) / w4, (np.arange(h4) + 0.5) / h4)
    c = sum(sample(img, U + dx / w, V + dy / h, "linear", "clamp") for dx, dy in ((-1, -1), (1, -1), (-1, 1), (1, 1)))
    bright = np.ones((h4, w4, 4))
    bright[..., :3] = np.maximum(c[..., :3] * 0.25 - p["BloomThreshold"], 0)
    blur = bright
    for _ in range(p["BloomRepeats"]):
        blur = conv1(conv1(blur, K5, 1), K5, 0)
    U, V = np.meshgrid((np.arange(w) + 0.5) / w, (np.arange(h) + 0.5) / h)
    up = sample(blur, U, V, "linear", "clamp")
    out = img.copy()
    out[..., :3] = p["SceneWeight"] * img[..., :3] + p["BloomWeight"] * up[..., :3]
    return bright, blur, out


@pytest.mark.parametrize("size", [(1, 1), (3, 3), (1023, 767)])
def test_blur_at_odd_sizes(rts, size):
    """Every blur at 1x1, 3x3 and 1023x767 (RGBA32F, 32F intermediates) equals the float64
    filter with clamp addressing: at 1x1 every tap reads the one texel (the output is the
    input), at 3x3 the clamp reaches across the whole image."""
    w, h = size
    rt = rts("rgba32f", size)
    img = base_image(w, h, seed=w)
    for technique in ("Box3x3", "Gaussian5x5", "Separable", "Repeated"):
        f = rt.render(effect("blur.fx", defines=BLUR_F32), technique, params={"BlurRepeats": 2},
                      input=img.astype(np.float32))
        if technique == "Box3x3":
            pad = np.pad(img, [(1, 1), (1, 1), (0, 0)], mode="edge")
            want = sum(pad[j:j + h, i:i + w] for j in range(3) for i in range(3)) / 9
        elif technique == "Repeated":
            want = repeated(img, 2)
        else:
            want = conv1(conv1(img, K5, 1), K5, 0)
        assert_outcome(f, want, 2e-5, f"{technique} {w}x{h}")
    if size == (1, 1):
        assert_outcome(f, img, 1e-7, "1x1 is the input")


def test_bloom_at_1023x767(rts):
    """1023x767: quarter targets of 255x191 (rounded down), Bright's taps no longer on 2x2
    corners; the float64 transcription of every stage (float SceneTexture and 32F
    intermediates, so no 8-bit filtering enters) matches.  Tolerance: a float32 texture
    coordinate near 1 is good to 2^-23, i.e. 1.2e-4 of a texel across 1023 texels, so a
    bilinear tap may be off by 1.2e-4 x the texel difference (<= 1): 1.5e-4 for Bright and the
    blur (which only averages it), BloomWeight x 2e-4 for the composite (measured: 5.9e-5)."""
    size = (1023, 767)
    rt = rts("rgba32f", size)
    img = base_image(*size, seed=3)
    img[100:200, 300:500, :3] = 1.0
    p = {"BloomThreshold": 0.5, "BloomRepeats": 3, "SceneWeight": 1.0, "BloomWeight": 2.5}
    eff = effect("bloom.fx", "A32B32G32R32F", BLOOM_F32)
    f = rt.render(eff, "Bloom", params=p, input=img.astype(np.float32), keep_targets=True)
    sizes = rt.allocated_targets(eff)
    assert sizes["BrightTexture"] == sizes["BlurTexture"] == sizes["BlurTempTexture"] == (255, 191)
    bright, blur, out = bloom_reference(img, p)
    assert_outcome(f.targets["BrightTexture"], bright, 1.5e-4, "BrightTexture 255x191")
    assert_outcome(f.targets["BlurTexture"], blur, 1.5e-4, "BlurTexture 255x191")
    assert_outcome(f, out, p["BloomWeight"] * 2e-4, "composite 1023x767")
    # and the shipped formats at that size: finite, the quarter targets the same size
    f = rt.render(effect("bloom.fx"), "Bloom", params=p, input=img.astype(np.float32))
    assert np.isfinite(np.asarray(f)).all()
    assert rt.allocated_targets(effect("bloom.fx"))["BrightTexture"] == (255, 191)


@pytest.mark.parametrize("size", [(1, 1), (3, 3)])
def test_bloom_below_four_pixels(rts, size):
    """Below 4 pixels a side bloom.fx's QuarterTexel = 1 / floor(ViewportPixelSize / 4) is
    1 / 0 = +inf (the runtime still makes 1x1 quarter targets): the quarter-size taps read at
    +inf / NaN coordinates, whose texel GL (and D3D) leave unspecified.  Asserted: finite
    output, the 1x1 quarter targets, and the composite's scene term intact (BloomWeight 0 gives
    the input exactly).  The glow itself is not a bloom of the image at these sizes (see the
    report: `max(floor(...), 1)` in the effect would make it one)."""
    rt = rts("rgba32f", size)
    img = base_image(*size, seed=9)
    eff = effect("bloom.fx", defines=BLOOM_F32)
    f = rt.render(eff, "Bloom", input=img.astype(np.float32), keep_targets=True)
    assert np.isfinite(np.asarray(f)).all()
    for name in ("BrightTexture", "BlurTexture"):
        assert np.isfinite(f.targets[name]).all() and rt.allocated_targets(eff)[name] == (1, 1)
    f = rt.render(eff, "Bloom", params={"BloomWeight": 0.0}, input=img.astype(np.float32))
    assert_outcome(f, img, 1e-7, "scene term")


BIG_FX = """
float Script : STANDARDSGLOBAL < string ScriptClass = "scene"; string ScriptOrder = "postprocess";
    string ScriptOutput = "color"; string Script = "Technique=Main;"; > = 0.8;
texture Big : RENDERCOLORTARGET < int2 Dimensions = {%(w)d, %(h)d}; string Format = "L8"; int MipLevels = 1; >;
sampler2D BigS = sampler_state { Texture = <Big>; MinFilter = Point; MagFilter = Point; MipFilter = None;
    AddressU = Clamp; AddressV = Clamp; };
float2 VPS_ : ViewportPixelSize;
struct VO { float4 Pos : POSITION; float2 UV : TEXCOORD0; };
VO QuadVS(float3 p : POSITION, float2 uv : TEXCOORD0) { VO o; o.Pos = float4(p, 1); o.UV = uv; return o; }
float4 FillPS(float2 uv : TEXCOORD0) : COLOR0 { return float4(0.6, 0, 0, 1); }
// output pixel (x, y), y = 0..3, reads Big's texel (x, y * (h - 1) / 3): its first and last rows
float4 ReadPS(float2 uv : TEXCOORD0) : COLOR0
{
    float2 t = floor(uv * VPS_ + 0.5);
    float2 at = (float2(t.x, floor(t.y * (%(h)d.0 - 1.0) / 3.0)) + 0.5) / float2(%(w)d.0, %(h)d.0);
    return tex2D(BigS, at);
}
technique Main < string Script = "RenderColorTarget0=Big; Pass=Fill; RenderColorTarget0=; Pass=Read;"; > {
    pass Fill < string Script = "Draw=Buffer;"; > { VertexShader = compile vs_3_0 QuadVS(); PixelShader = compile ps_3_0 FillPS();
        ZEnable = false; CullMode = None; }
    pass Read < string Script = "Draw=Buffer;"; > { VertexShader = compile vs_3_0 QuadVS(); PixelShader = compile ps_3_0 ReadPS();
        ZEnable = false; CullMode = None; }
}
"""
BIG_BYTES_LIMIT = 512 << 20  # what this test is willing to allocate (an L8 target: 1 byte a texel)


def test_target_of_gl_max_texture_size(rts):
    """A render target of GL_MAX_TEXTURE_SIZE x GL_MAX_TEXTURE_SIZE (16384 on llvmpipe: an L8
    target is 256 MiB; the test skips where that would exceed 512 MiB) is allocated and drawn
    across its full width: output row 0 reads 0.6 (8-bit) from every column of Big's first row.
    The effect binds no depth target, so the default one (the output's, n x 4 here) stays
    bound, and GL draws only where all attachments exist: Big's rows from 4 down keep their
    zero fill (D3D9 requires the depth buffer to be at least as large as the render target;
    bind a depth target of Big's size to draw all of it).  One texel more than the limit is
    FX4005 before anything is allocated, located at the texture's declaration."""
    import fxc
    from fxc.diagnostics import FxError
    rt = rts("rgba8", (4, 4))
    n = rt.max_texture_size
    if n * n > BIG_BYTES_LIMIT:
        pytest.skip(f"GL_MAX_TEXTURE_SIZE {n}: an L8 {n}x{n} target is over {BIG_BYTES_LIMIT >> 20} MiB")
    rt.size = (n, 4)
    eff = fxc.load(None, text=BIG_FX % {"w": n, "h": n})
    f = np.asarray(rt.render(eff), np.float64)
    assert rt.allocated_targets(eff)["Big"] == (n, n)
    q = np.round(0.6 * 255) / 255
    assert_outcome(f[0, :, :3], q, 1e-6, "Big's first row, all 16384 columns")
    assert_outcome(f[1:, :, :3], 0.0, 0.0, "Big's rows past the default depth buffer (not drawn)")
    rt.release_effect(eff)
    over = fxc.load(None, text=BIG_FX % {"w": n + 1, "h": 4})
    with pytest.raises(FxError) as ei:
        rt.render(over)
    d = ei.value.diagnostics[0]
    assert d.code == "FX4005" and "GL_MAX_TEXTURE_SIZE" in d.message and "Big" in d.message
    assert d.loc is not None and d.loc.line_col[0] == 4  # `texture Big : RENDERCOLORTARGET ...`
    assert "Big" not in rt.allocated_targets(over)
    rt.size = (4, 4)


# ----------------------------------------------------------------------------- repeated blur drift
DW, DH = 64, 48
DRIFT_N = 100
PASSES = 2 * DRIFT_N + 1  # Copy, then BlurH + BlurV per repeat (Show copies once more, exactly)
# per format: (BLUR_TARGET_FORMAT, worst-case bound, what bounds it)
DRIFT = {
    "rgba8": ("A8R8G8B8", PASSES * 0.5 / 255 + 0.5 / 255),     # one 8-bit rounding per pass (+ output)
    "rgba16f": ("A16B16G16R16F", PASSES * 2.0 ** -11 + 2.0 ** -11),  # one half ulp below 1 (toward zero) per pass
    "rgba32f": ("A32B32G32R32F", PASSES * 4 * 2.0 ** -24),     # a few float32 roundings per pass
}
MEASURED = {}


def drift_input():
    img = base_image(DW, DH, seed=7)
    img[10:20, 10:30, :3] = 1.0
    img[30:40, 40:60, :3] = 0.0
    return img


@pytest.mark.parametrize("fmt", ["rgba8", "rgba16f", "rgba32f"])
def test_repeated_blur_drift_per_format(rts, fmt):
    """blur.fx `Repeated` with BlurRepeats = 100 (201 passes through the intermediates): the
    effect's own RenderColorTarget formats fix the intermediates (BLUR_TARGET_FORMAT; Runtime's
    `format` only sets the back buffer), so each run sets both to the same precision.  Drift
    against the exact result (the float64 repeated [1 2 1] / 4 convolution with clamp) stays
    within the worst case of one rounding per pass; measured on llvmpipe (64x48, seeded 8-bit
    image with a white and a black block): RGBA8 max 0.163 (mean +0.019: 8-bit rounding rounds
    halves up), 16F max 0.041 (mean -0.024: llvmpipe converts to half toward zero), 32F
    max 1.7e-7.  The figures are asserted within 1.5x on llvmpipe."""
    target, bound = DRIFT[fmt]
    rt = rts(fmt, (DW, DH))
    img = drift_input()
    eff = effect("blur.fx", defines={"BLUR_TARGET_FORMAT": target})
    assert {t.name: t.format for t in eff.render_targets}["BlurTexture"] == target
    f = rt.render(eff, "Repeated", params={"BlurRepeats": DRIFT_N}, input=img.astype(np.float32))
    err = np.asarray(f, np.float64) - repeated(img, DRIFT_N)
    assert np.isfinite(err).all()
    worst = float(np.abs(err).max())
    MEASURED[fmt] = (worst, float(err.mean()))
    assert worst <= bound, (fmt, worst, bound)
    if is_llvmpipe(rt):
        figure, mean_sign = {"rgba8": (0.163, 1), "rgba16f": (0.041, -1), "rgba32f": (1.7e-7, 0)}[fmt]
        assert worst <= 1.5 * figure, (fmt, worst)
        if mean_sign:
            assert np.sign(err.mean()) == mean_sign, (fmt, err.mean())


def test_drift_orders_by_precision(rts):
    """32F drifts less than 16F, which drifts less than RGBA8 (same 100 repeats)."""
    got = {}
    for fmt in ("rgba8", "rgba16f", "rgba32f"):
        target, _ = DRIFT[fmt]
        rt = rts(fmt, (DW, DH))
        f = rt.render(effect("blur.fx", defines={"BLUR_TARGET_FORMAT": target}), "Repeated",
                      params={"BlurRepeats": DRIFT_N}, input=drift_input().astype(np.float32))
        got[fmt] = np.abs(np.asarray(f, np.float64) - repeated(drift_input(), DRIFT_N)).max()
    assert got["rgba32f"] < 1e-5 < got["rgba16f"] < got["rgba8"], got
