"""What `fxc render` writes besides the image (fxc/app/render_outputs.py, fxc/app/outputs.py):
the error heat map of `--reference` (`-o x.png` -> `x.error.png`: black where GL and the float64
reference agree, bright where a planted difference is, its numbers against the two arrays),
`--keep-targets DIR` (every intermediate target as PNG + NPY, row 0 at the top), and one-line
errors on outputs that cannot be written."""
from __future__ import annotations

import os
import subprocess
import sys

import numpy as np
import pytest

from conftest import ROOT, gl_runtime, missing_tool
from fxc.app.outputs import OutputError, write_output
from fxc.app.render_outputs import (
    ERROR_FULL_SCALE,
    error_map_path,
    heat_colours,
    pixel_errors,
    write_error_map,
    write_targets,
)
from fxc.runtime.images import load_image, to_rgba8


def fxc(*args, cwd=ROOT):
    env = dict(os.environ, PYTHONPATH=str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    env.pop("FXC_DEBUG", None)
    return subprocess.run([sys.executable, "-m", "fxc", *args], capture_output=True, text=True, cwd=cwd,
                          env=env, timeout=300)


def egl_or_skip(proc):
    if "FX4001" in proc.stderr:
        missing_tool("no EGL OpenGL context", "CI must provide Mesa EGL")


def png(path):
    """An 8-bit PNG as its integer values 0..255."""
    return np.round(np.asarray(load_image(str(path)), np.float64) * 255).astype(np.int64)


# ----------------------------------------------------------------------------- the colour scale
def test_error_map_path():
    assert error_map_path("out/x.png") == "out/x.error.png"
    assert error_map_path("x.npy") == "x.error.png"
    assert error_map_path("a.b/x") == "a.b/x.error.png"


def test_heat_colours_scale():
    full = ERROR_FULL_SCALE
    err = np.array([[0.0, full / 3, 2 * full / 3, full, 10 * full, np.inf, full / 6]])
    c = heat_colours(err)
    assert c.shape == (1, 7, 4) and c.dtype == np.float32
    np.testing.assert_allclose(c[0, :, 3], 1.0)
    np.testing.assert_allclose(c[0, 0, :3], [0, 0, 0])            # agree: black
    np.testing.assert_allclose(c[0, 1, :3], [1, 0, 0], atol=1e-6)  # a third: red
    np.testing.assert_allclose(c[0, 2, :3], [1, 1, 0], atol=1e-6)  # two thirds: yellow
    np.testing.assert_allclose(c[0, 3, :3], [1, 1, 1])             # full scale: white
    np.testing.assert_allclose(c[0, 4, :3], [1, 1, 1])             # beyond: white
    np.testing.assert_allclose(c[0, 5, :3], [0, 0.5, 1])           # non-finite: blue
    np.testing.assert_allclose(c[0, 6, :3], [0.5, 0, 0], atol=1e-6)


def test_pixel_errors_max_over_channels_and_non_finite():
    gl = np.zeros((2, 3, 4), np.float32)
    ref = np.zeros((2, 3, 4))
    gl[0, 1, 2] = 0.25              # one channel off
    gl[1, 0, 3] = -0.5              # alpha counts too
    gl[1, 1] = np.nan               # NaN in GL only: infinite
    gl[1, 2, 0] = ref[1, 2, 0] = np.nan   # NaN in both: agreement
    e = pixel_errors(gl, ref)
    assert e.shape == (2, 3)
    assert e[0, 0] == 0 and e[0, 1] == 0.25 and e[1, 0] == 0.5 and e[1, 1] == np.inf and e[1, 2] == 0


def test_heat_map_black_where_agreeing_bright_at_a_planted_difference(tmp_path):
    """A float32 render agrees with the reference to ~1e-6 (black at full scale 4/255); a
    planted difference of 0.05 in one channel of a block is white there, and the PNG holds
    exactly heat_colours(pixel_errors(GL, reference))."""
    import fxc
    rt = gl_runtime(size=(32, 24), format="rgba32f")
    try:
        eff = fxc.load(os.path.join(ROOT, "effects", "phong.fx"))
        frame = rt.render(eff, "Phong", reference=True)
    finally:
        rt.release()
    ref = frame.reference.image
    err = pixel_errors(frame, ref)
    assert err.max() < 1e-4                      # they agree
    planted = frame.copy()
    planted.reference = frame.reference
    planted[5:9, 10:16, 1] += 0.05
    line = write_error_map(str(tmp_path / "x.error.png"), planted)
    assert "4/255" in line and "largest 12.7" in line or "largest 12.8" in line, line
    got = png(tmp_path / "x.error.png")
    assert got.shape == (24, 32, 4)
    expect = to_rgba8(heat_colours(pixel_errors(planted, ref)))
    np.testing.assert_array_equal(got, expect)
    block = np.zeros((24, 32), bool)
    block[5:9, 10:16] = True
    assert (got[block, :3] == 255).all()           # bright (white) at the planted block
    assert (got[~block, :3] <= 1).all()    # black elsewhere (row 0 top, like the render)
    from PIL import Image
    assert "4/255" in Image.open(tmp_path / "x.error.png").text["fxc-error-scale"]


# ----------------------------------------------------------------------------- the CLI
def test_render_reference_writes_the_error_map(tmp_path):
    p = fxc("render", "effects/blur.fx", "--technique", "Box3x3", "--size", "40x32", "--reference",
            "-o", str(tmp_path / "out" / "x.png"), "--raw", str(tmp_path / "x.npy"))
    egl_or_skip(p)
    assert p.returncode == 0, p.stderr
    assert sorted(os.listdir(tmp_path / "out")) == ["x.error.png", "x.png"]
    assert f"error map: {tmp_path / 'out' / 'x.error.png'} (" in p.stdout
    assert "white >= full scale 4/255" in p.stdout
    heat = png(tmp_path / "out" / "x.error.png")
    assert heat.shape == (32, 40, 4)
    # an RGBA8 render differs from the unrounded reference by at most half a step plus the
    # 8-bit filtering of llvmpipe: never more than 2/255, so nothing is past yellow
    assert heat[..., 2].max() == 0
    assert (heat[..., 3] == 255).all()


def test_no_error_map_without_reference_or_out(tmp_path):
    p = fxc("render", "effects/phong.fx", "--size", "16x16", "-o", str(tmp_path / "x.png"))
    egl_or_skip(p)
    assert p.returncode == 0, p.stderr
    assert os.listdir(tmp_path) == ["x.png"]
    p = fxc("render", str(ROOT / "effects" / "phong.fx"), "--size", "16x16", "--reference", cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    assert os.listdir(tmp_path) == ["x.png"] and "error map" not in p.stdout


def test_keep_targets_png_and_npy_row_0_top(tmp_path):
    """bloom.fx over an input whose top half is red and bottom half blue: every target as
    NAME.png + NAME.npy, quarter-size targets at a quarter of the size, the PNG the RGBA8 view of
    the NPY, SceneTexture's row 0 the input's top (red)."""
    from fxc.runtime.images import save_png
    img = np.zeros((32, 48, 4), np.float32)
    img[:16, :, 0] = 1.0
    img[16:, :, 2] = 1.0
    img[..., 3] = 1.0
    save_png(str(tmp_path / "in.png"), img)
    p = fxc("render", "effects/bloom.fx", "--size", "48x32", "--input", str(tmp_path / "in.png"),
            "--keep-targets", str(tmp_path / "kt"), "-o", str(tmp_path / "out.png"))
    egl_or_skip(p)
    assert p.returncode == 0, p.stderr
    names = ("BlurTempTexture", "BlurTexture", "BrightTexture", "SceneTexture")
    assert sorted(os.listdir(tmp_path / "kt")) == sorted(f"{n}.{e}" for n in names for e in ("npy", "png"))
    assert f"targets: 4 into {tmp_path / 'kt'}" in p.stdout
    for n in names:
        a = np.load(tmp_path / "kt" / f"{n}.npy")
        assert a.dtype == np.float32 and a.shape == ((32, 48, 4) if n == "SceneTexture" else (8, 12, 4)), n
        np.testing.assert_array_equal(png(tmp_path / "kt" / f"{n}.png"), to_rgba8(a))
    scene = np.load(tmp_path / "kt" / "SceneTexture.npy")
    np.testing.assert_allclose(scene[0, :, :3], [[1, 0, 0]] * 48)
    np.testing.assert_allclose(scene[-1, :, :3], [[0, 0, 1]] * 48)
    bright = np.load(tmp_path / "kt" / "BrightTexture.npy")   # threshold 0.5: 1 - 0.5 in red on top
    np.testing.assert_allclose(bright[0, :, :3], [[0.5, 0, 0]] * 12, atol=1e-3)


def test_unwritable_outputs_are_one_line_errors(tmp_path):
    (tmp_path / "afile").write_text("x")
    p = fxc("render", "effects/bloom.fx", "--size", "16x16", "--keep-targets", str(tmp_path / "afile" / "kt"))
    egl_or_skip(p)
    assert p.returncode == 1
    # (named by the path component that is in the way, as `mkdir -p` names it)
    assert p.stderr.strip().splitlines()[-1] == f"fxc: error: cannot write '{tmp_path / 'afile'}': Not a directory"
    assert "Traceback" not in p.stderr
    (tmp_path / "x.error.png").mkdir()   # the error map's path is a folder
    p = fxc("render", "effects/phong.fx", "--size", "16x16", "--reference", "-o", str(tmp_path / "x.png"))
    assert p.returncode == 1
    assert p.stderr.strip().splitlines()[-1] == f"fxc: error: cannot write '{tmp_path / 'x.error.png'}': Is a directory"


# ----------------------------------------------------------------------------- write_output
def test_write_output_is_atomic_and_reports_one_line(tmp_path):
    write_output(str(tmp_path / "a" / "b.txt"), "one")
    assert (tmp_path / "a" / "b.txt").read_text() == "one"
    write_output(str(tmp_path / "a" / "b.txt"), b"two")
    assert (tmp_path / "a" / "b.txt").read_text() == "two"

    def fails(tmp):
        open(tmp, "w").write("half")
        raise OSError(28, "No space left on device")

    with pytest.raises(OutputError) as e:
        write_output(str(tmp_path / "a" / "b.txt"), fails)
    assert str(e.value) == f"cannot write '{tmp_path / 'a' / 'b.txt'}': No space left on device"
    assert (tmp_path / "a" / "b.txt").read_text() == "two"       # the old file stays
    assert os.listdir(tmp_path / "a") == ["b.txt"]               # no temporary file left
    (tmp_path / "f").write_text("")
    with pytest.raises(OutputError, match=r"^cannot write '.*/f': Not a directory$"):  # the file in the way
        write_output(str(tmp_path / "f" / "x" / "y.png"), b"")
    with pytest.raises(OutputError, match=r"^cannot write '/proc/fxc-test\.png': "):
        write_output("/proc/fxc-test.png", b"")
    os.umask(old := os.umask(0o022))
    write_output(str(tmp_path / "mode.txt"), "m")
    assert os.stat(tmp_path / "mode.txt").st_mode & 0o777 == 0o666 & ~old


def test_write_targets_api(tmp_path):
    a = np.linspace(-0.5, 2.0, 2 * 3 * 4, dtype=np.float32).reshape(2, 3, 4)
    paths = write_targets(str(tmp_path / "k"), {"T": a})
    assert paths == [str(tmp_path / "k" / "T.png"), str(tmp_path / "k" / "T.npy")]
    np.testing.assert_array_equal(np.load(paths[1]), a)
    np.testing.assert_array_equal(png(paths[0]), to_rgba8(a))
