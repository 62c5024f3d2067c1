"""Shared helpers for the shipped-effect tests (tests/test_effect_*.py): a GL runtime factory
that fails under CI=true instead of skipping, the analytic quad scene for object effects, D3D
texture sampling in float64, and RGBA8 quantisation.

Scene effects are checked on a *screen-aligned quad with analytic inputs*: `quad_params()` sets
World = View = Projection = identity (and the derived matrices), so `mesh="quad"` covers the
target with POSITION (x, y, 0) in clip space, NORMAL (0, 0, -1), TANGENT (1, 0, 0), BINORMAL
(0, -1, 0) and TEXCOORD0 = (0, 0) top-left ... (1, 1) bottom-right.  `quad_inputs(w, h)` gives
what every pixel interpolates (pixel centres: SM1-3 put the D3D9 centre at integer coordinates,
so a pixel's uv is (i / W, j / H) for vs_2_0 / vs_3_0; SM4 profiles give ((i + 0.5) / W, ...)).
"""
from __future__ import annotations

import os

import numpy as np

from conftest import gl_runtime

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EFFECTS = os.path.join(ROOT, "effects")


runtime = gl_runtime


def load(name: str):
    import fxc
    return fxc.load(os.path.join(EFFECTS, name))


I4 = np.eye(4)
MATRIX_SEMANTICS = [a + b for a in ("World", "View", "Projection", "WorldView", "ViewProjection",
                                    "WorldViewProjection")
                    for b in ("", "Inverse", "Transpose", "InverseTranspose")]


def quad_params(effect) -> dict:
    """Identity for every matrix parameter bound by semantic (so the quad mesh is screen-aligned
    and world space = clip space), for `Runtime.render(params=...)`."""
    out = {}
    for p in effect.parameters:
        if p.semantic and p.semantic.lower() in {s.lower() for s in MATRIX_SEMANTICS}:
            r, c = (int(p.type[-3]), int(p.type[-1])) if "x" in p.type else (4, 4)
            out[p.name] = I4[:r, :c]
    return out


def quad_inputs(w: int, h: int, sm4: bool = False):
    """Per-pixel (h, w) arrays of what the quad interpolates: dict with x, y (clip/world
    position), u, v (TEXCOORD0)."""
    off = 0.5 if sm4 else 0.0
    i = np.arange(w, dtype=np.float64) + off
    j = np.arange(h, dtype=np.float64) + off
    u, v = np.meshgrid(i / w, j / h)
    x = u * 2 - 1
    y = 1 - v * 2
    return {"u": u, "v": v, "x": x, "y": y}


def sample(img, u, v, filter="linear", address="wrap"):
    """D3D texture sampling (mip 0) in float64: texel centres at (i + 0.5) / size; `address`
    wrap or clamp; `filter` point or linear."""
    img = np.asarray(img, np.float64)
    h, w = img.shape[:2]
    x = np.asarray(u, np.float64) * w - 0.5
    y = np.asarray(v, np.float64) * h - 0.5

    def idx(k, n):
        return np.mod(k, n) if address == "wrap" else np.clip(k, 0, n - 1)
    if filter == "point":
        xi = idx(np.floor(x + 0.5).astype(int), w)
        yi = idx(np.floor(y + 0.5).astype(int), h)
        return img[yi, xi]
    x0, y0 = np.floor(x).astype(int), np.floor(y).astype(int)
    fx, fy = (x - x0)[..., None], (y - y0)[..., None]

    def at(yy, xx):
        return img[idx(yy, h), idx(xx, w)]
    return ((1 - fy) * ((1 - fx) * at(y0, x0) + fx * at(y0, x0 + 1))
            + fy * ((1 - fx) * at(y0 + 1, x0) + fx * at(y0 + 1, x0 + 1)))


def rgba8(x):
    """What an RGBA8 target stores: saturate, round to the nearest 1/255."""
    return np.floor(np.clip(np.asarray(x, np.float64), 0, 1) * 255 + 0.5) / 255


def assert_close(got, want, atol, what=""):
    got = np.asarray(got, np.float64)
    want = np.broadcast_to(np.asarray(want, np.float64), got.shape)
    assert np.isfinite(got).all(), f"{what}: non-finite output"
    err = np.abs(got - want)
    assert err.max() <= atol, f"{what}: max error {err.max():.3g} > {atol:.3g} at {np.unravel_index(err.argmax(), err.shape)}"
