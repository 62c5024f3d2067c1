"""C-style preprocessor for HLSL effect files (.fx, D3D9 / FX Composer dialect).

Takes: the main file (a path read from disk, or `text` plus a display name), `-D` style defines,
include directories and the compile's shared `Diagnostics`.  Gives: a `fxc.source.Unit` -- the
preprocessed text the parser sees, a `SourceMap` from every output character back to where the
user wrote it, every `SourceFile` read, and the `#pragma` lines for later stages.  It never
raises for bad input: unreadable or binary files, broken directives and truncated files become
diagnostics and a (possibly partial) unit is still returned.

What it does
------------
* Comments become whitespace (newlines inside them are kept so lines stay where they were),
  `\\`-newline splices join lines, string and character literals are single tokens (no
  expansion inside them; adjacent strings are left to the parser).
* Object-like and function-like macros, variadic ones (`...` / `__VA_ARGS__`, GNU `name...`,
  GNU `, ## __VA_ARGS__` comma elision), `#` stringification, `##` pasting with C99
  placemarkers, and C's rescanning rules implemented with Prosser's hide-set algorithm: a token
  that came out of macro M's expansion never re-expands M ("painted blue"), so recursive macros
  terminate.  Macro calls may span lines.
* `#define #undef #if #ifdef #ifndef #elif #else #endif #include #line #error #warning
  #pragma` and the null directive.  `#if` takes full C integer constant expressions in 64-bit
  arithmetic with C's signed/unsigned rules and short-circuiting (`0 && 1/0` is fine).
* `#include "x"`, `<x>` and `MACRO`: both forms search, in order, the including file's folder,
  the folder of each file up the include chain (innermost first, the main file's folder last),
  then each include dir: the rule of Microsoft's compilers, which effect libraries rely on both
  for `<include\\b.fxh>` written in `include/a.fxh` and for shared sub-files written relative
  to the effect that includes them.  `..` and absolute paths work as in every compiler; with a
  `root` folder, only files inside it and the include dirs may be read (FX1507 otherwise).
  `\\` and `\\\\` are path separators.  When no exact match exists in any of the folders, a
  path matched component-by-component ignoring case is used with warning X1510.
  `#pragma once` and whole-file include guards are honoured (a guarded file is not even
  rescanned); any other re-entry into a file being included is include cycle X1505 with a
  note per step of the chain.
* Files, the main one and includes alike, are read by `fxc.source.read_source_file`: a
  regular file only (a directory, FIFO or device is X1507, refused before a byte is read).
  When a limit cuts the output short (X1519 too large), `Unit.truncated` is set.
* Files are decoded by `fxc.source.decode_source`: UTF-8 (BOM stripped; UTF-16 with a BOM is
  accepted), else Shift-JIS (cp932), else Windows-1252, else latin-1, silently, so comments
  and strings may hold any bytes; `\\r\\n` line endings work.  A file with NUL bytes or many
  control characters gets one FX9000 error and is skipped.
* Predefined macros: `__FILE__` (current file as a string literal, `#line` aware), `__LINE__`
  (line of the outermost macro invocation), and `__FXC__` = 1 -- ours, so effect code can tell
  this compiler apart.  `DIRECT3D_VERSION` is deliberately not predefined.

Output and source map
---------------------
Lines without directives or defined macro names are copied wholesale, less any trailing comment
(one map segment per run of lines).  Directive lines and skipped `#if` groups become empty lines
(an included file's text comes before the empty line of its `#include`), and the newlines a
multi-line macro call swallows are added at the end of its last line, so line numbers of
unchanged text tend to stay put -- but the map is the authority.  In the map:

* text copied from a file is a non-fixed `Segment` (output and file offsets advance together);
* text made by a macro expansion is a fixed `Segment` at the *outermost invocation* (the macro
  name the user wrote) carrying `expansions` -- the macros involved, outermost first, each with
  the location of its `#define` name (`defined_at` is None for predefined and API macros);
* tokens that were macro *arguments* written by the user keep their own spelling location
  (non-fixed), wherever the expansion moved them; what an argument's own macros produced maps to
  that macro name inside the argument;
* segments carry `#line` renumbering (`line_delta`, `path_override`).

Diagnostic codes: X1500 syntax, X1501 #error, X1503 redefinition (warning; the later definition
wins), X1504 wrong argument count, X1505 include cycle, X1507 cannot open file, X1508 bad #if
expression, X1509 unbalanced conditionals, X1510 #warning / case-mismatched include, X1519 too
deep or too large (by default more than 64 nested includes, 200 nested macro expansions or
16 million characters of output; macro substitution may make at most 300k tokens plus 1 per
source character read, and never more than max_output_chars/8, each invocation counting as
one more token, which stops exponential expansions within a second; 16 MiB of source files
read, the main file and its includes together: `max_source_bytes`), FX9000 not text, FX1507
#include outside the root folder and the include dirs (only with a `root`, see
`preprocess`).  `#pragma once` is obeyed, not recorded in `Unit.pragmas`.

Known simplifications: a splice inside a token (`ab\\<newline>c`) yields two tokens; a
directive inside a macro call's arguments ends the call (X1500) instead of being executed;
`_Pragma` is not implemented; pasting that does not form one token keeps the pieces (as MSVC
does) without a diagnostic.  While running, the recursion limit is raised to fit the depth
limits (restored afterwards).
"""

from __future__ import annotations

import errno
import os
import re
import sys

from .._lazy import lazy_compile
from ..diagnostics import Diagnostics, Note
from ..source import (
    DEFAULT_MAX_SOURCE_BYTES,
    Expansion,
    Location,
    Pragma,
    Segment,
    SourceFile,
    SourceMap,
    Unit,
    decode_source,
    inside_folders,
    over_source_limit,
    read_source_file,
    real_folder,
)

__all__ = ["preprocess"]

# ---------------------------------------------------------------------------------------------
# Tokens
# ---------------------------------------------------------------------------------------------
# One regex does the whole tokeniser: groups 1-2 are the whitespace before the token (1: plain
# blanks, 2: anything after them -- comments, splices -- so "only blanks" is a cheap test), then
# exactly one of the groups below matches; its number is the token kind.
_TOKEN = lazy_compile(
    r"""
    ([ \t]*)((?:[ \t\f\v\r]+|\\\r?\n|/\*.*?\*/|//(?:\\\r?\n|[^\n])*)*)
    (?:(\n)
      |([A-Za-z_][A-Za-z0-9_]*)
      |(\.?[0-9](?:[eEpP][+-]|[A-Za-z0-9_.])*)
      |("(?:[^"\\\n]|\\(?:\r\n|.))*")
      |('(?:[^'\\\n]|\\(?:\r\n|.))*')
      |(/\*)
      |(\#\#|\.\.\.|<<=|>>=|->|\+\+|--|<<|>>|<=|>=|==|!=|&&|\|\||[-+*/%&|^]=
        |[-+*/%&|^!~=<>?:;,.(){}\[\]\#])
      |(.)
      |(\Z))
""",
    re.DOTALL | re.VERBOSE,
    bind=(globals(), "_TOKEN"),
)  # (a file without directives or macro uses never lexes)
NL, ID, NUM, STR, CHR, UNTERM, PUNCT, OTHER, EOF = 3, 4, 5, 6, 7, 8, 9, 10, 11
PM = 0  # C99 placemarker: an empty argument next to `##`; removed before rescanning
# Several macro-body tokens as one piece of text (see _Macro.ops); made only where rescanning
# cannot look inside it.
BLOCK = 1

# Fast path: a line can be copied unlexed if none of these occur outside strings ...
_SPECIAL = re.compile(r'[#"\'\\]|/[/*]')
# ... and none of its identifiers is a macro (false positives, like the `f` of `1.0f`, just
# take the slow path).
_IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
# Whitespace and comments that may precede an `#include` file name on the same line.
_INLINE_WS = lazy_compile(r"(?:[ \t\f\v\r]+|\\\r?\n|/\*.*?\*/)*", re.DOTALL, bind=(globals(), "_INLINE_WS"))
_SPLICE = lazy_compile(r"\\\r?\n", bind=(globals(), "_SPLICE"))
_PATH_SEP = lazy_compile(r"[\\/]+", bind=(globals(), "_PATH_SEP"))
_CTRL = re.compile(r"[\x01-\x08\x0e-\x19\x1b-\x1f\x7f]")  # not \t \n \v \f \r, not DOS ^Z
_LEADING_GUARD = lazy_compile(  # `#ifndef G` / `#if !defined(G)` opening a file
    r"(?:\s|//[^\n]*|/\*.*?\*/)*\#[ \t]*"
    r"(?:ifndef[ \t]+(\w+)|if[ \t]+![ \t]*defined[ \t]*\(?[ \t]*(\w+))",
    re.DOTALL,
)

_WORDISH = frozenset("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_.")
_GLUE_PAIRS = frozenset("++ -- += -= *= /= %= &= |= ^= << >> <= >= == != && || -> ## // /* */ ::".split())


def _glues(a: str, b: str) -> bool:
    """Would characters `a` then `b` with nothing between lex as one token?  Output tokens from
    different places (an expansion next to user text) get a space when they would."""
    return (a in _WORDISH and b in _WORDISH) or (a + b) in _GLUE_PAIRS


class Tok:
    """A preprocessing token.  `file`/`off` is where its characters are spelled; `exp` is None
    for text the user wrote (it maps to its spelling) or the `_Origin` of the macro expansion
    that produced it; `hs` is its hide set (macros it must not re-expand)."""

    __slots__ = ("kind", "text", "ws", "nls", "file", "off", "exp", "hs")

    def __init__(self, kind, text, ws, nls, file, off, exp=None, hs=None):
        self.kind = kind
        self.text = text
        self.ws = ws  # whitespace (or a comment) before it
        self.nls = nls  # newlines hidden in that whitespace (comments, splices)
        self.file = file
        self.off = off
        self.exp = exp
        self.hs = hs

    def __repr__(self) -> str:
        return f"Tok({self.kind}, {self.text!r})"


class _Origin:
    """Where a macro expansion's tokens map: the outermost invocation site (with that file's
    `#line` state) and the chain of macros, outermost first."""

    __slots__ = ("file", "off", "chain", "ld", "po")

    def __init__(self, file, off, chain, ld, po):
        self.file, self.off, self.chain, self.ld, self.po = file, off, chain, ld, po

    def location(self) -> Location:
        return Location(self.file, self.off, self.ld, self.po, self.chain)


class _Macro:
    __slots__ = ("name", "params", "variadic", "body", "pindex", "loc", "expansion", "builtin", "ops", "sig", "self_hs")

    def __init__(self, name, params, variadic, body, loc, defined_at, builtin=None):
        self.name = name
        self.params = params  # tuple of names, None for object-like
        self.variadic = variadic  # the last param collects the rest
        self.body = body
        self.pindex = {p: i for i, p in enumerate(params)} if params else {}
        self.loc = loc
        self.expansion = Expansion(name, defined_at)
        self.builtin = builtin
        # Without # and ##, substitution is "copy these tokens, insert that argument": `ops`
        # holds (param index, its ws) steps and (None, tokens, their text, their identifiers)
        # steps -- the text lets a run of tokens go out as one BLOCK.  With # or ##: None.
        self.ops = None
        if not any(t.kind == PUNCT and (t.text == "##" or (t.text == "#" and params is not None)) for t in body):
            ops: list = []
            run: list[Tok] = []
            for t in body + [None]:
                if t is None or (t.kind == ID and t.text in self.pindex):
                    if run:
                        parts = [run[0].text]
                        for x in run[1:]:
                            if x.ws or _glues(parts[-1][-1], x.text[0]):
                                parts.append(" ")
                            parts.append(x.text)
                        ids = [x.text for x in run if x.kind == ID]
                        ops.append((None, run, "".join(parts), ids))
                        run = []
                    if t is not None:
                        ops.append((self.pindex[t.text], t.ws))
                else:
                    run.append(t)
            self.ops = ops
        self.sig = (params, variadic, tuple((t.text, t.ws) for t in body))
        self.self_hs = frozenset((name,))


class _Cond:
    """One open #if group."""

    __slots__ = ("loc", "kind", "parent", "taken", "active", "in_else")

    def __init__(self, loc, kind, parent, value):
        self.loc = loc
        self.kind = kind
        self.parent = parent  # the enclosing region is active
        self.taken = value or not parent  # no later branch may become active
        self.active = value and parent
        self.in_else = False


class _Ctx:
    """State of one file being processed (includes nest these)."""

    __slots__ = (
        "sf",
        "key",
        "lx",
        "conds",
        "active",
        "ld",
        "po",
        "pend",
        "gs",
        "guard",
        "crlf",
        "stop",
        "stop_ls",
        "mline",
        "mver",
    )

    def __init__(self, sf, key, pp):
        self.sf = sf
        self.key = key
        self.lx = _Lexer(sf, pp)
        self.conds: list[_Cond] = []
        self.active = True
        self.ld = 0  # #line: reported line = physical line + ld
        self.po = None  # #line: reported path
        self.pend = 0  # newlines swallowed by a multi-line macro call, owed to the output
        # include-guard detection: 0 nothing significant yet, 1 inside `#ifndef G` that opened
        # the file, 2 after its #endif, -1 not a guarded file
        self.gs = 0
        self.guard: tuple[str, _Cond] | None = None
        self.crlf = "\r" in sf.text  # the fast path then goes line by line, dropping each \r
        self.stop = self.stop_ls = self.mline = self.mver = -1  # fast-path caches


class _Lexer:
    __slots__ = ("sf", "text", "pos", "lenient", "pp")

    def __init__(self, sf, pp):
        self.sf = sf
        self.text = sf.text
        self.pos = 0
        self.lenient = False  # skipped groups and #error text: no complaints about quotes
        self.pp = pp

    def next(self) -> Tok:
        text = self.text
        m = _TOKEN.match(text, self.pos)
        k = m.lastindex
        p = m.start()
        s, e = m.span(2)
        end = m.end()
        if k == UNTERM or k == OTHER:
            c = text[e]
            if k == UNTERM:  # `/*` without `*/`: the rest of the file is comment
                self.pp._err("X1500", "unterminated comment", self.pp._at(self.sf, e))
                self.pos = len(text)
                return Tok(EOF, "", True, text.count("\n", p), self.sf, len(text))
            if c == '"' or c == "'":  # unterminated literal: take the rest of the line
                end = text.find("\n", e)
                if end < 0:
                    end = len(text)
                if text[end - 1] == "\r":
                    end -= 1
                if not self.lenient:
                    self.pp._err("X1500", f"missing terminating {c} character", self.pp._at(self.sf, e))
                k = STR if c == '"' else CHR
        self.pos = end
        return Tok(k, text[e:end], p != e, text.count("\n", s, e) if s != e else 0, self.sf, e)


def _split_tokens(s: str) -> list[tuple[int, str]] | None:
    """Re-lex pasted text; None when it is not a clean run of tokens (e.g. `/` ## `/`)."""
    out, pos = [], 0
    while pos < len(s):
        m = _TOKEN.match(s, pos)
        k = m.lastindex
        if m.end(2) != m.start() or k in (NL, UNTERM, EOF):
            return None
        out.append((k, m.group(k)))
        pos = m.end()
    return out


def _c_string(s: str) -> str:
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _stringize(toks: list[Tok]) -> str:
    parts = []
    for i, t in enumerate(toks):
        if i and t.ws:
            parts.append(" ")
        txt = t.text
        if t.kind == STR or t.kind == CHR:
            txt = txt.replace("\\", "\\\\").replace('"', '\\"')
        parts.append(txt)
    return '"' + "".join(parts) + '"'


def _spell(toks: list[Tok]) -> str:
    return "".join((" " + t.text) if (i and t.ws) else t.text for i, t in enumerate(toks))


# ---------------------------------------------------------------------------------------------
# #if expressions
# ---------------------------------------------------------------------------------------------
_MASK = (1 << 64) - 1
_BINOPS = {
    "*": 10,
    "/": 10,
    "%": 10,
    "+": 9,
    "-": 9,
    "<<": 8,
    ">>": 8,
    "<": 7,
    ">": 7,
    "<=": 7,
    ">=": 7,
    "==": 6,
    "!=": 6,
    "&": 5,
    "^": 4,
    "|": 3,
    "&&": 2,
    "||": 1,
}
_INT_LIT = lazy_compile(
    r"(0[xX][0-9a-fA-F]+|0[bB][01]+|0[0-7]*|[1-9][0-9]*)"
    r"([uU](?:ll|LL|l|L)?|(?:ll|LL|l|L)[uU]?)?"
)
_FLOAT_LIT = lazy_compile(
    r"(?:[0-9]*\.[0-9]*(?:[eE][+-]?[0-9]+)?|[0-9]+[eE][+-]?[0-9]+)[fFhHlL]?"
    r"|[0-9]+[fFhH]"
)
_ESCAPES = {"n": 10, "t": 9, "r": 13, "0": 0, "a": 7, "b": 8, "f": 12, "v": 11, "\\": 92, "'": 39, '"': 34, "?": 63}


class _ExprError(Exception):
    def __init__(self, msg: str, tok: Tok | None):
        super().__init__(msg)
        self.msg, self.tok = msg, tok


def _wrap(v: int, unsigned: bool) -> int:
    return v & _MASK if unsigned else ((v + (1 << 63)) & _MASK) - (1 << 63)


class _Eval:
    """Recursive-descent evaluator over macro-expanded tokens.  Values are (int, unsigned);
    `live` is False in operands that short-circuiting leaves unevaluated, where division by
    zero is not an error."""

    def __init__(self, toks: list[Tok], macros: dict):
        self.t = toks
        self.i = 0
        self.macros = macros

    def run(self) -> int:
        v = self.comma(True)
        if self.i < len(self.t):
            tok = self.t[self.i]
            raise _ExprError(f"unexpected '{tok.text}' in #if expression", tok)
        return v[0]

    def _at(self, text: str) -> bool:
        if self.i < len(self.t):
            t = self.t[self.i]
            return t.kind == PUNCT and t.text == text
        return False

    def _last(self) -> Tok | None:
        return self.t[min(self.i, len(self.t) - 1)] if self.t else None

    def comma(self, live):
        v = self.cond(live)
        while self._at(","):
            self.i += 1
            v = self.cond(live)
        return v

    def cond(self, live):
        c = self.binary(1, live)
        if not self._at("?"):
            return c
        self.i += 1
        yes = c[0] != 0
        a = self.comma(live and yes)
        if not self._at(":"):
            raise _ExprError("expected ':' in conditional expression", self._last())
        self.i += 1
        b = self.cond(live and not yes)
        u = a[1] or b[1]
        return (_wrap((a if yes else b)[0], u), u)

    def binary(self, minp, live):
        lhs = self.unary(live)
        t = self.t
        while self.i < len(t):
            op = t[self.i]
            p = _BINOPS.get(op.text) if op.kind == PUNCT else None
            if p is None or p < minp:
                break
            self.i += 1
            o = op.text
            if o == "&&":
                rhs = self.binary(p + 1, live and lhs[0] != 0)
                lhs = (int(lhs[0] != 0 and rhs[0] != 0), False)
            elif o == "||":
                rhs = self.binary(p + 1, live and lhs[0] == 0)
                lhs = (int(lhs[0] != 0 or rhs[0] != 0), False)
            else:
                lhs = self._arith(o, lhs, self.binary(p + 1, live), live, op)
        return lhs

    @staticmethod
    def _arith(o, a, b, live, tok):
        if o in ("<<", ">>"):
            u = a[1]
            x = a[0] & _MASK if u else a[0]
            y = b[0]
            if (o == ">>") == (y >= 0):
                r = x >> min(abs(y), 64)
            else:
                r = x << min(abs(y), 64)
            return (_wrap(r, u), u)
        u = a[1] or b[1]
        x, y = a[0], b[0]
        if u:
            x, y = x & _MASK, y & _MASK
        if o in ("/", "%"):
            if y == 0:
                if live:
                    raise _ExprError("division by zero in #if expression", tok)
                return (0, u)
            q = abs(x) // abs(y)
            if (x < 0) != (y < 0):
                q = -q
            r = q if o == "/" else x - q * y
        elif o == "*":
            r = x * y
        elif o == "+":
            r = x + y
        elif o == "-":
            r = x - y
        elif o == "&":
            r = x & y
        elif o == "|":
            r = x | y
        elif o == "^":
            r = x ^ y
        else:
            r = {"<": x < y, ">": x > y, "<=": x <= y, ">=": x >= y, "==": x == y, "!=": x != y}[o]
            return (int(r), False)
        return (_wrap(r, u), u)

    def unary(self, live):
        if self.i >= len(self.t):
            raise _ExprError("expected a value in #if expression", self._last())
        t = self.t[self.i]
        self.i += 1
        k, x = t.kind, t.text
        if k == PUNCT:
            if x in ("+", "-", "~", "!"):
                v, u = self.unary(live)
                if x == "-":
                    return (_wrap(-v, u), u)
                if x == "~":
                    return (_wrap(~v, u), u)
                if x == "!":
                    return (int(v == 0), False)
                return (v, u)
            if x == "(":
                v = self.comma(live)
                if not self._at(")"):
                    raise _ExprError("missing ')' in #if expression", self._last())
                self.i += 1
                return v
        elif k == NUM:
            return self._int(t)
        elif k == CHR:
            return self._char(t)
        elif k == ID:
            if x == "defined":  # produced by a macro expansion
                paren = self._at("(")
                if paren:
                    self.i += 1
                if self.i >= len(self.t) or self.t[self.i].kind != ID:
                    raise _ExprError("operator 'defined' requires an identifier", t)
                v = int(self.t[self.i].text in self.macros)
                self.i += 1
                if paren:
                    if not self._at(")"):
                        raise _ExprError("missing ')' after 'defined'", t)
                    self.i += 1
                return (v, False)
            return (0, False)  # C 6.10.1: remaining identifiers are 0
        raise _ExprError(f"'{x}' is not valid in a #if expression", t)

    @staticmethod
    def _int(t):
        m = _INT_LIT.fullmatch(t.text)
        if m is None:
            if _FLOAT_LIT.fullmatch(t.text):
                raise _ExprError(f"floating constant '{t.text}' in #if expression", t)
            raise _ExprError(f"invalid integer constant '{t.text}' in #if expression", t)
        digits, suffix = m.group(1), m.group(2) or ""
        if len(digits) > 70:  # more than 64 bits in any base (and int() refuses > 4300 digits)
            raise _ExprError(f"integer constant '{t.text[:40]}...' is too large", t)
        if digits[:2] in ("0x", "0X"):
            v = int(digits[2:], 16)
        elif digits[:2] in ("0b", "0B"):
            v = int(digits[2:], 2)
        elif len(digits) > 1 and digits[0] == "0":
            v = int(digits, 8)
        else:
            v = int(digits)
        if v > _MASK:
            raise _ExprError(f"integer constant '{t.text}' is too large", t)
        return (v, "u" in suffix.lower() or v >= 1 << 63)

    @staticmethod
    def _char(t):
        body, v, i = t.text[1:-1], 0, 0
        if not t.text.endswith("'") or len(t.text) < 2 or not body:
            raise _ExprError("empty or unterminated character constant", t)
        while i < len(body):
            c = body[i]
            i += 1
            if c == "\\" and i < len(body):
                e = body[i]
                i += 1
                if e == "x":
                    j = i
                    while j < len(body) and body[j] in "0123456789abcdefABCDEF":
                        j += 1
                    code, i = int(body[i:j] or "0", 16), j
                elif e in "01234567":
                    j = i - 1
                    while j < len(body) and j < i + 2 and body[j] in "01234567":
                        j += 1
                    code, i = int(body[i - 1 : j], 8), j
                else:
                    code = _ESCAPES.get(e, ord(e))
            else:
                code = ord(c)
            v = (v << 8) | (code & 0xFF)
        return (_wrap(v, False), False)


# ---------------------------------------------------------------------------------------------
# The preprocessor
# ---------------------------------------------------------------------------------------------
WORK_BASE = 300_000  # substitution tokens any input may make ...
WORK_PER_CHAR = 1  # ... plus this many per character of source text read


class _Abort(Exception):
    """A limit was hit that makes going on pointless (output too large)."""


_BUILTIN_FILE = SourceFile("<built-in>", "1")


class _Preprocessor:
    def __init__(
        self,
        diagnostics: Diagnostics,
        include_dirs,
        max_include_depth,
        max_expansion_depth,
        max_output_chars,
        root=None,
        max_source_bytes=DEFAULT_MAX_SOURCE_BYTES,
    ):
        self.diags = diagnostics
        self.include_dirs = [os.fspath(d) for d in include_dirs or ()]
        # with a root: the realpaths #include may read under (root first, then the -I folders)
        self.roots: list[str] | None = None
        if root is not None:
            self.roots = [real_folder(os.fspath(root))] + [real_folder(d) for d in self.include_dirs]
        self.max_inc = max_include_depth
        self.max_exp = max_expansion_depth
        self.max_out = max_output_chars
        # bytes of source files the unit may still read (main file and includes together)
        self.max_src = max_source_bytes
        self.src_left = max_source_bytes
        self.truncated = False  # a limit stopped preprocessing part-way (_Abort)
        # Tokens macro substitution may make: a base allowance plus WORK_PER_CHAR per character
        # of source read, at most max_output_chars/8 in all.  Real effects make a few tokens
        # per source character; an exponential macro in a small file is stopped within a second.
        self.work_cap = max(max_output_chars // 8, 10_000)
        self.work_left = min(self.work_cap, WORK_BASE)
        self.work_granted = self.work_left
        self.macros: dict[str, _Macro] = {}
        self.mnames: set[str] = set()  # == macros.keys(), as a set for isdisjoint()
        self.mver = 0  # bumped whenever the macro set changes
        self.files: list[SourceFile] = []
        self.cache: dict[str, SourceFile | None] = {}
        self.once: set[str] = set()
        self.guards: dict[str, str] = {}
        self.stack: list[tuple[str, SourceFile, Location | None]] = []
        self.listdirs: dict[str, list[str]] = {}
        self.arg_depth = 0
        self.pragmas: list[Pragma] = []
        self.ctx: _Ctx = None  # type: ignore[assignment]  # the unit being read, set by _process
        # output: chunks joined once at the end; the map's continuity state
        self.chunks: list[str] = []
        self.n = 0
        self.map = SourceMap()
        self.last = "\n"  # last output character (for token-gluing checks)
        self.xf: SourceFile | None = None  # the current non-fixed segment is in step with xf ...
        self.xo = 0  # ... and the next output char would map to xf[xo]
        self.seg: _Origin | None = None  # origin of the current fixed segment
        self.ld = 0  # mirrors of the current file's #line state
        self.po: str | None = None

    # -- diagnostics -----------------------------------------------------------------------
    def _err(self, code, msg, at, notes=()):
        self.diags.error(code, msg, at=at, notes=notes)

    def _warn(self, code, msg, at, notes=()):
        self.diags.warning(code, msg, at=at, notes=notes)

    def _at(self, sf: SourceFile, off: int) -> Location:
        """A place in a file, with that file's #line state when it is the current one."""
        ctx = self.ctx
        if ctx is not None and sf is ctx.sf:
            return Location(sf, off, ctx.ld, ctx.po)
        return Location(sf, off)

    def _loc(self, t: Tok) -> Location:
        return t.exp.location() if t.exp is not None else self._at(t.file, t.off)

    # -- entry -----------------------------------------------------------------------------
    def run(self, path, text, defines) -> Unit:
        if path is not None:
            path = os.fspath(path)
        name = path if path is not None else "<input>"
        key = None
        if text is None:
            if path is None:
                main = SourceFile(name, "")
                self._err("X1507", "failed to open source file: no input given", Location(main, 0))
            else:
                data = self._read(path, name, None)
                if data is None:
                    main = self.files[-1]
                else:
                    main = self._make_file(name, data)
                    key = _file_key(path)
        elif self.max_src is not None and len(text) > self.max_src:  # (a str: its characters)
            main = SourceFile(name, "")
            self._err(
                "X1519",
                f"source too large: {over_source_limit(self.max_src, len(text), 'characters')}",
                Location(main, 0),
            )
        else:
            main = self._make_file(name, text)
            key = _file_key(path) if path is not None else "<input>"
        if main not in self.files:
            self.files.insert(0, main)
        self.map.add(Segment(0, main, 0))
        old_limit = sys.getrecursionlimit()
        want = 6 * self.max_inc + 4 * self.max_exp + 1000
        try:
            if want > old_limit:
                sys.setrecursionlimit(want)
            self._predefine(defines)
            if key is not None and main.text:
                self._process(main, key, None)
        except _Abort:
            self.truncated = True
        except RecursionError:
            self._err("X1519", "preprocessing nested too deeply", Location(main, 0))
        finally:
            if want > old_limit:
                sys.setrecursionlimit(old_limit)
        # end of output maps to the end of the main file (for "unexpected end of input")
        self.map.add(Segment(self.n, main, len(main.text)))
        return Unit(
            text="".join(self.chunks),
            source_map=self.map,
            main_file=main,
            files=self.files,
            pragmas=self.pragmas,
            truncated=self.truncated,
        )

    def _predefine(self, defines):
        self.macros["__FILE__"] = _Macro("__FILE__", None, False, [], None, None, "file")
        self.macros["__LINE__"] = _Macro("__LINE__", None, False, [], None, None, "line")
        self.macros["__FXC__"] = _Macro("__FXC__", None, False, [Tok(NUM, "1", False, 0, _BUILTIN_FILE, 0)], None, None)
        self.mnames.update(self.macros)
        if not defines:
            return
        items = []
        if isinstance(defines, dict):
            for k, v in defines.items():
                items.append((str(k), "1" if v is None else str(v)))
        else:
            for d in defines:
                d = str(d)
                k, eq, v = d.partition("=")
                items.append((k, v if eq else "1"))
        lines = [f"{k.strip()} {v}".replace("\r", " ").replace("\n", " ") for k, v in items]
        # -D values are parsed as #define lines of a pseudo file, so errors have a location.
        cmd = SourceFile("<command line>", "\n".join(lines) + "\n")
        lx = _Lexer(cmd, self)
        while lx.pos < len(cmd.text):
            start = lx.pos
            toks = self._rest(lx)
            self._define(toks, Tok(PUNCT, "#", False, 0, cmd, start), api=True)

    # -- files -----------------------------------------------------------------------------
    def _read(self, path: str, name: str, at: Location | None) -> bytes | None:
        """The bytes of a source file (`fxc.source.read_source_file`: a regular file, within
        what is left of the source budget), or None after an error at `at` -- the #include;
        None for the main file, whose error goes at its start (an empty SourceFile stands for it)."""
        try:
            data = read_source_file(path, self.src_left)
        except (OSError, ValueError) as e:
            reason = getattr(e, "strerror", None) or str(e)
            main = at is None
            if at is None:
                at = Location(SourceFile(name, ""), 0)
                self.files.append(at.file)
            if getattr(e, "errno", None) != errno.EFBIG:
                self._err("X1507", f"failed to open source file: '{name}': {reason}", at)
            elif main:
                self._err("X1519", f"source file too large: {reason}", at)  # (the location names it)
            else:
                total = "the source files read would be more than " + over_source_limit(self.max_src)
                self._err("X1519", f"#include '{name}' is too large: {total}", at)
            return None
        if self.src_left is not None:
            self.src_left -= len(data)
        return data

    def _make_file(self, path: str, data) -> SourceFile:
        """Decode a file; a binary one gets FX9000 and empty text."""
        if isinstance(data, (bytes, bytearray)):
            text = decode_source(bytes(data))[0]
        else:
            text = str(data)
        if text is not None and text.startswith("\ufeff"):
            text = text[1:]
        if text is None or "\0" in text or _looks_binary(text):
            sf = SourceFile(path, "")
            self.files.append(sf)
            self._err("FX9000", f"input is not text: '{path}'", Location(sf, 0))
            return sf
        sf = SourceFile(path, text)
        self.files.append(sf)
        grant = min(WORK_PER_CHAR * len(text), self.work_cap - self.work_granted)
        if grant > 0:
            self.work_left += grant
            self.work_granted += grant
        return sf

    def _process(self, sf: SourceFile, key: str, inc_loc: Location | None) -> None:
        ctx = _Ctx(sf, key, self)
        saved = (self.ctx, self.ld, self.po)
        self.ctx, self.ld, self.po = ctx, 0, None
        self.stack.append((key, sf, inc_loc))
        self.xf = None
        try:
            self._run(ctx)
            for f in ctx.conds:
                self._err("X1509", f"unterminated conditional: #{f.kind} without #endif", f.loc)
            if ctx.gs == 2 and ctx.guard is not None:
                self.guards[key] = ctx.guard[0]
        finally:
            self.stack.pop()
            self.ctx, self.ld, self.po = saved
            self.xf = None
            self.seg = None

    # -- the line loop ---------------------------------------------------------------------
    def _run(self, ctx: _Ctx) -> None:
        text = ctx.sf.text
        n = len(text)
        lx = ctx.lx
        pos = 0
        while pos < n:
            if not ctx.active:
                pos = self._skip(ctx, pos)
                continue
            pos = self._fast(ctx, pos)
            if pos >= n:
                break
            # a line for the lexer: a directive, or text the fast path could not copy
            q = pos
            while text[q : q + 1] in (" ", "\t"):
                q += 1
            c = text[q : q + 1]
            if c == "#" and text[q + 1 : q + 2] != "#":
                lx.pos = q + 1
                self._directive(ctx, Tok(PUNCT, "#", q > pos, 0, ctx.sf, q))
            elif c in ("/", "\\", "\r"):  # maybe a comment (or splice) before a directive
                lx.pos = pos
                t = lx.next()
                if t.kind == PUNCT and t.text == "#":
                    self._directive(ctx, t)
                elif t.kind != EOF:
                    self._text_line(ctx, t)
            else:
                lx.pos = pos
                self._text_line(ctx, None)
            pos = lx.pos

    def _fast(self, ctx: _Ctx, pos: int) -> int:
        """Copy lines that need no lexing; stop at the first one that does.  Jumps from one
        special character to the next: the whole lines between are checked for macro names
        with one findall."""
        sf = ctx.sf
        text = sf.text
        n = len(text)
        find = text.find
        rfind = text.rfind
        special = _SPECIAL.search
        idents = _IDENT.findall
        names = self.mnames
        watch = ctx.gs == 0 or ctx.gs == 2
        crlf = ctx.crlf
        run = pos
        while pos < n:
            if not crlf:
                # Caches (valid while pos has not passed them): the next special character and
                # the start of its line; the first line before that holding a macro name.  The
                # macro set only changes at directives, which are special, so both stay right.
                if ctx.stop < pos:
                    m = special(text, pos)
                    ctx.stop = m.start() if m is not None else n
                    ctx.stop_ls = rfind("\n", pos, ctx.stop) + 1 or pos
                    ctx.mline = -1
                stop_ls = ctx.stop_ls
                if ctx.mline < pos or ctx.mver != self.mver:
                    ctx.mline = self._macro_line(text, pos, max(pos, stop_ls))
                    ctx.mver = self.mver
                lim = min(ctx.mline, stop_ls)
                if lim > pos:  # whole lines without special characters or macros
                    if watch and text[pos:lim].strip():
                        ctx.gs = -1
                        watch = False
                    pos = lim
                if pos < stop_ls:
                    break  # the line at pos has a macro name: the slow path takes it
            # one line, holding a special character (or any line of a \r\n file)
            eol = find("\n", pos)
            if eol < 0:
                eol = n
            m = special(text, pos, eol)
            if m is None:
                end = eol
            else:
                end = _comment_cut(text, m.start(), eol)
                if end < 0:
                    break
            if end > pos and text[end - 1] == "\r":
                end -= 1
            if not names.isdisjoint(idents(text, pos, end)):
                break
            if watch and text[pos:end].strip():
                ctx.gs = -1
                watch = False
            if end == eol:
                pos = eol + 1
                continue
            # Only part of the line is kept (a // comment or \r cut off): flush the run so far,
            # copy the part without trailing blanks, and end it with a newline that maps to the
            # next character of the same line.
            if run < pos:
                self._copy(sf, run, pos)
            while end > pos and text[end - 1] in " \t":
                end -= 1
            if end > pos:
                self._copy(sf, pos, end)
            self._newline_at(sf, end)
            pos = eol + 1
            run = pos
        if run < pos:
            self._copy(sf, run, min(pos, n))
        return pos

    def _macro_line(self, text: str, pos: int, end: int) -> int:
        """Start of the first line in text[pos:end] (whole lines) naming a macro, or end.
        The window starts at one line and doubles, so a hit close by costs little and a long
        clean stretch few calls."""
        names = self.mnames
        w = 0
        while pos < end:
            lim = end
            if end - pos > w:
                lim = text.rfind("\n", pos, pos + w) + 1
                if lim <= pos:
                    lim = text.find("\n", pos, end) + 1 or end
                w = min(max(2 * w, 128), 1 << 16)
            if not names.isdisjoint(_IDENT.findall(text, pos, lim)):
                for mm in _IDENT.finditer(text, pos, lim):
                    if mm.group() in names:
                        return text.rfind("\n", pos, mm.start()) + 1 or pos
            pos = lim
        return end

    def _skip(self, ctx: _Ctx, pos: int) -> int:
        """Skip a false #if group; only conditional directives are looked at."""
        sf = ctx.sf
        text = sf.text
        n = len(text)
        find = text.find
        lx = ctx.lx
        start = pos
        while pos < n:
            eol = find("\n", pos)
            if eol < 0:
                eol = n
            if find("#", pos, eol) < 0 and find("/*", pos, eol) < 0:
                pos = eol + 1
                continue
            lx.pos = pos
            lx.lenient = True
            t = lx.next()
            if t.kind == PUNCT and t.text == "#":
                self._skipped_directive(ctx, t)
                pos = lx.pos
                if ctx.active:
                    lx.lenient = False
                    self._blank(sf, start, text.count("\n", start, pos))
                    return pos
                continue
            while t.kind != NL and t.kind != EOF:
                t = lx.next()
            lx.lenient = False
            pos = lx.pos
        lx.lenient = False
        pos = min(pos, n)
        self._blank(sf, start, text.count("\n", start, pos))
        return pos

    def _text_line(self, ctx: _Ctx, t: Tok | None) -> None:
        """Tokens up to the end of the line (further if a macro call spans lines), starting
        with `t` or, if None, at the lexer's position.  Tokens separated by nothing but blanks
        are copied as one run of source text; only macro names and odd tokens become `Tok`
        objects."""
        lx = ctx.lx
        sf = ctx.sf
        text = sf.text
        names = self.mnames
        match = _TOKEN.match
        if ctx.gs == 0 or ctx.gs == 2:
            if t is None or t.kind != NL:
                ctx.gs = -1
        rs = re_ = -1  # the pending run of plain tokens: text[rs:re_] ...
        r_ws, r_nls = False, 0  # ... and the whitespace before its first token
        pos = lx.pos
        while True:
            if t is None:
                m = match(text, pos)
                k = m.lastindex
                g, e = m.span(2)
                end = m.end()
                if k == ID:
                    if text[e:end] in names:
                        lx.pos = pos
                        t = lx.next()
                        continue
                elif k == NL:
                    lx.pos = end
                    if rs >= 0:
                        self._copy_run(sf, rs, re_, r_ws, r_nls)
                    self._nl(sf, e, text.count("\n", g, e) if g != e else 0)
                    return
                elif k == EOF or k == UNTERM or (k == OTHER and text[e] in "\"'"):
                    lx.pos = pos
                    t = lx.next()
                    continue
                if g == e and re_ == pos:  # only blanks since the run: extend it
                    re_ = pos = end
                    continue
                if rs >= 0:
                    self._copy_run(sf, rs, re_, r_ws, r_nls)
                rs, re_, r_ws = e, end, pos != e
                r_nls = text.count("\n", g, e) if g != e else 0
                pos = end
                continue
            k = t.kind
            if k == ID and t.text in names:
                if rs >= 0:
                    self._copy_run(sf, rs, re_, r_ws, r_nls)
                    rs = re_ = -1
                if t.nls:
                    ctx.pend += t.nls
                buf: list[Tok] = []
                self._expand([t], lx, buf)
                self._emit_many(buf)
            elif k == NL or k == EOF:
                if rs >= 0:
                    self._copy_run(sf, rs, re_, r_ws, r_nls)
                if k == NL:
                    self._nl(sf, t.off, t.nls)
                return
            else:  # a token the run loop left to the lexer (unterminated literal, ...)
                if rs >= 0:
                    self._copy_run(sf, rs, re_, r_ws, r_nls)
                rs, re_, r_ws, r_nls = t.off, t.off + len(t.text), t.ws, t.nls
            t = None
            pos = lx.pos

    # -- output ----------------------------------------------------------------------------
    def _check_size(self, sf, off):
        if self.n > self.max_out:
            self._err(
                "X1519", f"preprocessed output too large (more than {self.max_out} characters)", self._at(sf, off)
            )
            raise _Abort()

    def _copy(self, sf: SourceFile, a: int, b: int) -> None:
        if not (self.xf is sf and self.xo == a):
            self.map.add(Segment(self.n, sf, a, False, self.ld, self.po))
        chunk = sf.text[a:b]
        self.chunks.append(chunk)
        self.n += b - a
        self.last = chunk[-1]
        self.xf, self.xo, self.seg = sf, b, None
        if self.n > self.max_out:
            self._check_size(sf, a)

    def _newline_at(self, sf: SourceFile, at: int) -> None:
        if not (self.xf is sf and self.xo == at):
            self.map.add(Segment(self.n, sf, at, False, self.ld, self.po))
        self.chunks.append("\n")
        self.n += 1
        self.last = "\n"
        self.xf, self.xo, self.seg = sf, at + 1, None

    def _blank(self, sf: SourceFile, at: int, count: int) -> None:
        """Empty lines standing for directives and skipped text."""
        if count <= 0:
            return
        self.map.add(Segment(self.n, sf, at, True, self.ld, self.po))
        self.chunks.append("\n" * count)
        self.n += count
        self.last = "\n"
        self.xf = self.seg = None
        if self.n > self.max_out:
            self._check_size(sf, at)

    def _nl(self, sf: SourceFile, off: int, nls: int) -> None:
        """The newline at sf[off] ending a text line, plus the newlines owed for comments
        and multi-line macro calls on it."""
        ctx = self.ctx
        count = 1 + nls + ctx.pend
        ctx.pend = 0
        if not (self.xf is sf and self.xo == off):
            self.map.add(Segment(self.n, sf, off, False, self.ld, self.po))
        self.chunks.append("\n")
        self.n += 1
        self.xf, self.xo, self.seg = sf, off + 1, None
        if count > 1:  # owed newlines all stand for this one
            self._blank(sf, off, count - 1)
        self.last = "\n"

    def _copy_run(self, f: SourceFile, a: int, b: int, ws: bool, nls: int) -> None:
        """Append user-written text f[a:b] (whole tokens) with the separator it needs; the
        current segment goes on when only blanks lie between it and `a` in the source."""
        text = f.text
        xo = self.xo
        if self.xf is f and xo <= a and not nls and (xo == a or not text[xo:a].strip(" \t")):
            chunk = text[xo:b]
        else:
            if nls:
                sep = "\n" * nls
            elif ws or _glues(self.last, text[a]):
                sep = " "
            else:
                sep = ""
            if sep:
                self.chunks.append(sep)
                self.n += len(sep)
            self.map.add(Segment(self.n, f, a, False, self.ld, self.po))
            chunk = text[a:b]
        self.chunks.append(chunk)
        self.n += len(chunk)
        self.last = chunk[-1]
        self.xf, self.xo, self.seg = f, b, None
        if self.n > self.max_out:
            self._check_size(f, a)

    def _emit_many(self, toks: list[Tok]) -> None:
        """Append the tokens of one expansion.  Macro-made tokens map to their invocation site
        (one fixed segment per run of tokens with the same origin); argument tokens the user
        wrote map to themselves."""
        chunks = self.chunks
        i, n = 0, len(toks)
        while i < n:
            t = toks[i]
            o = t.exp
            text = t.text
            i += 1
            if o is None:
                # argument tokens the user wrote: one copy for a run of them that stands in
                # the source just as here (only blanks between them)
                f = t.file
                a, b = t.off, t.off + len(text)
                while i < n:
                    u = toks[i]
                    if (
                        u.exp is not None
                        or u.file is not f
                        or u.off < b
                        or (u.off > b and f.text[b : u.off].strip(" \t"))
                    ):
                        break
                    b = u.off + len(u.text)
                    i += 1
                self._copy_run(f, a, b, t.ws, 0)
                continue
            sep = None
            if self.xf is not None and self.xf is o.file and self.xo <= o.off:
                # first token after copied text: keep the user's spacing before the macro name
                gap = o.file.text[self.xo : o.off]
                if gap and not gap.strip(" \t"):
                    sep = gap
            if sep is None:
                sep = " " if t.ws or _glues(self.last, text[0]) else ""
            if sep:
                chunks.append(sep)
                self.n += len(sep)
            if self.seg is not o:
                self.map.add(Segment(self.n, o.file, o.off, True, o.ld, o.po, o.chain))
                self.seg = o
            parts = [text]
            last = text[-1]
            wordish, pairs = _WORDISH, _GLUE_PAIRS
            while i < n:
                t = toks[i]
                if t.exp is not o:
                    break
                x = t.text
                if t.ws or (last in wordish and x[0] in wordish) or (last + x[0]) in pairs:
                    parts.append(" ")
                parts.append(x)
                last = x[-1]
                i += 1
            s = "".join(parts)
            chunks.append(s)
            self.n += len(s)
            self.last = last
            self.xf = None
        if self.n > self.max_out:
            self._check_size(self.ctx.sf, self.ctx.lx.pos)

    # -- macro expansion (Prosser's algorithm) ---------------------------------------------
    def _expand(self, stack: list[Tok], lx: _Lexer | None, out: list[Tok]) -> None:
        """Expand the tokens on `stack` (next token last) onto `out`.  When a macro call needs
        more tokens than the stack holds they come from `lx` (None: an isolated list, e.g. a
        macro argument, where a call cannot reach beyond the list)."""
        macros = self.macros
        names = self.mnames
        emit = out.append
        while stack:
            t = stack.pop()
            if t.kind != ID:
                emit(t)
                continue
            m = macros.get(t.text)
            if m is None or (t.hs is not None and t.text in t.hs):
                emit(t)
                continue
            if m.builtin:
                emit(self._builtin(m, t))
                continue
            if m.params is None:
                hs = m.self_hs if t.hs is None else t.hs | m.self_hs
                o = self._origin(m, t)
                if o is None:
                    continue
                body = self._subst(m, None, hs, o)
            else:
                if not self._paren_follows(stack, lx):
                    emit(t)
                    continue
                o = self._origin(m, t)
                args, rp = self._collect(m, t, stack, lx)
                if args is None or o is None:
                    continue
                if t.hs is None or rp.hs is None:
                    hs = m.self_hs
                else:
                    hs = (t.hs & rp.hs) | m.self_hs
                body = self._subst(m, args, hs, o)
            if body:
                body[0].ws = t.ws
                # Rescanning can only start at a macro name: what comes before one goes out now.
                i = 0
                for x in body:
                    if x.kind == ID and x.text in names:
                        break
                    i += 1
                if i:
                    out.extend(body[:i] if i < len(body) else body)
                if i < len(body):
                    rest = body[i:]
                    rest.reverse()
                    stack.extend(rest)

    def _origin(self, m: _Macro, t: Tok) -> _Origin | None:
        e = t.exp
        if e is None:
            return _Origin(t.file, t.off, (m.expansion,), self.ld, self.po)
        chain = e.chain + (m.expansion,)
        if len(chain) > self.max_exp:
            self._err(
                "X1519",
                f"macro expansion nested too deeply (more than {self.max_exp} levels) expanding '{m.name}'",
                e.location(),
            )
            return None
        return _Origin(e.file, e.off, chain, e.ld, e.po)

    def _builtin(self, m: _Macro, t: Tok) -> Tok:
        e = t.exp
        if e is None:
            e = _Origin(t.file, t.off, (m.expansion,), self.ld, self.po)
        else:
            e = _Origin(e.file, e.off, e.chain + (m.expansion,), e.ld, e.po)
        if m.builtin == "line":
            return Tok(NUM, str(e.file.line_col(e.off)[0] + e.ld), t.ws, 0, e.file, e.off, e, t.hs)
        path = e.po or e.file.path
        return Tok(STR, _c_string(path), t.ws, 0, e.file, e.off, e, t.hs)

    def _paren_follows(self, stack: list[Tok], lx: _Lexer | None) -> bool:
        """Is the next token `(`?  Looks past newlines into the file, but not into a
        directive; when it is, the `(` is left on the stack."""
        if stack:
            s = stack[-1]
            return s.kind == PUNCT and s.text == "("
        if lx is None:
            return False
        save = lx.pos
        nl = 0
        while True:
            u = lx.next()
            if u.kind != NL:
                break
            nl += 1 + u.nls
        if u.kind == PUNCT and u.text == "(":
            self.ctx.pend += nl + u.nls
            stack.append(u)
            return True
        lx.pos = save
        return False

    def _collect(self, m: _Macro, name: Tok, stack: list[Tok], lx: _Lexer | None):
        """Read a call's arguments (the `(` is on the stack).  Returns (args, the closing
        paren), or (None, None) after reporting an error."""
        stack.pop()
        nparams = len(m.params)
        split_max = nparams - 1 if m.variadic else nparams  # commas after this many are kept
        cur: list[Tok] = []
        args = [cur]
        depth = 0
        nl = 0
        bol = False
        while True:
            if stack:
                u = stack.pop()
            elif lx is not None:
                save = lx.pos
                u = lx.next()
                if u.kind == NL:
                    nl += 1 + u.nls
                    bol = True
                    continue
                nl += u.nls
                if u.kind == EOF or (u.kind == PUNCT and u.text == "#" and (bol or u.nls)):
                    lx.pos = save
                    self.ctx.pend += nl
                    self._err("X1500", f"unterminated argument list invoking macro '{m.name}'", self._loc(name))
                    return None, None
                bol = False
            else:
                self._err("X1500", f"unterminated argument list invoking macro '{m.name}'", self._loc(name))
                return None, None
            if u.kind == PUNCT:
                x = u.text
                if x == "(":
                    depth += 1
                elif x == ")":
                    if depth == 0:
                        break
                    depth -= 1
                elif x == "," and depth == 0 and len(args) <= split_max:
                    cur = []
                    args.append(cur)
                    continue
            cur.append(u)
        if self.ctx is not None:
            self.ctx.pend += nl
        if nparams == 0:
            if len(args) == 1 and not args[0]:
                return [], u
            self._err("X1504", f"too many actual parameters for macro '{m.name}'", self._loc(name))
            return None, None
        if len(args) < nparams:
            if m.variadic and len(args) == nparams - 1:
                args.append([])
            else:
                self._err("X1504", f"not enough actual parameters for macro '{m.name}'", self._loc(name))
                return None, None
        elif len(args) > nparams:
            self._err("X1504", f"too many actual parameters for macro '{m.name}'", self._loc(name))
            return None, None
        return args, u

    def _subst(self, m: _Macro, args, hs, o: _Origin) -> list[Tok]:
        ops = m.ops
        if ops is not None:
            out: list[Tok] = []
            expanded: dict[int, list[Tok]] = {}
            # BLOCKs only in text expansion (an expanded argument is rescanned in a new
            # context) and only before anything rescanning could expand or take as arguments
            names = self.mnames
            blocks = self.arg_depth == 0
            for op in ops:
                j = op[0]
                if j is None:
                    g = op[1]
                    if blocks:
                        if names.isdisjoint(op[3]):
                            b = g[0]
                            out.append(Tok(BLOCK, op[2], b.ws, 0, b.file, b.off, o, None))
                            continue
                        blocks = False
                    out.extend([Tok(b.kind, b.text, b.ws, 0, b.file, b.off, o, hs) for b in g])
                    continue
                ex = expanded.get(j)
                if ex is None:
                    ex = expanded[j] = self._expand_list(args[j])
                if ex:
                    first = len(out)
                    out.extend(
                        [
                            Tok(
                                x.kind,
                                x.text,
                                x.ws,
                                0,
                                x.file,
                                x.off,
                                x.exp,
                                hs if x.hs is None or x.hs is hs else x.hs | hs,
                            )
                            for x in ex
                        ]
                    )
                    out[first].ws = op[1]
                    if blocks:
                        for x in ex:
                            if x.kind == ID and x.text in names:
                                blocks = False
                                break
            self.work_left -= len(out) + 1  # an invocation is work even when it makes little
            if self.work_left < 0:
                self._too_much(o)
            return out
        body = m.body
        pindex = m.pindex
        funclike = m.params is not None
        va = len(m.params) - 1 if m.variadic else -1
        expanded = {}
        out = []
        pm = False

        def raw(a):
            return [
                Tok(x.kind, x.text, x.ws, 0, x.file, x.off, x.exp, hs if x.hs is None or x.hs is hs else x.hs | hs)
                for x in a
            ]

        def is_param(b):
            return b.kind == ID and b.text in pindex

        i, n = 0, len(body)
        while i < n:
            b = body[i]
            if b.kind == PUNCT and b.text == "#" and funclike:
                j = pindex[body[i + 1].text]
                out.append(Tok(STR, _stringize(args[j]), b.ws, 0, b.file, b.off, o, hs))
                i += 2
                continue
            if b.kind == PUNCT and b.text == "##":
                r = body[i + 1]
                i += 2
                if is_param(r):
                    j = pindex[r.text]
                    a = args[j]
                    if not a:
                        if j == va and out and out[-1].kind == PUNCT and out[-1].text == ",":
                            out.pop()  # GNU: `, ## __VA_ARGS__` with no variadic arguments
                            continue
                        rhs = [Tok(PM, "", False, 0, r.file, r.off, o, hs)]
                        pm = True
                    else:
                        rhs = raw(a)
                elif r.kind == PUNCT and r.text == "#" and funclike:
                    rhs = [Tok(STR, _stringize(args[pindex[body[i].text]]), r.ws, 0, r.file, r.off, o, hs)]
                    i += 1
                else:
                    rhs = [Tok(r.kind, r.text, r.ws, 0, r.file, r.off, o, hs)]
                lhs = out.pop() if out else Tok(PM, "", False, 0, r.file, r.off, o, hs)
                out.extend(self._paste(lhs, rhs[0], o, hs))
                out.extend(rhs[1:])
                continue
            if pindex and b.kind == ID and b.text in pindex:
                j = pindex[b.text]
                if i + 1 < n and body[i + 1].kind == PUNCT and body[i + 1].text == "##":
                    if args[j]:
                        out.extend(raw(args[j]))
                    else:
                        out.append(Tok(PM, "", False, 0, b.file, b.off, o, hs))
                        pm = True
                    i += 1
                    continue
                ex = expanded.get(j)
                if ex is None:
                    ex = expanded[j] = self._expand_list(args[j])
                if ex:
                    first = len(out)
                    out.extend(raw(ex))
                    out[first].ws = b.ws
                i += 1
                continue
            out.append(Tok(b.kind, b.text, b.ws, 0, b.file, b.off, o, hs))
            i += 1
        if pm:
            out = [x for x in out if x.kind != PM]
        self.work_left -= len(out) + 1
        if self.work_left < 0:
            self._too_much(o)
        return out

    def _too_much(self, o: _Origin):
        self._err("X1519", "macro expansion too large", o.location())
        raise _Abort()

    def _paste(self, lhs: Tok, rhs: Tok, o: _Origin, hs) -> list[Tok]:
        if lhs.kind == PM:
            return [rhs]
        if rhs.kind == PM:
            return [lhs]
        text = lhs.text + rhs.text
        pieces = _split_tokens(text)
        hs2 = lhs.hs & rhs.hs if lhs.hs is not None and rhs.hs is not None else hs
        if pieces is None:  # not lexable as tokens: keep both, as MSVC does
            return [lhs, Tok(rhs.kind, rhs.text, False, 0, rhs.file, rhs.off, o, rhs.hs)]
        out = []
        for i, (k, s) in enumerate(pieces):
            out.append(Tok(k, s, lhs.ws if i == 0 else False, 0, lhs.file, lhs.off, o, hs2))
        return out

    def _expand_list(self, toks: list[Tok]) -> list[Tok]:
        """Fully macro-expand an isolated token list (an argument, a directive's operands)."""
        names = self.mnames
        for x in toks:
            if x.kind == ID and x.text in names:
                break
        else:
            return toks
        self.arg_depth += 1
        try:
            if self.arg_depth > self.max_exp:
                self._err(
                    "X1519", f"macro arguments nested too deeply (more than {self.max_exp} levels)", self._loc(toks[0])
                )
                return toks
            out: list[Tok] = []
            self._expand(toks[::-1], None, out)
            return out
        finally:
            self.arg_depth -= 1

    # -- directives ------------------------------------------------------------------------
    def _rest(self, lx: _Lexer) -> list[Tok]:
        """The tokens up to the end of the directive line (the newline is consumed)."""
        out: list[Tok] = []
        nxt = lx.next
        while True:
            t = nxt()
            if t.kind == NL or t.kind == EOF:
                return out
            out.append(t)

    def _directive(self, ctx: _Ctx, h: Tok) -> None:
        lx = ctx.lx
        sf = ctx.sf
        text = sf.text
        line_start = text.rfind("\n", 0, h.off) + 1
        t = lx.next()
        k = t.kind
        name = t.text if k == ID else ""
        watch = False
        if ctx.gs == 0 or ctx.gs == 2:  # a guard is a conditional around the whole file
            watch = ctx.gs == 0 and not ctx.conds
            if k != NL and k != EOF:
                ctx.gs = -1
        if k == NL or k == EOF:
            pass  # the null directive
        elif name == "define":
            self._define(self._rest(lx), h)
        elif name == "include":
            self._include_directive(ctx, h, t)
        elif name in ("if", "ifdef", "ifndef"):
            toks = self._rest(lx)
            if name == "if":
                value = self._eval(toks, t)
            else:
                value = self._ifdef(name, toks, t)
            f = _Cond(self._loc(h), name, True, value)
            ctx.conds.append(f)
            ctx.active = f.active
            if watch:
                g = _guard_name(name, toks)
                if g is not None:
                    ctx.gs, ctx.guard = 1, (g, f)
        elif name in ("elif", "else", "endif"):
            self._cond_directive(ctx, h, name, lx)
        elif name == "undef":
            toks = self._rest(lx)
            if not toks or toks[0].kind != ID:
                self._err("X1500", "#undef expects a macro name", self._loc(toks[0] if toks else t))
            else:
                self.macros.pop(toks[0].text, None)
                self.mnames.discard(toks[0].text)
                self.mver += 1
        elif name in ("error", "warning"):
            msg = self._raw_text(lx)
            if name == "error":
                self._err("X1501", msg or "#error", self._loc(h))
            else:
                self._warn("X1510", msg or "#warning", self._loc(h))
        elif name == "pragma":
            toks = self._rest(lx)
            if len(toks) == 1 and toks[0].kind == ID and toks[0].text == "once":
                self.once.add(ctx.key)
            else:
                self.pragmas.append(Pragma(self.n, _spell(toks), self._loc(toks[0] if toks else t)))
        elif name == "line" or k == NUM:
            toks = self._rest(lx)
            self._line(ctx, h, toks if name == "line" else [t] + toks)
        else:
            self._err("X1500", f"invalid preprocessor directive '#{t.text}'", self._loc(t))
            lx.lenient = True
            self._rest(lx)
            lx.lenient = False
        self._blank(sf, h.off, text.count("\n", line_start, lx.pos))

    def _skipped_directive(self, ctx: _Ctx, h: Tok) -> None:
        """A directive inside a false group: only nesting matters (the lexer is lenient)."""
        lx = ctx.lx
        t = lx.next()
        if t.kind == NL or t.kind == EOF:
            return
        name = t.text if t.kind == ID else ""
        if name in ("elif", "else", "endif"):
            self._cond_directive(ctx, h, name, lx)
            return
        self._rest(lx)
        if name in ("if", "ifdef", "ifndef"):
            ctx.conds.append(_Cond(self._loc(h), name, False, False))

    def _cond_directive(self, ctx: _Ctx, h: Tok, name: str, lx: _Lexer) -> None:
        toks = self._rest(lx)
        lx.lenient = False
        conds = ctx.conds
        if not conds:
            self._err("X1509", f"#{name} without #if", self._loc(h))
            return
        f = conds[-1]
        if ctx.gs == 1 and ctx.guard is not None and ctx.guard[1] is f:
            ctx.gs = 2 if name == "endif" else -1
        if name == "endif":
            conds.pop()
            ctx.active = conds[-1].active if conds else True
            return
        if f.in_else:
            self._err("X1509", f"#{name} after #else", self._loc(h))
        if name == "else":
            f.in_else = True
            f.active = f.parent and not f.taken
            f.taken = True
        elif f.parent and not f.taken:
            f.active = self._eval(toks, h)
            f.taken = f.active
        else:
            f.active = False
        ctx.active = f.active

    def _ifdef(self, name: str, toks: list[Tok], at: Tok) -> bool:
        if not toks or toks[0].kind != ID:
            self._err("X1500", f"#{name} expects a macro name", self._loc(toks[0] if toks else at))
            return False
        return (toks[0].text in self.macros) != (name == "ifndef")

    def _raw_text(self, lx: _Lexer) -> str:
        """The rest of the line as written (for #error / #warning; apostrophes are fine)."""
        lx.lenient = True
        toks = self._rest(lx)
        lx.lenient = False
        if not toks:
            return ""
        s = lx.text[toks[0].off : toks[-1].off + len(toks[-1].text)]
        return _SPLICE.sub("", s).strip()

    def _define(self, toks: list[Tok], h: Tok, api: bool = False) -> None:
        if not toks:
            self._err("X1500", "#define expects a macro name", self._loc(h))
            return
        nt = toks[0]
        if nt.kind != ID:
            self._err("X1500", f"macro name must be an identifier, not '{nt.text}'", self._loc(nt))
            return
        name = nt.text
        if name == "defined":
            self._err("X1500", "'defined' cannot be used as a macro name", self._loc(nt))
            return
        i, n = 1, len(toks)
        params = None
        variadic = False
        if i < n and toks[i].kind == PUNCT and toks[i].text == "(" and not toks[i].ws:
            plist: list[str] = []
            i += 1
            if i < n and toks[i].text == ")":
                i += 1
            else:
                while True:
                    if i >= n:
                        self._err("X1500", f"missing ')' in parameter list of macro '{name}'", self._loc(toks[-1]))
                        return
                    u = toks[i]
                    if u.kind == ID and u.text != "__VA_ARGS__":
                        if u.text in plist:
                            self._err("X1500", f"duplicate macro parameter '{u.text}'", self._loc(u))
                            return
                        plist.append(u.text)
                        i += 1
                        if i < n and toks[i].text == "...":  # GNU named variadic `args...`
                            variadic = True
                            i += 1
                    elif u.kind == PUNCT and u.text == "...":
                        plist.append("__VA_ARGS__")
                        variadic = True
                        i += 1
                    else:
                        self._err(
                            "X1500", f"expected a parameter name in macro '{name}', found '{u.text}'", self._loc(u)
                        )
                        return
                    if i >= n:
                        continue  # reports the missing ')'
                    u = toks[i]
                    i += 1
                    if u.kind == PUNCT and u.text == ")":
                        break
                    if variadic or not (u.kind == PUNCT and u.text == ","):
                        self._err(
                            "X1500",
                            f"expected ',' or ')' in parameter list of macro '{name}', found '{u.text}'",
                            self._loc(u),
                        )
                        return
            params = tuple(plist)
        body = toks[i:]
        if body:
            body[0].ws = False
            for b in (body[0], body[-1]):
                if b.kind == PUNCT and b.text == "##":
                    self._err("X1500", "'##' cannot appear at either end of a macro expansion", self._loc(b))
                    return
            if params is not None:
                for j, b in enumerate(body):
                    if (
                        b.kind == PUNCT
                        and b.text == "#"
                        and not (j + 1 < len(body) and body[j + 1].kind == ID and body[j + 1].text in params)
                    ):
                        self._err("X1500", "'#' is not followed by a macro parameter", self._loc(b))
                        return
        loc = self._loc(nt)
        m = _Macro(name, params, variadic, body, loc, None if api else loc)
        old = self.macros.get(name)
        if old is not None and old.sig == m.sig and old.builtin is None:
            return  # an identical redefinition: keep the first (notes point there)
        if old is not None and not (api and old.loc is None):
            notes = [Note("previous definition is here", old.loc)] if old.loc else []
            self._warn("X1503", f"'{name}': macro redefinition", loc, notes)
        self.macros[name] = m
        self.mnames.add(name)
        self.mver += 1

    def _line(self, ctx: _Ctx, h: Tok, toks: list[Tok]) -> None:
        toks = self._expand_list(toks)
        if not toks or toks[0].kind != NUM or not toks[0].text.isdigit():
            self._err("X1500", "#line expects a line number", self._loc(toks[0] if toks else h))
            return
        if len(toks[0].text) > 10 or int(toks[0].text) > 2147483647:
            self._err("X1500", "#line number out of range (at most 2147483647)", self._loc(toks[0]))
            return
        po = ctx.po
        if len(toks) > 1:
            if toks[1].kind != STR or len(toks) > 2:
                self._err("X1500", '#line expects a line number and an optional "file name"', self._loc(toks[1]))
                return
            po = _unescape(toks[1].text[1:-1])
        last_line = ctx.sf.line_col(max(ctx.lx.pos - 1, 0))[0]
        ctx.ld = int(toks[0].text) - (last_line + 1)
        ctx.po = po
        self.ld, self.po = ctx.ld, ctx.po
        self.xf = self.seg = None

    def _eval(self, toks: list[Tok], at: Tok) -> bool:
        if not toks:
            self._err("X1508", "#if with no expression", self._loc(at))
            return False
        pre = []
        i, n = 0, len(toks)
        while i < n:  # `defined` operands are not macro-expanded, so resolve them first
            t = toks[i]
            if t.kind == ID and t.text == "defined":
                j = i + 1
                paren = j < n and toks[j].kind == PUNCT and toks[j].text == "("
                if paren:
                    j += 1
                if j >= n or toks[j].kind != ID:
                    self._err("X1508", "operator 'defined' requires an identifier", self._loc(t))
                    return False
                v = toks[j].text in self.macros
                if paren:
                    j += 1
                    if j >= n or toks[j].text != ")":
                        self._err("X1508", "missing ')' after 'defined'", self._loc(t))
                        return False
                pre.append(Tok(NUM, "1" if v else "0", t.ws, 0, t.file, t.off, t.exp))
                i = j + 1
                continue
            pre.append(t)
            i += 1
        ex = self._expand_list(pre)
        try:
            return _Eval(ex, self.macros).run() != 0
        except _ExprError as e:
            self._err("X1508", e.msg, self._loc(e.tok) if e.tok is not None else self._loc(at))
        except RecursionError:
            self._err("X1508", "#if expression too complex", self._loc(at))
        return False

    # -- #include --------------------------------------------------------------------------
    def _include_directive(self, ctx: _Ctx, h: Tok, kw: Tok) -> None:
        lx = ctx.lx
        text = ctx.sf.text
        p = _INLINE_WS.match(text, lx.pos).end()
        c = text[p : p + 1]
        if c == '"' or c == "<":
            # a header name: taken literally (backslashes are separators, not escapes)
            q = text.find('"' if c == '"' else ">", p + 1)
            eol = text.find("\n", p)
            if eol < 0:
                eol = len(text)
            if q < 0 or q > eol:
                close = '"' if c == '"' else ">"
                self._err("X1500", f"missing terminating {close} in #include", self._at(ctx.sf, p))
                lx.lenient = True
                self._rest(lx)
                lx.lenient = False
                return
            fname, angled = text[p + 1 : q], c == "<"
            at = self._at(ctx.sf, p)
            lx.pos = q + 1
            self._rest(lx)
        else:
            toks = self._rest(lx)
            ex = self._expand_list(toks)
            at = self._loc(toks[0]) if toks else self._loc(kw)
            if ex and ex[0].kind == STR and ex[0].text.endswith('"') and len(ex[0].text) > 1:
                fname, angled = ex[0].text[1:-1], False
            elif (
                ex and ex[0].kind == PUNCT and ex[0].text == "<" and any(x.kind == PUNCT and x.text == ">" for x in ex)
            ):
                end = next(i for i, x in enumerate(ex) if x.kind == PUNCT and x.text == ">")
                fname, angled = _spell(ex[1:end]), True
            else:
                self._err("X1500", '#include expects "FILENAME" or <FILENAME>', at)
                return
        if not fname.strip():
            self._err("X1500", "empty file name in #include", at)
            return
        self._include(ctx, fname, angled, at)

    def _include(self, ctx: _Ctx, fname: str, angled: bool, at: Location) -> None:
        if len(self.stack) >= self.max_inc:
            self._err("X1519", f"#include nested too deeply (more than {self.max_inc} levels)", at)
            return
        found = self._find(fname, at)
        if found is None:
            self._err("X1507", f"failed to open source file: '{fname}'", at)
            return
        if isinstance(found, tuple):  # only files outside the allowed folders match
            self._err(
                "FX1507",
                f"#include '{fname}' is outside the root folder and the include folders",
                at,
                [
                    Note(f"it resolves to '{found[0]}'"),
                    Note("allowed: " + ", ".join(f"'{r}'" for r in self.roots or ())),
                ],
            )
            return
        key = _file_key(found)
        if key in self.once:
            return
        g = self.guards.get(key)
        if g is not None and g in self.macros:
            return  # a whole-file guard that is defined: the file would produce nothing
        for i, (k, sf, _) in enumerate(self.stack):
            if k == key:
                gm = _LEADING_GUARD.match(sf.text)
                gname = gm and (gm.group(1) or gm.group(2))
                if gname and gname in self.macros:
                    break  # its guard stops the recursion: include it (it comes out empty)
                chain = [f"'{s.path}'" for _, s, _ in self.stack[i:]] + [f"'{sf.path}'"]
                notes = [Note(f"'{s.path}' included from here", loc) for _, s, loc in self.stack[i:] if loc is not None]
                self._err("X1505", "include cycle: " + " -> ".join(chain), at, notes)
                return
        loaded = self._load(found, fname, key, at)
        if loaded is not None:
            self._process(loaded, key, at)

    def _load(self, full: str, fname: str, key: str, at: Location) -> SourceFile | None:
        if key in self.cache:
            return self.cache[key]
        data = self._read(full, fname, at)
        if data is None:
            self.cache[key] = None
            return None
        sf = self._make_file(os.path.normpath(full), data)
        self.cache[key] = sf if sf.text else None
        return self.cache[key]

    def search_dirs(self) -> list[str]:
        """Where `#include "x"` and `<x>` look, in order (Microsoft's rule, for both forms): the
        including file's folder, the folder of each file up the include chain (innermost
        first, the main file's folder last), then the -I folders; each folder once."""
        out, seen = [], set()
        for d in [os.path.dirname(sf.path) for _, sf, _ in reversed(self.stack)] + self.include_dirs:
            k = os.path.normcase(os.path.normpath(d or "."))
            if k not in seen:
                seen.add(k)
                out.append(d)
        return out

    def _find(self, fname: str, at: Location):
        """The file `#include` names, searched in `search_dirs()` order; an exact match in any
        folder beats a case-insensitive one (X1510).  Under a root, a match outside the allowed
        folders (`roots`) is passed over; when only such matches exist, the first is returned
        as a 1-tuple `(realpath,)` so the caller can say why it is refused."""
        rel = _PATH_SEP.sub("/", fname.strip())
        dirs = [""] if os.path.isabs(rel) else self.search_dirs()
        refused = None
        for d in dirs:
            cand = os.path.join(d, rel) if d else rel
            try:
                isfile = os.path.isfile(cand)
            except (OSError, ValueError):
                isfile = False
            if isfile:
                if self._inside(cand):
                    return cand
                refused = refused or (os.path.realpath(cand),)
        for d in dirs:
            hit = self._find_ignoring_case(d, rel)
            if hit is not None:
                path, spelled = hit
                if not self._inside(path):
                    refused = refused or (os.path.realpath(path),)
                    continue
                self._warn("X1510", f"include name '{fname}' matched file '{spelled}' only ignoring case", at)
                return path
        return refused

    def _inside(self, cand: str) -> bool:
        """Is the file `cand` (symlinks resolved) inside one of the allowed folders?  Always,
        without a root."""
        return self.roots is None or inside_folders(cand, self.roots)

    def _find_ignoring_case(self, base: str, rel: str):
        cur = base
        spelled = []
        for part in rel.split("/"):
            if part in ("", "."):
                if not cur and part == "":
                    cur = "/"  # absolute path
                continue
            nxt = os.path.join(cur, part) if cur else part
            if part != ".." and not os.path.exists(nxt):
                low = part.lower()
                entries = self.listdirs.get(cur)
                if entries is None:
                    try:
                        entries = sorted(os.listdir(cur or "."))
                    except (OSError, ValueError):
                        entries = []
                    self.listdirs[cur] = entries
                hit = next((e for e in entries if e.lower() == low), None)
                if hit is None:
                    return None
                part = hit
                nxt = os.path.join(cur, part) if cur else part
            cur = nxt
            spelled.append(part)
        return (cur, "/".join(spelled)) if os.path.isfile(cur) else None


def _comment_cut(text: str, i: int, eol: int) -> int:
    """For the fast path: where the copyable part of the line text[..eol] ends -- the start of
    a trailing comment outside strings, or eol -- given the first special character at i; -1
    when only the lexer can handle the line (directive, other block comments, char literal,
    escapes, splices)."""
    if text[eol - 1 : eol] == "\\" or text[eol - 2 : eol] == "\\\r":
        return -1
    inq = False
    for m in _SPECIAL.finditer(text, i, eol):
        s = m.group()
        if s == '"':
            inq = not inq
        elif inq:
            if s == "\\":
                return -1
        elif s == "//":
            return m.start()
        elif s == "/*":
            # a one-line block comment with nothing but blanks or a // comment after it
            c = text.find("*/", m.end(), eol)
            if c < 0:
                return -1
            rest = text[c + 2 : eol].strip(" \t\r")
            return m.start() if not rest or rest.startswith("//") else -1
        else:
            return -1
    return -1 if inq else eol


def _guard_name(kind: str, toks: list[Tok]) -> str | None:
    """The macro of `#ifndef G` / `#if !defined G` / `#if !defined(G)`, else None."""
    if kind == "ifndef":
        return toks[0].text if len(toks) == 1 and toks[0].kind == ID else None
    if kind == "if":
        s = [t.text for t in toks]
        if len(s) == 3 and s[:2] == ["!", "defined"] and toks[2].kind == ID:
            return s[2]
        if len(s) == 5 and s[:3] == ["!", "defined", "("] and s[4] == ")" and toks[3].kind == ID:
            return s[3]
    return None


_ESCAPED = lazy_compile(r"\\(.)")


def _unescape(s: str) -> str:
    return _ESCAPED.sub(lambda m: m.group(1), s)


def _looks_binary(text: str) -> bool:
    sample = text[:65536]
    bad = len(_CTRL.findall(sample))
    return bad >= 4 and bad * 20 > len(sample)


def _file_key(path: str) -> str:
    try:
        return os.path.normcase(os.path.realpath(path))
    except (OSError, ValueError):
        return os.path.normcase(os.path.abspath(path))


def preprocess(
    path: str | None = None,
    text: str | bytes | None = None,
    *,
    defines: dict[str, str] | list[str] | None = None,
    include_dirs=(),
    diagnostics: Diagnostics,
    max_include_depth: int = 64,
    max_expansion_depth: int = 200,
    max_output_chars: int = 16_000_000,
    root=None,
    max_source_bytes: int | None = DEFAULT_MAX_SOURCE_BYTES,
) -> Unit:
    """Preprocess one translation unit.

    `path` names the main file; it is read from disk when `text` is None, otherwise it is only
    the display name (default "<input>") and the folder `"..."` includes are looked up in.
    `defines` ({"NAME": "VALUE"} or ["NAME=VALUE", "NAME"], NAME alone meaning 1; "F(x)=..."
    defines a function-like macro) apply before the file.  Errors and warnings go to
    `diagnostics`; the returned `Unit` is always usable, if partial.

    `#include` may name any file, relative (`..` included) or absolute, as in every compiler.
    With `root` (a folder), it only reads files inside `root` and the `include_dirs` trees,
    symlinks resolved: anything else is error FX1507 at the `#include` (for effects that are
    not trusted; the main file itself is the caller's choice and is not checked).
    """
    pp = _Preprocessor(
        diagnostics, include_dirs, max_include_depth, max_expansion_depth, max_output_chars, root, max_source_bytes
    )
    return pp.run(path, text, defines)
