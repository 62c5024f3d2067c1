"""tools/examples/embed_moderngl.py, run as a user runs it: a ModernGL application draws its own
triangle into its own texture, fxc post-processes it (effects/color.fx) from that texture into
another of the application's, and the application draws the result on a quad of its own.  The
PNG is checked against the effect's formulas on the application's colours: each colour is
what the application's RGBA8 texture stored (k / 255), the effect computes in float32 and the
result is stored once more in RGBA8, so 1/255 covers the last rounding (half an LSB) with the
float32 arithmetic well inside it; and it must be the right way up (the triangle, drawn up and
to the left in the application's GL coordinates, is up and to the left in the image)."""
from __future__ import annotations

import importlib.util
import os
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

from conftest import ROOT, gl_context

EXAMPLE = ROOT / "tools" / "examples" / "embed_moderngl.py"
W, H = 64, 48


def _example_module():
    spec = importlib.util.spec_from_file_location("embed_moderngl", EXAMPLE)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _run(tmp_path, *args):
    gl_context().release()  # no EGL: skip locally, fail under CI (the example would only print the error)
    env = {**os.environ, "FXC_NO_CACHE": "1"}
    return subprocess.run([sys.executable, str(EXAMPLE), "--size", f"{W}x{H}", *args], capture_output=True,
                          text=True, cwd=tmp_path, env=env, timeout=300)


def _regions(img, inset):
    """(frame pixels, quad pixels, quad) with a pixel's margin at the quad's edges."""
    x0, y0 = round(W * inset), round(H * inset)
    quad = img[y0 + 1:H - y0 - 1, x0 + 1:W - x0 - 1]
    frame = np.concatenate([img[: y0 - 1].reshape(-1, 4), img[H - y0 + 1:].reshape(-1, 4)])
    return frame, quad


def _check(img, mod, post):
    frame, quad = _regions(img.astype(np.float64) / 255, mod.INSET)
    assert np.allclose(frame, np.round(np.array(mod.FRAME) * 255) / 255, atol=0)
    stored = lambda c: np.round(np.array(c[:3], np.float64) * 255) / 255  # noqa: E731 - the app's RGBA8 texture
    want_bg, want_tri = post(stored(mod.CLEAR)), post(stored(mod.TRIANGLE))
    bg = np.all(np.abs(quad[..., :3] - want_bg) <= 1 / 255, axis=-1)
    tri = np.all(np.abs(quad[..., :3] - want_tri) <= 1 / 255, axis=-1)
    assert np.all(bg | tri), "a quad pixel is neither the post-processed background nor the triangle"
    assert np.all(quad[..., 3] == 1.0)
    assert 0.05 < tri.mean() < 0.4  # the triangle is there, and not everywhere
    ys, xs = np.nonzero(tri)
    qh, qw = tri.shape
    assert ys.mean() < qh / 2 and xs.mean() < qw / 2, "upside down or mirrored"


def test_the_example_post_processes_the_applications_texture(tmp_path):
    mod = _example_module()
    r = _run(tmp_path, "-o", "out.png")
    assert r.returncode == 0, r.stderr
    assert "wrote out.png" in r.stdout and "BrightnessContrast" in r.stdout
    img = np.asarray(Image.open(tmp_path / "out.png").convert("RGBA"))
    assert img.shape == (H, W, 4)
    # effects/color.fx BrightnessContrast at its defaults: saturate((c - 0.5) * 1.6 + 0.5 + 0.05)
    _check(img, mod, lambda c: np.clip((c - 0.5) * 1.6 + 0.5 + 0.05, 0, 1))


def test_the_example_with_another_technique(tmp_path):
    mod = _example_module()
    r = _run(tmp_path, "-o", "grey.png", "--technique", "GreyYIQ", "--angle", "1.2")
    assert r.returncode == 0, r.stderr
    img = np.asarray(Image.open(tmp_path / "grey.png").convert("RGBA"))
    _check(img, mod, lambda c: np.full(3, np.clip(0.299 * c[0] + 0.587 * c[1] + 0.114 * c[2], 0, 1)))


@pytest.mark.parametrize("args, message", [(["-o", "no/such/folder/x.png"], "cannot write"),
                                           (["--size", "0x0"], "at least 1x1")])
def test_the_example_reports_bad_arguments(tmp_path, args, message):
    r = _run(tmp_path, *args)
    assert r.returncode != 0 and message in r.stderr and "Traceback" not in r.stderr
    assert not list(tmp_path.iterdir())
