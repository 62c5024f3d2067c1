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
    """The cache folder, or None when the cache is off (`FXC_NO_CACHE=1`)."""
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


def lookup(d: str | None, k: str):
    """The stored result (dict with "outputs", "stdout", "stderr") when the entry is intact
    and every source file it depends on is unchanged, else None."""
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
        deps = entry["deps"]
        for path, h in deps:
            with open(path, "rb") as f:
                if _digest(f.read()) != h:
                    return None
        entry["outputs"], entry["stdout"], entry["stderr"]  # noqa: B018 - shape check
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
        try:
            with open(path, "rb") as f:
                data = f.read()
        except (OSError, ValueError):
            return None
        from ..source import decode_source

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
        os.makedirs(os.path.dirname(final), exist_ok=True)
        tmp = f"{final}.{os.getpid()}.{os.urandom(4).hex()}.tmp"
        fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o644)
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


def write_files(out_dir: str, outputs: list) -> None:
    """Write cached outputs (relative path, bytes) under `out_dir` as a compile writes them
    (`outputs.write_tree`; a name leaving `out_dir` is refused)."""
    from .outputs import write_tree

    write_tree(out_dir, [(rel, data) for rel, data in outputs], last="manifest.json")
