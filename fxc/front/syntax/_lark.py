"""Everything of the parser that needs Lark: computing the LALR tables, and the reference lexer.

fxc parses without Lark (`fxc.front.syntax.parser` runs its own LALR driver over `fx_tables.py`),
so Lark is a development extra (`pip install -e '.[dev]'`): it is what turns grammar/fx.lark
into those tables:

    python tools/build_parser_tables.py      # rewrites fxc/front/syntax/fx_tables.py

`build_tables(grammar)` is that computation: Lark's LALR analysis of the grammar, its states
renumbered canonically (breadth first from the start state, symbols in name order: Lark's own
numbering depends on string hashing, so differs from run to run), every rule's size, goto
symbol and callback shape (the builder method, or how Lark's tree builder would wrap it:
`?rule` pass-through, `x+` / `x*` helper trees spliced by a child filter), and the terminal
definitions the lexer is built from.  `tables_source` writes it as a Python module.

`LarkLexerParser` is the reference path of `parse(..., lark_lexer=True)`: the same driver and
callbacks, fed by Lark's contextual lexer with `_PostLex` (tests check that both lexers give
the same AST and diagnostics).
"""

from __future__ import annotations

import functools
import inspect
import types
from typing import Any

import lark
from lark import Lark
from lark.exceptions import UnexpectedCharacters
from lark.exceptions import UnexpectedToken as LarkUnexpectedToken
from lark.lark import PostLex
from lark.lexer import Lexer, LexerThread
from lark.parse_tree_builder import ChildFilterLALR_NoPlaceholders, ExpandSingleChild

from . import lalr
from .builder import _Builder
from .lexer import Token, _FxLexer, _Names

_OPTIONS = dict(parser="lalr", start="start", keep_all_tokens=True, maybe_placeholders=False, propagate_positions=False)


class _NoLexer(Lexer):
    """Stands in for fxc's own lexer while Lark computes the tables (it never lexes)."""

    def __init__(self, conf):
        self.conf = conf

    def lex(self, lexer_state, parser_state):  # pragma: no cover - never called
        raise NotImplementedError


def convert(t) -> Token:
    """fxc's Token for one of Lark's."""
    return Token(str(t.type), str(t.value), t.start_pos, None, None, None, None, t.end_pos)


# ------------------------------------------------------------------------------ the tables
def _spec(f, rule, builder):
    """How Lark's parse-tree builder made rule `rule`'s callback `f` (see parser._callback)."""
    if isinstance(f, ExpandSingleChild):
        inner = _spec(f.node_builder, rule, builder)
        unit = len(rule.expansion) == 1 and not rule.expansion[0].name.startswith("_")
        return ("U" if unit else "E", inner)
    if type(f) is ChildFilterLALR_NoPlaceholders:
        return ("F", tuple((int(i), bool(x)) for i, x in f.to_include), _spec(f.node_builder, rule, builder))
    if isinstance(f, functools.partial):  # the default: a tree named after the rule
        return ("T", str(f.args[0]))
    if inspect.ismethod(f) and f.__self__ is builder:
        name = rule.alias or rule.options.template_source or rule.origin.name
        if getattr(builder, name) != f:
            raise ValueError(f"rule {rule}: callback {f} is not builder.{name}")
        return ("M", str(name))
    raise ValueError(f"rule {rule}: a callback fxc cannot reproduce: {f!r}")


def extract(lk: Lark, builder, grammar: str, canonical: bool = True) -> dict:
    """The tables of a Lark instance (made with `transformer=builder`) as plain data."""
    lark_lalr = lk.parser.parser.parser
    table = lark_lalr.parse_table
    callbacks = lark_lalr.callbacks
    rules: list = []
    index: dict = {}
    for r, cb in callbacks.items():
        if not isinstance(r, lark.grammar.Rule):
            continue
        index[r] = len(rules)
        rules.append((len(r.expansion), str(r.origin.name), _spec(cb, r, builder), str(r.alias or r.origin.name)))
    start, end = table.start_states["start"], table.end_states["start"]
    if canonical:  # breadth first from the start state, symbols in name order
        order, seen = [start], {start}
        for st in order:
            for sym in sorted(table.states[st], key=str):
                action, arg = table.states[st][sym]
                if action.name == "Shift" and arg not in seen:
                    seen.add(arg)
                    order.append(arg)
        if len(order) != len(table.states):
            raise ValueError("unreachable parser states")
        number = {st: i for i, st in enumerate(order)}
    else:
        order = sorted(table.states)
        number = {st: st for st in order}
    states = []
    for st in order:
        row = {}
        for sym in sorted(table.states[st], key=str):
            action, arg = table.states[st][sym]
            row[str(sym)] = number[arg] if action.name == "Shift" else ~index[arg]
        states.append(row)
    if not canonical and order != list(range(len(order))):
        raise ValueError("Lark's states are not numbered 0..n-1")
    terms = lk.terminals
    regexps = {
        t.name: t.pattern.to_regexp() for t in terms if t.pattern.type != "str" or t.name in lk.lexer_conf.ignore
    }
    return {
        "FORMAT": lalr.TABLES_FORMAT,
        "GRAMMAR": grammar,
        "LARK_VERSION": lark.__version__,
        "START_STATE": number[start],
        "END_STATE": number[end],
        "STR_TERMINALS": tuple((t.name, t.pattern.value) for t in terms if t.pattern.type == "str"),
        "REGEXPS": regexps,
        "IGNORE": tuple(lk.lexer_conf.ignore),
        "RULES": tuple(rules),
        "STATES": tuple(states),
    }


def build_tables(grammar: str | None = None) -> dict:
    """The parser tables of `grammar` (default: grammar/fx.lark) as plain data."""
    grammar = lalr.grammar_text() if grammar is None else grammar
    builder = _Builder()
    lk = Lark(grammar, lexer=_NoLexer, transformer=builder, **_OPTIONS)
    return extract(lk, builder, grammar)


def tables_namespace(data: dict):
    """`data` as the parser uses a tables module (`STATES` given as dicts, not ROWS)."""
    return types.SimpleNamespace(**data)


_HEADER = '''"""The LALR(1) tables of grammar/fx.lark, for fxc.front.syntax.parser (which needs no Lark to use them).

GENERATED by `python tools/build_parser_tables.py` (fxc.front.syntax._lark.build_tables): do not edit.
State s maps a symbol to an action, dict(zip(ROW_KEYS[ROWS[s][0]], ROWS[s][1])): a state to
shift to (>= 0) or ~i, reduce by RULES[i] = (size, goto symbol, callback spec, rule name).
"""
'''


def tables_source(data: dict) -> str:
    """The text of fxc/front/syntax/fx_tables.py for `data` (deterministic)."""
    out = [_HEADER]
    for key in ("FORMAT", "LARK_VERSION", "START_STATE", "END_STATE"):
        out.append(f"{key} = {data[key]!r}")
    out.append("STR_TERMINALS = (")
    out += [f"    {t!r}," for t in data["STR_TERMINALS"]]
    out.append(")")
    out.append("REGEXPS = {")
    out += [f"    {k!r}: {v!r}," for k, v in data["REGEXPS"].items()]
    out.append("}")
    out.append(f"IGNORE = {data['IGNORE']!r}")
    out.append("# the grammar these tables were computed from (the parser ignores tables of any other)")
    out.append("GRAMMAR = (")
    out += [f"    {line!r}" for line in data["GRAMMAR"].splitlines(keepends=True)]
    out.append(")" if data["GRAMMAR"] else "    ''\n)")
    out.append("RULES = (")
    out += [f"    {r!r},  # {i}" for i, r in enumerate(data["RULES"])]
    out.append(")")
    # STATES, compactly: ROWS[s] = (k, actions) means dict(zip(ROW_KEYS[k], actions)), rows of
    # the same symbols sharing one key tuple (the parser builds only the rows a parse visits)
    keys: dict = {}
    rows = []
    for row in data["STATES"]:
        k = keys.setdefault(tuple(row), len(keys))
        rows.append((k, tuple(row.values())))
    out.append("ROW_KEYS = (")
    out += [f"    {k!r},  # {i}" for i, k in enumerate(keys)]
    out.append(")")
    out.append("ROWS = (")
    out += [f"    {r!r},  # {i}" for i, r in enumerate(rows)]
    out.append(")")
    return "\n".join(out) + "\n"


# ------------------------------------------------------------------------------ the reference lexer
class _PostLex(PostLex):
    always_accept = ("IDENT",)

    def __init__(self):
        self.names: _Names | None = None

    def process(self, stream):
        classify = self.names.classify
        for tok in stream:
            yield classify(convert(tok))


class LarkLexerParser(lalr.Parser):
    """`parse(..., lark_lexer=True)`: Lark's contextual lexer + `_PostLex` instead of `_FxLexer`
    (slower; the reference the fast lexer is tested against).  Its tables come from a Lark
    instance built here (the contextual lexer is keyed by that instance's state numbers)."""

    char_errors = (UnexpectedCharacters,)
    convert = staticmethod(convert)

    def __init__(self):
        grammar = lalr.grammar_text()
        probe = _Builder()
        self.postlex: Any = _PostLex()
        self.lark = Lark(grammar, lexer="contextual", postlex=self.postlex, transformer=probe, **_OPTIONS)
        data = extract(self.lark, probe, grammar, canonical=False)
        super().__init__(tables_namespace(data), lexer=False)
        self.lark_lexer = self.lark.parser.lexer  # PostLexConnector(ContextualLexer, _PostLex)
        ctx_lexer = getattr(self.lark_lexer, "lexer", self.lark_lexer)
        self.root_lexer = ctx_lexer.root_lexer
        self.driver = lalr._Driver(self.char_errors, (LarkUnexpectedToken, convert))
        self.scanner = _FxLexer(data["STR_TERMINALS"], data["REGEXPS"], data["IGNORE"])

    def _lexer_thread(self, text: str):
        return LexerThread.from_text(self.lark_lexer, text)

    def _attach(self, ctx) -> None:
        self.postlex.names = ctx.names

    def _detach(self) -> None:
        self.postlex.names = None
