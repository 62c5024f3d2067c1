"""Shared test setup.

* `--update-snapshots` rewrites the golden files (tests/out/**, tests/errors/*.expected)
  instead of comparing; review the diff before committing.
* fxc's compile cache goes to a temporary folder (FXC_CACHE_DIR) for the whole run.
* Under CI (CI=true) tests that need an external tool (GL context, glslang, spirv-val) must
  fail, not skip, when it is missing: use `require_tool()`.
"""
from __future__ import annotations

import os
import shutil
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
# the compile cache of the tests' own fxc runs lives in a throwaway folder, never in ~/.cache
# (subprocesses inherit it); tests of the cache itself set their own
if "FXC_CACHE_DIR" not in os.environ:
    import tempfile
    os.environ["FXC_CACHE_DIR"] = tempfile.mkdtemp(prefix="fxc-test-cache-")
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))


def pytest_addoption(parser):
    parser.addoption("--update-snapshots", action="store_true", default=False,
                     help="rewrite golden/snapshot files instead of comparing")


@pytest.fixture
def update_snapshots(request) -> bool:
    return request.config.getoption("--update-snapshots")


@pytest.fixture
def in_root(monkeypatch):
    """Run with the repository root as working directory so paths in outputs are relative."""
    monkeypatch.chdir(ROOT)
    return ROOT


def missing_tool(msg: str, ci_msg: str):
    """Something a test needs is missing: skip locally, fail under CI (a skip there would hide
    a broken install)."""
    if os.environ.get("CI", "").lower() == "true":
        pytest.fail(f"{msg} - {ci_msg}")
    pytest.skip(msg)


def require_tool(name: str) -> str:
    """Path of an external program; skip locally, fail under CI, when it is missing."""
    path = shutil.which(name)
    if path is None:
        missing_tool(f"{name} not found (Debian package: glslang-tools / spirv-tools)", "CI must install it")
    return path


def gl_runtime(**kw):
    """An `fxc.Runtime(**kw)` on a headless EGL context; skip locally, fail under CI, without one."""
    import fxc
    try:
        return fxc.Runtime(**kw)
    except Exception as exc:  # noqa: BLE001
        missing_tool(f"no EGL OpenGL context ({exc})", "CI must provide Mesa EGL")


def gl_context():
    """An application's own ModernGL context (headless EGL), as a program embedding fxc makes
    it; skip locally, fail under CI, without one."""
    import moderngl
    try:
        return moderngl.create_standalone_context(backend="egl")
    except Exception as exc:  # noqa: BLE001
        missing_tool(f"no EGL OpenGL context ({exc})", "CI must provide Mesa EGL")


def compare_snapshot(path: Path, actual: str, update: bool) -> None:
    if update:
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(actual, encoding="utf-8")
        return
    if not path.exists():
        pytest.fail(f"missing snapshot {path.relative_to(ROOT)}; run pytest --update-snapshots and review it")
    expected = path.read_text(encoding="utf-8")
    if expected != actual:
        import difflib
        diff = "".join(difflib.unified_diff(expected.splitlines(True), actual.splitlines(True),
                                            str(path.relative_to(ROOT)), "actual", n=2))
        pytest.fail(f"snapshot differs: {path.relative_to(ROOT)}\n{diff[:6000]}")
