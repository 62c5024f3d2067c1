"""`fxc compile`: output files, manifest (reflection, left-out lists, D3D registers), options."""
from __future__ import annotations

import json
import os
import subprocess
import sys

from conftest import ROOT


def fxc(*args):
    env = {k: v for k, v in os.environ.items() if k != "FXC_DEBUG"}
    return subprocess.run([sys.executable, "-m", "fxc", *args], capture_output=True, text=True, cwd=ROOT, env=env)


def test_compile_writes_passes_and_manifest(tmp_path):
    out = tmp_path / "o"
    p = fxc("compile", "effects/phong.fx", "-t", "glsl450", "-o", str(out), "--report")
    assert p.returncode == 0, p.stderr
    assert (out / "Phong" / "p0.vert").read_text().startswith("#version 450")
    assert (out / "BlinnPhong" / "p0.frag").exists()
    m = json.loads((out / "manifest.json").read_text())
    assert m["target"] == "glsl450" and {(x["technique"], x["pass"]) for x in m["passes"]} == {
        ("Phong", "p0"), ("BlinnPhong", "p0")}
    regs = {r["name"]: r for r in m["d3d_registers"]["d3d9"]}
    assert regs["matW"]["register"] == "c0" and regs["matW"]["rows"] == 4
    assert "Script" not in regs  # unused parameters get no D3D9 register
    phong = next(x for x in m["passes"] if x["technique"] == "Phong")
    assert "float4 BlinnPS(v2f)" in phong["left_out"]["functions"] or any(
        "BlinnPS" in f for f in phong["left_out"]["functions"])
    assert "left out" in p.stdout  # --report


def test_fxc_exe_spellings_and_technique_filter(tmp_path):
    out = tmp_path / "o2"
    p = fxc("compile", "/T", "fx_2_0", "/Fo", str(out), "--technique", "BlinnPhong", "effects/phong.fx")
    assert p.returncode == 0, p.stderr
    assert (out / "BlinnPhong" / "p0.vert").exists() and not (out / "Phong").exists()
    assert json.loads((out / "manifest.json").read_text())["target"] == "glsl330"


def test_compile_of_bad_input_is_diagnostics(tmp_path):
    out = tmp_path / "o3"
    p = fxc("compile", "tests/errors/undeclared_identifier.fx", "-o", str(out))
    assert p.returncode == 1 and "X3004" in p.stderr and "Traceback" not in p.stderr
    assert not (out / "manifest.json").exists()
