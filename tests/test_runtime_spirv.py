"""The runtime's `spirv` backend: every technique of every shipped effect renders the same image
through GLSL and through SPIR-V (glslang's OpenGL SPIR-V of our GLSL 450, loaded with
glShaderBinary + glSpecializeShader, uniforms by location), within 1 LSB in RGBA8; object
effects on a torus, post-process effects over a known input image."""
from __future__ import annotations

import glob
import os

import numpy as np
import pytest

from conftest import require_tool
from effects_util import EFFECTS, runtime

W, H = 48, 40
FILES = sorted(os.path.basename(f) for f in glob.glob(os.path.join(EFFECTS, "*.fx")))


@pytest.fixture(scope="module")
def pair():
    require_tool("glslangValidator")
    a = runtime(size=(W, H))
    try:
        b = runtime(size=(W, H), backend="spirv")
    except Exception:
        a.release()
        raise
    yield a, b
    a.release()
    b.release()


def _input():
    rng = np.random.default_rng(3)
    img = rng.integers(0, 256, (H, W, 4)).astype(np.float32) / 255
    img[..., 3] = 1
    img[8:20, 10:30, :3] = 1.0
    return img


@pytest.mark.parametrize("name", FILES)
def test_glsl_and_spirv_render_the_same(pair, name):
    import fxc
    a, b = pair
    eff = fxc.load(os.path.join(EFFECTS, name))
    img = _input()
    for t in eff.techniques:
        fa = a.render(eff, t.name, mesh="torus", input=img)
        fb = b.render(eff, t.name, mesh="torus", input=img)
        assert np.isfinite(np.asarray(fb)).all()
        assert np.asarray(fa).std() > 0.01, f"{name} {t.name}: a flat image proves nothing"
        diff = np.abs(np.asarray(fa, np.float64) - np.asarray(fb, np.float64)).max() * 255
        assert diff <= 1.0 + 1e-6, f"{name} {t.name}: glsl vs spirv differ by {diff:.2f} LSB"
        progs = list(b._state(eff).programs.values())
        assert progs and all(type(p).__name__ == "SpirvProgram" for p in progs if p is not None)


def test_spirv_comparison_can_fail(pair):
    import fxc
    a, b = pair
    eff = fxc.load(os.path.join(EFFECTS, "phong.fx"))
    fa = a.render(eff, "Phong", mesh="torus")
    fb = b.render(eff, "Phong", mesh="torus", params={"lightPosition": [10.0, -10.0, -10.0]})
    assert np.abs(np.asarray(fa) - np.asarray(fb)).max() * 255 > 1.0


def test_spirv_backend_without_glslang_is_a_clear_error(pair, tmp_path, monkeypatch):
    """The glslang route without glslang is FX3006; the direct route needs no tool at all."""
    import fxc
    from fxc.diagnostics import FxError
    monkeypatch.setenv("PATH", str(tmp_path))
    r = runtime(size=(8, 8), backend="spirv", spirv_via="glslang")
    direct = runtime(size=(8, 8), backend="spirv")
    try:
        eff = fxc.load(os.path.join(EFFECTS, "phong.fx"))
        with pytest.raises(FxError) as ei:
            r.render(eff, "Phong")
        assert ei.value.diagnostics[0].code == "FX3006" and "glslang-tools" in str(ei.value)
        frame = direct.render(eff, "Phong")
        assert np.asarray(frame).shape[:2] == (8, 8)
    finally:
        r.release()
        direct.release()


def test_cli_render_backend_spirv(tmp_path):
    import subprocess
    import sys
    require_tool("glslangValidator")
    root = os.path.dirname(EFFECTS)
    out = {}
    for backend in ("glsl", "spirv"):
        out[backend] = tmp_path / f"{backend}.npy"
        r = subprocess.run([sys.executable, "-m", "fxc", "render", os.path.join(EFFECTS, "toon.fx"), "--size", "32x24",
                            "--backend", backend, "--raw", str(out[backend])], capture_output=True, text=True,
                           env=dict(os.environ, PYTHONPATH=root))
        assert r.returncode == 0, r.stderr
        assert backend in r.stdout
    assert np.abs(np.load(out["glsl"]) - np.load(out["spirv"])).max() <= 1 / 255 + 1e-6
