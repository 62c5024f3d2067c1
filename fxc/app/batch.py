"""Many effect files in one `fxc check` / `fxc compile` / `fxc render`: the inputs, the jobs
the pool runs, the summary line.

Takes: the FILE arguments (files and folders), the parsed options.  Gives: the list of
inputs (a folder stands for its `.fx` files, recursively, sorted: `.fxh` includes and hidden
folders are not inputs of their own), each with the name its outputs take (the file's stem,
or its path inside the folder it was found in, without `.fx`); the job functions, which run
in a worker process (fxc.app.pool) or in this one and return their output as text, printed
by the caller in input order exactly as a one-file run prints it; and the summary line
(`check: 130 files, 120 clean, 7 with warnings, 3 with errors`).

A job never prints: the caller does, so output of jobs that ran at the same time never
interleaves, and `-j 1` and `-j N` print the same bytes.  Colour is decided by the caller
(its stderr is the terminal, not the worker's) and passed in.
"""

from __future__ import annotations

import os
import re

TYPE_CHECKING = False
if TYPE_CHECKING:
    from typing import Any


class Input:
    """One effect file of a batch: `path` as it is opened, `name` the stem its outputs take
    ('/'-separated: 'presets/Red/x' for effects/presets/Red/x.fx found in `effects/`), and
    whether it came from a folder."""

    __slots__ = ("path", "name", "from_folder")

    def __init__(self, path: str, name: str, from_folder: bool):
        self.path, self.name, self.from_folder = path, name, from_folder

    def __repr__(self) -> str:
        return f"Input({self.path!r}, {self.name!r})"


def folder_effects(folder: str) -> list[str]:
    """The `.fx` files under `folder`, recursively, as '/'-separated paths relative to it,
    sorted (by the path, case-insensitively, then exactly); hidden folders and files skipped,
    symlinked folders not followed (no cycles)."""
    out = []
    for here, dirs, names in os.walk(folder):
        dirs[:] = sorted(d for d in dirs if not d.startswith("."))
        rel = os.path.relpath(here, folder)
        for n in names:
            if n.lower().endswith(".fx") and not n.startswith(".") and os.path.isfile(os.path.join(here, n)):
                out.append(n if rel == "." else f"{rel.replace(os.sep, '/')}/{n}")
    return sorted(out, key=lambda p: (p.lower(), p))


def expand(args: list[str]) -> tuple[list[Input], list[str]]:
    """The inputs the FILE arguments name, in order (a folder's files where the folder is), and
    the folders that hold no `.fx` file.  A path that is not a folder stays as given (the front
    end says if it is missing), and so does a folder named like an effect (`x.fx/`): whoever
    names it means a file, and hears the front end's located X1507 "is a directory"."""
    inputs: list[Input] = []
    empty: list[str] = []
    for a in args:
        if os.path.isdir(a) and not a.rstrip("/" + os.sep).lower().endswith(".fx"):
            found = folder_effects(a)
            if not found:
                empty.append(a)
            for rel in found:
                inputs.append(Input(os.path.join(a, *rel.split("/")), rel[: -len(".fx")], True))
        else:
            inputs.append(Input(a, os.path.splitext(os.path.basename(a))[0], False))
    return inputs, empty


def is_batch(args: list[str]) -> bool:
    """More than one FILE, or a folder: outputs then go into `-o DIR` by name."""
    return len(args) != 1 or (os.path.isdir(args[0]) and not args[0].rstrip("/" + os.sep).lower().endswith(".fx"))


# ----------------------------------------------------------------------------- the summary
CLEAN, WARNINGS, ERRORS = "clean", "warnings", "errors"
_ANSI = re.compile(r"\x1b\[[0-9;]*m")
_WARNING = re.compile(r"(?m)^\S[^\n]*?: warning( [A-Z]+[0-9]+)?: ")


def outcome(rc: int, diagnostics_text: str) -> str:
    """CLEAN, WARNINGS or ERRORS of a job from its exit status and the diagnostics it printed
    (a located `warning` line among them)."""
    if rc:
        return ERRORS
    return WARNINGS if _WARNING.search(_ANSI.sub("", diagnostics_text)) else CLEAN


def summary(label: str, outcomes: list[str]) -> str:
    """`check: 130 files, 120 clean, 7 with warnings, 3 with errors` (every count shown)."""
    n = len(outcomes)
    counts = {k: outcomes.count(k) for k in (CLEAN, WARNINGS, ERRORS)}
    return (
        f"{label}: {n} file{'s' if n != 1 else ''}, {counts[CLEAN]} clean, "
        f"{counts[WARNINGS]} with warnings, {counts[ERRORS]} with errors"
    )


def failure_text(label: str, path: str, exc: BaseException) -> str:
    """The one diagnostic line of a job that raised or whose worker died (never a traceback)."""
    from .pool import WorkerDied

    if isinstance(exc, WorkerDied):
        return f"{path}: error FX9999: {label}: {exc}"
    return f"{path}: error FX9999: internal error: {type(exc).__name__}: {exc} (FXC_DEBUG=1 -j 1 shows the traceback)"


# ----------------------------------------------------------------------------- the jobs
def check_job(task: tuple[str, dict]) -> tuple[str, bool, bool]:
    """`fxc check` of one file: (diagnostics text, has errors, has warnings)."""
    from ..effect.load import run_frontend

    path, o = task
    r = run_frontend(
        path,
        defines=o["defines"],
        include_dirs=o["include_dirs"],
        root=o["root"],
        max_source_bytes=o["max_source_bytes"],
        fx_profile=o["fx_profile"],
    )
    text = r.diagnostics.render(caret=o["caret"], color=o["color"])
    return text, r.diagnostics.has_errors, bool(r.diagnostics.warnings)


def captured(fn, *a: Any) -> tuple[int, str, str, tuple[str, str] | None]:
    """(fn(*a), what it printed to stdout, to stderr, the (path, reason) of an `OutputError`
    it raised or None): a job's output, kept for the caller, which raises the OutputError
    again (an output that cannot be written stops the command, as with one file)."""
    import contextlib
    import io

    from .outputs import OutputError

    out, err = io.StringIO(), io.StringIO()
    stop = None
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            rc = fn(*a)
        except OutputError as exc:
            rc, stop = 1, (exc.path, exc.reason)
    return rc, out.getvalue(), err.getvalue(), stop


def compile_job(task: tuple[Any, str, str, str, bool]) -> tuple[int, str, str, tuple[str, str] | None]:
    """`fxc compile` of one file into its folder: `captured`'s (status, stdout, stderr, stop)."""
    import sys

    from .cli import _compile_one

    args, path, out, target, color = task
    return captured(lambda: _compile_one(args, path, out, target, color, sys.stderr))


def render_job(args) -> tuple[int, str, str, tuple[str, str] | None]:
    """`fxc render` of one file (`args.file`, its outputs set): `captured`'s (status, stdout,
    stderr, stop).  Each worker process makes its own headless context (the Runtime's, per
    render)."""
    from .cli import render_one

    return captured(render_one, args)


def options(args) -> dict:
    """The front-end options of `fxc check` as a job takes them (plain values: they pickle)."""
    from .cli import _use_color

    return {
        "defines": list(args.defines),
        "include_dirs": list(args.include_dirs),
        "root": args.root,
        "max_source_bytes": args.max_source_bytes,
        "fx_profile": args.fx_profile,
        "caret": not args.no_caret,
        "color": _use_color(args),
    }
