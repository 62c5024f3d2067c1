"""A fast stand-in for the part of `dataclasses` fxc uses: `dataclass`, `field`, `fields`.

Why: `import dataclasses` costs ~12 ms (it imports `inspect`), and `@dataclass` compiles
fresh source for every class (`__init__`, `__repr__`, `__eq__`, ...: ~0.3 ms a class); fxc's
compile path defines ~110 of them, which was about a third of a cold `fxc compile`.

What it makes is what `dataclasses.dataclass` makes, for the options fxc uses (`frozen`, `eq`,
`kw_only`; fields with `default`, `default_factory`, `repr`, `compare`, `hash`, `kw_only`):
the same `__init__` signature and attribute stores (in field order), `__repr__` text, `__eq__`
(tuples of the compared fields), `__hash__` rules, frozen `__setattr__` / `__delattr__`,
`__match_args__` and class-attribute defaults.  How, without compiling per class:
  * `__init__`: one template function is compiled per *shape* (frozen?, number of positional
    and keyword-only parameters, which fields have a default factory) with placeholder names;
    each class gets a copy of its code object with the names replaced (`CodeType.replace`),
    and its defaults in `__defaults__` / `__kwdefaults__`.  So instances are created exactly as
    fast as with `dataclasses`.
  * `__eq__` / `__hash__`: closures over `operator.attrgetter` (C code);
  * `__repr__`: a closure (the same text as dataclasses' generated one, recursion-safe).
`__dataclass_fields__` and `__dataclass_params__` are filled in on first access (importing
`dataclasses` then), as real `dataclasses.Field` / `_DataclassParams` objects, so
`dataclasses.fields`, `replace`, `asdict`, `is_dataclass` and stdlib subclasses all keep
working.  Anything else (`order`, `slots`, `init=False`, `__post_init__`, `ClassVar`,
`InitVar`, `KW_ONLY`, metaclasses, other Python versions than the ones checked below) is
handed to `dataclasses.dataclass` itself, so the result is always a correct dataclass.
"""
from __future__ import annotations

import sys
from _thread import get_ident
try:  # the C modules themselves: operator.py and types.py are ~0.6 ms of imports
    from _operator import attrgetter
except ImportError:  # pragma: no cover - not CPython
    from operator import attrgetter

FunctionType = type(lambda: None)

__all__ = ["dataclass", "field", "fields", "MISSING", "FrozenInstanceError"]


class _MissingType:
    __slots__ = ()

    def __repr__(self):
        return "MISSING"


class _HasDefaultFactoryType:
    __slots__ = ()

    def __repr__(self):
        return "<factory>"


MISSING = _MissingType()
_HAS_DEFAULT_FACTORY = _HasDefaultFactoryType()
_FAST = (3, 11) <= sys.version_info[:2] <= (3, 13)  # where the template trick is checked


class FrozenInstanceError(AttributeError):
    """Assigning to a field of a frozen record (stdlib: dataclasses.FrozenInstanceError)."""


class Field:
    __slots__ = ("name", "type", "default", "default_factory", "init", "repr", "hash", "compare",
                 "metadata", "kw_only")

    def __init__(self, default, default_factory, init, repr, hash, compare, metadata, kw_only):
        self.name = None
        self.type = None
        self.default = default
        self.default_factory = default_factory
        self.init = init
        self.repr = repr
        self.hash = hash
        self.compare = compare
        self.metadata = metadata
        self.kw_only = kw_only

    def __repr__(self):
        return (f"Field(name={self.name!r},type={self.type!r},default={self.default!r},"
                f"default_factory={self.default_factory!r},init={self.init!r},repr={self.repr!r},"
                f"hash={self.hash!r},compare={self.compare!r},metadata={self.metadata!r},"
                f"kw_only={self.kw_only!r})")


def field(*, default=MISSING, default_factory=MISSING, init=True, repr=True, hash=None,
          compare=True, metadata=None, kw_only=MISSING):
    if default is not MISSING and default_factory is not MISSING:
        raise ValueError("cannot specify both default and default_factory")
    return Field(default, default_factory, init, repr, hash, compare, metadata, kw_only)


def fields(class_or_instance) -> tuple:
    """The fields of a record class or instance (also of a stdlib dataclass)."""
    cls = class_or_instance if isinstance(class_or_instance, type) else type(class_or_instance)
    fs = _own_fields(cls)
    if fs is None:
        import dataclasses
        return dataclasses.fields(class_or_instance)
    return tuple(fs.values())


def _own_fields(cls):
    for c in cls.__mro__:
        fs = c.__dict__.get("__fxc_fields__")
        if fs is not None:
            return fs
    return None


# ------------------------------------------------------------------------------ the decorator
def dataclass(cls=None, /, *, init=True, repr=True, eq=True, order=False, unsafe_hash=False,
              frozen=False, match_args=True, kw_only=False, slots=False, weakref_slot=False):
    def wrap(c):
        opts = dict(init=init, repr=repr, eq=eq, order=order, unsafe_hash=unsafe_hash,
                    frozen=frozen, match_args=match_args, kw_only=kw_only, slots=slots)
        if weakref_slot:
            opts["weakref_slot"] = weakref_slot
        made = _process(c, repr, eq, frozen, kw_only) if (
            _FAST and init and match_args and not (order or unsafe_hash or slots or weakref_slot)) else None
        if made is None:
            return _stdlib(c, opts)
        return made
    return wrap if cls is None else wrap(cls)


def _stdlib(cls, opts):
    """`dataclasses.dataclass` itself (with our `field()` objects turned into its own)."""
    import dataclasses
    for name, v in list(cls.__dict__.items()):
        if isinstance(v, Field):
            setattr(cls, name, _real_field(v, dataclasses, typed=False))
    return dataclasses.dataclass(cls, **opts)


def _special(t) -> bool:
    """Annotations only the stdlib handles: ClassVar, InitVar, KW_ONLY."""
    if isinstance(t, str):
        return "ClassVar" in t or "InitVar" in t or "KW_ONLY" in t
    r = getattr(t, "__origin__", t)
    name = type(t).__name__
    return "ClassVar" in str(r) or name in ("InitVar", "_KW_ONLY_TYPE") or "KW_ONLY" in str(t)


def _process(cls, repr_, eq, frozen, kw_only):
    d = cls.__dict__
    if type(cls) is not type or "__slots__" in d or hasattr(cls, "__post_init__"):
        return None
    ann = d.get("__annotations__", {})
    # fields of the bases (records or stdlib dataclasses), nearest last
    all_fields: dict = {}
    has_bases = any_frozen_base = False
    for b in cls.__mro__[-1:0:-1]:
        bf = b.__dict__.get("__fxc_fields__")
        if bf is not None:
            has_bases = True
            all_fields.update(bf)
            any_frozen_base |= b.__dict__["__fxc_params__"][5]
        elif "__dataclass_fields__" in b.__dict__:  # a stdlib dataclass base
            import dataclasses
            has_bases = True
            for f in b.__dict__["__dataclass_fields__"].values():
                if f._field_type is not dataclasses._FIELD or not f.init:
                    return None
                g = Field(MISSING if f.default is dataclasses.MISSING else f.default,
                          MISSING if f.default_factory is dataclasses.MISSING else f.default_factory,
                          f.init, f.repr, f.hash, f.compare, f.metadata, f.kw_only)
                g.name, g.type = f.name, f.type
                all_fields[g.name] = g
            any_frozen_base |= b.__dict__["__dataclass_params__"].frozen
    own = []
    for name, typ in ann.items():
        if _special(typ) or name == "self" or name.startswith("__dc_"):
            return None
        default = getattr(cls, name, MISSING)
        if type(default) is Field:
            f = default
        elif type(default).__name__ == "Field" and type(default).__module__ == "dataclasses":
            return None
        else:
            f = Field(default, MISSING, True, True, None, True, None, MISSING)
        if not f.init:
            return None
        f.name, f.type = name, typ
        if f.kw_only is MISSING:
            f.kw_only = kw_only
        if f.default is not MISSING and f.default.__class__.__hash__ is None:
            raise ValueError(f"mutable default {type(f.default)} for field {name} is not allowed: "
                             "use default_factory")
        own.append(f)
    for name, v in d.items():
        if isinstance(v, Field) and name not in ann:
            raise TypeError(f"{name!r} is a field but has no type annotation")
    if has_bases:
        if any_frozen_base and not frozen:
            raise TypeError("cannot inherit non-frozen dataclass from a frozen one")
        if not any_frozen_base and frozen:
            raise TypeError("cannot inherit frozen dataclass from a non-frozen one")
    for f in own:
        if isinstance(d.get(f.name), Field) or isinstance(getattr(cls, f.name, None), Field):
            if f.default is MISSING:
                delattr(cls, f.name)
            else:
                setattr(cls, f.name, f.default)
        all_fields[f.name] = f
    flds = list(all_fields.values())
    std = [f for f in flds if not f.kw_only]
    kws = [f for f in flds if f.kw_only]
    seen_default = False
    for f in std:
        if not (f.default is MISSING and f.default_factory is MISSING):
            seen_default = True
        elif seen_default:
            raise TypeError(f"non-default argument {f.name!r} follows default argument")

    cls.__fxc_fields__ = all_fields
    cls.__fxc_params__ = (True, repr_, eq, False, False, frozen)
    cls.__dataclass_fields__ = _LazyFields(cls)
    cls.__dataclass_params__ = _LazyParams(cls)
    # __init__, __repr__ and __eq__ are made on first use (see _Lazy): a run uses a fraction
    # of the ~110 record classes fxc defines
    if "__init__" not in d:
        cls.__init__ = _Lazy(cls, "__init__", _make_init, (cls, flds, std, kws, frozen))
    if repr_ and "__repr__" not in d:
        cls.__repr__ = _Lazy(cls, "__repr__", _make_repr, (cls, flds))
    if eq and "__eq__" not in d:
        cls.__eq__ = _Lazy(cls, "__eq__", _make_eq, (flds,))
    class_hash = d.get("__hash__", MISSING)
    explicit_hash = not (class_hash is MISSING or (class_hash is None and "__eq__" in d))
    if eq and not explicit_hash:
        if frozen:
            cls.__hash__ = _make_hash(tuple(f.name for f in flds if (f.compare if f.hash is None else f.hash)))
        else:
            cls.__hash__ = None
    if frozen:
        for name in ("__setattr__", "__delattr__"):
            if name in d:
                raise TypeError(f"Cannot overwrite attribute {name} in class {cls.__name__}")
        names = tuple(f.name for f in flds)
        cls.__setattr__, cls.__delattr__ = _frozen_methods(cls, names)
    if "__match_args__" not in d:
        cls.__match_args__ = tuple(f.name for f in std)
    return cls


class _Lazy:
    """A record method not made yet: the first lookup (an instance created, compared or shown;
    `Cls.__init__` read, say by `inspect.signature`) makes it, puts it in the class in place of
    this and answers with it.  Making `__init__` costs ~10 us; many classes are never used."""

    __slots__ = ("cls", "name", "make", "args")

    def __init__(self, cls, name, make, args):
        self.cls = cls
        self.name = name
        self.make = make
        self.args = args

    def real(self):
        fn = self.make(*self.args)
        if self.cls.__dict__.get(self.name) is self:
            type.__setattr__(self.cls, self.name, fn)
        return fn

    def __get__(self, obj, objtype=None):
        fn = self.real()
        return fn if obj is None else fn.__get__(obj, objtype)

    def __call__(self, *args, **kwargs):  # only via cls.__dict__[name](...)
        return self.real()(*args, **kwargs)


# ------------------------------------------------------------------------------ __init__
_TEMPLATES: dict = {}  # shape -> template function
USED: dict = {}  # shape name -> shape, of every record class made (tools/build_record_shapes.py)
COMPILED: list = []  # shape names compiled at run time: missing from fxc/_record_shapes.py
_PARAM = "__dc_p%d"
_SHAPES = None


def shape_name(frozen: bool, n_std: int, n_kw: int, body: tuple) -> str:
    return (("F" if frozen else "N") + f"{n_std}_{n_kw}"
            + "".join(f"_{i}{'f' if factory else ''}" for i, factory in body))


def template_source(frozen: bool, n_std: int, n_kw: int, body: tuple) -> str:
    """The template `__init__` of one shape: placeholder parameter names `__dc_p<i>` (in
    signature order), stores in field order; `__dc_f<i>` is field i's default factory."""
    params = ["self"] + [_PARAM % i for i in range(n_std)]
    if n_kw:
        params += ["*"] + [_PARAM % (n_std + i) for i in range(n_kw)]
    lines = []
    for i, factory in body:
        p = _PARAM % i
        value = f"__dc_f{i}() if {p} is __dc_HDF else {p}" if factory else p
        lines.append(f"    __dc_osa(self, {p!r}, {value})" if frozen else f"    self.{p} = {value}")
    return (f"def {shape_name(frozen, n_std, n_kw, body)}({', '.join(params)}):\n"
            + ("\n".join(lines) or "    pass") + "\n")


def _template(frozen: bool, n_std: int, n_kw: int, body: tuple):
    """The template `__init__` for one shape: precompiled in fxc/_record_shapes.py (an ordinary
    module, so Python caches its bytecode), else compiled now."""
    global _SHAPES
    key = (frozen, n_std, n_kw, body)
    fn = _TEMPLATES.get(key)
    if fn is None:
        name = shape_name(frozen, n_std, n_kw, body)
        USED[name] = key
        if _SHAPES is None:
            try:
                from . import _record_shapes as _SHAPES
            except ImportError:  # pragma: no cover
                _SHAPES = False
        fn = getattr(_SHAPES, name, None) if _SHAPES else None
        if fn is None:
            ns: dict = {}
            exec(compile(template_source(frozen, n_std, n_kw, body), "<fxc record __init__>", "exec"), ns)
            fn = ns[name]
            COMPILED.append(name)
        _TEMPLATES[key] = fn
    return fn


_GLOBALS = {"__builtins__": __builtins__, "__dc_HDF": _HAS_DEFAULT_FACTORY, "__dc_osa": object.__setattr__}


_PARAMS = tuple(_PARAM % i for i in range(64))


def _make_init(cls, flds, std, kws, frozen):
    order = std + kws
    names = [f.name for f in order]
    index = dict(zip(names, range(len(names))))
    body = tuple([(index[f.name], f.default_factory is not MISSING) for f in flds])
    code = _template(frozen, len(std), len(kws), body).__code__
    rename = dict(zip(_PARAMS if len(names) <= 64 else [_PARAM % i for i in range(len(names))], names))
    get = rename.get
    qualname = cls.__qualname__ + ".__init__"
    code = code.replace(co_varnames=tuple(map(get, code.co_varnames, code.co_varnames)),
                        co_names=tuple(map(get, code.co_names, code.co_names)),
                        co_consts=tuple(map(get, code.co_consts, code.co_consts)) if frozen else code.co_consts,
                        co_name="__init__", co_qualname=qualname)
    g = _GLOBALS
    defaults = []
    kwd = {}
    ann = {}
    for i, f in enumerate(order):
        ann[f.name] = f.type
        if f.default_factory is not MISSING:
            if g is _GLOBALS:
                g = dict(_GLOBALS)
            g[f"__dc_f{i}"] = f.default_factory
            dflt = _HAS_DEFAULT_FACTORY
        elif f.default is not MISSING:
            dflt = f.default
        else:
            continue
        if f.kw_only:
            kwd[f.name] = dflt
        else:
            defaults.append(dflt)
    fn = FunctionType(code, g, "__init__", tuple(defaults) if defaults else None)
    if kwd:
        fn.__kwdefaults__ = kwd
    fn.__qualname__ = qualname
    fn.__module__ = cls.__module__
    ann["return"] = None
    fn.__annotations__ = ann
    return fn


# ------------------------------------------------------------------------------ the others
def _make_repr(cls, flds):
    names = tuple(f.name for f in flds if f.repr)
    running: set = set()
    parts = tuple((n, n + "=") for n in names)

    def __repr__(self):
        key = id(self), get_ident()
        if key in running:
            return "..."
        running.add(key)
        try:
            return (self.__class__.__qualname__ + "("
                    + ", ".join([eq_ + repr(getattr(self, n)) for n, eq_ in parts]) + ")")
        finally:
            running.discard(key)
    __repr__.__qualname__ = f"{cls.__qualname__}.__repr__"
    return __repr__


def _tuple_getter(names):
    if len(names) >= 2:
        return attrgetter(*names)
    if len(names) == 1:
        g = attrgetter(names[0])
        return lambda o: (g(o),)
    return lambda o: ()


def _make_eq(flds):
    get = _tuple_getter(tuple(f.name for f in flds if f.compare))

    def __eq__(self, other):
        if other.__class__ is self.__class__:
            return get(self) == get(other)
        return NotImplemented
    return __eq__


def _make_hash(names):
    get = _tuple_getter(names)

    def __hash__(self):
        return hash(get(self))
    return __hash__


def _frozen_methods(cls, names):
    def __setattr__(self, name, value):
        if type(self) is cls or name in names:
            raise FrozenInstanceError(f"cannot assign to field {name!r}")
        super(cls, self).__setattr__(name, value)

    def __delattr__(self, name):
        if type(self) is cls or name in names:
            raise FrozenInstanceError(f"cannot delete field {name!r}")
        super(cls, self).__delattr__(name)
    return __setattr__, __delattr__


# ------------------------------------------------------------------------------ stdlib views
def _real_field(f, dataclasses, typed=True):
    M = dataclasses.MISSING
    r = dataclasses.field(default=M if f.default is MISSING else f.default,
                          default_factory=M if f.default_factory is MISSING else f.default_factory,
                          init=f.init, repr=f.repr, hash=f.hash, compare=f.compare,
                          metadata=f.metadata, kw_only=M if f.kw_only is MISSING else f.kw_only)
    if typed:
        r.name, r.type = f.name, f.type
        r._field_type = dataclasses._FIELD
    return r


class _LazyFields:
    """`cls.__dataclass_fields__`: real `dataclasses.Field` objects, made on first access."""

    def __init__(self, owner):
        self.owner = owner

    def __get__(self, obj, objtype=None):
        import dataclasses
        owner = self.owner
        real = {n: _real_field(f, dataclasses) for n, f in owner.__dict__["__fxc_fields__"].items()}
        type.__setattr__(owner, "__dataclass_fields__", real)
        return real


class _LazyParams:
    def __init__(self, owner):
        self.owner = owner

    def __get__(self, obj, objtype=None):
        import dataclasses
        owner = self.owner
        init, repr_, eq, order, unsafe_hash, frozen = owner.__dict__["__fxc_params__"]
        P = dataclasses._DataclassParams
        kw = dict(init=init, repr=repr_, eq=eq, order=order, unsafe_hash=unsafe_hash, frozen=frozen,
                  match_args=True, kw_only=False, slots=False, weakref_slot=False)
        names = getattr(P, "__slots__", None) or tuple(kw)[:6]
        params = P(**{k: kw[k] for k in names if k in kw})
        type.__setattr__(owner, "__dataclass_params__", params)
        return params


# ------------------------------------------------------------------------------ named tuples
_NT_PROHIBITED = frozenset(("__new__", "__init__", "__slots__", "__getnewargs__", "_fields",
                            "_field_defaults", "_make", "_replace", "_asdict", "_source"))
_NT_SPECIAL = frozenset(("__module__", "__name__", "__annotations__", "__dict__", "__weakref__",
                         "__qualname__", "__doc__"))


def _nt_new1(_cls, __nt0):
    return _tuple_new(_cls, (__nt0,))


def _nt_new2(_cls, __nt0, __nt1):
    return _tuple_new(_cls, (__nt0, __nt1))


def _nt_new3(_cls, __nt0, __nt1, __nt2):
    return _tuple_new(_cls, (__nt0, __nt1, __nt2))


def _nt_new4(_cls, __nt0, __nt1, __nt2, __nt3):
    return _tuple_new(_cls, (__nt0, __nt1, __nt2, __nt3))


_tuple_new = tuple.__new__
_NT_NEW = {1: _nt_new1, 2: _nt_new2, 3: _nt_new3, 4: _nt_new4}


def _namedtuple(typename, field_names, defaults, module):
    """`collections.namedtuple(typename, field_names, defaults=defaults, module=module)` for up
    to four valid, distinct field names, without importing collections (with keyword, operator,
    reprlib: ~1.5 ms) or compiling source: `__new__` is a template with its parameters renamed,
    the fields are `_collections._tuplegetter`s as in the stdlib."""
    template = _NT_NEW.get(len(field_names))
    if template is None or not all(n.isidentifier() and not n.startswith("_") for n in field_names) \
            or len(set(field_names)) != len(field_names):
        from collections import namedtuple
        return namedtuple(typename, field_names, defaults=defaults, module=module)
    from _collections import _tuplegetter
    field_names = tuple(field_names)
    n = len(field_names)
    code = template.__code__
    code = code.replace(co_varnames=("_cls",) + field_names + code.co_varnames[n + 1:], co_name="__new__",
                        co_qualname=f"{typename}.__new__")
    __new__ = FunctionType(code, {"_tuple_new": _tuple_new, "__builtins__": __builtins__}, "__new__",
                           tuple(defaults) if defaults else None)
    arg_list = ", ".join(field_names) + ("," if n == 1 else "")
    __new__.__doc__ = f"Create new instance of {typename}({arg_list})"
    repr_fmt = "(" + ", ".join(f"{name}=%r" for name in field_names) + ")"

    @classmethod
    def _make(cls, iterable):
        result = _tuple_new(cls, iterable)
        if len(result) != n:
            raise TypeError(f"Expected {n} arguments, got {len(result)}")
        return result

    def _replace(self, /, **kwds):
        result = self._make(map(kwds.pop, field_names, self))
        if kwds:
            raise ValueError(f"Got unexpected field names: {list(kwds)!r}")
        return result

    def __repr__(self):
        return self.__class__.__name__ + repr_fmt % self

    def _asdict(self):
        return dict(zip(self._fields, self))

    def __getnewargs__(self):
        return tuple(self)

    ns = {"__doc__": f"{typename}({arg_list})", "__slots__": (), "_fields": field_names,
          "_field_defaults": dict(zip(field_names[n - len(defaults):], defaults)) if defaults else {},
          "__new__": __new__, "_make": _make, "_replace": _replace, "__repr__": __repr__,
          "_asdict": _asdict, "__getnewargs__": __getnewargs__, "__match_args__": field_names}
    for i, name in enumerate(field_names):
        ns[name] = _tuplegetter(i, f"Alias for field number {i}")
    for method in (__new__, _make.__func__, _replace, __repr__, _asdict, __getnewargs__):
        method.__qualname__ = f"{typename}.{method.__name__}"
    result = type(typename, (tuple,), ns)
    result.__module__ = module
    return result


def named_tuple(cls):
    """`@named_tuple class P: x: int; y: int = 0` is `class P(typing.NamedTuple): ...` (the same
    class: `collections.namedtuple` plus the body's methods; annotations are kept as written where
    typing makes ForwardRefs of strings) without importing typing (~2.5 ms) or collections."""
    d = cls.__dict__
    ann = d.get("__annotations__", {})
    names = list(ann)
    defaults = []
    for n in names:
        if n in d:
            defaults.append(d[n])
        elif defaults:
            raise TypeError(f"Non-default namedtuple field {n} cannot follow default field"
                            f"{'s' if len(defaults) > 1 else ''} {', '.join(names[:len(defaults)])}")
    nt = _namedtuple(cls.__name__, names, defaults, cls.__module__)
    nt.__annotations__ = dict(ann)
    if d.get("__doc__") is not None:
        nt.__doc__ = d["__doc__"]
    nt.__qualname__ = cls.__qualname__
    for key, val in d.items():
        if key in _NT_PROHIBITED:
            raise AttributeError("Cannot overwrite NamedTuple attribute " + key)
        if key not in _NT_SPECIAL and key not in nt._fields:
            setattr(nt, key, val)
    return nt
