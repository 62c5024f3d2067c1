"""Write fxc's node and record classes from their specs (pycparser's _c_ast.cfg approach).

    python tools/build_nodes.py           # rewrite every generated file / block
    python tools/build_nodes.py --check   # exit 1 when any of them is not what its spec gives

Why generated and not `@dataclass`: a stdlib dataclass builds its methods with exec() when the
class is created, ~0.5 ms a class at import (the compile path had ~110: fxc.front.syntax.ast alone
took 37 ms to import, 2 ms now), and importing `dataclasses` pulls in inspect/ast/dis/tokenize/
copy.  The generated code is checked in, so nothing is generated at run time and a reader sees
ordinary Python.

Three outputs, one spec language (one line per class, `Name(Base): field, field, ...`; a line
ending in `,` goes on on the next):

* fxc/ir/nodes.cfg -> fxc/ir/nodes.py, the lowered IR.  Fields `name: Type`; `name*` a child
  node, `name**` a list of child nodes, `name*?` an optional child (see nodes.cfg).
* fxc/front/syntax/ast.cfg -> fxc/front/syntax/ast.py, the syntax tree (its `%% head` / `%% tail`
  sections are copied around the classes).  Fields may also have a default (`= value`; `[]`,
  `{}`, `set()` give a fresh one per instance) and words before the name: `meta` (left out of
  `==`, hash and repr: spans, checker annotations), `kw` (keyword-only, after the positional
  fields), `slot` (a scratch slot starting with `_`, not a field: no constructor argument).
* records: a `# record[ frozen][ noeq]: fields` comment (continued on `#   ` lines) inside a
  hand-written class of a module under fxc/; the generator rewrites what follows it down
  to `# end record`, so the class keeps its docstring and methods where they are.  The class
  must name its fxc.records base last: `FrozenRecord` for `frozen`, `IdentityRecord` for
  `noeq` (both: `IdentityRecord, FrozenRecord`), else `Record`.  Field words as for the AST,
  plus `nocmp` (left out of `==` and hash, kept in repr).

What is generated per class is its `__slots__` (its own fields), `_meta` / `_nocmp` and an
`__init__` (positional fields, then keyword-only ones; one tuple assignment, from which mypy
reads the attribute types).  `==` (same class only, else NotImplemented), hash (frozen: by
value; mutable with `==`: unhashable; noeq: identity), repr `Name(field=value, ...)` and the
field tuples (`_fields`, what `dataclasses.fields()` gave; `_compared`; `_shown`) are
fxc/records.py's, once for every class: the dataclass behaviour, without per-class code.
"""
from __future__ import annotations

import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
IR_CFG = ROOT / "fxc" / "ir" / "nodes.cfg"
IR_OUT = ROOT / "fxc" / "ir" / "nodes.py"
AST_CFG = ROOT / "fxc" / "front" / "syntax" / "ast.cfg"
AST_OUT = ROOT / "fxc" / "front" / "syntax" / "ast.py"
# the `# record` blocks are found by scanning fxc/ (so moving a module needs no edit here)
PACKAGE = ROOT / "fxc"

_FRESH = {"[]": "[]", "{}": "{}", "set()": "set()"}  # defaults made fresh per instance


# ----------------------------------------------------------------------------- the spec language
class Field:
    def __init__(self, name: str, kind: str, type: str, default: str | None, words: set[str]):
        self.name, self.kind, self.type, self.default = name, kind, type, default  # kind: attr child opt list
        self.compare = not words & {"meta", "nocmp"}
        self.repr = "meta" not in words
        self.kw = "kw" in words
        self.slot_only = "slot" in words


class Spec:
    def __init__(self, name: str, base: str | None, fields: list[Field], flags: frozenset = frozenset()):
        self.name, self.base, self.fields, self.flags = name, base, fields, flags

    @property
    def ir_fields(self) -> list[tuple[str, str, str]]:
        return [(f.name, f.kind, f.type) for f in self.fields]


def _split_top(text: str, sep: str = ",") -> list[str]:
    """`text` split at `sep` outside brackets and quotes."""
    parts, depth, quote, cur = [], 0, "", []
    for ch in text:
        if quote:
            quote = "" if ch == quote else quote
        elif ch in "'\"":
            quote = ch
        elif ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
        elif ch == sep and depth == 0:
            parts.append("".join(cur))
            cur = []
            continue
        cur.append(ch)
    parts.append("".join(cur))
    return [p.strip() for p in parts if p.strip()]


def parse_fields(text: str) -> list[Field]:
    fields = []
    for part in _split_top(text):
        head, _, rest = part.partition(":")
        *words, fname = head.split()
        ftype, eq, default = (s.strip() for s in rest.partition("="))
        kind = "attr"
        for mark, k in (("*?", "opt"), ("**", "list"), ("*", "child")):
            if fname.endswith(mark):
                fname, kind = fname[:-len(mark)], k
                break
        fields.append(Field(fname, kind, ftype, default if eq else None, set(words)))
    return fields


def parse(text: str) -> list[Spec]:
    """The class lines of a .cfg (comments and blank lines skipped; a line ending in `,` goes on)."""
    specs: list[Spec] = []
    pending = ""
    for raw in text.splitlines():
        line = raw.split("#", 1)[0].strip() if not raw.lstrip().startswith("#") else ""
        if not line:
            continue
        line = pending + line
        if line.endswith(","):
            pending = line + " "
            continue
        pending = ""
        head, _, rest = line.partition(":")
        base = None
        if "(" in head:
            head, base = head.rstrip(")").split("(")
        specs.append(Spec(head.strip(), base, parse_fields(rest)))
    return specs


def _parse_cfg(text: str) -> tuple[list[Spec], str, str]:
    """A .cfg with optional verbatim Python: `%% head` (after the imports) and `%% tail` sections."""
    sections = re.split(r"^%% (head|tail)[^\n]*\n", text, flags=re.M)
    extra = {"head": "", "tail": ""}
    for i in range(1, len(sections), 2):
        extra[sections[i]] = sections[i + 1]
    return parse(sections[0]), extra["head"], extra["tail"]


# ----------------------------------------------------------------------------- the IR (nodes.cfg)
def _annot(kind: str, t: str) -> str:
    return {"list": f"list[{t}]", "opt": f"{t} | None"}.get(kind, t)


def generate_ir(specs: list[Spec]) -> str:
    by_name = {s.name: s for s in specs}
    out = ['"""The lowered IR\'s node classes: GENERATED by tools/build_nodes.py from nodes.cfg, do not edit.',
           "", "See fxc/ir/nodes.cfg (one line per node) and fxc/ir/__init__.py (the contract).", '"""',
           "from __future__ import annotations", "", "from collections.abc import Iterator", "",
           "TYPE_CHECKING = False  # typing stays off the run-time path (~4.7 ms to import); mypy reads the block",
           "if TYPE_CHECKING:", "    from typing import Any"]

    def inherited(s: Spec) -> list[tuple[str, str, str]]:
        return (inherited(by_name[s.base]) if s.base else []) + s.ir_fields

    for s in specs:
        own = s.ir_fields
        allf = inherited(s)
        # base fields (span, type) come last in the constructor, as keywords with a default
        base_f = inherited(by_name[s.base]) if s.base else []
        lead = [f for f in allf if f not in base_f] if s.base else []
        out += ["", "", f"class {s.name}({s.base}):" if s.base else f"class {s.name}:"]
        out.append(f"    __slots__ = ({''.join(repr(f[0]) + ', ' for f in own)})")
        kids = "".join(repr(f[0]) + ", " for f in allf if f[1] != "attr")
        attrs = "".join(repr(f[0]) + ", " for f in allf if f[1] == "attr")
        out.append(f"    child_fields: tuple[str, ...] = ({kids})")
        out.append(f"    attr_fields: tuple[str, ...] = ({attrs})")
        for fname, kind, ftype in own:
            out.append(f"    {fname}: {_annot(kind, ftype)}")
        if s.base is None:  # the root: `span` only
            out += ["", "    def __init__(self, span: Any = None) -> None:", "        self.span = span", "",
                    "    def children(self) -> Iterator[Node]:",
                    '        """The child nodes, in field order (lists flattened, None skipped)."""',
                    "        for name in self.child_fields:", "            v = getattr(self, name)",
                    "            if isinstance(v, list):", "                yield from v",
                    "            elif v is not None:", "                yield v", "",
                    "    def __repr__(self) -> str:",
                    "        names = self.attr_fields + self.child_fields",
                    '        fs = ", ".join(f"{n}={getattr(self, n)!r}" for n in names if n not in ("span", "type"))',
                    "        return f\"{type(self).__name__}({fs})\""]
            continue
        params = [f"{f[0]}: {_annot(f[1], f[2])}" for f in lead]
        kws = [f"{f[0]}: {_annot(f[1], f[2])} = None" for f in base_f]
        sig = ", ".join(["self"] + params + (["*"] + kws if kws else []))
        out += ["", f"    def __init__({sig}) -> None:"]
        for f in lead:
            out.append(f"        self.{f[0]} = {f[0]}")
        for f in base_f:
            out.append(f"        self.{f[0]} = {f[0]}")
        if not lead and not base_f:
            out.append("        pass")
    out += ["", "", "NODE_CLASSES: dict[str, type[Node]] = {", *[f"    {s.name!r}: {s.name}," for s in specs], "}", ""]
    return "\n".join(_fit(out))


# ----------------------------------------------------------------------------- records (AST + in place)
def _tuple(items: list[str], fmt: str = "{!r}") -> str:
    """A tuple display of the items: `()`, `(a,)`, `(a, b)`."""
    shown = [fmt.format(x) for x in items]
    return f"({shown[0]},)" if len(shown) == 1 else f"({', '.join(shown)})"


def record_body(name: str, own: list[Field], inherited: list[Field], flags: frozenset | set,
                pad: str = "    ") -> list[str]:
    """The generated members of one record class (indented by `pad`): `__slots__`, `_meta` /
    `_nocmp` (what fxc.records.Record reads) and `__init__` (its assignments give mypy the
    attribute types)."""
    allf = [f for f in inherited + own if not f.slot_only]
    out = [f"{pad}__slots__ = {_tuple([f.name for f in own])}"]
    meta = [f.name for f in own if not f.repr]
    nocmp = [f.name for f in own if f.repr and not f.compare]
    if meta:
        out.append(f"{pad}_meta: tuple[str, ...] = {_tuple(meta)}")
    if nocmp:
        out.append(f"{pad}_nocmp: tuple[str, ...] = {_tuple(nocmp)}")
    if [f.name for f in own if f.slot_only] != [f.name for f in own if f.name.startswith("_")]:
        raise SystemExit(f"{name}: a field starting with `_` must be a `slot`, and a slot must start with `_`")
    # __init__: positional fields in order (no default before a default is the spec's job),
    # then the keyword-only ones
    pos = [f for f in allf if not f.kw]
    kws = [f for f in allf if f.kw]
    if "frozen" in flags and kws:
        raise SystemExit(f"{name}: a frozen record has positional fields only (copy rebuilds it by position)")

    def param(f: Field) -> str:
        t = _annot(f.kind, f.type)
        if f.default is None:
            return f"{f.name}: {t}"
        if f.default in _FRESH:
            return f"{f.name}: {t} | None = None"
        return f"{f.name}: {t} = {f.default}"

    def value(f: Field) -> str:
        return f"{_FRESH[f.default]} if {f.name} is None else {f.name}" if f.default in _FRESH else f.name

    sig = ", ".join(["self"] + [param(f) for f in pos] + (["*"] + [param(f) for f in kws] if kws else []))
    out += ["", f"{pad}def __init__({sig}) -> None:"]
    if not allf:
        out.append(f"{pad}    pass")
    elif len(allf) == 1:
        out.append(f"{pad}    self.{allf[0].name} = {value(allf[0])}")
    else:
        out.append(f"{pad}    ({', '.join('self.' + f.name for f in allf)}) = ({', '.join(value(f) for f in allf)})")
    return _fit(out)


def _fit(lines: list[str], width: int = 116) -> list[str]:
    """Lines longer than `width` broken after commas inside their outermost brackets (packed,
    continuation lines indented 4 more), so the generated code keeps the project's line length."""
    out = []
    for line in lines:
        pad = " " * (len(line) - len(line.lstrip()) + 4)
        while len(line) > width:
            cut = line.rfind(", ", 0, width)
            if cut < 0:
                break
            out.append(line[:cut + 1])
            line = pad + line[cut + 2:]
        out.append(line)
    return out


def generate_ast(specs: list[Spec], head: str, tail: str) -> str:
    by_name = {s.name: s for s in specs}

    def inherited(s: Spec) -> list[Field]:
        return (inherited(by_name[s.base]) + by_name[s.base].fields) if s.base else []

    out = [head.rstrip("\n")]
    for s in specs:
        out += ["", "", f"class {s.name}({s.base or 'Record'}):"]
        out += record_body(s.name, s.fields, inherited(s), s.flags)
    out += ["", "", "NODE_CLASSES: dict[str, type[Node]] = {", *[f"    {s.name!r}: {s.name}," for s in specs], "}"]
    if tail.strip():
        out += ["", "", tail.strip("\n")]
    return "\n".join(out) + "\n"


# in-place record blocks: `# record[ flags]: fields` (continued on `#` lines) ... `# end record`
_RECORD = re.compile(r"^(?P<pad>[ ]*)# record(?P<flags>(?: \w+)*):(?P<fields>.*)$", re.M)


def regenerate_records(text: str, path: str) -> str:
    lines = text.split("\n")
    out: list[str] = []
    i = 0
    cls_fields: dict[str, list[Field]] = {}  # class name -> all fields (for subclasses)
    while i < len(lines):
        line = lines[i]
        m = _RECORD.match(line)
        if not m:
            out.append(line)
            i += 1
            continue
        pad = m["pad"]
        spec = [line]
        fields_text = m["fields"]
        i += 1
        while i < len(lines) and lines[i].startswith(pad + "#   "):
            spec.append(lines[i])
            fields_text += " " + lines[i][len(pad) + 1:].strip()
            i += 1
        j = i
        while j < len(lines) and lines[j].strip() != "# end record":
            j += 1
        if j == len(lines):
            raise SystemExit(f"{path}: `# record` without `# end record` near line {i}")
        header = next(ln for ln in reversed(out) if re.match(r"\s*class \w+", ln))
        cm = re.match(r"\s*class (\w+)(?:\(([\w., ]*)\))?:", header)
        if cm is None:
            raise SystemExit(f"{path}: cannot read the class line {header!r}")
        name, bases = cm[1], [b.strip() for b in (cm[2] or "").split(",") if b.strip()]
        inherited = next((cls_fields[b] for b in bases if b in cls_fields), [])
        flags = set(m["flags"].split())
        need = ["IdentityRecord"] * ("noeq" in flags) + ["FrozenRecord"] * ("frozen" in flags) or ["Record"]
        if not inherited and [b for b in bases if b.endswith("Record")] != need:
            raise SystemExit(f"{path}: class {name} wants the bases {', '.join(need)} (fxc.records), last")
        own = parse_fields(fields_text)
        cls_fields[name] = inherited + own
        out += spec
        out.append(pad + "# fmt: off")  # generated: `ruff format` leaves it as the generator wrote it
        out += record_body(name, own, inherited, flags, pad=pad)
        out.append(pad + "# fmt: on")
        out.append(pad + "# end record")
        i = j + 1
    return "\n".join(out)


# ----------------------------------------------------------------------------- main
def outputs() -> dict[Path, str]:
    """Every generated file and what its spec gives."""
    res = {IR_OUT: generate_ir(parse(IR_CFG.read_text(encoding="utf-8")))}
    specs, head, tail = _parse_cfg(AST_CFG.read_text(encoding="utf-8"))
    res[AST_OUT] = generate_ast(specs, head, tail)
    for p in sorted(PACKAGE.rglob("*.py")):
        text = p.read_text(encoding="utf-8")
        if _RECORD.search(text) and p not in res:
            res[p] = regenerate_records(text, p.relative_to(ROOT).as_posix())
    return res


def main(argv: list[str]) -> int:
    stale = []
    for path, text in outputs().items():
        current = path.read_text(encoding="utf-8") if path.exists() else ""
        if current == text:
            continue
        if "--check" in argv:
            stale.append(path)
        else:
            path.write_text(text, encoding="utf-8")
    for path in stale:
        print(f"{path.relative_to(ROOT)} is stale: run python tools/build_nodes.py", file=sys.stderr)
    return 1 if stale else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
