"""A deterministic, indented text dump of the AST (for snapshot tests and `fxc info --ast`).

Takes: any AST node.  Gives: one line per node, `ClassName field=value ...`, children
indented below, and the checker's type after `::` on expressions that have one.
"""

from __future__ import annotations

from . import ast as A

_SKIP = {"span", "resolved", "symbol", "target", "swizzle", "parts", "callee_span", "entry_span", "name_span", "text"}


def dump(node, indent: int = 0) -> str:
    out: list[str] = []
    _dump(node, indent, out, "")
    return "\n".join(out) + "\n"


def _is_leaf(v) -> bool:
    return not isinstance(v, (A.Node, list, tuple)) or (
        isinstance(v, (list, tuple)) and all(not isinstance(x, (A.Node, list, tuple)) for x in v)
    )


def _dump(n, ind: int, out: list[str], label: str):
    pad = "  " * ind + (f"{label}: " if label else "")
    if isinstance(n, A.TypeRef):
        out.append(pad + _typeref(n))
        return
    if not isinstance(n, A.Node):
        out.append(pad + repr(n))
        return
    head = [type(n).__name__]
    kids = []
    for k in n._fields:
        if k in _SKIP or (k == "type" and isinstance(n, A.Expr)):
            continue
        v = getattr(n, k)
        if v is None or v == [] or v == ():
            continue
        if isinstance(v, A.TypeRef):
            head.append(f"{k}={_typeref(v)}")
        elif _is_leaf(v):
            head.append(f"{k}={v!r}")
        else:
            kids.append((k, v))
    t = getattr(n, "type", None)
    if isinstance(n, A.Expr) and t is not None:
        head.append(f":: {t.name()}")
    out.append(pad + " ".join(head))
    for k, v in kids:
        if isinstance(v, (list, tuple)):
            out.append("  " * (ind + 1) + f"{k}:")
            for x in v:
                if isinstance(x, tuple):  # Typedef names (name, dims)
                    out.append("  " * (ind + 2) + repr(x[0]))
                    for d in x[1]:
                        _dump(d, ind + 3, out, "dim")
                else:
                    _dump(x, ind + 2, out, "")
        else:
            _dump(v, ind + 1, out, k)


def _typeref(t: A.TypeRef) -> str:
    if not t.args:
        return t.name
    args = ",".join(_typeref(a) if isinstance(a, A.TypeRef) else str(a) for a in t.args)
    return f"{t.name}<{args}>"
