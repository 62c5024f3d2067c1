"""The lowered IR (fxc/ir): nodes.py is what tools/build_ir_nodes.py makes of nodes.cfg; every
pass of the corpus (tests/in, effects, tests/in/library) lowers and validates; the text dumps
of tests/in/*.fx and effects/*.fx match tests/out/ir/<file>/<technique>.<pass>.txt
(regenerate with `pytest --update-snapshots`)."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from conftest import ROOT, compare_snapshot
from fxc import types as T
from fxc.diagnostics import Diagnostics
from fxc.frontend import run_frontend
from fxc.ir import nodes as N
from fxc.ir.dump import dump
from fxc.ir.lower import coerce, lower_pass
from fxc.ir.validate import ValidationError, validate

SNAPSHOT = sorted((ROOT / "tests" / "in").glob("*.fx")) + sorted((ROOT / "effects").glob("*.fx"))
CORPUS = SNAPSHOT + sorted((ROOT / "tests" / "in" / "library").rglob("*.fx"))
OUT = ROOT / "tests" / "out" / "ir"


def _id(p: Path) -> str:
    return p.relative_to(ROOT).as_posix()


def _modules(path: Path):
    """(technique, pass, selection, PassModule) for every pass and shader-array variant."""
    r = run_frontend(path.relative_to(ROOT).as_posix())
    assert r.effect is not None
    for t in r.effect.techniques:
        for p in t.passes:
            for sel in (p.variants() if p.selectors else [None]):
                d = Diagnostics(r.effect.unit)
                found = r.effect.find_pass(t.name, p.name, d, sel)
                assert found is not None, d.items
                yield t.name, p.name, sel, lower_pass(r.effect, found[0], found[1], d)


def test_nodes_py_is_generated_from_nodes_cfg():
    res = subprocess.run([sys.executable, str(ROOT / "tools" / "build_ir_nodes.py"), "--check"],
                         capture_output=True, text=True)
    assert res.returncode == 0, res.stderr


def test_node_classes_list_their_children():
    b = N.Binary("+", N.Const((1.0,), type=T.FLOAT_T), N.Const((2.0,), type=T.FLOAT_T), type=T.FLOAT_T)
    assert list(b.children()) == [b.left, b.right]
    assert N.Binary.child_fields == ("left", "right") and "op" in N.Binary.attr_fields
    assert not hasattr(b, "__dict__")


@pytest.mark.parametrize("path", CORPUS, ids=_id)
def test_corpus_lowers_and_validates(in_root, path):
    mods = list(_modules(path))
    assert mods
    for _, _, _, m in mods:
        validate(m)


@pytest.mark.parametrize("path", SNAPSHOT, ids=_id)
def test_ir_snapshot(in_root, path, update_snapshots):
    for tech, pas, sel, m in _modules(path):
        if sel is not None and sel != m.pass_model.default_selection():
            continue
        compare_snapshot(OUT / path.stem / f"{tech}.{pas}.txt", dump(m), update_snapshots)


def test_dump_is_deterministic(in_root):
    path = ROOT / "effects" / "phong.fx"
    assert [dump(m) for *_, m in _modules(path)] == [dump(m) for *_, m in _modules(path)]


def test_coerce_makes_each_conversion_explicit():
    x = N.VarRef(N.Var("x", T.INT_T, "local", None, None, None), type=T.INT_T)
    s = coerce(x, T.Vector(T.FLOAT, 3))  # int -> float3: Splat(Convert(x))
    assert isinstance(s, N.Splat) and isinstance(s.operand, N.Convert) and s.operand.type == T.FLOAT_T
    v = N.VarRef(N.Var("v", T.Vector(T.FLOAT, 4), "local", None, None, None), type=T.Vector(T.FLOAT, 4))
    t = coerce(v, T.Vector(T.INT, 2))  # float4 -> int2: Convert(Truncate(v))
    assert isinstance(t, N.Convert) and isinstance(t.operand, N.Truncate) and t.operand.type == T.Vector(T.FLOAT, 2)
    m = coerce(v, T.Matrix(T.FLOAT, 2, 2))
    assert isinstance(m, N.Reshape)
    assert coerce(v, v.type) is v


def test_validate_rejects_a_mistyped_binary():
    a = N.Const((1.0,), type=T.FLOAT_T)
    b = N.Const((1, 2), type=T.Vector(T.INT, 2))
    bad = N.Binary("+", a, b, type=T.FLOAT_T)
    fn = N.Function("f", None, [], (), T.FLOAT_T, [], N.Block([N.Return(bad)]), False)
    sm = N.StageModule("pixel", "ps_3_0", None, fn, [], [fn], [], [], [], [], [], [], [], [])
    mod = N.PassModule("t", "p", [sm], [], [], {}, None, None, None)
    with pytest.raises(ValidationError, match="right operand"):
        validate(mod)
