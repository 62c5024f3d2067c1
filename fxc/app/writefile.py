"""Writing one output file the user asked for: atomically, with one-line errors.

Takes: a path and its content (bytes, text, or a function that writes a file at a path it is
given).  Gives: the file, written into a temporary file beside it and renamed over the path
(`os.replace`), so a reader never sees half a file and a failed write leaves the old file;
its folder is created first.  Any failure is an `OutputError` whose text is
``cannot write 'PATH': REASON`` (the CLI prints ``fxc: error: `` before it and exits 1).

The gallery, the report, `fxc info --graph` and `fxc render`'s error map and `--keep-targets`
write through `write_output`: it is the one place to point at a common output module.
"""

from __future__ import annotations

import errno
import os
import secrets

TYPE_CHECKING = False
if TYPE_CHECKING:
    from collections.abc import Callable


class OutputError(Exception):
    """An output file that could not be written; `str()` is ``cannot write 'PATH': REASON``."""

    def __init__(self, path: str, reason: str) -> None:
        super().__init__(path, reason)
        self.path, self.reason = path, reason

    def __str__(self) -> str:
        return f"cannot write '{self.path}': {self.reason}"


def _reason(exc: BaseException) -> str:
    if isinstance(exc, FileExistsError):  # makedirs over a file: the path runs through a file
        return os.strerror(errno.ENOTDIR)
    if isinstance(exc, OSError) and exc.strerror:
        return exc.strerror
    reason = getattr(exc, "reason", None)  # fxc.runtime.errors.ImageError: "cannot write: REASON"
    if isinstance(reason, str) and reason:
        return reason.removeprefix("cannot write: ")
    return str(exc) or type(exc).__name__


def ensure_folder(path: str) -> None:
    """Create folder `path` (and its parents) unless it exists; `OutputError` if it cannot be."""
    if not path or os.path.isdir(path):
        return
    try:
        os.makedirs(path, exist_ok=True)
    except OSError as exc:
        raise OutputError(path, _reason(exc)) from None


def write_output(path: str, content: bytes | str | Callable[[str], None]) -> None:
    """Write `content` to `path` (text as UTF-8; a callable is called with the temporary
    path, which ends in the same extension, and writes the file there)."""
    path = os.fspath(path)
    folder = os.path.dirname(path)
    try:
        ensure_folder(folder)
    except OutputError as exc:  # named by the path the user gave, as open() would
        raise OutputError(path, exc.reason) from None
    if os.path.isdir(path):
        raise OutputError(path, os.strerror(errno.EISDIR))
    base, ext = os.path.splitext(os.path.basename(path))
    tmp = os.path.join(folder, f".{base}.{secrets.token_hex(4)}.tmp{ext}")
    try:
        # O_EXCL: a fresh name; mode 0o666 so the file gets the user's umask, as open() would
        fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)
    except OSError as exc:
        raise OutputError(path, _reason(exc)) from None
    try:
        if callable(content):
            os.close(fd)
            content(tmp)
        else:
            with os.fdopen(fd, "wb") as f:
                f.write(content.encode("utf-8") if isinstance(content, str) else content)
        os.replace(tmp, path)
    except Exception as exc:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise OutputError(path, _reason(exc)) from None
