"""The shared half of fxc's record classes (the syntax tree's nodes and the `# record` classes).

Takes: nothing.  Gives: `Record` (fields compared by value, unhashable: a mutable record),
`FrozenRecord` (assignment raises AttributeError, hashed by value) and `IdentityRecord`
(`==` and hash by identity), the bases of the classes tools/build_nodes.py writes.  The
generator writes each class's `__slots__`, its field tuples (`_fields`: every field, in
constructor order, as `dataclasses.fields()` gave; `_compared`: those `==` and hash read;
`_shown`: those repr shows) and its `__init__`; what every record does with those tuples lives
here once, as pycparser's `c_ast.Node` holds what its generated nodes share.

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
    """Fields compared by value (when both sides are of the same class), repr `Name(f=v, ...)`."""

    __slots__ = ()
    _fields: tuple[str, ...] = ()
    _compared: tuple[str, ...] = ()
    _shown: tuple[str, ...] = ()
    _key: Callable[[Any], Any] = staticmethod(_nothing)  # the compared fields' values

    def __init_subclass__(cls, **kw: Any) -> None:
        super().__init_subclass__(**kw)
        names = cls.__dict__.get("_compared")
        if names is not None:  # a C attrgetter, so `==` and hash cost no Python loop
            cls._key = staticmethod(attrgetter(*names) if names else _nothing)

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
    """A value: its fields are set once, by `_assign` in the generated `__init__`."""

    __slots__ = ()

    def _assign(self, *values: object) -> None:
        for name, value in zip(self._fields, values):
            object.__setattr__(self, name, value)

    def __hash__(self) -> int:  # type: ignore[override]  # Record: None (unhashable)
        return hash(self._key(self))

    def __setattr__(self, name: str, value: object) -> None:
        raise AttributeError(f"cannot assign to field {name!r}")

    def __delattr__(self, name: str) -> None:
        raise AttributeError(f"cannot delete field {name!r}")

    def __reduce__(self) -> tuple:  # copy / pickle by the constructor (no __setattr__)
        return (self.__class__, tuple(getattr(self, n) for n in self._fields))


class IdentityRecord(Record):
    """A record that is an identity (a symbol, a type declaration): `==` and hash are `is`."""

    __slots__ = ()
    __eq__ = object.__eq__
    __hash__ = object.__hash__  # type: ignore[assignment]
