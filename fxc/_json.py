"""`json.dumps(obj, indent=N, default=str)` without importing `json` (~1.5 ms: the package
imports its decoder and compiles its regexes) and faster than its pure-Python indenting
encoder.  Same text, byte for byte (tests/test_json.py); used for manifest.json.
"""
from __future__ import annotations

try:
    from _json import encode_basestring_ascii as _encode_str  # the C function json itself uses
except ImportError:  # pragma: no cover - exotic builds
    from json.encoder import py_encode_basestring_ascii as _encode_str

_INF = float("inf")


def _float(o: float) -> str:
    if o != o:
        return "NaN"
    if o == _INF:
        return "Infinity"
    if o == -_INF:
        return "-Infinity"
    return float.__repr__(o)


def dumps(obj, indent: int = 2, default=str) -> str:
    """`json.dumps(obj, indent=indent, sort_keys=False, default=default)`."""
    parts: list[str] = []
    emit = parts.append
    step = " " * indent
    markers: dict = {}

    def enc(o, level: int) -> None:
        if isinstance(o, str):
            emit(_encode_str(o))
        elif o is None:
            emit("null")
        elif o is True:
            emit("true")
        elif o is False:
            emit("false")
        elif isinstance(o, int):
            emit(int.__repr__(o))
        elif isinstance(o, float):
            emit(_float(o))
        elif isinstance(o, (list, tuple)):
            if not o:
                emit("[]")
                return
            mid = id(o)
            if mid in markers:
                raise ValueError("Circular reference detected")
            markers[mid] = o
            inner = "\n" + step * (level + 1)
            emit("[" + inner)
            first = True
            for v in o:
                if first:
                    first = False
                else:
                    emit("," + inner)
                enc(v, level + 1)
            emit("\n" + step * level + "]")
            del markers[mid]
        elif isinstance(o, dict):
            if not o:
                emit("{}")
                return
            mid = id(o)
            if mid in markers:
                raise ValueError("Circular reference detected")
            markers[mid] = o
            inner = "\n" + step * (level + 1)
            emit("{" + inner)
            first = True
            for k, v in o.items():
                if isinstance(k, str):
                    pass
                elif isinstance(k, float):
                    k = _float(k)
                elif k is True:
                    k = "true"
                elif k is False:
                    k = "false"
                elif k is None:
                    k = "null"
                elif isinstance(k, int):
                    k = int.__repr__(k)
                else:
                    raise TypeError(f"keys must be str, int, float, bool or None, not {k.__class__.__name__}")
                if first:
                    first = False
                else:
                    emit("," + inner)
                emit(_encode_str(k) + ": ")
                enc(v, level + 1)
            emit("\n" + step * level + "}")
            del markers[mid]
        else:
            mid = id(o)
            if mid in markers:
                raise ValueError("Circular reference detected")
            markers[mid] = o
            enc(default(o), level)
            del markers[mid]

    enc(obj, 0)
    return "".join(parts)
