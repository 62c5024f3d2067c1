"""`lazy_compile`: a module-level regex compiled by `re` on first use.

Takes: a pattern string and `re` flags.  Gives: an object with the `re.Pattern` API.

`re.compile` runs `re`'s parser and code generator (in Python: 0.05-2 ms a pattern), so the
patterns that many runs never touch (error paths, rare constructs) are compiled when first
used instead of when their module is imported.  Patterns every run needs are plain
`re.compile` calls.
"""

from __future__ import annotations

import re

TYPE_CHECKING = False  # typing stays off the run-time path (~4.7 ms to import); mypy reads the block
if TYPE_CHECKING:
    from typing import Any


class LazyPattern:
    """Stands in for `re.compile(pattern, flags)` until the first attribute lookup compiles it."""

    __slots__ = ("pattern", "flags", "_rx", "_bind")

    def __init__(self, pattern: str, flags: int = 0, bind: tuple[dict, str] | None = None) -> None:
        self.pattern = pattern
        self.flags = int(flags)
        self._rx: re.Pattern[str] | None = None
        self._bind = bind

    def __getattr__(self, name: str) -> Any:  # only for what the object itself lacks: the pattern's API
        rx = self._rx
        if rx is None:
            rx = self._rx = re.compile(self.pattern, self.flags)
            if self._bind is not None:  # from now on the module global is the pattern itself
                namespace, var = self._bind
                if namespace.get(var) is self:
                    namespace[var] = rx
        return getattr(rx, name)

    def __repr__(self) -> str:
        return f"lazy_compile({self.pattern!r}, {self.flags!r})"


def lazy_compile(pattern: str, flags: int = 0, bind: tuple[dict, str] | None = None) -> Any:
    """`re.compile(pattern, flags)`, deferred to first use.  `bind=(globals(), "NAME")`: on first
    use the compiled pattern replaces the lazy one as module global NAME, so hot code that looks
    it up pays nothing for the laziness.  (Typed `Any`: callers use it as an `re.Pattern`.)"""
    return LazyPattern(pattern, flags, bind)
