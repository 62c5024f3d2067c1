"""Determinism: compiling the same effect gives byte-identical GLSL (every GLSL target, with the
reflection and the dead-code report) and identical `fxc info --json`, whether compiled twice in
one process or in two processes with different string-hash seeds (PYTHONHASHSEED), so no set or
dict iteration order, id() or hash() leaks into an output."""
from __future__ import annotations

import io
import json
import os
import subprocess
import sys
from contextlib import redirect_stdout
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
EFFECTS = sorted(p.relative_to(ROOT).as_posix() for p in (ROOT / "effects").glob("*.fx"))
TARGETS = ("glsl330", "glsl450", "essl300", "glsl450vk")  # the GLSL targets (SPIR-V is made from glsl450*)


def outputs(rel: str) -> dict[str, str]:
    """Every output of one effect as text: per target and pass the vertex and fragment source,
    the reflection and the left-out report, plus `fxc info --json` (through the CLI's own
    entry point) and the API's Effect.to_json()."""
    from fxc.app.cli import main as cli_main
    from fxc.back.glsl import compile_effect
    from fxc.effect.load import run_frontend

    r = run_frontend(rel)
    assert r.ok and r.effect is not None, r.diagnostics.render()
    out = {"to_json": json.dumps(r.effect.to_json(), indent=1, default=str)}
    for target in TARGETS:
        progs = compile_effect(r.effect, target)
        assert progs, (rel, target)
        for (tech, ps), pp in progs.items():
            k = f"{target}/{tech}/{ps}"
            out[k + ".vert"] = pp.vertex
            out[k + ".frag"] = pp.fragment
            out[k + ".json"] = json.dumps({"reflection": pp.reflection, "left_out": pp.report},
                                          indent=1, default=str)
    buf = io.StringIO()
    with redirect_stdout(buf):
        rc = cli_main(["info", rel, "--json"])
    assert rc == 0, (rel, rc)
    out["info --json"] = buf.getvalue()
    return out


def all_outputs() -> dict[str, str]:
    res = {}
    for rel in EFFECTS:
        for k, v in outputs(rel).items():
            res[f"{rel}:{k}"] = v
    return res


def test_effects_are_found():
    assert len(EFFECTS) >= 10


@pytest.mark.parametrize("rel", EFFECTS)
def test_same_output_twice_in_one_process(rel, monkeypatch):
    monkeypatch.chdir(ROOT)
    a = outputs(rel)
    b = outputs(rel)
    assert a.keys() == b.keys()
    diff = [k for k in a if a[k] != b[k]]
    assert not diff, f"{rel}: differs between two compiles in one process: {diff}"


_CHILD = r"""
import json, sys
sys.path.insert(0, sys.argv[1])
from tests.test_determinism import all_outputs
json.dump(all_outputs(), sys.stdout)
"""


def _child(seed: str) -> dict[str, str]:
    env = dict(os.environ, PYTHONHASHSEED=seed, PYTHONPATH=str(ROOT), FXC_NO_CACHE="1")
    p = subprocess.run([sys.executable, "-c", _CHILD, str(ROOT)], cwd=ROOT, env=env,
                       capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stderr[-4000:]
    return json.loads(p.stdout)


def test_same_output_in_two_processes_with_different_hash_seeds():
    a = _child("1")
    b = _child("2")
    assert len(a) > 50 and a.keys() == b.keys()
    diff = sorted(k for k in a if a[k] != b[k])
    assert not diff, f"outputs depend on PYTHONHASHSEED: {diff[:20]}"


def test_cli_info_json_identical_across_hash_seeds():
    """The real command line, twice, for an effect with includes, macros and Scripts."""
    rel = "effects/toon.fx"
    outs = []
    for seed in ("0", "12345"):
        env = dict(os.environ, PYTHONHASHSEED=seed, PYTHONPATH=str(ROOT), FXC_NO_CACHE="1")
        p = subprocess.run([sys.executable, "-m", "fxc", "info", rel, "--json"], cwd=ROOT, env=env,
                           capture_output=True, text=True, timeout=300)
        assert p.returncode == 0, p.stderr[-4000:]
        outs.append(p.stdout)
    assert outs[0] == outs[1]
    assert json.loads(outs[0])
