"""The LALR(1) driver of the FX parser, and the parser object that joins tables, lexer and builder.

Takes: a tables namespace (`fxc.front.syntax.fx_tables`, generated from grammar/fx.lark by
`tools/build_parser_tables.py`, or one computed by `fxc.front.syntax._lark`).  Gives: `Parser`, whose
`parse(unit, diagnostics)` runs the LALR loop over `fxc.front.syntax.lexer`'s tokens with
`fxc.front.syntax.builder`'s callbacks.  The driver keeps the shape of Lark's LALR machinery that error
recovery works with (parser state, interactive parser, `UnexpectedToken`, the `on_error` loop).
Nothing here imports Lark.
"""

from __future__ import annotations

import gc
import os

from ...diagnostics import Diagnostics
from ...source import Unit
from . import ast as A
from .builder import _TOKEN_WORDS, _Builder, _Context
from .lexer import _SOFT_KEYWORDS, Token, UnexpectedToken, _FxLexer, _span

TYPE_CHECKING = False  # typing stays off the run-time path (~4.7 ms to import); mypy reads the block
if TYPE_CHECKING:
    from typing import Any


# ============================================================================ grammar loading
def grammar_text() -> str:
    """The text of fx.lark: from the checkout if there is one, else from the installed package."""
    pkg = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))  # .../fxc
    for here in (
        os.path.join(os.path.dirname(pkg), "grammar", "fx.lark"),  # a checkout
        os.path.join(pkg, "grammar", "fx.lark"),
    ):  # an installed wheel
        if os.path.isfile(here):
            with open(here, encoding="utf-8") as f:
                return f.read()
    from importlib.resources import files

    return (files("fxc.grammar") / "fx.lark").read_text(encoding="utf-8")


# ============================================================================ LALR driver
# A plain-Python LALR(1) driver over the tables of `fx_tables.py` (computed by Lark from
# grammar/fx.lark, see tools/build_parser_tables.py): no Lark at run time.  It keeps the shape
# of Lark's machinery that error recovery (`_Context`) works with -- a parser state with
# `state_stack` / `value_stack` / `parse_conf` / `feed_token` / `copy`, an interactive parser
# with `resume_parse`, `UnexpectedToken` carrying both -- and Lark's `on_error` protocol, so
# recovery, messages and the AST are exactly what the Lark-driven parser gave.
#
# The table: state -> {symbol: action}, an action being the target state of a shift (>= 0)
# or `~i` for a reduction by rule i.  A rule is (size, callback, goto symbol, key, unit):
# `unit` marks a `?rule: x` passing its only child through (just a change of state).
class _Conf:
    """What a parse runs on: the table, the rules and the callbacks table in use (the real
    builder callbacks, `{}` for none -- values are then the children lists -- or a recorder)."""

    __slots__ = ("states", "rules", "callbacks", "real_callbacks", "start_state", "end_state")

    def __init__(self, states, rules, callbacks, start_state, end_state):
        self.states = states
        self.rules = rules
        self.callbacks = self.real_callbacks = callbacks
        self.start_state = start_state
        self.end_state = end_state

    def __copy__(self):
        c = _Conf(self.states, self.rules, self.real_callbacks, self.start_state, self.end_state)
        c.callbacks = self.callbacks
        return c

    copy = __copy__


class _State:
    """A parser state (Lark's ParserState interface)."""

    __slots__ = ("parse_conf", "lexer", "state_stack", "value_stack")

    def __init__(self, parse_conf, lexer, state_stack=None, value_stack=None):
        self.parse_conf = parse_conf
        self.lexer = lexer
        self.state_stack = state_stack or [parse_conf.start_state]
        self.value_stack = value_stack or []

    @property
    def position(self):
        return self.state_stack[-1]

    def __eq__(self, other):
        if not isinstance(other, _State):
            return NotImplemented
        return len(self.state_stack) == len(other.state_stack) and self.position == other.position

    __hash__ = None  # type: ignore[assignment]  # mutable: unhashable, as Lark's

    def __copy__(self):
        return self.copy()

    def copy(self, deepcopy_values=True):
        if deepcopy_values:
            from copy import deepcopy

            values = deepcopy(self.value_stack)
        else:
            values = list(self.value_stack)
        return type(self)(self.parse_conf, self.lexer, list(self.state_stack), values)

    def feed_token(self, token, is_end=False):
        state_stack = self.state_stack
        value_stack = self.value_stack
        conf = self.parse_conf
        table = conf.states
        rules = conf.rules
        end_state = conf.end_state
        cbs = conf.callbacks
        real = cbs is conf.real_callbacks
        ttype = token.type
        while True:
            try:
                act = table[state_stack[-1]][ttype]
            except KeyError:
                expected = {t for t in table[state_stack[-1]] if t.isupper()}
                raise UnexpectedToken(token, expected, state=self, interactive_parser=None) from None
            if act >= 0:  # shift
                state_stack.append(act)
                value_stack.append(token)
                return None
            size, cb, goto, key, unit = rules[~act]
            if unit:  # `?rule: x` passing its only child through: just change state
                state_stack[-1] = table[state_stack[-2]][goto]
            else:
                if size:
                    s = value_stack[-size:]
                    del state_stack[-size:]
                    del value_stack[-size:]
                else:
                    s = []
                if real:
                    value = cb(s)
                elif cbs:
                    value = cbs[key](s)
                else:
                    value = s
                state_stack.append(table[state_stack[-1]][goto])
                value_stack.append(value)
            if is_end and state_stack[-1] == end_state:
                return value_stack[-1]


class _Interactive:
    """The parser stopped at an error (Lark's InteractiveParser interface)."""

    def __init__(self, driver, parser_state, lexer_thread):
        self.parser = driver
        self.parser_state = parser_state
        self.lexer_thread = lexer_thread

    def resume_parse(self):
        return self.parser.parse_from_state(self.parser_state, last_token=self.lexer_thread.state.last_token)

    def __eq__(self, other):
        if not isinstance(other, _Interactive):
            return False
        return self.parser_state == other.parser_state and self.lexer_thread == other.lexer_thread

    __hash__ = None  # type: ignore[assignment]  # mutable: unhashable, as Lark's


class _LineCounter:
    __slots__ = ("char_pos",)

    def __init__(self):
        self.char_pos = 0


class _LexerState:
    __slots__ = ("text", "line_ctr", "last_token")

    def __init__(self, text):
        self.text = text
        self.line_ctr = _LineCounter()
        self.last_token = None


class _LexerThread:
    __slots__ = ("lexer", "state")

    def __init__(self, lexer, state):
        self.lexer = lexer
        self.state = state

    def lex(self, parser_state):
        return self.lexer.lex(self.state, parser_state)


class _Driver:
    """The LALR loop and Lark's `on_error` protocol.  `char_errors`: the exception classes of
    a lexer that raises on bad characters (the Lark reference lexer; ours reports them itself),
    `foreign`: `(token exception class, token converter)` of such a lexer, or None."""

    def __init__(self, char_errors=(), foreign=None):
        self.char_errors = char_errors
        self.foreign = foreign

    def parse(self, conf, lexer_thread, on_error):
        state = _State(conf, lexer_thread)
        char_errors = self.char_errors
        try:
            return self.parse_from_state(state)
        except (UnexpectedToken, *char_errors) as e0:
            e = e0
        while True:
            if isinstance(e, char_errors):
                s = e.interactive_parser.lexer_thread.state
                p = s.line_ctr.char_pos
            if not on_error(e):
                raise e
            if isinstance(e, char_errors):
                if p == s.line_ctr.char_pos:  # the handler did not move on: skip the character
                    s.line_ctr.feed(s.text.text[p : p + 1])
            try:
                return e.interactive_parser.resume_parse()
            except UnexpectedToken as e2:
                if (
                    isinstance(e, UnexpectedToken)
                    and e.token.type == e2.token.type == "$END"
                    and e.interactive_parser == e2.interactive_parser
                ):
                    raise e2  # no progress at the end of the input: give up
                e = e2
            except char_errors as e2:
                e = e2

    def parse_from_state(self, state, last_token=None):
        """The main loop (`feed_token` inlined for the real callbacks)."""
        try:
            token = last_token
            conf = state.parse_conf
            if conf.callbacks is not conf.real_callbacks:
                for token in state.lexer.lex(state):
                    state.feed_token(token)
            else:
                state_stack = state.state_stack
                value_stack = state.value_stack
                table = conf.states
                rules = conf.rules
                push_state = state_stack.append
                push_value = value_stack.append
                for token in state.lexer.lex(state):
                    ttype = token.type
                    while True:
                        try:
                            act = table[state_stack[-1]][ttype]
                        except KeyError:
                            state.feed_token(token)  # raises UnexpectedToken
                            raise
                        if act >= 0:  # shift
                            push_state(act)
                            push_value(token)
                            break
                        size, cb, goto, _, unit = rules[~act]
                        if unit:  # pass-through `?rule`
                            state_stack[-1] = table[state_stack[-2]][goto]
                            continue
                        if size:
                            s = value_stack[-size:]
                            del state_stack[-size:]
                            del value_stack[-size:]
                        else:
                            s = []
                        push_state(table[state_stack[-1]][goto])
                        push_value(cb(s))
            end_token = Token.new_borrow_pos("$END", "", token) if token else Token("$END", "", 0, 1, 1)
            return state.feed_token(end_token, True)
        except UnexpectedToken as e:
            e.interactive_parser = _Interactive(self, state, state.lexer)
            raise
        except self.char_errors as e:
            e.interactive_parser = _Interactive(self, state, state.lexer)
            raise
        except Exception as e:
            # the reference lexer's own "unexpected token" (a character valid somewhere, not here)
            if self.foreign is None or not isinstance(e, self.foreign[0]):
                raise
            raise UnexpectedToken(
                self.foreign[1](e.token),
                e.expected,
                state=state,
                interactive_parser=_Interactive(self, state, state.lexer),
            ) from None


class _Tree:
    """The value of a grammar-generated helper rule (`x+`, `x*`): its children, which the
    rule using it splices into its own (Lark's Tree, as far as the parse goes)."""

    __slots__ = ("data", "children")

    def __init__(self, data, children):
        self.data = data
        self.children = children

    def __repr__(self):
        return f"Tree({self.data!r}, {self.children!r})"


def _callback(spec, builder):
    """The callback of a rule from its recorded spec (what Lark's parse-tree builder made):
    ("M", name) the builder's method; ("T", name) a helper tree; ("E", inner) a `?rule` of
    several symbols (a lone child passes through); ("F", to_include, inner) children filtered
    and helper rules' children spliced in (Lark's ChildFilterLALR_NoPlaceholders)."""
    kind = spec[0]
    if kind == "M":
        return getattr(builder, spec[1])
    if kind == "T":
        name = spec[1]
        return lambda children: _Tree(name, children)
    if kind in ("E", "U"):
        inner = _callback(spec[1], builder)
        return lambda children: children[0] if len(children) == 1 else inner(children)
    if kind == "F":
        to_include = spec[1]
        inner = _callback(spec[2], builder)

        def child_filter(children):
            filtered = []
            for i, to_expand in to_include:
                if to_expand:
                    if filtered:
                        filtered += children[i].children
                    else:  # left recursion: reuse the list
                        filtered = children[i].children
                else:
                    filtered.append(children[i])
            return inner(filtered)

        return child_filter
    raise ValueError(f"unknown rule callback kind {kind!r}")


# ============================================================================ the tables
# `fx_tables.py` is generated from grammar/fx.lark by `python tools/build_parser_tables.py`
# (the LALR tables Lark computes, renumbered canonically, plus the terminal definitions);
# tests/test_parser_tables.py fails while it is stale.  A stale module (the grammar edited, the
# tables not rebuilt) is never used: the tables are then computed with Lark at start-up, as
# the build tool would (slow, ~0.5 s per process, but correct).
TABLES_FORMAT = 2


def _shipped_tables():
    """The `fx_tables` module, or None when it is missing, unreadable or stale (built from
    another grammar text than grammar/fx.lark's, which it records whole)."""
    try:
        from . import fx_tables as T
    except Exception:  # noqa: BLE001 - a broken tables module is as good as none
        return None
    try:
        grammar = grammar_text()
    except OSError:
        grammar = None
    if getattr(T, "FORMAT", None) != TABLES_FORMAT or (grammar is not None and getattr(T, "GRAMMAR", None) != grammar):
        return None
    return T


class _LazyRow(dict):
    """A state's row not built yet (a parse visits ~1/4 of the 800 states; building all the
    dicts cost ~1 ms of every start).  Any use builds the real row, puts that plain dict in
    the table instead, and answers from it."""

    __slots__ = ("table", "index", "keys_", "actions")

    def __init__(self, table, index, keys, actions):
        self.table = table
        self.index = index
        self.keys_ = keys
        self.actions = actions

    def _real(self) -> dict:
        row = self.table[self.index]
        if row is self:
            row = self.table[self.index] = dict(zip(self.keys_, self.actions))
        return row

    def __missing__(self, key):
        return self._real()[key]

    def __contains__(self, key):
        return key in self._real()

    def __iter__(self):
        return iter(self._real())

    def __len__(self):
        return len(self._real())

    def get(self, key, default=None):
        return self._real().get(key, default)

    def keys(self):
        return self._real().keys()

    def values(self):
        return self._real().values()

    def items(self):
        return self._real().items()

    def __repr__(self):
        return repr(self._real())


def _states(T) -> list:
    """The table (state -> row) of a tables namespace: rows built on first use from ROWS, or
    the STATES dicts of tables computed in this process."""
    rows = getattr(T, "ROWS", None)
    if rows is None:
        return list(T.STATES)
    keys = T.ROW_KEYS
    table: list = [None] * len(rows)
    for i, (k, actions) in enumerate(rows):
        table[i] = _LazyRow(table, i, keys[k], actions)
    return table


# ============================================================================ the parser object
class Parser:
    """The tables, the builder and the lexer, set up once per process (`_get_parser`).

    `tables`: a tables namespace (`fx_tables` or one built by `fxc.front.syntax._lark`).  The
    reference path (`lark_lexer=True`: Lark's contextual lexer, see `fxc.front.syntax._lark`)
    subclasses this and swaps the lexer."""

    postlex = None  # the reference path's post-lexer
    root_lexer = None  # the reference path's context-free lexer (skipping after errors)
    char_errors: tuple = ()  # the reference lexer's bad-character exception
    convert = staticmethod(lambda t: t)  # the reference lexer's tokens -> Token

    def __init__(self, tables, *, lexer: bool = True):
        T = tables
        self.tables = T
        self.builder = _Builder()
        rules = []
        self.rule_names = []
        for i, (size, goto, spec, name) in enumerate(T.RULES):
            unit = spec[0] == "U"
            rules.append((size, _callback(spec, self.builder), goto, i, unit))
            self.rule_names.append(name)
        self.callbacks = {"<builder>": True}  # identity marks the real callbacks (see _Conf)
        self.conf = _Conf(_states(T), rules, self.callbacks, T.START_STATE, T.END_STATE)
        self.driver = _Driver()
        self.fxlexer = _FxLexer(T.STR_TERMINALS, T.REGEXPS, T.IGNORE) if lexer else None
        self.scanner: Any = self.fxlexer  # what skips input after an error (the reference path's own)
        self.keywords: dict[str, str] = {}
        self.punct: dict[str, str] = {}
        self.term_text: dict[str, str] = dict(_TOKEN_WORDS)
        for name, v in T.STR_TERMINALS:
            self.term_text[name] = v
            if v[:1].isalpha() or v[:1] == "_":
                if v not in _SOFT_KEYWORDS:
                    self.keywords[v] = name
            else:
                self.punct[v] = name
        self.keyword_types = frozenset(self.keywords.values())
        self.type_starters = frozenset({"TYPE_NAME", self.keywords.get("unsigned", "UNSIGNED")})
        self._recorders: dict | None = None
        self._record_target: list = []

    def recorder(self, target: list) -> dict:
        """A callbacks table that records the names of the rules reduced (for messages)."""
        if self._recorders is None:
            rec = {}
            outer = self

            def make(name):
                def f(children):
                    outer._record_target.append(name)
                    return None

                return f

            for key, name in enumerate(self.rule_names):
                rec[key] = make(name)
            self._recorders = rec
        self._record_target = target
        return self._recorders

    def parse(self, unit: Unit, diagnostics: Diagnostics) -> A.TranslationUnit:
        gc_was_enabled = gc.isenabled()
        gc.disable()  # the parse allocates many small acyclic objects: no cycles to collect
        try:
            return self._parse(unit, diagnostics)
        finally:
            if gc_was_enabled:
                gc.enable()

    # the lexer hooks (the reference path overrides them)
    def _lexer_thread(self, text: str):
        return _LexerThread(self.fxlexer, _LexerState(text))

    def _attach(self, ctx) -> None:
        assert self.fxlexer is not None
        self.fxlexer.names = ctx.names
        self.fxlexer.ctx = ctx

    def _detach(self) -> None:
        assert self.fxlexer is not None
        self.fxlexer.names = self.fxlexer.ctx = None

    def _parse(self, unit: Unit, diagnostics: Diagnostics) -> A.TranslationUnit:
        text = unit.text
        ctx = _Context(text, diagnostics, self)
        self.builder.ctx = ctx
        self._attach(ctx)
        try:
            tu = self.driver.parse(self.conf, self._lexer_thread(text), ctx.on_error)
            if not isinstance(tu, A.TranslationUnit):
                tu = A.TranslationUnit(ctx.decls, span=_span(0, len(text)))
        except (UnexpectedToken, *self.char_errors) as e:
            if not diagnostics.has_errors:
                pos = getattr(e, "pos_in_stream", None) or 0
                diagnostics.error("X3000", "syntax error", at=_span(pos, pos + 1))
            tu = A.TranslationUnit(ctx.decls, span=_span(0, len(text)))
        except RecursionError:
            diagnostics.error("X3000", "syntax error: expression nested too deeply", at=_span(0, 1))
            tu = A.TranslationUnit(ctx.decls, span=_span(0, len(text)))
        finally:
            self.builder.ctx = None
            self._detach()
        return tu
