"""Lint and types, as CI runs them: `ruff check fxc tools tests`, `ruff format --check fxc` and
`mypy` (configured in pyproject.toml: rule set, per-file ignores, mypy's files and overrides).
A missing ruff or mypy skips locally and fails under CI=true (`pip install -e '.[test]'`)."""
from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

from conftest import ROOT, missing_tool


def _tool(name: str) -> list[str]:
    """The command for `name`: the console script beside this interpreter (the venv's), else on PATH."""
    here = Path(sys.executable).with_name(name)
    found = str(here) if here.is_file() else shutil.which(name)
    if found is None:
        missing_tool(f"{name} not found (pip install -e '.[test]')", "CI must install the test extra")
    return [str(found)]


def _run(cmd: list[str]) -> subprocess.CompletedProcess:
    return subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)


def test_ruff_check():
    r = _run([*_tool("ruff"), "check", "fxc", "tools", "tests"])
    assert r.returncode == 0, r.stdout[-6000:] + r.stderr[-2000:]


def test_ruff_format():
    r = _run([*_tool("ruff"), "format", "--check", "fxc"])
    assert r.returncode == 0, r.stdout[-6000:] + r.stderr[-2000:]


def test_mypy():
    r = _run([*_tool("mypy")])
    assert r.returncode == 0, r.stdout[-6000:] + r.stderr[-2000:]
