"""The parser tables (fxc/front/syntax/fx_tables.py, generated from grammar/fx.lark by
tools/build_parser_tables.py) match the grammar exactly, parse like tables computed afresh,
and the parser needs no Lark to use them; a stale tables module is never used."""
from __future__ import annotations

import os
import subprocess
import sys

from conftest import ROOT
from fxc.front.syntax import parser as P
from fxc.front.syntax.dump import dump

FILES = sorted((ROOT / "tests" / "in").glob("*.fx")) + sorted((ROOT / "tests" / "errors").glob("*.fx"))


def test_shipped_tables_are_current():
    """The committed module is byte for byte what the build tool makes of the grammar now."""
    from fxc.front.syntax import _lark, fx_tables

    assert fx_tables.GRAMMAR == P.grammar_text(), \
        "fx_tables.py is stale: run python tools/build_parser_tables.py"
    path = ROOT / "fxc" / "front" / "syntax" / "fx_tables.py"
    assert path.read_text(encoding="utf-8") == _lark.tables_source(_lark.build_tables()), \
        "fx_tables.py differs from a fresh build: run python tools/build_parser_tables.py"


def test_tables_parse_like_a_fresh_build(monkeypatch):
    from fxc.diagnostics import Diagnostics
    from fxc.effect.load import run_frontend
    from fxc.front.syntax import _lark, fx_tables

    loaded = P._Parser()
    assert loaded.tables is fx_tables  # really the shipped module
    fresh = P._Parser(_lark.tables_namespace(_lark.build_tables()))
    assert fresh.tables is not fx_tables
    for f in FILES:
        unit = run_frontend(str(f), stop_after="preprocess").unit
        outs = []
        for parser in (loaded, fresh):
            monkeypatch.setitem(P._PARSERS, False, parser)
            d = Diagnostics(unit)
            tu = P.parse(unit, d)
            outs.append((dump(tu), d.render()))
        assert outs[0] == outs[1], f.name


def test_stale_tables_are_not_used(monkeypatch):
    from fxc.front.syntax import fx_tables

    assert P._shipped_tables() is fx_tables
    monkeypatch.setattr(fx_tables, "GRAMMAR", fx_tables.GRAMMAR.replace("technique", "technique_", 1))
    assert P._shipped_tables() is None
    p = P._Parser()  # computed with Lark instead
    assert p.tables is not fx_tables
    monkeypatch.setitem(P._PARSERS, False, p)
    tu, d = P.parse_text("float4 f() : COLOR { return 1; }")
    assert not d.has_errors and len(tu.decls) == 1
    monkeypatch.setattr(fx_tables, "GRAMMAR", P.grammar_text())
    monkeypatch.setattr(fx_tables, "FORMAT", 0)
    assert P._shipped_tables() is None


def test_parsing_needs_no_lark():
    """Neither a clean parse nor error recovery imports Lark (a development extra)."""
    code = ("import sys\n"
            "before = set(sys.modules)\n"
            "from fxc.front.syntax.parser import parse_text\n"
            "tu, d = parse_text('float4 f() : COLOR { return 1; }')\n"
            "assert not d.has_errors\n"
            "tu, d = parse_text('float x = 1\\nfloat y = ; void f() { x = (1; } struct S { @ }')\n"
            "assert d.error_count >= 3, d.render()\n"
            "bad = [m for m in ('lark',) if m in sys.modules and m not in before]\n"
            "assert not bad, bad\n")
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, cwd=ROOT)
    assert r.returncode == 0, r.stderr[-3000:]


def test_build_tool_check_mode():
    r = subprocess.run([sys.executable, str(ROOT / "tools" / "build_parser_tables.py"), "--check"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
