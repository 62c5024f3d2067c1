"""Error goldens: each tests/errors/*.fx holds one mistake; its first line says which
diagnostic codes it must produce (`// EXPECT: X3004` — errors and warnings, in source order).
The full rendered diagnostics (location, code, message, caret line, notes) are compared with
tests/errors/<name>.expected (regenerate with `pytest --update-snapshots`)."""
from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import ROOT, compare_snapshot
from fxc.effect.load import run_frontend

ERRORS = sorted((ROOT / "tests" / "errors").glob("*.fx"))
_EXPECT = re.compile(r"//\s*EXPECT:\s*(.*)")


def expected_codes(path: Path) -> list[str]:
    first = path.read_text(encoding="utf-8", errors="replace").splitlines()[0]
    m = _EXPECT.match(first)
    assert m, f"{path.name}: first line must be // EXPECT: CODE[, CODE...]"
    return [c.strip() for c in m.group(1).split(",") if c.strip()]


def test_there_are_enough_distinct_mistakes():
    assert len(ERRORS) >= 30
    assert len({tuple(expected_codes(p)) for p in ERRORS}) >= 25


@pytest.mark.parametrize("path", ERRORS, ids=lambda p: p.stem)
def test_error_golden(path, in_root, update_snapshots):
    rel = path.relative_to(ROOT).as_posix()
    r = run_frontend(rel)
    got = [d.code for d in r.diagnostics.sorted() if d.severity in ("error", "warning")]
    assert got == expected_codes(path), r.diagnostics.render()
    for d in r.diagnostics.items:
        if d.severity == "error":
            assert d.loc is not None, f"error without a location: {d.render()}"
    compare_snapshot(path.with_suffix(".expected"), r.diagnostics.render() + "\n", update_snapshots)


@pytest.mark.parametrize("path", ERRORS[:6], ids=lambda p: p.stem)
def test_cli_reports_without_traceback(path, in_root):
    rel = path.relative_to(ROOT).as_posix()
    p = subprocess.run([sys.executable, "-m", "fxc", "check", rel], capture_output=True, text=True, cwd=ROOT)
    assert "Traceback" not in p.stderr + p.stdout
    assert p.returncode in (0, 1)
    assert rel.split("/")[-1] in p.stderr
