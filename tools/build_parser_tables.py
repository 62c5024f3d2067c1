#!/usr/bin/env python3
"""Rebuild fxc/front/syntax/fx_tables.py, the LALR tables of grammar/fx.lark (computed by Lark).

    python tools/build_parser_tables.py          # rewrite the module
    python tools/build_parser_tables.py --check  # exit 1 if it is stale (nothing written)

Run it after changing the grammar (tests/test_parser_tables.py fails while the module is
stale).  It needs Lark, the `dev` extra (`pip install -e '.[dev]'`; `.[test]` has it too).
fxc parses with these tables and needs no Lark at run time; with a stale module it still
works where Lark is installed, computing the tables at start-up (~0.5 s per process).
"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

try:
    from fxc.front.syntax._lark import build_tables, tables_source
except ImportError as exc:
    sys.exit(f"build_parser_tables.py needs Lark: pip install -e '.[dev]' ({exc})")
from generated import write_or_check  # noqa: E402  (tools/generated.py)

path = Path(__file__).resolve().parents[1] / "fxc" / "front" / "syntax" / "fx_tables.py"
text = tables_source(build_tables())
write_or_check(path, text, "python tools/build_parser_tables.py", f"{len(text)} bytes")
