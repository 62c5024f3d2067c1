"""The FX parser: text of a preprocessed unit -> typed AST (`fxc.front.syntax.ast`).

Takes: a `Unit` (its `text`) and a `Diagnostics`.  Gives: an `ast.TranslationUnit`; syntax
errors become X3000 diagnostics and the returned AST is then partial.  `parse` never raises
for bad input.

Modules: `lexer` (tokens, type names), `builder` (AST callbacks, error recovery), `lalr` (the
LALR driver and the parser object over a tables namespace), this module (the shipped tables or,
when stale, tables computed by `_lark`; the API).  `_lark` (development only: Lark) imports
`lalr`, `lexer` and `builder`, never this module, so there is no import circle.

How it works
------------
* `grammar/fx.lark` is an LALR(1) grammar.  Lark computes its tables once, at development time
  (`python tools/build_parser_tables.py` writes `fxc/front/syntax/fx_tables.py`, see
  `fxc.front.syntax._lark`); at run time this module parses with its own LALR driver over those
  tables and never imports Lark (a development extra: `pip install -e '.[dev]'`).  The tables
  record the grammar text they were made from: if grammar/fx.lark (from the checkout, or the
  `fxc.grammar` package data of a wheel) differs, they are ignored and Lark computes fresh ones
  at start-up (slow, but never wrong; without Lark an ImportError says what to run).  The only
  LALR conflict is the dangling `else` (shift).
* The AST is built *while parsing*: each reduction calls `_Builder`'s method for the rule (its
  name or `-> alias`), which directly returns an AST node (no parse tree is built).  All tokens
  are kept (as Lark's `keep_all_tokens=True` would), so callbacks see their punctuation and
  keywords and compute exact spans from token offsets.  Rules Lark generates for `x+` / `x*`
  are spliced into their users' children and `?rule`s with one child pass it through, exactly
  as Lark's tree builder does (`_callback`).  Binary operators arrive as a flat chain and are
  grouped by C precedence here (`_Builder.binary`).
* Type names.  An IDENT becomes TYPE_NAME when it spells a built-in type
  (`fxc.types.builtin_type`, plus the SM4/SM5 object types in `_EXTRA_TYPE_NAMES`) or a name
  declared earlier by `struct NAME` / `typedef ... NAME` (scoped by braces).  The driver pulls
  tokens lazily, so a struct declared on line 10 is a type name on line 11.  This makes `(T)x`
  a cast and `(x)` a parenthesised expression without guessing.  An identifier right after `.` stays
  an IDENT (`v.x`, `t.Sample`).  Hard keywords are keywords wherever they appear (`float
  return;` is an error); soft keywords (`linear`, `sample`, `point`, ...) are keywords only
  where the parser state accepts them, identifiers elsewhere.  The logic lives in `_Names`.
* Two lexer set-ups run the same grammar and give the same result (tested):
  - default: `_FxLexer`: one regex built from the grammar's own terminal patterns (recorded in
    the tables), made contextual by consulting the LALR state the way Lark's contextual lexer
    does (soft keywords, `>>` / `>=` split where only `>` fits, `asm {...}` blocks), with the
    `_Names` classification inlined.  Lark's own lexers cost ~8us a token, which alone capped
    the parser near 12k lines/s;
  - `lark_lexer=True` (the reference, `fxc.front.syntax._lark`): Lark's `lexer="contextual"` with a
    post-lexer doing the `_Names` classification, feeding the same driver.
* The driver (`_Driver`, `_State`) keeps the shape of Lark's LALR machinery that error
  recovery works with (parser state, interactive parser, `UnexpectedToken`, the `on_error`
  loop), so recovery and messages are what they were when Lark ran the parse.
* Error recovery (`_Context.on_error`, the `on_error` hook): a readable message from the
  tokens the parser would have accepted; then a one-token repair (insert a missing `;`, `)`,
  `]` or `>` when that lets the offending token through) or panic mode: pop the parser stack
  to the nearest declaration/statement/state list, shift the ERR terminal there, and skip
  input up to the next `;` or past a balanced `{...}` block.  Errors within a few tokens of the
  previous recovery are not reported (no cascades).  At end of file an unfinished function is
  dropped and other constructs get their missing closers.  Unknown characters are reported
  and skipped; an unterminated string runs to the end of its line.
* Nesting limits: expressions deeper than `MAX_EXPR_DEPTH` and statements deeper than
  `MAX_STMT_DEPTH` are replaced by a placeholder with an "... nested too deeply" error, so no
  later recursive pass (checker, `==`) can hit Python's recursion limit.  Parentheses create no
  node, so any number of them is fine.
"""

from __future__ import annotations

from threading import RLock

from ...diagnostics import Diagnostics
from ...source import SourceFile, SourceMap, Unit
from . import ast as A
from . import lalr
from .builder import MAX_EXPR_DEPTH, MAX_STMT_DEPTH
from .lalr import _shipped_tables, grammar_text

__all__ = ["parse", "parse_text", "grammar_text", "MAX_EXPR_DEPTH", "MAX_STMT_DEPTH"]


def _load_tables():
    """The tables to parse with: the shipped module if current, else built now with Lark (a
    checkout whose grammar/fx.lark was edited; Lark comes with the `dev` extra)."""
    T = _shipped_tables()
    if T is not None:
        return T
    try:
        from . import _lark
    except ImportError as exc:
        raise ImportError(
            "fxc/front/syntax/fx_tables.py does not match grammar/fx.lark: run "
            "`python tools/build_parser_tables.py`, which needs Lark "
            "(pip install -e '.[dev]')"
        ) from exc
    return _lark.tables_namespace(_lark.build_tables(grammar_text()))


class _Parser(lalr.Parser):
    """The parser over the shipped tables (or, when they are stale, tables computed now)."""

    def __init__(self, tables=None, *, lexer: bool = True):
        super().__init__(tables if tables is not None else _load_tables(), lexer=lexer)


_PARSERS: dict[bool, lalr.Parser] = {}
_LOCK = RLock()


def _get_parser(lark_lexer: bool = False) -> lalr.Parser:
    p = _PARSERS.get(lark_lexer)
    if p is None:
        with _LOCK:
            p = _PARSERS.get(lark_lexer)
            if p is None:
                if lark_lexer:
                    from ._lark import LarkLexerParser

                    p = LarkLexerParser()
                else:
                    p = _Parser()
                _PARSERS[lark_lexer] = p
    return p


# ============================================================================ API
def parse(unit: Unit, diagnostics: Diagnostics, *, lark_lexer: bool = False) -> A.TranslationUnit:
    """Parse a preprocessed unit into an AST.  Syntax errors go to `diagnostics` (X3000); the
    AST is then partial.  Never raises for bad input.  (`lark_lexer=True` runs the same grammar
    with Lark's contextual lexer + post-lexer instead of the fast lexer: same result, slower.)"""
    P = _get_parser(lark_lexer)
    with _LOCK:
        return P.parse(unit, diagnostics)


def parse_text(text: str, path: str = "<input>", *, lark_lexer: bool = False) -> tuple[A.TranslationUnit, Diagnostics]:
    """Parse `text` as if it were a whole preprocessed file (for tests and tools)."""
    f = SourceFile(path, text)
    unit = Unit(text, SourceMap.identity(f), f, [f])
    diags = Diagnostics(unit)
    return parse(unit, diags, lark_lexer=lark_lexer), diags
