"""The shared half of fxc's record classes (the syntax tree's nodes and the `# record` classes).

Takes: nothing.  Gives: `Record` (fields compared by value, unhashable: a mutable record),
`FrozenRecord` (assignment after `__init__` raises AttributeError, hashed by value) and `IdentityRecord`
(`==` and hash by identity), the bases of the classes tools/build_nodes.py writes.  The
generator writes each class's `__slots__` (its fields), `_meta` / `_nocmp` and `__init__`;
what every record does with its fields lives here once, as pycparser's `c_ast.Node` holds what
its generated nodes share.

Not `dataclasses`: a stdlib dataclass exec()s its generated methods when the class is created,
~0.5 ms a class, and the compile path had ~110 of them (issue 15: a cold `fxc compile` went
from 66 to 150 ms CPU); a class statement with these bases costs a few microseconds.
"""

from __future__ import annotations

from operator import attrgetter

TYPE_CHECKING = False  # (typing is not imported for annotations only)
if TYPE_CHECKING:
    from collections.abc import Callable
    from typing import Any


def _nothing(obj: object) -> tuple:
    return ()


class Record:
    """Fields compared by value (when both sides are of the same class), repr `Name(f=v, ...)`.

    A subclass names its fields in `__slots__` (after its bases' fields; a slot starting with
    `_` is scratch, not a field) and may list some in `_meta` (left out of `==`, hash and
    repr) or `_nocmp` (left out of `==` and hash only); from those, class creation sets
    `_fields` (every field, in constructor order: what `dataclasses.fields()` gave),
    `_compared`, `_shown` and `_key` (the compared values, as a C attrgetter: no Python loop in
    `==` or hash)."""

    __slots__ = ()
    _meta: tuple[str, ...] = ()
    _nocmp: tuple[str, ...] = ()
    _fields: tuple[str, ...] = ()
    _compared: tuple[str, ...] = ()
    _shown: tuple[str, ...] = ()
    _key: Callable[[Any], Any] = staticmethod(_nothing)

    def __init_subclass__(cls, **kw: Any) -> None:
        super().__init_subclass__(**kw)
        fields: list[str] = []
        meta: set[str] = set()
        nocmp: set[str] = set()
        for c in reversed(cls.__mro__):
            d = c.__dict__
            fields += [n for n in d.get("__slots__", ()) if not n.startswith("_")]
            meta.update(d.get("_meta", ()))
            nocmp.update(d.get("_nocmp", ()))
        cls._fields = tuple(fields)
        cls._compared = tuple(n for n in fields if n not in meta and n not in nocmp)
        cls._shown = tuple(n for n in fields if n not in meta)
        cls._key = staticmethod(attrgetter(*cls._compared) if cls._compared else _nothing)

    def __eq__(self, other: object) -> bool:
        if other.__class__ is not self.__class__:
            return NotImplemented
        key = self._key
        return key(self) == key(other)

    __hash__ = None  # type: ignore[assignment]  # mutable and compared by value, as a dataclass

    def __repr__(self) -> str:
        shown = ", ".join(f"{n}={getattr(self, n)!r}" for n in self._shown)
        return f"{self.__class__.__qualname__}({shown})"


class FrozenRecord(Record):
    """A value: each field is set once, by the generated `__init__`."""

    __slots__ = ()

    def __hash__(self) -> int:  # type: ignore[override]  # Record: None (unhashable)
        return hash(self._key(self))

    def __setattr__(self, name: str, value: object) -> None:
        if hasattr(self, name):  # set already: only __init__ assigns
            raise AttributeError(f"cannot assign to field {name!r}")
        object.__setattr__(self, name, value)

    def __delattr__(self, name: str) -> None:
        raise AttributeError(f"cannot delete field {name!r}")

    def __reduce__(self) -> tuple:  # copy / pickle by the constructor (no __setattr__)
        return (self.__class__, tuple(getattr(self, n) for n in self._fields))


class IdentityRecord(Record):
    """A record that is an identity (a symbol, a type declaration): `==` and hash are `is`."""

    __slots__ = ()
    __eq__ = object.__eq__
    __hash__ = object.__hash__  # type: ignore[assignment]
