"""Snapshot tests: every file of the corpus (tests/in/*.fx) and every shipped effect
(effects/*.fx) checks clean, and its checked AST dump and effect model match the goldens in
tests/out/ast/ and tests/out/effect/ (regenerate with `pytest --update-snapshots`)."""
from __future__ import annotations

import json
from pathlib import Path

import pytest

from conftest import ROOT, compare_snapshot
from fxc.app.info import format_effect
from fxc.effect.load import run_frontend
from fxc.front.syntax.dump import dump

CORPUS = sorted((ROOT / "tests" / "in").glob("*.fx")) + sorted((ROOT / "effects").glob("*.fx"))
OUT = ROOT / "tests" / "out"


def _id(p: Path) -> str:
    return f"{p.parent.name}/{p.name}"


@pytest.fixture(params=CORPUS, ids=_id)
def frontend(request, in_root):
    rel = request.param.relative_to(ROOT).as_posix()
    return rel, run_frontend(rel)


def test_corpus_is_not_empty():
    names = {p.name for p in CORPUS}
    assert len(CORPUS) >= 10
    assert {"globals.fx", "fxcomposer_post.fx", "phong.fx"} <= names


def test_checks_clean(frontend):
    rel, r = frontend
    errors = [d.render() for d in r.diagnostics.errors]
    assert not errors, "\n".join(errors)
    assert r.effect is not None and r.effect.techniques


def test_ast_snapshot(frontend, update_snapshots):
    rel, r = frontend
    name = Path(rel).stem
    compare_snapshot(OUT / "ast" / f"{Path(rel).parent.name}__{name}.txt", dump(r.ast), update_snapshots)


def test_effect_snapshot(frontend, update_snapshots):
    rel, r = frontend
    name = Path(rel).stem
    js = json.dumps(r.effect.to_json(), indent=1) + "\n"
    compare_snapshot(OUT / "effect" / f"{Path(rel).parent.name}__{name}.json", js, update_snapshots)
    compare_snapshot(OUT / "info" / f"{Path(rel).parent.name}__{name}.txt", format_effect(r.effect) + "\n",
                     update_snapshots)


def test_output_is_deterministic(frontend):
    rel, r = frontend
    again = run_frontend(rel)
    assert dump(again.ast) == dump(r.ast)
    assert again.effect.to_json() == r.effect.to_json()
