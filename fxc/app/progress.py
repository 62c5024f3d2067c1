"""A progress line for long batch work on a terminal (`fxc gallery`, `fxc report`, `fxc
compile` / `fxc check` of several files).

Takes: the number of items, then each item's name as work on it starts, and the text the
command prints meanwhile.  Gives: one line on the terminal, redrawn in place
(`\\r` + erase-line), like

    gallery [########------------]  27/64 blur.fx Repeated torus  5.2 s, ~7 s left

cleared at the end; lines written through it (diagnostics, failures) appear above it.
`progress_for` gives one only when the stream is a terminal (and TERM is not "dumb"): in a
pipe, a log file or CI the commands print their per-item lines as before.  The line is
redrawn when an item starts (no thread: the elapsed time moves item by item).
"""

from __future__ import annotations

import os
import sys
import time

TYPE_CHECKING = False
if TYPE_CHECKING:
    from typing import TextIO

BAR = 20  # characters of the bar itself


def is_terminal(stream) -> bool:
    try:
        return bool(stream.isatty()) and os.environ.get("TERM") != "dumb"
    except (AttributeError, ValueError):
        return False


def terminal_columns(stream) -> int:
    """COLUMNS, else the width of the terminal `stream` writes to, else 80 (the rule of
    `shutil.get_terminal_size()`, without importing shutil: see fxc/app/cli.py)."""
    try:
        columns = int(os.environ["COLUMNS"])
    except (KeyError, ValueError):
        columns = 0
    if columns <= 0:
        try:
            columns = os.get_terminal_size(stream.fileno()).columns
        except (AttributeError, ValueError, OSError):
            columns = 0
    return columns or 80


class Progress:
    """The line; file-like (`write`, `flush`), so `print(text, file=progress)` puts `text`
    above it."""

    def __init__(self, total: int, stream: TextIO | None = None, label: str = ""):
        self.total = max(0, int(total))
        self.stream = stream if stream is not None else sys.stderr
        self.label = label
        self.done = 0
        self.item = ""
        self.start = time.monotonic()
        self._pending = ""  # text written without its newline yet
        self._shown = False

    def _columns(self) -> int:
        return terminal_columns(self.stream)

    def line(self) -> str:
        """The progress line as it is drawn now (without the carriage return)."""
        n = self.total
        filled = BAR * self.done // n if n else BAR
        elapsed = time.monotonic() - self.start
        left = ""
        if 0 < self.done < n:
            left = f", ~{elapsed / self.done * (n - self.done):.0f} s left"
        width = len(str(n))
        head = (self.label + " " if self.label else "") + f"[{'#' * filled}{'-' * (BAR - filled)}] "
        head += f"{self.done + (1 if self.item and self.done < n else 0):>{width}}/{n}"
        tail = f"  {elapsed:.1f} s{left}"
        room = self._columns() - 1 - len(head) - len(tail) - 1  # the last column stays free: no wrap
        item = self.item if len(self.item) <= room else self.item[: max(0, room - 3)] + "..."
        return f"{head} {item}{tail}" if room > 3 else head + tail

    def _draw(self) -> None:
        self.stream.write("\r\x1b[K" + self.line())
        self.stream.flush()
        self._shown = True

    def _clear(self) -> None:
        if self._shown:
            self.stream.write("\r\x1b[K")
            self._shown = False

    def update(self, k: int, total: int, item: str) -> None:
        """Work on item `k` of `total` (1-based) starts: the callback form the batch loops call."""
        self.total = total
        self.done = max(0, k - 1)
        self.item = item
        self._draw()

    def write(self, text: str) -> int:
        self._pending += text
        if "\n" in self._pending:
            lines, _, self._pending = self._pending.rpartition("\n")
            shown = self._shown
            self._clear()
            self.stream.write(lines + "\n")
            if shown:
                self._draw()
        return len(text)

    def flush(self) -> None:
        self.stream.flush()

    def close(self) -> None:
        """Clear the line (what was written without a newline is written out)."""
        if self._pending:
            self._clear()
            self.stream.write(self._pending + "\n")
            self._pending = ""
        self._clear()
        self.stream.flush()

    def __enter__(self) -> Progress:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def progress_for(total: int, stream: TextIO | None = None, label: str = "") -> Progress | None:
    """A `Progress` on `stream` (default stderr) when it is a terminal and there is more than
    one item, else None (the caller prints its per-item lines)."""
    stream = stream if stream is not None else sys.stderr
    if total < 2 or not is_terminal(stream):
        return None
    return Progress(total, stream, label)
