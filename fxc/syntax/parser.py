"""The FX parser: text of a preprocessed unit -> typed AST (`fxc.syntax.ast`).

Takes: a `Unit` (its `text`) and a `Diagnostics`.  Gives: an `ast.TranslationUnit`; syntax
errors become X3000 diagnostics and the returned AST is then partial.  `parse` never raises
for bad input.

How it works
------------
* `grammar/fx.lark` is an LALR(1) grammar.  Lark computes its tables once, at development time
  (`python tools/build_parser_tables.py` writes `fxc/syntax/fx_tables.py`, see
  `fxc.syntax._lark`); at run time this module parses with its own LALR driver over those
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
  - `lark_lexer=True` (the reference, `fxc.syntax._lark`): Lark's `lexer="contextual"` with a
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

import gc
import os
import re
import sys
from threading import RLock
from typing import Any

from .._lazy import lazy_compile
from ..diagnostics import Diagnostics
from ..source import SourceFile, SourceMap, Span, Unit
from ..types import builtin_type
from . import ast as A

__all__ = ["parse", "parse_text", "grammar_text", "MAX_EXPR_DEPTH", "MAX_STMT_DEPTH"]

MAX_EXPR_DEPTH = 256
MAX_STMT_DEPTH = 128

# SM4/SM5 object types that `fxc.types.builtin_type` does not know (the checker reports them as
# unsupported) but that must parse as types: `TriangleStream<GSOut> s`, `RWTexture2D<float4> t`.
_EXTRA_TYPE_NAMES = frozenset("""
    Buffer RWBuffer StructuredBuffer RWStructuredBuffer AppendStructuredBuffer
    ConsumeStructuredBuffer ByteAddressBuffer RWByteAddressBuffer
    RWTexture1D RWTexture1DArray RWTexture2D RWTexture2DArray RWTexture3D
    Texture2DMSArray TextureCubeArray
    PointStream LineStream TriangleStream InputPatch OutputPatch
    HullShader DomainShader ComputeShader hullshader domainshader computeshader
    SamplerComparisonState SamplerState
""".split())

# Keywords that are also common identifiers: only keywords where the grammar expects them.
_SOFT_KEYWORDS = frozenset("linear centroid nointerpolation noperspective sample "
                           "point line triangle lineadj triangleadj".split())

_tnew = tuple.__new__


def _span(a: int, b: int) -> Span:
    return _tnew(Span, (a, b))


def _start(x) -> int:
    return x.start_pos if isinstance(x, Token) else x.span[0]


def _end(x) -> int:
    return x.end_pos if isinstance(x, Token) else x.span[1]


# ============================================================================ grammar loading
def grammar_text() -> str:
    """The text of fx.lark: from the checkout if there is one, else from the installed package."""
    pkg = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))  # .../fxc
    for here in (os.path.join(os.path.dirname(pkg), "grammar", "fx.lark"),  # a checkout
                 os.path.join(pkg, "grammar", "fx.lark")):  # an installed wheel
        if os.path.isfile(here):
            with open(here, encoding="utf-8") as f:
                return f.read()
    from importlib.resources import files

    return (files("fxc.grammar") / "fx.lark").read_text(encoding="utf-8")


# ============================================================================ post-lexer
_BUILTIN_MEMO: dict[str, bool] = {}


def _is_builtin_type_name(v: str) -> bool:
    r = _BUILTIN_MEMO.get(v)
    if r is None:
        r = builtin_type(v) is not None or v in _EXTRA_TYPE_NAMES
        if len(_BUILTIN_MEMO) > 100_000:
            _BUILTIN_MEMO.clear()
        _BUILTIN_MEMO[v] = r
    return r


class _Names:
    """Per-parse state of the identifier classification shared by `_PostLex` and `_FxLexer`:
    the declared type names (scoped by braces) and the struct/typedef declaration trackers."""

    # effect codes of the tokens that matter for classification
    STRUCT, TYPEDEF, LBRACE, RBRACE, SEMI, OPEN, CLOSE = range(1, 8)

    def __init__(self, kw: dict, t: dict):
        self.kw = kw  # hard keyword text -> terminal name
        self.user: dict[str, int] = {}  # user type name -> number of live declarations
        self.scopes: list[list[str]] = [[]]
        self.prev: Token | None = None  # the last token classified (postlex path)
        self.struct_pending = False  # the next identifier is a struct's name
        self.typedef = False  # inside `typedef ... ;`
        self.tdepth = 0  # bracket depth inside a typedef
        self.pending = False  # struct_pending or a typedef name may come next
        self.memo = _BUILTIN_MEMO
        self.DOT = t["."]
        effects = {kw["struct"]: self.STRUCT, kw["typedef"]: self.TYPEDEF,
                   t["{"]: self.LBRACE, t["}"]: self.RBRACE, t[";"]: self.SEMI}
        for p in "([<":
            effects[t[p]] = self.OPEN
        for p in ")]>":
            effects[t[p]] = self.CLOSE
        self.effects = effects

    def declare(self, name: str) -> None:
        self.user[name] = self.user.get(name, 0) + 1
        self.scopes[-1].append(name)

    def is_type(self, v: str) -> bool:
        if v in self.user:
            return True
        r = self.memo.get(v)
        return _is_builtin_type_name(v) if r is None else r

    def pending_ident(self, v: str) -> str:
        """The type of identifier `v` (not a keyword) while a struct or typedef name may come."""
        if self.struct_pending:
            self.struct_pending = False
            self.pending = self.typedef and self.tdepth == 0
            self.declare(v)
            return "IDENT"
        if self.is_type(v):
            return "TYPE_NAME"
        self.declare(v)  # the name a typedef declares
        return "IDENT"

    def effect(self, e: int) -> None:
        if e == 1:
            self.struct_pending = True
        elif e == 2:
            self.typedef = True
            self.tdepth = 0
        elif e == 3:
            self.scopes.append([])
        elif e == 4:
            if len(self.scopes) > 1:
                for name in self.scopes.pop():
                    n = self.user.get(name, 0) - 1
                    if n > 0:
                        self.user[name] = n
                    else:
                        self.user.pop(name, None)
        elif e == 5:
            self.typedef = False
        elif self.typedef:
            self.tdepth += 1 if e == 6 else -1
        self.pending = self.struct_pending or (self.typedef and self.tdepth == 0)

    def classify(self, tok: Token) -> Token:
        """Classify one token (the post-lexer path; `_FxLexer.lex` inlines the same logic)."""
        prev = self.prev
        self.prev = tok
        ty = tok.type
        if ty == "IDENT":
            if prev is not None and prev.type == self.DOT:
                return tok  # member / swizzle name: always an identifier
            v = tok.value
            k = self.kw.get(v)
            if k is None:
                if self.pending:
                    tok.type = self.pending_ident(v)
                elif self.is_type(v):
                    tok.type = "TYPE_NAME"
                return tok
            tok.type = ty = k  # a hard keyword where the grammar did not expect one
        if self.struct_pending:
            self.struct_pending = False
            self.pending = self.typedef and self.tdepth == 0
        e = self.effects.get(ty)
        if e is not None and (e < 5 or self.typedef):
            self.effect(e)
        return tok


class Token(str):
    """A token: its text (the str value), `type` (terminal name) and offsets.  Lark's Token
    interface as far as this module uses it (`Token(type, value, start_pos, ..., end_pos)`,
    `new_borrow_pos`); spans never need line/column, so those are always None."""

    __slots__ = ("type", "value", "start_pos", "end_pos")
    type: str
    value: str
    start_pos: int
    end_pos: int
    line = column = end_line = end_column = None

    def __new__(cls, type, value, start_pos=None, line=None, column=None, end_line=None,
                end_column=None, end_pos=None):
        self = str.__new__(cls, value)
        self.type = type
        self.value = value
        self.start_pos = start_pos
        self.end_pos = end_pos
        return self

    @classmethod
    def new_borrow_pos(cls, type_, value, borrow_t):
        return cls(type_, value, borrow_t.start_pos, None, None, None, None, borrow_t.end_pos)

    def __reduce__(self):
        return (Token, (self.type, self.value, self.start_pos, None, None, None, None, self.end_pos))

    def __deepcopy__(self, memo):
        return Token(self.type, self.value, self.start_pos, None, None, None, None, self.end_pos)

    def __repr__(self):
        return f"Token({self.type!r}, {self.value!r})"


class _FxLexer:
    """The default lexer: one compiled regex over the grammar's own terminal patterns, made
    contextual by consulting the LALR parser state, exactly like Lark's contextual lexer does:
    a soft keyword is a keyword only where the state accepts it, a multi-character operator
    the state does not accept is split (`>>` -> `>` `>`, `>=` -> `>` `=` after `<...`), and
    `asm {...}` is one ASM_BLOCK token only where one is accepted.  Classification of
    identifiers (TYPE_NAME, hard keywords) is shared with the reference path's post-lexer
    (`_Names.classify`).

    Built from the terminal definitions recorded in the parser tables (`fx_tables.py`):
    `str_terminals` ((name, text) of every string terminal, in grammar order), `regexps`
    (name -> regex of the pattern terminals) and `ignore` (the %ignore'd terminal names).

    About 5x faster than Lark's lexers, which alone would cap the parser near 12k lines/s."""

    def __init__(self, str_terminals, regexps, ignore):
        self.punct: dict[str, str] = {}
        self.soft: dict[str, str] = {}
        for name, v in str_terminals:
            if v[:1].isalpha() or v[:1] == "_":
                if v in _SOFT_KEYWORDS:
                    self.soft[v] = name
            else:
                self.punct[v] = name

        rx = regexps.__getitem__
        # case-insensitive keywords (`Technique`, `PASS`): lower-case word -> its *_CI terminal,
        # a keyword only where the parser state accepts it (like the soft keywords)
        self.ci: dict[str, str] = {}
        for name, pattern in regexps.items():
            if name.endswith("_CI"):
                whole = re.compile(pattern)
                for _, word in str_terminals:
                    if whole.fullmatch(word):
                        self.ci[word] = name
        ignore = "|".join(rx(n) for n in ignore)
        puncts = "|".join(re.escape(p) for p in sorted(self.punct, key=len, reverse=True))
        # Skip whitespace and comments *atomically*: a backtracking `(?:\s+|...)*` can split a
        # long run of blanks in exponentially many ways when no token follows (end of file).
        if sys.version_info >= (3, 11):
            skip = f"(?:{ignore})*+"
        else:  # the atomic-group idiom: a lookahead cannot be backtracked into
            skip = f"(?=((?:{ignore})*))\\1"
        self.rx = re.compile(
            f"{skip}(?:(?P<I>{rx('IDENT')})|(?P<F>{rx('FLOAT')})|(?P<N>{rx('INT')})"
            f"|(?P<S>{rx('STRING')})|(?P<P>{puncts})|(?P<B>[^ \\t\\f\\r\\n]))")
        self.asm_rx = re.compile(rx("ASM_BLOCK"))
        self.names: _Names | None = None
        self.ctx: _Context | None = None

    def lex(self, lexer_state, parser_state):
        text = lexer_state.text
        text = getattr(text, "text", text)
        lc = lexer_state.line_ctr
        pos = lc.char_pos
        match = self.rx.match
        names = self.names
        user = names.user
        memo_get = names.memo.get
        kw_get = names.kw.get
        effects_get = names.effects.get
        DOT = names.DOT
        stack = parser_state.state_stack
        states = parser_state.parse_conf.states
        punct = self.punct
        soft_get = self.soft.get
        ci_get = self.ci.get
        Tok = Token
        new = str.__new__
        prev_dot = False
        while True:
            m = match(text, pos)
            if m is None:
                lc.char_pos = len(text)
                return
            g = m.lastgroup
            end = m.end()
            v = m.group(g)
            start = end - len(v)
            if g == "I":
                if prev_dot:
                    ty = "IDENT"  # member / swizzle name
                    prev_dot = False
                else:
                    ty = kw_get(v)
                    if ty is not None:  # a hard keyword
                        e = effects_get(ty)
                        if names.struct_pending:
                            names.struct_pending = False
                            names.pending = names.typedef and names.tdepth == 0
                        if e is not None:
                            names.effect(e)
                    elif names.pending:
                        ty = names.pending_ident(v)
                    elif v in user:
                        ty = "TYPE_NAME"
                    else:
                        r = memo_get(v)
                        if r is None:
                            r = _is_builtin_type_name(v)
                        if r:
                            ty = "TYPE_NAME"
                        else:
                            ty = "IDENT"
                            st = soft_get(v)
                            if st is not None:
                                if st in states[stack[-1]]:
                                    ty = st
                            elif (st := ci_get(v.lower())) is not None:
                                if st in states[stack[-1]]:
                                    ty = st
                            elif (len(v) == 3 and v.lower() == "asm"
                                  and "ASM_BLOCK" in states[stack[-1]]):
                                m2 = self.asm_rx.match(text, start)
                                if m2 is not None:
                                    ty = "ASM_BLOCK"
                                    v = m2.group()
                                    end = m2.end()
            elif g == "P":
                ty = punct[v]
                if len(v) > 1:
                    acc = states[stack[-1]]
                    if ty not in acc:  # split `>>`, `>=`, ... where only `>` fits
                        for k in range(len(v) - 1, 0, -1):
                            t2 = punct.get(v[:k])
                            if t2 is not None and t2 in acc:
                                v = v[:k]
                                ty = t2
                                end = start + k
                                break
                prev_dot = ty == DOT
                if names.struct_pending:
                    names.struct_pending = False
                    names.pending = names.typedef and names.tdepth == 0
                e = effects_get(ty)
                if e is not None and (e < 5 or names.typedef):
                    names.effect(e)
            elif g == "F":
                ty = "FLOAT"
                prev_dot = False
            elif g == "N":
                ty = "INT"
                prev_dot = False
            elif g == "S":
                ty = "STRING"
                prev_dot = False
            else:
                pos = self.ctx.bad_character(start)
                lc.char_pos = pos
                if v != '"':
                    continue
                # an unterminated string: a STRING up to the end of the line
                ty = "STRING"
                v = text[start:pos]
                end = pos
                prev_dot = False
            pos = end
            lc.char_pos = end
            t = new(Tok, v)
            t.type = ty
            t.value = v
            t.start_pos = start
            t.end_pos = end
            yield t

    def raw_next(self, lexer_state):
        """The next token without a parser context (used while skipping after an error)."""
        text = lexer_state.text
        text = getattr(text, "text", text)
        lc = lexer_state.line_ctr
        while True:
            m = self.rx.match(text, lc.char_pos)
            if m is None:
                lc.char_pos = len(text)
                return None
            g = m.lastgroup
            end = m.end()
            v = m.group(g)
            start = end - len(v)
            if g == "B":
                lc.char_pos = self.ctx.bad_character(start)
                continue
            lc.char_pos = end
            ty = {"I": "IDENT", "F": "FLOAT", "N": "INT", "S": "STRING"}.get(g) or self.punct[v]
            return self.names.classify(Token(ty, v, start, None, None, None, None, end))


# ============================================================================ AST builder
class _Dims(list):
    """The dimensions of `[2][]` (None for `[]`), with the source range they cover."""

    __slots__ = ("start", "end")


class _Anns(list):
    __slots__ = ("start", "end")


class _Attrs(list):
    __slots__ = ("start", "end")


class _Mods(list):
    __slots__ = ("start",)


class _Label:
    __slots__ = ("expr", "span")

    def __init__(self, expr, span):
        self.expr = expr
        self.span = span


_PREC = {"||": 1, "&&": 2, "|": 3, "^": 4, "&": 5, "==": 6, "!=": 6, "<": 7, ">": 7,
         "<=": 7, ">=": 7, "<<": 8, ">>": 8, "+": 9, "-": 9, "*": 10, "/": 10, "%": 10}

_ESCAPES = {"n": "\n", "t": "\t", "r": "\r", "\\": "\\", '"': '"', "'": "'", "a": "\a",
            "b": "\b", "f": "\f", "v": "\v", "?": "?"}


def _decode_string(lit: str) -> str:
    body = lit[1:-1] if len(lit) > 1 and lit.endswith('"') else lit[1:]  # (unterminated)
    if "\\" not in body:
        return body
    out = []
    i, n = 0, len(body)
    while i < n:
        ch = body[i]
        if ch != "\\" or i + 1 >= n:
            out.append(ch)
            i += 1
            continue
        e = body[i + 1]
        if e in _ESCAPES:
            out.append(_ESCAPES[e])
            i += 2
        elif e in "01234567":
            j = i + 1
            while j < n and j < i + 4 and body[j] in "01234567":
                j += 1
            out.append(chr(int(body[i + 1:j], 8)))
            i = j
        elif e == "x":
            j = i + 2
            while j < n and j < i + 4 and body[j] in "0123456789abcdefABCDEF":
                j += 1
            out.append(chr(int(body[i + 2:j], 16)) if j > i + 2 else "x")
            i = j
        else:
            out.append(e)
            i += 2
    return "".join(out)


def _int_value(text: str) -> tuple[int, str]:
    body = text.rstrip("uUlL")
    sfx = text[len(body):].lower()
    suffix = ("u" if "u" in sfx else "") + ("l" if "l" in sfx else "")
    if suffix == "lu":
        suffix = "ul"
    if body[:2] in ("0x", "0X"):
        return int(body[2:], 16), _norm_int_suffix(sfx)
    if len(body) > 1 and body[0] == "0" and all(c in "01234567" for c in body):
        return int(body, 8), _norm_int_suffix(sfx)
    return int(body, 10), _norm_int_suffix(sfx)


def _norm_int_suffix(sfx: str) -> str:
    if not sfx:
        return ""
    return ("u" if "u" in sfx else "") + ("l" if "l" in sfx else "")


def _float_value(text: str) -> tuple[float, str]:
    low = text.lower()
    if low.endswith("lf"):
        return float(text[:-2]), "lf"
    if low[-1] in "fhl":
        return float(text[:-1]), low[-1]
    return float(text), ""


class _Builder:
    """The parser's callbacks: one method per grammar rule/alias (the rule names and `-> alias`
    names of fx.lark), each gets the children (tokens and earlier results) and returns an AST
    node."""

    def __init__(self):
        self.ctx: _Context | None = None

    # ----------------------------------------------------------------- depth limiting
    def _too_deep(self, node, what="expression"):
        ctx = self.ctx
        sp = node.span
        last = ctx.deep_span
        if last is None or not (sp[0] <= last[0] and last[1] <= sp[1]):
            ctx.diags.error("X3000", f"syntax error: {what} nested too deeply", at=sp)
        ctx.deep_span = sp
        if what == "statement":
            return A.Block([], span=sp)
        return A.Name("<error>", span=sp)

    def _expr(self, node, *kids):
        return self._exprs(node, kids)

    def _exprs(self, node, kids):
        d = 1
        for k in kids:
            kd = k.__dict__.get("_d", 1)
            if kd > d:
                d = kd
        d += 1
        if d > MAX_EXPR_DEPTH:
            return self._too_deep(node)
        node._d = d
        return node

    def _stmt(self, node, *kids):
        d = 1
        for k in kids:
            if k is not None:
                kd = k.__dict__.get("_sd", 1)
                if kd > d:
                    d = kd
        d += 1
        if d > MAX_STMT_DEPTH:
            return self._too_deep(node, "statement")
        node._sd = d
        return node

    # ----------------------------------------------------------------- the file
    def start(self, c):
        return A.TranslationUnit(c[0], span=_span(0, len(self.ctx.text)))

    def decls_empty(self, c):
        return self.ctx.decls

    def decls_more(self, c):
        lst = c[0]
        if c[1] is not None:
            lst.append(c[1])
        return lst

    def empty_decl(self, c):
        return None

    def error_item(self, c):
        return None

    # ----------------------------------------------------------------- types
    def type_simple(self, c):
        t = c[0]
        return A.TypeRef(t.value, span=_tnew(Span, (t.start_pos, t.end_pos)))

    def type_template(self, c):
        t = c[0]
        return A.TypeRef(t.value, tuple(c[2]), span=_span(t.start_pos, c[3].end_pos))

    def type_unsigned(self, c):
        return A.TypeRef("unsigned " + c[1].value, span=_span(c[0].start_pos, c[1].end_pos))

    def type_args(self, c):
        a = c[-1]
        if isinstance(a, A.IntLiteral):
            a = a.value
        if len(c) == 1:
            return [a]
        c[0].append(a)
        return c[0]

    # ----------------------------------------------------------------- modifiers
    def modifier(self, c):
        return c[0]

    field_modifier = modifier
    param_modifier = modifier

    def modifiers(self, c):
        m = _Mods(t.value for t in c)
        m.start = c[0].start_pos
        return m

    # ----------------------------------------------------------------- declarations
    def var_decl(self, c):
        if len(c) == 3:
            t, decls, semi = c
            return A.VarDecl([], t, decls, span=_span(t.span[0], semi.end_pos))
        mods, t, decls, semi = c
        return A.VarDecl(list(mods), t, decls, span=_span(mods.start, semi.end_pos))

    def declarators(self, c):
        if len(c) == 1:
            return [c[0]]
        c[0].append(c[2])
        return c[0]

    def declarator(self, c):
        name = c[0]
        d = A.Declarator(name.value)
        end = name.end_pos
        i, n = 1, len(c)
        while i < n:
            x = c[i]
            tx = type(x)
            if tx is _Dims:
                d.array_dims = list(x)
                end = x.end
            elif tx is list:  # decl_posts
                for kind, val, e in x:
                    if kind == 0:
                        d.semantic = val
                    elif kind == 1:
                        d.register = val
                    else:
                        d.packoffset = val
                    end = e
            elif tx is _Anns:
                d.annotations = list(x)
                end = x.end
            else:  # '=' initializer
                init = c[i + 1]
                d.init = init
                end = init.span[1]
                i += 1
            i += 1
        d.span = _span(name.start_pos, end)
        return d

    def array_dims(self, c):
        d = _Dims(x[0] for x in c)
        d.start = c[0][1]
        d.end = c[-1][2]
        return d

    def array_dim(self, c):
        return (c[1], c[0].start_pos, c[2].end_pos)

    def array_dim_unsized(self, c):
        return (None, c[0].start_pos, c[1].end_pos)

    def decl_posts(self, c):
        return list(c)

    def post_semantic(self, c):
        return (0, c[1].value, c[1].end_pos)

    def post_register(self, c):
        return (1, c[1], c[1].span[1])

    def post_packoffset(self, c):
        text = "".join(t.value for t in c[3:-1])
        return (2, text, c[-1].end_pos)

    def register(self, c):
        if len(c) == 4:
            return A.Register(None, c[2], span=_span(c[0].start_pos, c[3].end_pos))
        return A.Register(c[2].value, c[4], span=_span(c[0].start_pos, c[5].end_pos))

    def reg_slot(self, c):
        return "".join(t.value for t in c)

    def asm_block(self, c):
        t = c[0]
        sp = _span(t.start_pos, t.end_pos)
        self.ctx.diags.error("X3000", "syntax error: asm blocks are not supported "
                             "(compile the shader from HLSL instead)", at=sp)
        return A.NullShader(span=sp)

    def init_list(self, c):
        items = c[1] if len(c) > 2 else []
        node = A.InitList(items, span=_span(c[0].start_pos, c[-1].end_pos))
        return self._exprs(node, items) if items else node

    def init_items(self, c):
        if len(c) == 1:
            return [c[0]]
        c[0].append(c[2])
        return c[0]

    def list_empty(self, c):
        return []

    def list_more(self, c):
        lst = c[0]
        if c[1] is not None:
            lst.append(c[1])
        return lst

    def sampler_state(self, c):
        states = c[2]
        kw = c[0]
        if kw.type == "TYPE_NAME" and kw.value not in ("SamplerState", "SamplerComparisonState"):
            self.ctx.diags.error("X3000", f"syntax error: expected 'sampler_state' before '{{', "
                                 f"found '{kw.value}'", at=_span(kw.start_pos, kw.end_pos))
        return A.SamplerStateBlock(states, span=_span(c[0].start_pos, c[-1].end_pos))

    # ----------------------------------------------------------------- annotations
    def annotations(self, c):
        a = _Anns()
        for x in c[1]:  # `int w = 1, h = 2;` arrives as a list of annotations
            if type(x) is list:
                a.extend(x)
            else:
                a.append(x)
        a.start = c[0].start_pos
        a.end = c[-1].end_pos
        return a

    def ann_declarator(self, c):
        dims = list(c[1]) if len(c) == 4 else []
        return c[0], dims, c[-1]

    def annotation(self, c):
        t = c[0]
        decls = c[1:-1:2]  # declarators between the commas
        end = c[-1].end_pos
        if len(decls) == 1:
            name, dims, value = decls[0]
            return A.Annotation(t, name.value, value, dims, span=_span(t.span[0], end))
        # one annotation per name, each spanning the type and its own declarator (the last
        # one up to the `;`)
        out = []
        for i, (name, dims, value) in enumerate(decls):
            last = i == len(decls) - 1
            out.append(A.Annotation(t, name.value, value, dims,
                                    span=_span(t.span[0] if i == 0 else name.start_pos,
                                               end if last else _end(value))))
        return out

    # ----------------------------------------------------------------- structs, typedefs
    def struct_decl(self, c):
        fields = []
        for f in c[3]:
            fields.extend(f)
        return A.StructDecl(c[1].value, fields, span=_span(c[0].start_pos, c[-1].end_pos))

    def struct_field(self, c):
        mods = []
        i = 0
        while isinstance(c[i], Token):
            mods.append(c[i].value)
            i += 1
        t = c[i]
        start = c[0].start_pos if mods else t.span[0]
        out = []
        for fd in c[i + 1:-1]:
            if isinstance(fd, Token):
                continue
            name, dims, sem, end = fd
            out.append(A.StructField(list(mods), t, name, dims, sem, span=_span(start, end)))
        return out

    def field_declarator(self, c):
        name = c[0]
        dims = []
        sem = None
        end = name.end_pos
        for x in c[1:]:
            if type(x) is _Dims:
                dims = list(x)
                end = x.end
            elif x.type != "COLON":
                sem = x.value
                end = x.end_pos
        return (name.value, dims, sem, end)

    def typedef_decl(self, c):
        mods = []
        i = 1
        if isinstance(c[1], Token):
            mods.append(c[1].value)
            i = 2
        t = c[i]
        names = [x for x in c[i + 1:-1] if not isinstance(x, Token)]
        return A.Typedef(mods, t, names, span=_span(c[0].start_pos, c[-1].end_pos))

    def typedef_name(self, c):
        return (c[0].value, list(c[1]) if len(c) > 1 else [])

    # ----------------------------------------------------------------- cbuffers
    def buffer_decl(self, c):
        kind = c[0].value
        name = c[1].value
        reg = None
        anns = []
        i = 2
        while True:
            x = c[i]
            if isinstance(x, A.Register):
                reg = x
            elif type(x) is _Anns:
                anns = list(x)
            elif x.type == "LBRACE":
                break
            i += 1
        members = c[i + 1]
        return A.BufferDecl(kind, name, reg, members, anns,
                            span=_span(c[0].start_pos, c[-1].end_pos))

    # ----------------------------------------------------------------- functions
    def function_def(self, c):
        i = 0
        attrs = []
        mods = []
        start = None
        x = c[0]
        if type(x) is _Attrs:
            attrs = list(x)
            start = x.start
            i += 1
            x = c[i]
        if type(x) is _Mods:
            mods = list(x)
            if start is None:
                start = x.start
            i += 1
        rtype = c[i]
        if start is None:
            start = rtype.span[0]
        name = c[i + 1]
        i += 3  # type, name, '('
        params = []
        if type(c[i]) is list:
            params = c[i]
            i += 1
        i += 1  # ')'
        sem = None
        if isinstance(c[i], Token) and c[i].type == "COLON":
            sem = c[i + 1].value
            i += 2
        last = c[i]
        body = last if isinstance(last, A.Block) else None
        if (len(params) == 1 and params[0].name == "" and params[0].type.name == "void"
                and not params[0].type.args and not params[0].array_dims
                and not params[0].modifiers):
            params = []
        return A.FunctionDecl(mods, rtype, name.value, params, sem, body, attrs,
                              name_span=_span(name.start_pos, name.end_pos),
                              span=_span(start, _end(last)))

    def params(self, c):
        if len(c) == 1:
            return [c[0]]
        c[0].append(c[2])
        return c[0]

    def param(self, c):
        mods = []
        i = 0
        while isinstance(c[i], Token):
            mods.append(c[i].value)
            i += 1
        t = c[i]
        start = c[0].start_pos if mods else t.span[0]
        end = t.span[1]
        p = A.Param(mods, t, "")
        i += 1
        n = len(c)
        while i < n:
            x = c[i]
            if type(x) is _Dims:
                p.array_dims = list(x)
                end = x.end
            elif isinstance(x, Token):
                if x.type == "IDENT":
                    p.name = x.value
                    end = x.end_pos
                elif x.type == "COLON":
                    p.semantic = c[i + 1].value
                    end = c[i + 1].end_pos
                    i += 1
                else:  # '='
                    p.default = c[i + 1]
                    end = p.default.span[1]
                    i += 1
            i += 1
        p.span = _span(start, end)
        return p

    def attributes(self, c):
        a = _Attrs(c)
        a.start = c[0].span[0]
        a.end = c[-1].span[1]
        return a

    def attribute(self, c):
        args = c[3] if len(c) == 6 else []
        return A.Attribute(c[1].value, args, span=_span(c[0].start_pos, c[-1].end_pos))

    # ----------------------------------------------------------------- statements
    def block(self, c):
        stmts = c[1]
        node = A.Block(stmts, span=_span(c[0].start_pos, c[-1].end_pos))
        return self._stmt(node, *stmts) if stmts else node

    def decl_stmt(self, c):
        d = c[0]
        return A.DeclStmt(d, span=d.span)

    def expr_stmt(self, c):
        e = c[0]
        return A.ExprStmt(e, span=_span(e.span[0], c[1].end_pos))

    def empty_stmt(self, c):
        t = c[0]
        return A.ExprStmt(None, span=_span(t.start_pos, t.end_pos))

    @staticmethod
    def _body(s, after):
        """A statement that error recovery replaced (None): an empty statement instead."""
        if s is None:
            e = _end(after)
            return A.ExprStmt(None, span=_span(e, e))
        return s

    def if_stmt(self, c):
        then = self._body(c[4], c[3])
        otherwise = self._body(c[6], c[5]) if len(c) == 7 else None
        last = otherwise if otherwise is not None else then
        node = A.If(c[2], then, otherwise, span=_span(c[0].start_pos, last.span[1]))
        return self._stmt(node, then, otherwise)

    def for_stmt(self, c):
        init = c[2]
        i = 3
        cond = step = None
        if not isinstance(c[i], Token):
            cond = c[i]
            i += 1
        i += 1  # ';'
        if not isinstance(c[i], Token):
            step = c[i]
            i += 1
        body = self._body(c[-1], c[-2])
        node = A.For(init, cond, step, body, span=_span(c[0].start_pos, _end(body)))
        return self._stmt(node, body)

    def while_stmt(self, c):
        body = self._body(c[4], c[3])
        node = A.While(c[2], body, span=_span(c[0].start_pos, _end(body)))
        return self._stmt(node, body)

    def do_stmt(self, c):
        body = self._body(c[1], c[0])
        node = A.DoWhile(body, c[4], span=_span(c[0].start_pos, c[-1].end_pos))
        return self._stmt(node, body)

    def switch_stmt(self, c):
        cases: list[A.Case] = []
        cur = None
        for it in c[5]:
            if type(it) is _Label:
                if cur is None or cur.body:
                    cur = A.Case([it.expr], [], span=it.span)
                    cases.append(cur)
                else:
                    cur.labels.append(it.expr)
                    cur.span = _span(cur.span[0], it.span[1])
            elif cur is None:
                self.ctx.diags.error("X3000", "syntax error: statement before the first "
                                     "'case' label of a switch", at=it.span)
            else:
                cur.body.append(it)
                cur.span = _span(cur.span[0], it.span[1])
        node = A.Switch(c[2], cases, span=_span(c[0].start_pos, c[-1].end_pos))
        return self._stmt(node, *[s for k in cases for s in k.body])

    def case_label(self, c):
        return _Label(c[1], _span(c[0].start_pos, c[2].end_pos))

    def default_label(self, c):
        return _Label(None, _span(c[0].start_pos, c[1].end_pos))

    def attributed(self, c):
        attrs, stmt = c
        stmt.attributes = list(attrs)
        stmt.span = _span(attrs.start, stmt.span[1])
        return stmt

    def return_stmt(self, c):
        value = c[1] if len(c) == 3 else None
        return A.Return(value, span=_span(c[0].start_pos, c[-1].end_pos))

    def break_stmt(self, c):
        return A.Break(span=_span(c[0].start_pos, c[1].end_pos))

    def continue_stmt(self, c):
        return A.Continue(span=_span(c[0].start_pos, c[1].end_pos))

    def discard_stmt(self, c):
        return A.Discard(span=_span(c[0].start_pos, c[1].end_pos))

    def asm_stmt(self, c):
        self.asm_block(c)
        return None

    # ----------------------------------------------------------------- expressions
    def seq_start(self, c):
        a, b = c[0], c[2]
        return self._expr(A.Sequence([a, b], span=_span(a.span[0], b.span[1])), a, b)

    def seq_more(self, c):
        s, b = c[0], c[2]
        if not isinstance(s, A.Sequence):  # replaced by a depth placeholder
            return s
        s.items.append(b)
        s.span = _span(s.span[0], b.span[1])
        return self._expr(s, s, b)

    def assignment(self, c):
        t, op, v = c
        return self._expr(A.Assign(op.value, t, v, span=_span(t.span[0], v.span[1])), t, v)

    def conditional(self, c):
        a, b, e = c[0], c[2], c[4]
        return self._expr(A.Conditional(a, b, e, span=_span(a.span[0], e.span[1])), a, b, e)

    def conditional_chain(self, c):
        a, b, e = self.binary([c[0]]), c[2], c[4]
        return self._expr(A.Conditional(a, b, e, span=_span(a.span[0], e.span[1])), a, b, e)

    def chain_start(self, c):
        return c

    def chain_more(self, c):
        lst = c[0]
        lst.append(c[1])
        lst.append(c[2])
        return lst

    def _bin(self, op, left, r):
        node = A.Binary(op, left, r, span=_tnew(Span, (left.span[0], r.span[1])))
        ld = left.__dict__.get("_d", 1)
        rd = r.__dict__.get("_d", 1)
        d = (ld if ld > rd else rd) + 1
        if d > MAX_EXPR_DEPTH:
            return self._too_deep(node)
        node._d = d
        return node

    def binary(self, c):
        items = c[0]
        if len(items) == 3:
            return self._bin(items[1].value, items[0], items[2])
        prec = _PREC
        out = [items[0]]
        ops: list = []
        for i in range(1, len(items), 2):
            op = items[i].value
            p = prec[op]
            while ops and ops[-1][0] >= p:
                o = ops.pop()[1]
                r = out.pop()
                out[-1] = self._bin(o, out[-1], r)
            ops.append((p, op))
            out.append(items[i + 1])
        while ops:
            o = ops.pop()[1]
            r = out.pop()
            out[-1] = self._bin(o, out[-1], r)
        return out[0]

    def prefix(self, c):
        op, e = c
        return self._expr(A.Unary(op.value, e, span=_span(op.start_pos, e.span[1])), e)

    def cast(self, c):
        t = c[1]
        e = c[-1]
        dims = list(c[2]) if len(c) == 5 else []
        node = A.Cast(t, e, dims, span=_span(c[0].start_pos, e.span[1]))
        return self._expr(node, e)

    def index(self, c):
        o, i = c[0], c[2]
        return self._expr(A.Index(o, i, span=_span(o.span[0], c[3].end_pos)), o, i)

    def member(self, c):
        o = c[0]
        return self._expr(A.Member(o, c[2].value, span=_tnew(Span, (o.span[0], c[2].end_pos))), o)

    def method_call(self, c):
        o = c[0]
        args = c[4] if len(c) == 6 else []
        node = A.MethodCall(o, c[2].value, args, span=_span(o.span[0], c[-1].end_pos))
        return self._exprs(node, [o, *args])

    def postfix_op(self, c):
        e, op = c
        return self._expr(A.Postfix(op.value, e, span=_span(e.span[0], op.end_pos)), e)

    def name(self, c):
        t = c[0]
        return A.Name(t.value, span=_tnew(Span, (t.start_pos, t.end_pos)))

    def int_lit(self, c):
        t = c[0]
        sp = _tnew(Span, (t.start_pos, t.end_pos))
        if len(t.value) > 100:  # far past 64 bits (and Python's 4300-digit int() limit)
            self.ctx.diags.error("X3000", f"syntax error: integer literal of {len(t.value)} digits is too large",
                                 at=sp)
            return A.IntLiteral(0, "", "0", span=sp)
        v, sfx = _int_value(t.value)
        return A.IntLiteral(v, sfx, t.value, span=sp)

    def float_lit(self, c):
        t = c[0]
        v, sfx = _float_value(t.value)
        return A.FloatLiteral(v, sfx, t.value, span=_tnew(Span, (t.start_pos, t.end_pos)))

    def true_lit(self, c):
        t = c[0]
        return A.BoolLiteral(True, span=_span(t.start_pos, t.end_pos))

    def false_lit(self, c):
        t = c[0]
        return A.BoolLiteral(False, span=_span(t.start_pos, t.end_pos))

    def null(self, c):
        t = c[0]
        return A.NullShader(span=_span(t.start_pos, t.end_pos))

    def string_lit(self, c):
        t = c[-1]
        text = _decode_string(t.value)
        sp = _span(t.start_pos, t.end_pos)
        if len(c) == 1:
            return A.StringLiteral(text, [(text, sp)], span=sp)
        s = c[0]
        s.value += text
        s.parts.append((text, sp))
        s.span = _span(s.span[0], t.end_pos)
        return s

    def paren(self, c):
        e = c[1]
        e.span = _span(c[0].start_pos, c[2].end_pos)
        return e

    def args(self, c):
        if len(c) == 1:
            return [c[0]]
        c[0].append(c[2])
        return c[0]

    def call(self, c):
        t = c[0]
        args = c[2] if len(c) == 4 else []
        sp = _span(t.start_pos, c[-1].end_pos)
        tsp = _span(t.start_pos, t.end_pos)
        if t.value == "CompileShader":
            if (len(args) == 2 and isinstance(args[0], A.Name) and isinstance(args[1], A.Call)):
                entry = args[1]
                node = A.Compile(args[0].name, entry.callee, entry.args, True,
                                 entry_span=entry.callee_span, span=sp)
                return self._exprs(node, entry.args)
            self.ctx.diags.error("X3000", "syntax error: CompileShader expects "
                                 "(profile, entry(arguments))", at=sp)
        node = A.Call(t.value, args, callee_span=tsp, span=sp)
        return self._exprs(node, args) if args else node

    def constructor(self, c):
        t = c[0]
        args = c[2] if len(c) == 4 else []
        node = A.Constructor(t, args, span=_span(t.span[0], c[-1].end_pos))
        return self._exprs(node, args) if args else node

    def compile(self, c):
        entry = c[2]
        args = c[4] if len(c) == 6 else []
        node = A.Compile(c[1].value, entry.value, args, False,
                         entry_span=_span(entry.start_pos, entry.end_pos),
                         span=_span(c[0].start_pos, c[-1].end_pos))
        return self._exprs(node, args) if args else node

    def texture_ref(self, c):
        return A.TextureRef(c[1].value, span=_span(c[0].start_pos, c[2].end_pos))

    # ----------------------------------------------------------------- effect states
    def state_assign(self, c):
        name = c[0]
        if len(c) == 4:
            return A.StateAssign(name.value, c[2], None,
                                 span=_span(name.start_pos, c[3].end_pos))
        return A.StateAssign(name.value, c[5], c[2], span=_span(name.start_pos, c[6].end_pos))

    def state_call(self, c):
        args = c[2] if len(c) == 5 else []
        return A.StateCall(c[0].value, args, span=_span(c[0].start_pos, c[-1].end_pos))

    def state_object(self, c):
        t = c[0]
        name = c[1]
        dims = []
        anns = []
        i = 2
        while not isinstance(c[i], Token):
            x = c[i]
            if type(x) is _Dims:
                dims = list(x)
            else:
                anns = list(x)
            i += 1
        states = c[i + 1]
        return A.StateObjectDecl(t.name, name.value, states, dims, anns,
                                 span=_span(t.span[0], c[-1].end_pos))

    @staticmethod
    def _name_anns(c):
        """`technique`/`pass` heads: an optional name and annotation list after the keyword;
        returns (name, annotations, index of the body)."""
        name, anns, i = None, [], 1
        while True:
            x = c[i]
            if type(x) is _Anns:
                anns = list(x)
            elif x.type == "IDENT":
                name = x.value
            else:
                return name, anns, i + 1
            i += 1

    def technique(self, c):
        kw = c[0]
        name, anns, body = self._name_anns(c)
        return A.Technique(kw.value, name, anns, c[body], span=_span(kw.start_pos, c[-1].end_pos))

    def pass_(self, c):
        name, anns, body = self._name_anns(c)
        return A.Pass(name, anns, c[body], span=_span(c[0].start_pos, c[-1].end_pos))


# `pass` is a Python keyword: the grammar rule `pass` is served by `pass_`.
setattr(_Builder, "pass", _Builder.pass_)


# ============================================================================ error recovery
_CLOSERS_TO_INSERT = ("SEMICOLON", "RPAR", "RSQB", "MORETHAN")
# (`}` before `;`: inside a block an empty statement `;` is always acceptable, but useless)
_EOF_CLOSERS = ("RPAR", "RSQB", "MORETHAN", "RBRACE", "SEMICOLON")
_SUPPRESS_WINDOW = 3  # errors this many tokens after a recovery are not reported
_MAX_RECOVERIES = 1000

_CONTEXT_PHRASES = {
    "var_decl": "declaration", "declarator": "declaration", "struct_field": "struct member",
    "struct_decl": "struct definition", "typedef_decl": "typedef",
    "expr_stmt": "expression", "return_stmt": "return statement",
    "break_stmt": "'break'", "continue_stmt": "'continue'", "discard_stmt": "'discard'",
    "do_stmt": "do-while loop", "state_assign": "state assignment",
    "state_call": "state call", "annotation": "annotation",
    "function_def": "function declaration",
}

_PREV_IDENT_RX = lazy_compile(r"(?:([;{}])|^)\s*([A-Za-z_][A-Za-z0-9_]*)\s*$")

_TOKEN_WORDS = {"IDENT": "identifier", "TYPE_NAME": "type name", "INT": "number",
                "FLOAT": "number", "STRING": "string", "$END": "end of file"}


class _Context:
    """Everything one parse needs besides the (shared, stateless) parser tables and driver."""

    def __init__(self, text: str, diags: Diagnostics, P: _Parser):
        self.text = text
        self.diags = diags
        self.P = P
        self.decls: list = []
        self.names = _Names(P.keywords, P.punct)
        self.deep_span = None
        self.resume_pos = -1  # where the input resumed after the last recovery
        self.recoveries = 0
        self.last_char_error = -2

    # ------------------------------------------------------------------ helpers
    def _nocb(self, ps):
        st = ps.copy(deepcopy_values=False)
        conf = ps.parse_conf.copy()
        conf.callbacks = {}
        st.parse_conf = conf
        return st

    def _feeds(self, ps, types, record=None) -> bool:
        """Would the parser accept these token types from state `ps`? (Tried on a copy.)"""
        st = self._nocb(ps)
        try:
            for i, ty in enumerate(types):
                if record is not None and i == len(types) - 1:
                    st.parse_conf.callbacks = self.P.recorder(record)
                st.feed_token(Token(ty, ""), ty == "$END")
            return True
        except UnexpectedToken:
            return False
        except Exception:
            return False

    def _accepts(self, ps) -> set:
        states = ps.parse_conf.states
        out = set()
        for ty in states[ps.position]:
            if ty.isupper() and self._feeds(ps, [ty]):
                out.add(ty)
        return out

    def _report(self, msg: str, a: int, b: int) -> None:
        self.diags.error("X3000", "syntax error: " + msg, at=_span(a, max(b, a + 1)))

    def _suppressed(self, tok) -> bool:
        """Is `tok` within a few tokens of where the last recovery resumed?"""
        if self.resume_pos < 0:
            return False
        end = len(self.text) if tok.type == "$END" else tok.start_pos
        if end < self.resume_pos:
            return True
        n = 0
        for _ in self.P.scanner.rx.finditer(self.text, self.resume_pos, end):
            n += 1
            if n >= _SUPPRESS_WINDOW:
                return False
        return True

    def _last_token_span(self, ps) -> tuple[int, int]:
        """The last token the parser has consumed (for messages at the end of the file)."""
        rx = self.P.scanner.rx
        for v in reversed(ps.value_stack):
            if isinstance(v, list) and v:
                v = v[-1]
            if isinstance(v, Token):
                if v.end_pos > v.start_pos:
                    return v.start_pos, v.end_pos
                continue
            sp = getattr(v, "span", None)
            if isinstance(sp, tuple) and sp[1] > sp[0]:
                last = None
                for m in rx.finditer(self.text, sp[0], sp[1]):
                    last = m
                if last is not None and last.lastgroup:
                    return last.start(last.lastgroup), last.end()
                return sp[1] - 1, sp[1]
        n = len(self.text)
        return max(0, n - 1), n

    def _show(self, tok) -> str:
        if tok.type == "$END":
            return "end of file"
        v = str(tok.value)
        if len(v) > 40:
            v = v[:37] + "..."
        return f"'{v}'"

    # ------------------------------------------------------------------ the message
    def _message(self, ps, tok) -> tuple[str, int, int]:
        a, b = tok.start_pos, tok.end_pos
        if tok.type == "$END":
            a, b = self._last_token_span(ps)
            return "unexpected end of file", a, b
        E = self._accepts(ps)
        P = self.P
        n = self.names
        if tok.type == "IDENT" and "TYPE_NAME" in E and "IDENT" not in E:
            return f"unknown type '{tok.value}'", a, b
        if "ERR" in E:  # between two declarations / statements / states
            return f"unexpected token {self._show(tok)}", a, b
        if tok.type == "IDENT":  # `Foo x` at the start of a statement: Foo is no type
            lo = max(0, a - 200)
            m = _PREV_IDENT_RX.search(self.text[lo:a])
            if m is not None and (m.group(1) or lo == 0):
                w = m.group(2)
                if w not in P.keywords and not n.is_type(w):
                    return f"unknown type '{w}'", lo + m.start(2), lo + m.end(2)
        expr_start = {"IDENT", "INT", "LPAR"} <= E
        if tok.type in P.keyword_types and "IDENT" in E:
            what = "expression" if expr_start else "identifier"
            return f"expected {what} ('{tok.value}' is a reserved word)", a, b
        if "SEMICOLON" in E:
            if expr_start:
                return "expected expression or ';'", a, b
            ctx = self._semicolon_context(ps, tok)
            return ("expected ';'" + (f" after {ctx}" if ctx else "")), a, b
        if expr_start and "RBRACE" not in E:
            return "expected expression", a, b
        operators = "PLUS" in E  # an expression could go on: `<` `>` are operators then
        for ty in ("RPAR", "RSQB", "COLON", "MORETHAN", "EQUAL", "LBRACE", "LPAR"):
            if ty in E and not (operators and ty == "MORETHAN"):
                return f"expected '{P.term_text[ty]}'", a, b
        if E and E <= {"IDENT", "TYPE_NAME"}:
            if tok.type in P.keyword_types:
                return f"expected identifier ('{tok.value}' is a reserved word)", a, b
            return "expected identifier", a, b
        if E == {"TYPE_NAME"} or (E and E <= P.type_starters):
            return "expected type", a, b
        return f"unexpected token {self._show(tok)}", a, b

    def _semicolon_context(self, ps, tok) -> str | None:
        after = self._nocb(ps)
        try:
            after.feed_token(Token("SEMICOLON", ";"))
        except Exception:
            return None
        for la in (tok.type, "RBRACE", "$END", "IDENT", "TYPE_NAME"):
            rec: list = []
            if self._feeds(after, [la], record=rec):
                for name in rec:
                    if name in _CONTEXT_PHRASES:
                        return _CONTEXT_PHRASES[name]
                return None
        return None

    # ------------------------------------------------------------------ the hook
    def on_error(self, e) -> bool:
        try:
            return self._on_error(e)
        except Exception:  # never let recovery itself crash the parse
            return False

    def _on_error(self, e) -> bool:
        self.recoveries += 1
        if self.recoveries > _MAX_RECOVERIES:
            return False
        if isinstance(e, self.P.char_errors):
            return self._bad_character(e)
        if not isinstance(e, UnexpectedToken):
            return False
        ip = e.interactive_parser
        ps = ip.parser_state
        tok = e.token
        n = self.names
        if self.P.postlex is not None and tok.type != "$END" and tok is not n.prev:
            n.classify(tok)  # a token the contextual lexer re-lexed: keep the books straight
        if not self._suppressed(tok):
            msg, a, b = self._message(ps, tok)
            self._report(msg, a, b)
        if tok.type == "$END":
            ok = self._finish_at_eof(ps)
        else:
            ok = self._insert(ps, tok) or self._panic(ps, ip, tok)
        self.resume_pos = ip.lexer_thread.state.line_ctr.char_pos
        return ok

    def bad_character(self, pos: int) -> int:
        """Report the character at `pos` that starts no token; returns where lexing resumes."""
        text = self.text
        ch = text[pos] if pos < len(text) else ""
        if ch == '"':
            eol = text.find("\n", pos)
            if eol < 0:
                eol = len(text)
            self._report("unterminated string literal", pos, eol)
            self.last_char_error = eol
            self.resume_pos = eol
            return eol
        if pos != self.last_char_error + 1:  # one report per run of bad characters
            shown = ch if ch.isprintable() else repr(ch)[1:-1]
            self._report(f"unexpected character '{shown}'", pos, pos + 1)
        self.last_char_error = pos
        self.resume_pos = pos + 1
        return pos + 1

    def _bad_character(self, e) -> bool:  # Lark's lexers
        pos = e.pos_in_stream
        ip = e.interactive_parser
        lexer_thread = ip.lexer_thread
        new = self.bad_character(pos)
        lexer_thread.state.line_ctr.feed(self.text[pos:new])
        if self.text[pos:pos + 1] == '"':  # an unterminated string: a STRING to end of line
            tok = self.names.classify(Token("STRING", self.text[pos:new], pos, 0, 0, 0, 0, new))
            if self._feeds(ip.parser_state, ["STRING"]):
                ip.parser_state.feed_token(tok)
        return True

    def _insert(self, ps, tok) -> bool:
        """One-token repair: a missing `;`, `)`, `]` or `>` right before `tok`."""
        for ty in _CLOSERS_TO_INSERT:
            if self._feeds(ps, [ty, tok.type]):
                text = self.P.term_text.get(ty, "")
                fake = Token(ty, text, tok.start_pos, 0, 0, 0, 0, tok.start_pos)
                ps.feed_token(fake)
                ps.feed_token(tok)
                return True
        return False

    def _panic(self, ps, ip, tok) -> bool:
        states = ps.parse_conf.states
        stack = ps.state_stack
        values = ps.value_stack
        paren = brace = 0
        while len(stack) > 1 and "ERR" not in states[stack[-1]]:
            stack.pop()
            v = values.pop()
            if isinstance(v, Token):
                t = v.type
                if t == "LPAR" or t == "LSQB":
                    paren += 1
                elif t == "RPAR" or t == "RSQB":
                    paren -= 1
                elif t == "LBRACE":
                    brace += 1
                elif t == "RBRACE":
                    brace -= 1
        if "ERR" not in states[stack[-1]]:
            return False
        paren = max(paren, 0)
        brace = max(brace, 0)
        lexer_thread = ip.lexer_thread
        pending = None
        t = tok
        while t is not None:
            ty = t.type
            if ty == "LPAR" or ty == "LSQB":
                paren += 1
            elif ty == "RPAR" or ty == "RSQB":
                if paren > 0:
                    paren -= 1
            elif ty == "LBRACE":
                brace += 1
            elif ty == "RBRACE":
                if brace == 0:
                    pending = t  # closes an enclosing block: keep it
                    break
                brace -= 1
                if brace == 0 and paren == 0:
                    break
            elif ty == "SEMICOLON" and brace == 0 and paren == 0:
                break
            t = self._next_raw(lexer_thread)
        err = Token.new_borrow_pos("ERR", "", tok)
        ps.feed_token(err)
        if pending is not None and self._feeds(ps, [pending.type]):
            ps.feed_token(pending)
        if t is None:  # hit the end of the file while skipping
            self._finish_at_eof(ps)
        return True

    def _next_raw(self, lexer_thread):
        """The next token, lexed without a parser context (while skipping)."""
        if self.P.fxlexer is not None:
            return self.P.fxlexer.raw_next(lexer_thread.state)
        root = self.P.root_lexer
        state = lexer_thread.state
        while True:
            try:
                t = root.next_token(state)
            except EOFError:
                return None
            except self.P.char_errors as ue:
                pos = ue.pos_in_stream
                new = self.bad_character(pos)
                state.line_ctr.feed(self.text[pos:new])
                continue
            return self.names.classify(self.P.convert(t))

    def _closer(self, ps, semis: int = 0):
        """A closing token to supply at end of file: one the parser accepts now and after
        which it can still go on (so `>` is never taken as an operator), or None."""
        for ty in _EOF_CLOSERS:
            if ty == "SEMICOLON" and semis > 2:
                continue
            if self._feeds(ps, [ty]) and any(self._feeds(ps, [ty, nxt])
                                             for nxt in ("$END",) + _EOF_CLOSERS):
                return ty
        return None

    @staticmethod
    def _in_function(ps) -> bool:
        """Is the parser inside a top-level function definition (`type name (` seen)?"""
        vals = ps.value_stack
        i = 1
        while i < len(vals) and type(vals[i]) in (_Attrs, _Mods):
            i += 1
        return (i + 2 < len(vals) and isinstance(vals[i], A.TypeRef)
                and isinstance(vals[i + 1], Token) and vals[i + 1].type == "IDENT"
                and isinstance(vals[i + 2], Token) and vals[i + 2].type == "LPAR")

    def _finish_at_eof(self, ps) -> bool:
        """Make `$END` acceptable.  An unfinished function is dropped (its cut-off body would
        only breed follow-up errors in the checker); otherwise the missing closers (`)`, `]`,
        `>`, `}`, `;`) are supplied, and where none fits the innermost unfinished construct
        is dropped (ERR shifted below it)."""
        n = len(self.text)
        if self._in_function(ps) and "ERR" in ps.parse_conf.states[ps.state_stack[1]]:
            trial = self._nocb(ps)
            del trial.state_stack[2:]
            del trial.value_stack[1:]
            if self._feeds(trial, ["ERR", "$END"]):
                del ps.state_stack[2:]
                del ps.value_stack[1:]
                ps.feed_token(Token("ERR", "", n, 0, 0, 0, 0, n))
                return True
        semis = 0
        for _ in range(1000):
            if self._feeds(ps, ["$END"]):
                return True
            ty = self._closer(ps, semis)
            if ty is not None:
                semis = semis + 1 if ty == "SEMICOLON" else 0
                ps.feed_token(Token(ty, self.P.term_text.get(ty, ""), n, 0, 0, 0, 0, n))
                continue
            states = ps.parse_conf.states
            stack = ps.state_stack
            for k in range(len(stack) - 1, 0, -1):
                if "ERR" not in states[stack[k - 1]]:
                    continue
                trial = self._nocb(ps)
                del trial.state_stack[k:]
                del trial.value_stack[k - 1:]
                try:
                    trial.feed_token(Token("ERR", ""))
                except UnexpectedToken:
                    continue
                if self._feeds(trial, ["$END"]) or self._closer(trial) is not None:
                    del stack[k:]
                    del ps.value_stack[k - 1:]
                    ps.feed_token(Token("ERR", "", n, 0, 0, 0, 0, n))
                    semis = 0
                    break
            else:
                return False
        return False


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
class UnexpectedToken(Exception):
    """The parser met a token its state does not accept (Lark's exception of that name)."""

    def __init__(self, token, expected, state=None, interactive_parser=None):
        self.token = token
        self.expected = expected
        self.state = state
        self.interactive_parser = interactive_parser
        self.pos_in_stream = token.start_pos
        super().__init__(f"Unexpected token {token!r}")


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
        return self.parser.parse_from_state(self.parser_state,
                                            last_token=self.lexer_thread.state.last_token)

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
                    s.line_ctr.feed(s.text.text[p:p + 1])
            try:
                return e.interactive_parser.resume_parse()
            except UnexpectedToken as e2:
                if (isinstance(e, UnexpectedToken) and e.token.type == e2.token.type == "$END"
                        and e.interactive_parser == e2.interactive_parser):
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
            end_token = Token.new_borrow_pos("$END", "", token) if token else \
                Token("$END", "", 0, 1, 1)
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
            raise UnexpectedToken(self.foreign[1](e.token), e.expected, state=state,
                                  interactive_parser=_Interactive(self, state, state.lexer)) from None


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
    if getattr(T, "FORMAT", None) != TABLES_FORMAT or (
            grammar is not None and getattr(T, "GRAMMAR", None) != grammar):
        return None
    return T


def _load_tables():
    """The tables to parse with: the shipped module if current, else built now with Lark (a
    checkout whose grammar/fx.lark was edited; Lark comes with the `dev` extra)."""
    T = _shipped_tables()
    if T is not None:
        return T
    try:
        from . import _lark
    except ImportError as exc:
        raise ImportError("fxc/syntax/fx_tables.py does not match grammar/fx.lark: run "
                          "`python tools/build_parser_tables.py`, which needs Lark "
                          "(pip install -e '.[dev]')") from exc
    return _lark.tables_namespace(_lark.build_tables(grammar_text()))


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
class _Parser:
    """The tables, the builder and the lexer, set up once per process (`_get_parser`).

    `tables`: a tables namespace (`fx_tables` or one built by `fxc.syntax._lark`).  The
    reference path (`lark_lexer=True`: Lark's contextual lexer, see `fxc.syntax._lark`)
    subclasses this and swaps the lexer."""

    postlex = None  # the reference path's post-lexer
    root_lexer = None  # the reference path's context-free lexer (skipping after errors)
    char_errors: tuple = ()  # the reference lexer's bad-character exception
    convert = staticmethod(lambda t: t)  # the reference lexer's tokens -> Token

    def __init__(self, tables=None, *, lexer: bool = True):
        T = tables if tables is not None else _load_tables()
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
            diagnostics.error("X3000", "syntax error: expression nested too deeply",
                              at=_span(0, 1))
            tu = A.TranslationUnit(ctx.decls, span=_span(0, len(text)))
        finally:
            self.builder.ctx = None
            self._detach()
        return tu


_PARSERS: dict[bool, _Parser] = {}
_LOCK = RLock()


def _get_parser(lark_lexer: bool = False) -> _Parser:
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


def parse_text(text: str, path: str = "<input>", *,
               lark_lexer: bool = False) -> tuple[A.TranslationUnit, Diagnostics]:
    """Parse `text` as if it were a whole preprocessed file (for tests and tools)."""
    f = SourceFile(path, text)
    unit = Unit(text, SourceMap.identity(f), f, [f])
    diags = Diagnostics(unit)
    return parse(unit, diags, lark_lexer=lark_lexer), diags
