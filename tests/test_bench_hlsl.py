"""The per-effect benchmark's inputs (tools/bench_data/<effect>/<stage>.hlsl, the plain HLSL a
user without fxc would give glslang) still compile, are current with the shipped effects, and
the benchmark script runs.  No timings are checked here (tools/bench/per_effect.py reports them)."""
from __future__ import annotations

import subprocess
import sys

import pytest

from conftest import ROOT, require_tool

sys.path.insert(0, str(ROOT / "tools"))
from make_bench_hlsl import HEADER, pass_stages, stage_files  # noqa: E402

STAGES = stage_files()
FILES = [(f, args) for files in STAGES.values() for f, args in files]


def test_every_shipped_effect_has_its_stages():
    effects = sorted(p.stem for p in (ROOT / "effects").glob("*.fx"))
    assert sorted(STAGES) == effects
    assert all(STAGES[e] for e in effects)


def test_pass_stages_are_the_effects_passes():
    """The benchmark's primary count: one glslang run per shader of every pass of every
    technique, read from the stage files' second lines, is what the effect model lists."""
    from fxc.effect.load import run_frontend
    got = pass_stages()
    for e, files in got.items():
        fe = run_frontend(str(ROOT / "effects" / f"{e}.fx"))
        want = sorted(f"{t.name}/{p.name}/{stage}" for t in fe.effect.techniques for p in t.passes
                      for stage in p.shaders)
        stage = {"vert": "vertex", "frag": "pixel"}
        have = sorted(f"{u}/{stage[args[3]]}" for _, args, used_by in files for u in used_by)
        assert have == want, e
    assert sum(len(u) for _, _, u in got["phong"]) == 4  # the "four glslangValidator runs"


def test_stage_files_are_current():
    """A changed effect (or printer) needs `python tools/make_bench_hlsl.py` rerun."""
    p = subprocess.run([sys.executable, str(ROOT / "tools" / "make_bench_hlsl.py"), "--check"],
                       capture_output=True, text=True, cwd=ROOT)
    assert p.returncode == 0, p.stdout + p.stderr[-3000:]


@pytest.mark.parametrize("path,args", FILES, ids=[f"{f.parent.name}/{f.name}" for f, _ in FILES])
def test_stage_compiles_with_glslang(path, args, tmp_path):
    glslang = require_tool("glslangValidator")
    text = path.read_text(encoding="utf-8")
    assert HEADER.match(text).group(0).split()[-1] == f"{path.parent.name}/{path.name}"
    assert "technique" not in text and "sampler_state" not in text and "texture " not in text
    p = subprocess.run([glslang, *args, "-o", str(tmp_path / "out.spv"), str(path)], capture_output=True, text=True)
    assert p.returncode == 0, p.stdout[-3000:] + p.stderr[-3000:]
    assert (tmp_path / "out.spv").stat().st_size > 0


def test_single_stage_file_compiles(tmp_path):
    glslang = require_tool("glslangValidator")
    p = subprocess.run([glslang, "-D", "-V", "-S", "frag", "-e", "main", "-o", str(tmp_path / "ps.spv"),
                        str(ROOT / "tools" / "bench_data" / "phong_ps.hlsl")], capture_output=True, text=True)
    assert p.returncode == 0, p.stdout[-3000:]


def test_per_effect_bench_runs():
    require_tool("glslangValidator")
    p = subprocess.run([sys.executable, str(ROOT / "tools" / "bench" / "per_effect.py"), "--quick", "--pairs", "1",
                        "--only", "phong", "--no-wheel"], capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert p.returncode == 0, p.stderr[-3000:]
    rows = [ln for ln in p.stdout.splitlines() if ln.startswith("| ")]
    assert [r.split(" | ")[0] for r in rows[1:]] == ["| phong.fx", "| **all 1 effects**",
                                                      "| phong.fx vs phong_ps.hlsl only (old single-stage row)"]
    cells = rows[1].split(" | ")
    assert cells[1] == "4"  # pass stages: Phong/p0 and BlinnPhong/p0, a VS and a PS each
    assert cells[8] == "3"  # distinct stages: LightingVS, LightingPS, BlinnPS (the shared VS once)


def test_compile_profile_runs():
    """tools/bench/profile_compile.py (the phases of one cold compile) imports the compile path
    by its module names: it must follow the package layout."""
    p = subprocess.run([sys.executable, str(ROOT / "tools" / "bench" / "profile_compile.py"), "effects/texture.fx"],
                       capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert p.returncode == 0, p.stderr[-3000:]
    phases = [ln.split(" | ")[0] for ln in p.stdout.splitlines() if ln.startswith("| ")]
    assert "| parse" in phases and "| GLSL backend (every pass)" in phases, p.stdout
