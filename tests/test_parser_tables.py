"""The prebuilt LALR tables (fxc/syntax/fx_lark.tables) match the grammar and parse exactly
like tables built from grammar/fx.lark; a bad tables file is ignored, never fatal."""
from __future__ import annotations

from pathlib import Path

from lark import Lark

from conftest import ROOT
from fxc.syntax import parser as P
from fxc.syntax.dump import dump

FILES = sorted((ROOT / "tests" / "in").glob("*.fx")) + sorted((ROOT / "tests" / "errors").glob("*.fx"))


def test_shipped_tables_are_current():
    data = P.TABLES_PATH.read_bytes()
    assert data.startswith(P._TABLES_MAGIC + P.tables_key(P.grammar_text())), \
        "fx_lark.tables is stale: run python tools/build_parser_tables.py"


def test_tables_parse_like_a_fresh_build(monkeypatch):
    from fxc.frontend import run_frontend
    loaded = P._Parser()
    assert loaded.lark.source_path == "<deserialized>"  # really came from the file
    monkeypatch.setattr(P, "_load_tables", lambda transformer: None)
    fresh = P._Parser()
    assert fresh.lark.source_path != "<deserialized>"
    for f in FILES:
        unit = run_frontend(str(f), stop_after="preprocess").unit
        outs = []
        for parser in (loaded, fresh):
            monkeypatch.setitem(P._PARSERS, False, parser)
            from fxc.diagnostics import Diagnostics
            d = Diagnostics(unit)
            tu = P.parse(unit, d)
            outs.append((dump(tu), d.render()))
        assert outs[0] == outs[1], f.name


def test_corrupt_or_stale_tables_fall_back(monkeypatch, tmp_path):
    bad = tmp_path / "fx_lark.tables"
    for content in (b"", b"garbage", P._TABLES_MAGIC + P.tables_key(P.grammar_text()) + b"\x80\x04junk",
                    P._TABLES_MAGIC + b"0" * 64 + b"\n" + P.TABLES_PATH.read_bytes()):
        bad.write_bytes(content)
        monkeypatch.setattr(P, "TABLES_PATH", bad)
        assert P._load_tables(None) is None
    monkeypatch.setattr(P, "TABLES_PATH", tmp_path / "missing")
    assert P._load_tables(None) is None
    assert isinstance(P._Parser().lark, Lark)
