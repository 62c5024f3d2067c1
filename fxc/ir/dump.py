"""A stable text dump of a `PassModule` (the IR snapshots in tests/out/ir/).

Takes: a PassModule.  Gives: text, one node per line, children indented below their parent,
attributes as `name=value` (types by their HLSL spelling, variables as `name:storage`,
functions by name, intrinsics by their chosen signature); spans and checker records are left
out, so the dump depends on the code alone and is deterministic.
"""

from __future__ import annotations

from typing import Any

from .. import types as T
from ..sema.check import FunctionSymbol
from ..sema.intrinsics import Resolution
from . import nodes as N

_SKIP = {"span", "reach", "tech", "pass_model", "symbol", "entry"}


def _fmt(v: Any) -> str:
    if isinstance(v, N.Var):
        return f"{v.name}:{v.storage}"
    if isinstance(v, N.Function):
        return v.name
    if isinstance(v, N.IOLeaf):
        return f"{v.key}@{v.param}{''.join(f'.{p}' if isinstance(p, str) else f'[{p}]' for p in v.path)}"
    if isinstance(v, T.Type):
        return v.name()
    if isinstance(v, T.Field):
        return v.name
    if isinstance(v, dict):
        return "{" + ", ".join(f"{k}: {_fmt(v[k])}" for k in sorted(v)) + "}"
    if isinstance(v, (list, tuple)):
        return "(" + ", ".join(_fmt(x) for x in v) + ")"
    if isinstance(v, Resolution):
        return str(v.signature)
    if isinstance(v, FunctionSymbol):
        return v.name
    if isinstance(v, float):
        return repr(v)
    return str(v) if not isinstance(v, str) else repr(v) if v == "" or " " in v else v


def dump(node: N.Node) -> str:
    out: list[str] = []
    _dump(node, 0, out, None)
    return "\n".join(out) + "\n"


def _dump(node: N.Node, depth: int, out: list[str], label: str | None) -> None:
    attrs = []
    for name in node.attr_fields:
        if name in _SKIP:
            continue
        v = getattr(node, name)
        if v is None or v == () or v == [] or v == {} or v is False:
            continue
        attrs.append(f"{name}={_fmt(v)}")
    pad = "  " * depth
    out.append(f"{pad}{label + ': ' if label else ''}{type(node).__name__}" + (" " + " ".join(attrs) if attrs else ""))
    for name in node.child_fields:
        v = getattr(node, name)
        if isinstance(v, list):
            for item in v:
                _dump(item, depth + 1, out, name)
        elif v is not None:
            _dump(v, depth + 1, out, name)
