#!/usr/bin/env python3
"""Rebuild fxc/syntax/fx_lark.tables, the prebuilt LALR tables of grammar/fx.lark.

    python tools/build_parser_tables.py

Run it after changing the grammar (tests/test_parser_tables.py fails while the file is stale).
Without the file, or with a stale one, fxc still works: it builds the tables at start-up
(~0.4 s per process instead of ~20 ms).
"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from fxc.syntax.parser import TABLES_PATH, build_tables  # noqa: E402

data = build_tables()
TABLES_PATH.write_bytes(data)
print(f"wrote {TABLES_PATH} ({len(data)} bytes)")
