"""The `fxc compile` cache: a repeat compile of an unchanged effect costs milliseconds.

Takes: the compile's options and the effect's main file.  Gives: the outputs of an earlier
identical compile (file names relative to the output folder, their bytes, and what was printed),
or None.

Where it lives: `$FXC_CACHE_DIR`, else `$XDG_CACHE_HOME/fxc`, else `~/.cache/fxc`.  It is the
only place `fxc compile` writes besides the output folder the user gave.  Off with
`--no-cache` or `FXC_NO_CACHE=1`; an unwritable or missing-and-uncreatable folder silently
means no cache.

Key.  `key()` hashes the cache format, fxc's version *and* a fingerprint of its own source
files (name, size, mtime of every module; so an edited checkout never reuses old outputs),
the working folder, the file argument as given, target, technique, `-D` / `-I` in order and
the flags that change what is printed.  The entry stored under that key records every source
file the preprocessor read (the main file and each include, by the path it resolved to) with a
hash of its bytes; a lookup re-reads and re-hashes those files, and any difference is a miss.
So preprocessing is skipped on a hit.  Not noticed: a *new* file that would now shadow an
include already resolved elsewhere in the search path (touching the main file, or
`--no-cache`, recompiles).

Safety.  An entry is `MAGIC + blake2b(payload) + payload` (payload: marshal of plain data); a
truncated or garbled entry fails the checksum, is ignored and rewritten by the compile that
follows.  Writers write a temporary file in the cache folder and `os.replace` it into place,
so concurrent compiles of the same effect never see a half-written entry.  Only successful
compiles are stored.

Trust.  The checksum is not a signature: whoever can write the folder can forge an entry.  So
the folder is made 0700 (entries 0600), and one owned by another user or writable by group or
others is not used at all (warning FX9001, once; ccache and pip do the same).  An entry stores
output *names* relative to `-o`; one naming anything else (an absolute path, a `..`, a name
that resolves outside `-o` through a symlink) is corrupt: warning FX9001, recompiled.  The
source files an entry depends on are re-read with `fxc.source.read_source_file` (regular
files only: a forged entry naming a FIFO or /dev/zero cannot make a lookup hang).
"""

from __future__ import annotations

import marshal
import os
import sys


def blake2b(*args, **kwargs):
    """`hashlib.blake2b`, imported on first use (a compile with the cache off never needs it)."""
    from hashlib import blake2b as b

    return b(*args, **kwargs)


FORMAT = b"fxc-cache-1\n"
_MAGIC = b"FXCC1\n"
_SUM = 32  # blake2b digest size


def cache_dir() -> str | None:
    """The cache folder (created 0700 when missing), or None when the cache is off
    (`FXC_NO_CACHE=1`), cannot be made, or is not private (FX9001, `_private`)."""
    d = _configured_dir()
    return d if d is not None and _private(d) else None


def _configured_dir() -> str | None:
    env = os.environ
    if env.get("FXC_NO_CACHE", "") not in ("", "0"):
        return None
    d = env.get("FXC_CACHE_DIR")
    if d:
        return d
    x = env.get("XDG_CACHE_HOME")
    if x:
        return os.path.join(x, "fxc")
    return os.path.join(os.path.expanduser("~"), ".cache", "fxc")


_WARNED: set[str] = set()


def _warn(message: str) -> None:
    """An unlocated warning FX9001 on stderr, once per process and message."""
    if message not in _WARNED:
        _WARNED.add(message)
        print(f"fxc: warning FX9001: {message}", file=sys.stderr)


def _private(d: str) -> bool:
    """Make `d` (0700) if missing; is it a folder only this user can write?  A folder owned by
    someone else, or writable by group or others, could hold forged entries: it is ignored
    with a warning.  One that cannot be made or read means no cache, silently."""
    try:
        os.makedirs(d, mode=0o700, exist_ok=True)
        st = os.stat(d)
    except (OSError, ValueError):
        return False
    import stat

    if not stat.S_ISDIR(st.st_mode):
        return False
    why = None
    if hasattr(os, "geteuid") and st.st_uid != os.geteuid():
        why = f"it is owned by another user (uid {st.st_uid})"
    elif os.name == "posix" and st.st_mode & 0o022:
        why = f"it is writable by group or others (mode {stat.S_IMODE(st.st_mode):04o})"
    if why:
        _warn(f"compile cache folder '{d}' not used: {why}; make it yours with mode 0700, or set FXC_CACHE_DIR")
        return False
    return True


def output_names_ok(out_dir: str | None, outputs) -> bool:
    """Are `outputs` (name, bytes) pairs whose names stay inside the output folder?  Each name is
    relative (not absolute, no drive), its components neither empty, `.` nor `..`, and, with
    `out_dir`, it resolves (symlinks followed) inside `out_dir`."""
    from ..source import inside_folders, real_folder

    real_out = real_folder(out_dir) if out_dir is not None else None
    for item in outputs:
        if not (isinstance(item, tuple) and len(item) == 2 and isinstance(item[1], bytes)):
            return False
        rel = item[0]
        if not isinstance(rel, str) or not rel or "\0" in rel or "\\" in rel or ":" in rel:
            return False
        if os.path.isabs(rel) or any(part in ("", ".", "..") for part in rel.split("/")):
            return False
        if out_dir is not None and real_out is not None and not inside_folders(os.path.join(out_dir, rel), [real_out]):
            return False
    return True


_FINGERPRINT: bytes | None = None


def _fingerprint() -> bytes:
    """fxc's version plus (name, size, mtime) of every module and table file of the package."""
    global _FINGERPRINT
    if _FINGERPRINT is None:
        from .. import __version__

        here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))  # .../fxc
        parts = [__version__, sys.version]
        for sub in ("", "front", "front/syntax", "sema", "effect", "ir", "back"):  # the compile path
            d = os.path.join(here, sub) if sub else here
            try:
                with os.scandir(d) as it:
                    for e in sorted(it, key=lambda e: e.name):
                        if e.name.endswith((".py", ".tables", ".marshal")) and e.is_file():
                            st = e.stat()
                            parts.append(f"{sub}/{e.name}:{st.st_size}:{st.st_mtime_ns}")
            except OSError:
                parts.append(f"{sub}:?")
        _FINGERPRINT = "\n".join(parts).encode("utf-8", "surrogateescape")
    return _FINGERPRINT


def key(file: str, options: tuple) -> str:
    """The hex key of one compile: `file` as given, `options` a tuple of plain values."""
    h = blake2b(digest_size=20)
    h.update(FORMAT)
    h.update(_fingerprint())
    try:
        cwd = os.getcwd()
    except OSError:
        cwd = "?"
    h.update(repr((cwd, file, options)).encode("utf-8", "surrogateescape"))
    return h.hexdigest()


def _digest(data: bytes) -> bytes:
    return blake2b(data, digest_size=_SUM).digest()


def _entry_path(d: str, k: str) -> str:
    return os.path.join(d, k[:2], k[2:] + ".fxcc")


def lookup(d: str | None, k: str, out_dir: str | None = None):
    """The stored result (dict with "outputs", "stdout", "stderr") when the entry is intact,
    every source file it depends on is unchanged and every output name stays inside `out_dir`
    (`output_names_ok`; else FX9001: corrupt), else None."""
    if d is None:
        return None
    try:
        with open(_entry_path(d, k), "rb") as f:
            data = f.read()
    except (OSError, ValueError):
        return None
    n = len(_MAGIC)
    if len(data) < n + _SUM or data[:n] != _MAGIC or _digest(data[n + _SUM :]) != data[n : n + _SUM]:
        return None  # truncated / garbled: ignore (the compile that follows rewrites it)
    try:
        entry = marshal.loads(data[n + _SUM :])
        from ..source import read_source_file

        outputs = entry["outputs"]
        entry["stdout"], entry["stderr"]  # noqa: B018 - shape check
        if not output_names_ok(out_dir, outputs):
            _warn(
                f"compile cache entry '{_entry_path(d, k)}' is corrupt (names a file outside the output folder); "
                "recompiling"
            )
            return None
        for path, h in entry["deps"]:
            if _digest(read_source_file(path, None)) != h:
                return None
    except Exception:  # noqa: BLE001 - anything odd is a miss
        return None
    return entry


def dependencies(unit) -> list | None:
    """[(path, hash of bytes)] of every file the preprocessor read, or None when one of them no
    longer holds the text that was compiled (changed meanwhile, or an encoding we do not
    re-check): such a compile is not stored."""
    out = []
    seen = set()
    for sf in getattr(unit, "files", None) or ():
        path = sf.path
        if path in seen or path.startswith("<"):
            continue
        seen.add(path)
        from ..source import decode_source, read_source_file

        try:
            data = read_source_file(path, None)
        except (OSError, ValueError):
            return None

        text = decode_source(data)[0]
        if text != sf.text:
            return None
        out.append((path, _digest(data)))
    return out or None


def store(d: str | None, k: str, deps: list | None, outputs: list, stdout: str | None, stderr: str) -> bool:
    """Write an entry (temp file + os.replace); False, silently, when the folder is unusable."""
    if d is None or deps is None:
        return False
    payload = marshal.dumps(
        {
            "deps": [tuple(x) for x in deps],
            "outputs": [(str(p), bytes(b)) for p, b in outputs],
            "stdout": stdout,
            "stderr": stderr,
        }
    )
    data = _MAGIC + _digest(payload) + payload
    final = _entry_path(d, k)
    tmp = None
    try:
        os.makedirs(os.path.dirname(final), mode=0o700, exist_ok=True)
        tmp = f"{final}.{os.getpid()}.{os.urandom(4).hex()}.tmp"
        fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
        try:
            view = memoryview(data)
            while view:
                view = view[os.write(fd, view) :]
        finally:
            os.close(fd)
        os.replace(tmp, final)
        return True
    except OSError:
        if tmp is not None:
            try:
                os.unlink(tmp)
            except OSError:
                pass
        return False


def write_files(out_dir: str, outputs: list) -> bool:
    """Write cached outputs (relative path, bytes) under `out_dir` as a compile writes them
    (`outputs.write_tree`); False, writing nothing, when a name would leave `out_dir`
    (`lookup` checked them: checked again, symlinks too, just before writing)."""
    if not output_names_ok(out_dir, outputs):
        return False
    from .outputs import write_tree

    write_tree(out_dir, [(rel, data) for rel, data in outputs], last="manifest.json")
    return True
