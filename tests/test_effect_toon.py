"""effects/toon.fx (EFFECTS.md section 8.2, Fig. 32-34) against float64 numpy transcriptions.

* Toon1/2/3 on the analytic quad (tests/effects_util.py): every pixel is the quantisation of
  the float64 N.L (plus the quantised highlight), away from the tone / highlight boundaries.
* ToonEdges on the quad: the normal target is the (rotated) quad normal, the depth target the
  known linear view depth, the tone target the same quantisation with the `Tones` parameter,
  no edges on a flat quad, composite = tones.
* ToonEdges on the sphere: depth and normal targets against the analytic ray-sphere hit, the
  edge target equals a numpy Sobel of the read-back maps, edges cover the silhouette band
  (where the depth target jumps) and nothing in the interior; composite = tones * (1 - edge).

Tolerances: RGBA8 outputs within 1/255; the 16F normal target within 1e-3 (half-float
rounding of values in [0, 1] is < 2.5e-4); the 32F depth target within 1e-5 on the quad (an
affine attribute interpolated in float32), against the analytic sphere within 2e-4 of the
normalised depth within 5e-4 (the 64 x 32 tessellation's facets lie at most 2.4e-3 inside the
sphere: see the test).
"""
from __future__ import annotations

import numpy as np
import pytest

from effects_util import assert_close, load, quad_inputs, quad_params, rgba8, runtime

W, H = 64, 48
LIGHT = np.array([0.3, 0.2, -0.5])   # in front of the quad: N.L runs from 1 down to ~0.27
EYE = np.array([0.0, 0.0, -2.0])     # row 3 of ViewInverse
MARGIN = 1e-4


@pytest.fixture(scope="module")
def eff():
    return load("toon.fx")


@pytest.fixture(scope="module")
def rt():
    r = runtime(size=(W, H))
    yield r
    r.release()


def defaults(eff):
    def d(name):
        return np.asarray(eff.parameter(name).default, np.float64)
    return {k: d(k) for k in ("materialColor", "lightColor", "ShadowTone", "materialKs",
                              "materialShininess", "SpecularThreshold", "DepthRange",
                              "NormalEdgeThreshold", "DepthEdgeThreshold", "BackgroundColor")}


def tone_of(d, n, shadow):
    """The effect's quantisation in float64: tone index floor(d n) (clamped), mapped linearly
    from `shadow` (index 0) to 1 (index n-1); one tone is 1."""
    n = max(int(np.floor(n + 0.5)), 1)
    k = np.minimum(np.floor(np.clip(d, 0, 1) * n), n - 1)
    return np.ones_like(d) if n == 1 else shadow + (1 - shadow) * k / (n - 1)


def quad_reference(eff, n, wv3=None):
    """(expected rgb, mask of pixels away from every boundary) for the quad."""
    wv3 = np.eye(3) if wv3 is None else wv3
    p = defaults(eff)
    q = quad_inputs(W, H)
    pos = np.stack([q["x"], q["y"], np.zeros_like(q["x"])], -1)
    unit = lambda v: v / np.linalg.norm(v, axis=-1, keepdims=True)  # noqa: E731
    N = unit(np.broadcast_to(np.array([0.0, 0.0, -1.0]) @ wv3, pos.shape))
    L = unit(LIGHT - pos)
    V = unit(EYE - pos)
    Hv = unit(L + V)
    ndl = np.clip((N * L).sum(-1), 0, 1)
    spec = np.clip((N * Hv).sum(-1), 0, 1) ** p["materialShininess"]
    tone = tone_of(ndl, n, p["ShadowTone"])
    hi = (spec >= p["SpecularThreshold"]).astype(np.float64)
    rgb = (p["materialColor"] * p["lightColor"] * tone[..., None]
           + p["materialKs"] * p["lightColor"] * hi[..., None])
    bounds = np.arange(1, max(int(n), 1)) / max(int(n), 1)
    ok = np.abs(spec - p["SpecularThreshold"]) > MARGIN
    for b in bounds:
        ok &= np.abs(ndl - b) > MARGIN
    return rgb, ok, tone, hi


def quad_render(rt, eff, technique, extra=None, **kw):
    params = quad_params(eff)
    vi = np.eye(4)
    vi[3, :3] = EYE
    params.update({"lightPosition": LIGHT, "matVI": vi})
    params.update(extra or {})
    return rt.render(eff, technique, params=params, mesh="quad", **kw)


@pytest.mark.parametrize("technique,n", [("Toon1", 1), ("Toon2", 2), ("Toon3", 3)])
def test_toon_quantised_lighting_on_quad(rt, eff, technique, n):
    frame = quad_render(rt, eff, technique)
    assert frame.technique == technique
    want, ok, tone, hi = quad_reference(eff, n)
    # the scene really shows every tone and both highlight states, so a wrong mapping fails
    assert len(np.unique(tone[ok])) == n
    assert hi[ok].any() and not hi[ok].all()
    assert ok.mean() > 0.9
    got = np.asarray(frame, np.float64)
    assert_close(got[..., :3][ok], rgba8(want)[ok], 1 / 255, f"{technique} rgb")
    assert_close(got[..., 3], 1.0, 0, f"{technique} alpha")


def test_toon2_maps_to_07_and_10(rt, eff):
    """Fig. 33: two tones, 0.7 below N.L = 0.5, 1.0 above (checked where no highlight)."""
    frame = quad_render(rt, eff, "Toon2", extra={"materialKs": 0.0, "materialColor": (1.0, 1.0, 1.0)})
    got = np.asarray(frame, np.float64)[..., 0]
    _, ok, tone, _ = quad_reference(eff, 2)
    assert set(np.unique(tone[ok]).round(6)) == {0.7, 1.0}
    assert_close(got[ok], rgba8(tone)[ok], 1 / 255, "Toon2 tones")


def _wv():
    from fxc.runtime.scene import rotation_x, rotation_y, translation
    return rotation_y(0.5) @ rotation_x(-0.3) @ translation(0.0, 0.0, 3.0)


def test_toon_edges_targets_on_quad(rt, eff):
    wv = _wv()
    p = defaults(eff)
    frame = quad_render(rt, eff, "ToonEdges", extra={"matWV": wv, "Tones": 2.0}, keep_targets=True)
    assert frame.technique == "ToonEdges"
    t = frame.targets
    assert {"NormalTexture", "DepthTexture", "ToneTexture", "EdgeTexture"} <= set(t)
    q = quad_inputs(W, H)
    # (1) normal map: the rotated quad normal, encoded * 0.5 + 0.5
    n = np.array([0.0, 0.0, -1.0]) @ wv[:3, :3]
    n /= np.linalg.norm(n)
    assert_close(t["NormalTexture"][..., :3], n * 0.5 + 0.5, 1e-3, "normal target")
    # depth map: the view-space z of (x, y, 0) through WorldView, / DepthRange
    z = (q["x"] * wv[0, 2] + q["y"] * wv[1, 2] + wv[3, 2]) / p["DepthRange"]
    assert np.ptp(z) > 0.05
    for c in range(3):
        assert_close(t["DepthTexture"][..., c], z, 1e-5, "depth target")
    # quantised lighting with the Tones parameter (2), the normal from WorldView
    want, ok, tone, _ = quad_reference(eff, 2, wv[:3, :3])
    assert len(np.unique(tone[ok])) == 2
    assert_close(t["ToneTexture"][..., :3][ok], rgba8(want)[ok], 1 / 255, "tone target")
    # (2) a flat quad has no edges (the Sobel responses are far below the thresholds)
    assert_close(t["EdgeTexture"][..., :3], 0.0, 0, "edge target")
    # (3) composite = tones
    assert_close(np.asarray(frame)[..., :3], t["ToneTexture"][..., :3], 0.5 / 255, "composite")


def sobel(f):
    """Sobel gradient magnitude of (h, w) or (h, w, c) data, edge-clamped, float64."""
    f = np.asarray(f, np.float64)
    if f.ndim == 2:
        f = f[..., None]
    p = np.pad(f, ((1, 1), (1, 1), (0, 0)), mode="edge")
    h, w = f.shape[:2]

    def at(dx, dy):
        return p[1 + dy:1 + dy + h, 1 + dx:1 + dx + w]
    gx = (at(1, -1) + 2 * at(1, 0) + at(1, 1)) - (at(-1, -1) + 2 * at(-1, 0) + at(-1, 1))
    gy = (at(-1, 1) + 2 * at(0, 1) + at(1, 1)) - (at(-1, -1) + 2 * at(0, -1) + at(1, -1))
    return np.sqrt((gx ** 2).sum(-1) + (gy ** 2).sum(-1))


def neighbourhood_any(mask, r=1):
    p = np.pad(mask, r, mode="edge")
    h, w = mask.shape
    out = np.zeros_like(mask)
    for dy in range(-r, r + 1):
        for dx in range(-r, r + 1):
            out |= p[r + dy:r + dy + h, r + dx:r + dx + w]
    return out


def test_toon_edges_on_sphere(eff):
    import fxc
    size = 96
    with runtime(size=(size, size)) as r:
        frame = r.render(eff, "ToonEdges", scene=fxc.Scene(), mesh="sphere", keep_targets=True)
    p = defaults(eff)
    t = frame.targets
    depth = t["DepthTexture"][..., 0].astype(np.float64)
    normal = t["NormalTexture"][..., :3].astype(np.float64) * 2 - 1
    edge = t["EdgeTexture"][..., 0].astype(np.float64)
    tone = t["ToneTexture"][..., :3].astype(np.float64)
    bg = depth >= 1.0
    obj = ~bg

    # the analytic sphere (radius 1, camera at z = -3.2, 45 degree fov): D3D9 pixel centres
    i = np.arange(size, dtype=np.float64)
    xs, ys = np.meshgrid(2 * i / size - 1, 1 - 2 * i / size)
    tn = np.tan(np.radians(22.5))
    d = np.stack([xs * tn, ys * tn, np.ones_like(xs)], -1)
    d /= np.linalg.norm(d, axis=-1, keepdims=True)
    o = np.array([0.0, 0.0, -3.2])
    b = (d * o).sum(-1)
    disc = b * b - (o @ o - 1.0)
    hit = disc > 0
    s = -b - np.sqrt(np.where(hit, disc, 0))
    pt = o + s[..., None] * d
    zview = pt[..., 2] + 3.2
    inner = hit & (-(pt * d).sum(-1) > 0.5)   # away from the silhouette: N.(-ray) > 0.5
    assert inner.sum() > 800
    assert (obj[inner]).all() and not obj[~neighbourhood_any(hit, 2)].any()
    # flat facets lie inside the sphere by at most 2 x (1 - cos(pi / 64)) = 2.4e-3 radially,
    # so along a ray with N.(-ray) > 0.5 by < 4.8e-3, i.e. 4.8e-4 of the depth map
    assert_close(depth[inner], zview[inner] / p["DepthRange"], 5e-4, "sphere depth target")
    assert_close(depth[bg], 1.0, 0, "background depth")
    assert_close(normal[inner], pt[inner], 2e-2, "sphere normal target")   # view space = world

    # edge target = thresholded Sobel of the two maps as read back
    gn, gd = sobel(normal), sobel(depth)
    want = ((gn >= p["NormalEdgeThreshold"]) | (gd >= p["DepthEdgeThreshold"])).astype(np.float64)
    clear = ((np.abs(gn - p["NormalEdgeThreshold"]) > 1e-3)
             & (np.abs(gd - p["DepthEdgeThreshold"]) > 1e-3))
    assert clear.mean() > 0.98
    assert_close(edge[clear], want[clear], 0, "edge target vs numpy Sobel")
    assert set(np.unique(edge)) <= {0.0, 1.0}

    # edges lie on the silhouette band, where the depth map jumps, and cover it
    band = neighbourhood_any(bg) & neighbourhood_any(obj)
    assert band.sum() > 100
    on = edge > 0.5
    assert on[band].all(), "silhouette band pixels without an edge"
    assert not on[~neighbourhood_any(band, 1)].any(), "edges away from the silhouette"
    interior = obj & ~neighbourhood_any(bg, 3)
    assert interior.sum() > 1000 and not on[interior].any()

    # tones: the quantised palette (3 tones, optionally + highlight), background outside
    col, ks, sh = p["materialColor"], p["materialKs"], p["ShadowTone"]
    levels = [col * v for v in (sh, (1 + sh) / 2, 1.0)]
    palette = np.array(levels + [c + ks for c in levels])
    dist = np.abs(tone[obj][:, None, :] - rgba8(palette)[None]).max(-1)
    assert dist.min(-1).max() <= 1 / 255, "a tone outside the 3-tone palette"
    used = np.unique(dist.argmin(-1))
    assert {0, 1, 2} <= set(used.tolist())
    assert_close(tone[bg], p["BackgroundColor"][:3], 0.5 / 255, "background tone")

    # composite = tones * (1 - edge): black outlines
    out = np.asarray(frame, np.float64)[..., :3]
    assert_close(out, tone * (1 - edge[..., None]), 0.5 / 255, "composite")
    assert_close(out[band], 0.0, 0, "outline colour")


@pytest.mark.parametrize("nthr,dthr", [(0.3, 100.0), (100.0, 0.012)], ids=["normal-only", "depth-only"])
def test_toon_edge_thresholds(eff, nthr, dthr):
    """Low thresholds put edges inside the sphere too (normal edges where the normal turns
    fastest, depth edges where the depth slope is steep): each map alone, against numpy."""
    import fxc
    size = 96
    with runtime(size=(size, size)) as r:
        frame = r.render(eff, "ToonEdges", scene=fxc.Scene(), mesh="sphere", keep_targets=True,
                         params={"NormalEdgeThreshold": nthr, "DepthEdgeThreshold": dthr})
    t = frame.targets
    depth = t["DepthTexture"][..., 0].astype(np.float64)
    normal = t["NormalTexture"][..., :3].astype(np.float64) * 2 - 1
    edge = t["EdgeTexture"][..., 0].astype(np.float64)
    g, thr = (sobel(normal), nthr) if nthr < 100 else (sobel(depth), dthr)
    want = (g >= thr).astype(np.float64)
    clear = np.abs(g - thr) > 1e-4   # float32 vs float64 arithmetic on the same texels
    assert clear.mean() > 0.97
    assert_close(edge[clear], want[clear], 0, "edge target vs numpy Sobel")
    interior = (depth < 1) & ~neighbourhood_any(depth >= 1, 3)
    assert 0.05 < edge[interior].mean() < 0.95, "thresholds do not reach into the interior"
