"""manifest.json, byte for byte: the `fxc compile` manifest of every shipped effect (GLSL 330)
matches its golden in tests/out/manifest/ (the text `json.dumps(..., indent=2)` writes; the
goldens were written by the encoder it replaced, so the change of encoder changed no byte).
Regenerate with `pytest --update-snapshots` when a manifest changes on purpose."""
from __future__ import annotations

from pathlib import Path

import pytest

from conftest import ROOT, compare_snapshot
from fxc.app.compile import compile_effect, render_outputs
from fxc.effect.load import run_frontend

EFFECTS = sorted((ROOT / "effects").glob("*.fx"))


@pytest.mark.parametrize("path", EFFECTS, ids=lambda p: p.name)
def test_manifest_text(path: Path, in_root, update_snapshots):
    r = run_frontend(path.relative_to(ROOT).as_posix())
    assert r.effect is not None and not r.diagnostics.has_errors
    files = dict(render_outputs(r.effect, compile_effect(r.effect, "glsl330"), "glsl330"))
    compare_snapshot(ROOT / "tests" / "out" / "manifest" / f"{path.stem}.json", files["manifest.json"].decode("utf-8"),
                     update_snapshots)
