"""`lazy_compile(pattern, flags)`: a module-level regex compiled on first use.

Compiling a regex costs 0.05-0.7 ms (the `re` compiler is Python); a pattern that many runs
never use (error paths, rare constructs, the preprocessor's tokenizer for a file without
directives or macros) should not cost every `fxc` start that much.  The
object forwards every attribute (`match`, `sub`, `pattern`, ...) to the compiled pattern.
"""
from __future__ import annotations


class LazyPattern:
    __slots__ = ("_args", "_rx", "_bind")

    def __init__(self, pattern, flags=0, bind=None):
        self._args = (pattern, flags)
        self._rx = None
        self._bind = bind

    def __getattr__(self, name):  # only for what the object itself lacks: the pattern's API
        rx = self._rx
        if rx is None:
            import re
            rx = self._rx = re.compile(*self._args)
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
