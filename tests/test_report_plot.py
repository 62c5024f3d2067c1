"""`fxc report`'s plot and its explanation (fxc/app/report.py): every point labelled with its
technique and knob (a technique's sizes joined, labelled once at the largest), exact rows (RMS 0)
on a floor line a decade below the smallest error, said in accuracy.md and drawn in the PNG."""
from __future__ import annotations

import os

import pytest

from fxc.app import report as R


def row(group, technique, knob, size, rms, ms, effect="blur.fx"):
    r = R.Row(R.Case(group, effect, technique, size, knob=knob))
    r.rms, r.max_abs, r.gl_ms = rms, (0.0 if rms == 0 else rms * 3), ms
    return r


ROWS = [
    row("techniques", "Box3x3", "", (16, 16), 1e-3, 0.5),
    row("techniques", "Box3x3", "", (64, 64), 2e-3, 1.5),
    row("techniques", "SquareWave", "", (16, 16), 0.0, 0.4, "procedural.fx"),
    row("techniques", "SquareWave", "", (64, 64), 0.0, 0.9, "procedural.fx"),
    row("blur repetitions", "Repeated", "BlurRepeats=4", (32, 32), 3.2e-4, 2.0),
    row("procedural filtering", "SquareWave", "SquareWave freq=15", (32, 32), 0.0, 0.7, "procedural.fx"),
    row("bloom downsample", "Bloom", "1/4", (32, 32), 5e-4, 3.0, "bloom.fx"),
]


def test_points_are_labelled_with_technique_and_knob():
    pts = R.plot_points(ROWS)
    labels = [p["label"] for p in pts]
    assert labels == ["", "Box3x3", "", "SquareWave", "Repeated BlurRepeats=4", "SquareWave freq=15", "Bloom 1/4"]
    assert pts[0]["series"] == pts[1]["series"] == ("blur.fx", "Box3x3")
    assert pts[4]["series"] is None


def test_exact_rows_sit_on_the_floor():
    assert R.exact_floor(ROWS) == pytest.approx(1e-5)      # the decade below 3.2e-4
    assert R.exact_floor([ROWS[2]]) == 1e-6                # no non-zero error at all
    pts = R.plot_points(ROWS)
    exact = [p for p in pts if p["exact"]]
    assert len(exact) == 3 and all(p["y"] == pytest.approx(1e-5) for p in exact)
    assert all(p["y"] == r.rms for p, r in zip(pts, ROWS) if not p["exact"])
    note = R.exact_note(ROWS)
    assert "RMS 0" in note and "hollow markers on the dotted line at 1e-05" in note


def test_markdown_explains_exact_rows(tmp_path):
    R.write_markdown(ROWS, str(tmp_path / "a.md"), "machine", "fxc report")
    md = (tmp_path / "a.md").read_text()
    assert R.exact_note(ROWS) in md
    assert "| procedural.fx | SquareWave |  | 16x16 | rgba8 | 0 (exact) |" in md
    assert "| SquareWave | SquareWave freq=15 | 32x32 | 0 (exact) |" in md


def test_plot_png(tmp_path):
    pytest.importorskip("matplotlib")
    assert R.write_plot(ROWS, str(tmp_path / "p.png")) is None
    from PIL import Image
    im = Image.open(tmp_path / "p.png")
    assert im.format == "PNG" and im.size == (1300, 850)
    assert os.path.getsize(tmp_path / "p.png") > 10000


def test_unwritable_output_folder_is_one_line(tmp_path):
    import io
    (tmp_path / "afile").write_text("")
    log = io.StringIO()
    rc = R.main(str(tmp_path / "afile" / "acc"), None, [(16, 16)], (16, 16), ["color.fx:GreyYIQ"], knobs=False,
                frames=1, log=log)
    assert rc == 1
    assert log.getvalue().strip() == f"fxc: error: cannot write '{tmp_path / 'afile'}': Not a directory"
