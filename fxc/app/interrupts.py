"""SIGINT and SIGTERM on the command line: stop soon, leave no partial output, exit 130 / 143.

Takes: the signals, while `handling()` is active (fxc's `main`).  Gives: `Interrupted`, raised
in the main thread, which `main` prints as `fxc: interrupted` and turns into exit status 128 +
the signal number (130 SIGINT, 143 SIGTERM).

Where it is raised: at once (as Python raises KeyboardInterrupt) outside a `deferred()` block;
inside one - around each `Runtime.render` - only where the runtime calls `check`, which it does
at every pass boundary (`Runtime.stop_check`, before each draw and each ScriptExternal), so a
render stops between two GL draws, never inside one, and at the latest when the block ends.
`Interrupted` is a BaseException, as KeyboardInterrupt: `except Exception` handlers (a gallery
going on after a failed render) let it through, and the output writers' cleanup
(fxc/app/outputs.py) removes their temporaries on the way out.  A second signal while the first
is handled is ignored, so that the cleanup itself is not cut short.
"""

from __future__ import annotations

import signal

TYPE_CHECKING = False
if TYPE_CHECKING:
    from typing import Any

SIGNALS = (signal.SIGINT, signal.SIGTERM)


class Interrupted(BaseException):
    """SIGINT or SIGTERM arrived; `exit_code` is 128 + the signal number."""

    def __init__(self, signum: int):
        self.signum = signum
        super().__init__(signum)

    @property
    def exit_code(self) -> int:
        return 128 + self.signum


_pending = 0  # the signal received, 0 when none
_raised = False  # Interrupted has been raised: later signals change nothing
_depth = 0  # deferred() blocks open


def _handler(signum: int, frame: Any) -> None:
    global _pending
    if _pending:
        return
    _pending = signum
    if _depth == 0:
        check()


def check() -> None:
    """Raise `Interrupted` once a signal has arrived (the runtime's pass boundaries call it)."""
    global _raised
    if _pending and not _raised:
        _raised = True
        raise Interrupted(_pending)


class deferred:
    """`with deferred(): rt.render(...)`: a signal inside the block is raised where `check`
    is called (a pass boundary), or at the end of the block."""

    def __enter__(self) -> None:
        global _depth
        _depth += 1

    def __exit__(self, kind, exc, tb) -> None:
        global _depth
        _depth -= 1
        if exc is None and _depth == 0:
            check()


class handling:
    """`with handling(): ...`: SIGINT and SIGTERM raise `Interrupted` (as above) inside the
    block; the previous handlers come back after it.  Only the main thread can take signals:
    elsewhere the block changes nothing."""

    def __init__(self) -> None:
        self.previous: list = []

    def __enter__(self) -> handling:
        global _pending, _raised, _depth
        _pending, _raised, _depth = 0, False, 0
        try:
            self.previous = [(s, signal.signal(s, _handler)) for s in SIGNALS]
        except ValueError:  # not the main thread
            self.previous = []
        return self

    def __exit__(self, kind, exc, tb) -> None:
        for s, h in self.previous:
            signal.signal(s, h)
