"""The runtime's errors.

Takes: nothing (this module imports no other runtime module, so the file readers (`images`,
`dds`) and the executor share it without importing each other).  Gives: `ImageError`, a texture
or output file that cannot be read or written, and `runtime_error`, the unlocated `FxError` of
one runtime diagnostic (FX4xxx: a bad argument, a GL limit, a context that cannot be made).
"""

from __future__ import annotations

import os

from ..diagnostics import Diagnostic, FxError


class ImageError(Exception):
    """A texture or output file that cannot be read or written; str() is "path: reason"."""

    def __init__(self, path, reason: str):
        self.path = os.fspath(path) if isinstance(path, os.PathLike) else str(path)
        self.reason = reason
        super().__init__(f"{self.path}: {reason}")


def runtime_error(code: str, message: str) -> FxError:
    return FxError([Diagnostic("error", code, message, None)])


class ArgumentError(FxError, ValueError):
    """A bad value given to the API: a ValueError carrying its diagnostic."""


def argument_error(code: str, message: str) -> ArgumentError:
    return ArgumentError([Diagnostic("error", code, message, None)])
