"""effects/phong.fx (paper section 4): Phong and Blinn-Phong against a float64 transcription.

The quad is screen-aligned (World = Projection = identity) and the camera is moved back along
-z by View = translation(0, 0, 2), so every pixel's inputs are analytic: position (x, y, 0),
normal (0, 0, -1), eye (0, 0, -2).  All vertex outputs are linear in x, y and w = 1, so the
interpolated light and eye vectors are exact; the only float32 error left is in the pixel
shader's normalize / pow (relative ~1e-6; tolerance 1e-5 in RGBA32F).  The RGBA8 run checks the
same image within 0.5/255 + that."""
from __future__ import annotations

import numpy as np
import pytest

from effects_util import assert_close, load, quad_inputs, rgba8, runtime

W, H = 40, 30


def _params(light, shin=32.0, kd=0.8, ks=0.5):
    V = np.eye(4)
    V[3, 2] = 2.0  # world -> view: z + 2 (the eye at (0, 0, -2))
    return {"matW": np.eye(4), "matV": V, "matVI": np.linalg.inv(V), "matWV": V, "matWVP": np.eye(4),
            "lightPosition": light, "materialShininess": shin, "materialKd": kd, "materialKs": ks}


def _reference(light, blinn, shin=32.0, kd=0.8, ks=0.5, amb=(0.1, 0.1, 0.1), lc=(1, 1, 1), mc=(0.8, 0.3, 0.2)):
    q = quad_inputs(W, H)
    P = np.stack([q["x"], q["y"], np.zeros_like(q["x"])], -1)
    N = np.array([0.0, 0.0, -1.0])
    L = np.asarray(light, np.float64) - P
    L /= np.linalg.norm(L, axis=-1, keepdims=True)
    Vv = np.array([0.0, 0.0, -2.0]) - P
    Vv /= np.linalg.norm(Vv, axis=-1, keepdims=True)
    ndl = L @ N
    diff = np.clip(ndl, 0, 1)
    if blinn:
        Hh = L + Vv
        Hh /= np.linalg.norm(Hh, axis=-1, keepdims=True)
        s = np.clip(Hh @ N, 0, 1)
    else:
        R = -L - 2 * (-ndl)[..., None] * N  # reflect(-L, N) = -L - 2 dot(N, -L) N
        s = np.clip(np.sum(Vv * R, -1), 0, 1)
    spec = s ** shin
    rgb = spec[..., None] * ks * np.asarray(lc) + np.asarray(mc) * (np.asarray(amb) + diff[..., None] * kd * np.asarray(lc))
    return np.concatenate([rgb, np.ones((H, W, 1))], -1)


@pytest.fixture(scope="module")
def rt32():
    r = runtime(size=(W, H), format="rgba32f")
    yield r
    r.release()


@pytest.mark.parametrize("tech,blinn", [("Phong", False), ("BlinnPhong", True)])
@pytest.mark.parametrize("light", [(-1.0, 1.0, -2.0), (0.3, -0.2, -0.5), (2.0, 0.0, -0.1)])
def test_phong_matches_transcription(rt32, tech, blinn, light):
    eff = load("phong.fx")
    f = rt32.render(eff, tech, params=_params(light), mesh="quad")
    want = _reference(light, blinn)
    assert_close(f, want, 1e-5, f"{tech} light {light}")


def test_phong_and_blinn_differ_and_shininess_matters(rt32):
    eff = load("phong.fx")
    light = (-1.0, 1.0, -2.0)
    a = np.asarray(rt32.render(eff, "Phong", params=_params(light), mesh="quad"))
    b = np.asarray(rt32.render(eff, "BlinnPhong", params=_params(light), mesh="quad"))
    assert np.abs(a - b).max() > 0.05  # the halfway vector gives a wider highlight
    c = np.asarray(rt32.render(eff, "Phong", params=_params(light, shin=4.0), mesh="quad"))
    assert_close(c, _reference(light, False, shin=4.0), 1e-5, "Phong shininess 4")
    assert np.abs(a - c).max() > 0.05


def test_phong_rgba8_output():
    r = runtime(size=(W, H), format="rgba8")
    try:
        eff = load("phong.fx")
        light = (-1.0, 1.0, -2.0)
        f = r.render(eff, "Phong", params=_params(light), mesh="quad")
        # a float32 value within 1e-5 of a rounding boundary may round to the other neighbour
        assert_close(f, rgba8(_reference(light, False)), 1 / 255 + 1e-6, "Phong RGBA8")
    finally:
        r.release()
