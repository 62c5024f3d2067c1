"""The effect library (tests/in/library/, see its README.md): effect files in the style of the
FX Composer shader library, the DirectX SDK samples and MikuMikuEffect-style suites.

For every `.fx` file under the library (recursively):
* `fxc check` reports no errors, and exactly the warning codes its `// EXPECT-WARN:` header
  names (each of them at least once, no other);
* every technique renders through its own Script at 64x64 (object effects on the sphere,
  post-processes over `library_input()`), with no run-time warning but those its
  `// EXPECT-RUN-WARN:` header names, to a non-trivial image (several colours, not one flat
  colour) equal to the snapshot `tests/out/library/<path>/<technique>.png` within 1/255 per
  channel (RGBA8 rounding) on all but 0.5% of the pixels (silhouette pixels can flip between
  Mesa builds) and 4/255 everywhere.

Regenerate snapshots with `pytest tests/test_library.py --update-snapshots` and look at them.
Feature-specific checks against numpy live beside each feature's tests; this module is the
"every file of the library checks and renders" net.
"""
from __future__ import annotations

import os
import re
from pathlib import Path

import numpy as np
import pytest

from conftest import ROOT, gl_runtime

LIBRARY = ROOT / "tests" / "in" / "library"
SNAPSHOTS = ROOT / "tests" / "out" / "library"
SIZE = (64, 64)


def library_files() -> list[Path]:
    return sorted(p for p in LIBRARY.rglob("*.fx") if p.is_file())


def rel(p: Path) -> str:
    return p.relative_to(LIBRARY).as_posix()


def header(path: Path) -> dict:
    """The `// KEY: value` lines at the top of a library file (before the first non-comment)."""
    out: dict = {"EXPECT-WARN": set(), "EXPECT-RUN-WARN": set(), "RENDER": {}}
    for raw in path.read_bytes().decode("latin-1").splitlines():
        line = raw.strip()
        if not line:
            continue
        if not line.startswith("//"):
            break
        m = re.match(r"//\s*(EXPECT-WARN|EXPECT-RUN-WARN|RENDER):\s*(.*)$", line)
        if not m:
            continue
        key, value = m.groups()
        if key == "RENDER":
            for item in value.split():
                if "=" in item:
                    k, v = item.split("=", 1)
                    out["RENDER"][k] = v
        else:
            out[key] |= set(value.split())
    return out


def library_input(size=SIZE) -> np.ndarray:
    """The image post-processes draw at ScriptExternal: smooth gradients, a bright disc (for
    thresholds and blooms), hard edges (for edge detectors) and a grey ramp; alpha 1."""
    w, h = size
    y, x = np.mgrid[0:h, 0:w].astype(np.float64)
    u, v = (x + 0.5) / w, (y + 0.5) / h
    img = np.zeros((h, w, 4))
    img[..., 0] = u
    img[..., 1] = v
    img[..., 2] = 0.5 + 0.5 * np.sin(6.0 * u + 3.0 * v)
    disc = (u - 0.65) ** 2 + (v - 0.35) ** 2 < 0.03
    img[disc, :3] = (1.0, 0.95, 0.8)
    box = (u > 0.15) & (u < 0.4) & (v > 0.55) & (v < 0.85)
    img[box, :3] = (0.05, 0.1, 0.6)
    img[v > 0.92, :3] = u[v > 0.92][:, None]
    img[..., 3] = 1.0
    return np.round(img * 255) / 255


FILES = library_files()


def test_library_has_enough_files():
    assert len(FILES) >= 25, f"the library has {len(FILES)} effect files; the issue asks for 25"


@pytest.mark.parametrize("path", FILES, ids=rel)
def test_library_file_checks_clean(path):
    from fxc.effect.load import run_frontend
    r = run_frontend(str(path))
    errors = [d for d in r.diagnostics.items if d.severity == "error"]
    assert not errors, r.diagnostics.render()
    seen = {d.code for d in r.diagnostics.items if d.severity == "warning"}
    expected = header(path)["EXPECT-WARN"]
    assert seen == expected, (f"warnings {sorted(seen)}, header says {sorted(expected)}\n"
                              + r.diagnostics.render())


def _cases():
    import fxc
    from fxc.diagnostics import FxError
    out = []
    for p in FILES:
        try:
            eff = fxc.load(str(p))
        except FxError:
            out.append(pytest.param(p, None, id=rel(p) + ":<load>"))
            continue
        skip = set(header(p)["RENDER"].get("skip", "").split(",")) - {""}
        for t in eff.techniques:
            if t.name not in skip:
                out.append(pytest.param(p, t.name, id=f"{rel(p)}:{t.name}"))
    return out


@pytest.fixture(scope="module")
def rt():
    r = gl_runtime(size=SIZE)
    yield r
    r.release()


def _load_snapshot(path: Path) -> np.ndarray:
    from fxc.runtime.images import load_image
    return np.asarray(load_image(str(path)), np.float64)


def _render(rt, path: Path, technique: str):
    import fxc
    from fxc.app.gallery import is_post_process
    eff = fxc.load(str(path))
    opts = header(path)["RENDER"]
    size = tuple(int(s) for s in opts.get("size", "64x64").split("x"))
    kw = {"size": size}
    if is_post_process(eff):
        kw["input"] = library_input(size)
    else:
        kw["mesh"] = opts.get("mesh", "sphere")
    frame = rt.render(eff, technique, **kw)
    rt.release_effect(eff)
    return eff, frame


@pytest.mark.parametrize("path,technique", _cases())
def test_library_technique_renders(rt, path, technique, update_snapshots):
    assert technique is not None, f"{rel(path)} does not load"
    _, frame = _render(rt, path, technique)
    img = np.asarray(frame, np.float64)
    assert np.isfinite(img).all()
    allowed = header(path)["EXPECT-RUN-WARN"]
    warned = {d.code for d in frame.diagnostics if d.severity == "warning"}
    assert warned <= allowed, [str(d) for d in frame.diagnostics]
    assert not getattr(frame, "placeholders", None), f"checker placeholders: {frame.placeholders}"
    q = np.round(np.clip(img, 0, 1) * 255).astype(np.int64)
    colours = np.unique(q.reshape(-1, 4), axis=0)
    assert len(colours) >= 4, f"{technique}: a flat image ({len(colours)} colours)"
    snap = SNAPSHOTS / rel(path) / f"{technique}.png"
    if update_snapshots:
        from fxc.runtime.images import save_png
        snap.parent.mkdir(parents=True, exist_ok=True)
        save_png(str(snap), img)
        return
    if not snap.exists():
        pytest.fail(f"missing snapshot {snap.relative_to(ROOT)}; run pytest --update-snapshots and look at it")
    want = _load_snapshot(snap)
    assert want.shape == img.shape
    diff = np.abs(np.round(np.clip(img, 0, 1) * 255) - np.round(want * 255))
    off = (diff.max(axis=-1) > 1).mean()
    assert diff.max() <= 4 and off <= 0.005, (
        f"{rel(path)}:{technique} differs from its snapshot: max {diff.max():.0f}/255, "
        f"{off:.2%} of pixels over 1/255")


def test_snapshot_folder_has_no_strays():
    """Every snapshot belongs to a technique that is rendered (renamed effects leave none)."""
    if not SNAPSHOTS.exists():
        return
    wanted = {SNAPSHOTS / rel(c.values[0]) / f"{c.values[1]}.png" for c in _cases() if c.values[1]}
    strays = [p for p in SNAPSHOTS.rglob("*.png") if p not in wanted]
    assert not strays, [str(p.relative_to(ROOT)) for p in strays]


def test_library_input_is_deterministic():
    a, b = library_input(), library_input()
    assert np.array_equal(a, b) and a.shape == (64, 64, 4)
    assert os.path.isdir(LIBRARY / "include")


@pytest.mark.parametrize("target", ["glsl330", "glsl450", "essl300"])
@pytest.mark.parametrize("path", FILES, ids=rel)
def test_library_passes_validate_in_every_target(path, target, tmp_path):
    """Every pass of every library file (every element of a shader array too) is accepted by
    glslangValidator in each GLSL target, not only linked by llvmpipe in the default one."""
    import subprocess

    from conftest import require_tool
    from fxc.back.glsl import compile_pass
    from fxc.effect.load import run_frontend
    tool = require_tool("glslangValidator")
    r = run_frontend(str(path))
    assert r.effect is not None and not r.diagnostics.has_errors, r.diagnostics.render()
    files = []
    for t in r.effect.techniques:
        for p in t.passes:
            if p.vertex is None:
                continue  # (a pass with no vertex shader draws nothing: FX3003 at run time)
            selections = [None] + [{stage: i} for stage, sel in p.selectors.items()
                                   for i, ep in enumerate(sel.elements) if ep is not None]
            for k, select in enumerate(selections):
                kw = {"select": select} if select else {}
                pp = compile_pass(r.effect, t.name, p.name, target, r.diagnostics, **kw)
                assert pp is not None and pp.ok, r.diagnostics.render(caret=False)
                for ext, src in (("vert", pp.vertex), ("frag", pp.fragment)):
                    if src:
                        f = tmp_path / f"{len(files)}_{t.name}_{p.name}_{k}.{ext}"
                        f.write_text(src, encoding="utf-8")
                        files.append(f)
    assert files, "no pass to validate"
    proc = subprocess.run([tool, *map(str, files)], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout[-4000:]
