"""The FX lexer: terminals of grammar/fx.lark -> `Token`s, with type names told from identifiers.

Takes: the terminal definitions recorded in the LALR tables (`fx_tables.py`) and the text of a
preprocessed unit.  Gives: `Token`s, pulled by the LALR driver (`fxc.front.syntax.lalr`) one at a time,
so a `struct` or `typedef` name declared earlier is a TYPE_NAME (`_Names`); soft keywords are
keywords only where the parser state accepts them.  See `fxc.front.syntax.parser` for the design.
"""

from __future__ import annotations

import re
import sys

from ...source import Span
from ...types import builtin_type

# SM4/SM5 object types that `fxc.types.builtin_type` does not know (the checker reports them as
# unsupported) but that must parse as types: `TriangleStream<GSOut> s`, `RWTexture2D<float4> t`.
_EXTRA_TYPE_NAMES = frozenset(
    """
    Buffer RWBuffer StructuredBuffer RWStructuredBuffer AppendStructuredBuffer
    ConsumeStructuredBuffer ByteAddressBuffer RWByteAddressBuffer
    RWTexture1D RWTexture1DArray RWTexture2D RWTexture2DArray RWTexture3D
    Texture2DMSArray TextureCubeArray
    PointStream LineStream TriangleStream InputPatch OutputPatch
    HullShader DomainShader ComputeShader hullshader domainshader computeshader
    SamplerComparisonState SamplerState
""".split()
)

# Keywords that are also common identifiers: only keywords where the grammar expects them.
_SOFT_KEYWORDS = frozenset(
    "linear centroid nointerpolation noperspective sample point line triangle lineadj triangleadj".split()
)

_tnew = tuple.__new__


def _span(a: int, b: int) -> Span:
    return _tnew(Span, (a, b))


def _start(x) -> int:
    return x.start_pos if isinstance(x, Token) else x.span[0]


def _end(x) -> int:
    return x.end_pos if isinstance(x, Token) else x.span[1]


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
        effects = {
            kw["struct"]: self.STRUCT,
            kw["typedef"]: self.TYPEDEF,
            t["{"]: self.LBRACE,
            t["}"]: self.RBRACE,
            t[";"]: self.SEMI,
        }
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

    def __new__(cls, type, value, start_pos=None, line=None, column=None, end_line=None, end_column=None, end_pos=None):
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
            f"|(?P<S>{rx('STRING')})|(?P<P>{puncts})|(?P<B>[^ \\t\\f\\r\\n]))"
        )
        self.asm_rx = re.compile(rx("ASM_BLOCK"))
        self.names: _Names | None = None
        self.ctx = None  # the parse's builder._Context while a parse runs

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
                            elif len(v) == 3 and v.lower() == "asm" and "ASM_BLOCK" in states[stack[-1]]:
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


class UnexpectedToken(Exception):
    """The parser met a token its state does not accept (Lark's exception of that name)."""

    def __init__(self, token, expected, state=None, interactive_parser=None):
        self.token = token
        self.expected = expected
        self.state = state
        self.interactive_parser = interactive_parser
        self.pos_in_stream = token.start_pos
        super().__init__(f"Unexpected token {token!r}")
