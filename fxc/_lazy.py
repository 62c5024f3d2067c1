"""Regexes for the compile path without the `re` module: `lazy_compile` and `compile_regex`.

Takes: pattern strings and flags.  Gives: ordinary `re.Pattern` objects.

Two costs of a regex at start-up, both paid by every `fxc compile` before this module:
  * `import re` (~4-6 ms cold: it imports enum, functools, collections, ...), and
  * compiling each pattern (0.05-2 ms each: `re`'s parser and code generator are Python).
So the patterns fxc uses are compiled ahead of time by `tools/build_regex_programs.py` into
`fxc/_regex_programs.py` (the regex engine's own program: a list of opcodes, group counts and
names), and `compile_regex` hands a stored program straight to the engine (`_sre.compile`,
what `re.compile` itself calls last).  That is valid only for the engine that made it, so the
table records the Python version and `_sre.MAGIC`; for any other interpreter, or a pattern
not in the table, `compile_regex` is `re.compile` (correct, just slower).
`tests/test_regex_programs.py` checks that every stored program equals what `re.compile`
makes here and that the table is current.

`lazy_compile(pattern, flags)` is a module-level pattern compiled on first use: patterns that
many runs never touch (error paths, rare constructs) should not cost every start.
The flag constants below are `re`'s values (so callers need not import `re` for them).
"""
from __future__ import annotations

import sys

IGNORECASE, MULTILINE, DOTALL, VERBOSE = 2, 8, 16, 64  # re.I, re.M, re.S, re.X

DECLARED: list = []  # (pattern, flags) of every lazy_compile made (tools/build_regex_programs.py)
COMPILED: dict = {}  # (pattern, flags) -> Pattern of every compile_regex call in this process
_PROGRAMS = None  # the table for this interpreter, {} when it is not this engine's


def _programs() -> dict:
    global _PROGRAMS
    if _PROGRAMS is None:
        try:
            import _sre
            from . import _regex_programs as T
            ok = T.ENGINE == (tuple(sys.version_info[:2]), _sre.MAGIC, _sre.CODESIZE)
            _PROGRAMS = T.PROGRAMS if ok else {}
        except Exception:  # noqa: BLE001 - a missing or damaged table only costs time
            _PROGRAMS = {}
    return _PROGRAMS


def compile_regex(pattern: str, flags: int = 0):
    """`re.compile(pattern, flags)`, from the precompiled program when there is one."""
    key = (pattern, int(flags))
    rx = COMPILED.get(key)
    if rx is not None:
        return rx
    prog = _programs().get(key)
    if prog is not None:
        import _sre
        out_flags, code, groups, groupindex, indexgroup = prog
        rx = _sre.compile(pattern, out_flags, list(code), groups, dict(groupindex), indexgroup)
    else:
        import re
        rx = re.compile(pattern, flags)
    COMPILED[key] = rx
    return rx


def escape(text: str) -> str:
    """`re.escape(text)` (the same characters escaped)."""
    return "".join("\\" + c if c in _SPECIAL_CHARS else c for c in text)


_SPECIAL_CHARS = frozenset("()[]{}?*+-|^$\\.&~# \t\n\r\v\f")  # re.escape's set (3.7+)


class LazyPattern:
    __slots__ = ("_args", "_rx", "_bind")

    def __init__(self, pattern, flags=0, bind=None):
        self._args = (pattern, int(flags))
        self._rx = None
        self._bind = bind
        DECLARED.append(self._args)

    def __getattr__(self, name):  # only for what the object itself lacks: the pattern's API
        rx = self._rx
        if rx is None:
            rx = self._rx = compile_regex(*self._args)
            if self._bind is not None:  # from now on the module global is the pattern itself
                namespace, var = self._bind
                if namespace.get(var) is self:
                    namespace[var] = rx
        return getattr(rx, name)

    def __repr__(self):
        return f"lazy_compile({self._args[0]!r}, {self._args[1]!r})"


def lazy_compile(pattern, flags=0, bind=None) -> LazyPattern:
    """`bind=(globals(), "NAME")`: on first use the compiled pattern replaces the lazy one as
    module global NAME, so hot code that looks it up pays nothing for the laziness."""
    return LazyPattern(pattern, flags, bind)
