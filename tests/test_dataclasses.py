"""fxc._dataclasses makes what dataclasses.dataclass makes (for the options fxc uses), and
fxc/_record_shapes.py holds every `__init__` template fxc's own records need."""
from __future__ import annotations

import copy
import dataclasses
import inspect
import pickle
import subprocess
import sys
import typing

import pytest

from conftest import ROOT
from fxc import _dataclasses as F


def _family(dc, fieldf):
    @dc(kw_only=True)
    class Node:
        span: tuple = fieldf(default=(0, 0), compare=False, repr=False)

    @dc
    class A(Node):
        name: str
        args: tuple = ()
        lst: list = fieldf(default_factory=list)
        meta: object = fieldf(default=None, compare=False, repr=False)

    @dc
    class E(Node):
        type: object = fieldf(default=None, compare=False, repr=False, kw_only=True)

    @dc
    class B(E):
        value: int
        suffix: str = ""

    @dc(frozen=True)
    class T:
        k: str
        n: int = 1

    @dc(frozen=True, eq=False)
    class S(T):
        fields: tuple = ()

    @dc(eq=False)
    class Q:
        x: list = fieldf(default_factory=list)
        y: dict = fieldf(default_factory=dict)

    @dc
    class Z:
        pass

    @dc
    class H:
        a: int

        def __hash__(self):
            return 7

    @dc(frozen=True)
    class FF:
        a: int
        b: list = fieldf(default_factory=list, hash=False)
        c: str = fieldf(default="c", compare=False)

    return dict(Node=Node, A=A, E=E, B=B, T=T, S=S, Q=Q, Z=Z, H=H, FF=FF)


STD = _family(dataclasses.dataclass, dataclasses.field)
OURS = _family(F.dataclass, F.field)


def _strip(text: str) -> str:
    return text.replace("_family.<locals>.", "")


@pytest.mark.parametrize("name", list(STD))
def test_class_shape(name):
    a, b = STD[name], OURS[name]
    assert "__fxc_fields__" in vars(b)  # really made by fxc._dataclasses, not handed to the stdlib
    assert str(inspect.signature(a)) == str(inspect.signature(b))
    assert a.__match_args__ == b.__match_args__
    assert (a.__hash__ is None) == (b.__hash__ is None)
    key = ("name", "default", "default_factory", "compare", "repr", "kw_only", "hash", "init", "type")
    assert [tuple(getattr(f, k) for k in key) for f in dataclasses.fields(a)] == \
        [tuple(getattr(f, k) for k in key) for f in dataclasses.fields(b)]
    assert [f.name for f in F.fields(b)] == [f.name for f in dataclasses.fields(a)]
    assert str(a.__dataclass_params__) == str(b.__dataclass_params__)
    assert dataclasses.is_dataclass(b)
    for attr in ("span", "args", "lst", "meta", "type", "suffix", "n", "x", "c"):
        assert (attr in vars(a)) == (attr in vars(b)), attr
        if attr in vars(a):
            assert vars(a)[attr] == vars(b)[attr]


def _instances(d):
    return [d["A"]("x"), d["A"]("x", (1,), [2], meta=3, span=(1, 2)), d["B"](3, type="t"),
            d["B"](value=3, suffix="u"), d["T"]("f"), d["T"]("f", 2), d["S"]("s", 1, (1,)), d["Q"](),
            d["Z"](), d["H"](1), d["FF"](1), d["FF"](1, [2], "d")]


def test_instances_behave_the_same():
    for x, y in zip(_instances(STD), _instances(OURS)):
        assert _strip(repr(x)) == _strip(repr(y))
        assert list(vars(x).items()) == list(vars(y).items())
        assert (x == copy.copy(x)) == (y == copy.copy(y))
        assert (x == copy.deepcopy(x)) == (y == copy.deepcopy(y))
        if type(x).__name__ in ("T", "H", "FF"):
            assert hash(x) == hash(y)
    a, b = OURS["A"]("x"), OURS["A"]("x", span=(5, 5))
    assert a == b and a != OURS["A"]("y") and a.__eq__(1) is NotImplemented
    assert OURS["A"]("x").lst is not OURS["A"]("x").lst  # a fresh default per instance


def test_frozen_and_errors():
    for d in (STD, OURS):
        o = d["T"]("a")
        with pytest.raises(AttributeError, match="cannot assign to field 'k'"):
            o.k = "b"
        with pytest.raises(AttributeError, match="cannot delete field 'k'"):
            del o.k
    with pytest.raises(TypeError, match="non-default argument 'b' follows default argument"):
        @F.dataclass
        class Bad:
            a: int = 1
            b: int
    with pytest.raises(ValueError, match="mutable default"):
        @F.dataclass
        class Bad2:
            a: list = []
    with pytest.raises(TypeError, match="frozen"):
        @F.dataclass
        class Bad3(OURS["T"]):
            z: int = 0


def test_stdlib_functions_and_mixing():
    y = _instances(OURS)[1]
    assert dataclasses.replace(y, name="q").name == "q"
    assert dataclasses.asdict(y) == dataclasses.asdict(_instances(STD)[1])
    assert pickle.loads(pickle.dumps(OURS_T("k", 2))) == OURS_T("k", 2)

    @dataclasses.dataclass
    class Sub(OURS["A"]):
        extra: int = 0

    @F.dataclass
    class Sub2(STD["A"]):
        extra: int = 0
    assert str(inspect.signature(Sub)) == str(inspect.signature(Sub2))
    assert repr(Sub("n", extra=3)).endswith("Sub(name='n', args=(), lst=[], extra=3)")
    assert repr(Sub2("n", extra=3)).endswith("Sub2(name='n', args=(), lst=[], extra=3)")


@F.dataclass(frozen=True)
class OURS_T:  # module level: picklable
    k: str
    n: int = 0


def test_what_is_left_to_the_stdlib():
    @F.dataclass(order=True)
    class O:
        a: int

    @F.dataclass
    class P:
        a: int

        def __post_init__(self):
            self.b = self.a + 1

    @F.dataclass
    class C:
        a: int
        k: typing.ClassVar[int] = 3
    assert O(1) < O(2) and P(1).b == 2 and C(1).k == 3 and "a" in C.__dataclass_fields__
    assert "__fxc_fields__" not in vars(O) and "__fxc_fields__" not in vars(P)


def test_named_tuple_is_typing_namedtuple():
    class A(typing.NamedTuple):
        """doc"""
        x: int
        y: str = "y"

        def twice(self):
            return self.x * 2

    @F.named_tuple
    class B:
        """doc"""
        x: int
        y: str = "y"

        def twice(self):
            return self.x * 2
    a, b = A(1), B(1)
    assert tuple(a) == tuple(b) and repr(a)[1:] == repr(b)[1:] and a.twice() == b.twice() == 2
    assert A._fields == B._fields and A._field_defaults == B._field_defaults
    assert list(A.__annotations__) == list(B.__annotations__) and A.__doc__ == B.__doc__  # (typing: ForwardRefs)
    assert B.__mro__ == (B, tuple, object) and B(1, "z")._replace(x=2) == (2, "z")


def test_record_shapes_are_current():
    """Every record class of fxc gets its `__init__` from fxc/_record_shapes.py (compiling
    templates at import time is slower); `python tools/build_record_shapes.py` rebuilds it."""
    r = subprocess.run([sys.executable, str(ROOT / "tools" / "build_record_shapes.py"), "--check"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr


def test_named_tuple_matches_collections_namedtuple():
    """Without importing collections, the same class as `collections.namedtuple`: constructor
    signature and defaults, keyword construction, errors, repr, _make/_replace/_asdict, pickling,
    pattern matching; over four fields it is collections' own."""
    import collections
    import inspect
    import pickle
    for names, defaults in ((["a"], []), (["start", "end"], [0]), (["x", "y", "z"], [1, 2, 3]),
                            (["p", "q", "r", "s"], []), (["a", "b", "c", "d", "e"], [5])):
        ours = F._namedtuple("T", names, defaults, __name__)
        std = collections.namedtuple("T", names, defaults=defaults, module=__name__)
        assert ours._fields == std._fields and ours._field_defaults == std._field_defaults
        assert str(inspect.signature(ours)) == str(inspect.signature(std))
        assert ours.__doc__ == std.__doc__ and ours.__new__.__doc__ == std.__new__.__doc__
        args = list(range(10, 10 + len(names)))
        o, s = ours(*args), std(*args)
        assert o == s and repr(o) == repr(s) and o._asdict() == s._asdict() and hash(o) == hash(s)
        assert ours(**dict(zip(names, args))) == o and ours._make(args) == o
        assert o._replace(**{names[0]: -1}) == s._replace(**{names[0]: -1})
        assert [getattr(o, n) for n in names] == args and ours.__mro__[1:] == (tuple, object)
        for bad in (lambda: ours(*args, 99), lambda: ours._make(args + [1]), lambda: o._replace(zz=1),
                    lambda: setattr(o, names[0], 3), lambda: ours(**{"zz": 1})):
            try:
                bad()
            except (TypeError, ValueError, AttributeError) as e:
                err = type(e)
            else:
                err = None
            assert err is not None
        match o:
            case ours(first):
                assert first == args[0]
    globals()["PickledNT"] = F._namedtuple("PickledNT", ["u", "v"], [], __name__)
    PickledNT.__qualname__ = "PickledNT"
    p = PickledNT(1, 2)
    assert pickle.loads(pickle.dumps(p)) == p and type(pickle.loads(pickle.dumps(p))) is PickledNT
