"""The typed AST of an FX file.

Takes: nothing (plain data).  Gives: small dataclasses, one per construct, each with a `span`
(offsets in the preprocessed text; `fxc.source.Unit.locate` turns it into file:line:col).
Spans and checker annotations (`type`, `symbol`) are excluded from equality, so two parses of
the same program compare equal whatever their layout (the round-trip tests rely on that).

Syntactic types are `TypeRef`s (names as written); the checker resolves them to
`fxc.types.Type` values.
"""
from __future__ import annotations

from dataclasses import dataclass, field, fields
from operator import attrgetter
from typing import Any, TypeAlias

from ..source import Span

NO_SPAN = Span(0, 0)


def _meta(default=None):
    return field(default=default, compare=False, repr=False)


@dataclass(kw_only=True)
class Node:
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


# ----------------------------------------------------------------------------- types & bits
@dataclass
class TypeRef(Node):
    """A type as written: `float4`, `MyStruct`, `vector<float,3>` (name 'vector', args
    (TypeRef('float'), 3)), `Texture2D<float4>`, `matrix` (defaults)."""

    name: str
    args: tuple = ()
    resolved: Any = _meta()  # fxc.types.Type once checked


@dataclass
class Register(Node):
    """`: register(c0)`, `: register(ps, s0)`, `: register(c0[2])` (text kept as written)."""

    profile: str | None
    slot: str


@dataclass
class Attribute(Node):
    """`[unroll]`, `[unroll(4)]`, `[loop]`, `[branch]`, `[maxvertexcount(3)]`."""

    name: str
    args: list[Expr] = field(default_factory=list)


@dataclass
class Annotation(Node):
    """One entry of `< string UIName = "x"; float2 R = {1,1}; >`."""

    type: TypeRef
    name: str
    value: Expr
    array_dims: list[Expr | None] = field(default_factory=list)


# ----------------------------------------------------------------------------- expressions
@dataclass
class Expr(Node):
    type: Any = field(default=None, compare=False, repr=False, kw_only=True)  # set by the checker


@dataclass
class IntLiteral(Expr):
    value: int
    suffix: str = ""  # "", "u", "l", "ul"
    text: str = _meta("")


@dataclass
class FloatLiteral(Expr):
    value: float
    suffix: str = ""  # "", "f", "h", "l" (double), "lf"
    text: str = _meta("")


@dataclass
class BoolLiteral(Expr):
    value: bool


@dataclass
class StringLiteral(Expr):
    """Adjacent literals are concatenated; `parts` keeps each piece's span for precise
    locations inside Script strings: [(decoded_text, Span of the literal incl. quotes)]."""

    value: str
    parts: list = _meta(None)


@dataclass
class Name(Expr):
    name: str
    symbol: Any = _meta()  # the checker's Symbol


@dataclass
class Unary(Expr):
    op: str  # '-', '+', '!', '~', '++' (prefix), '--' (prefix)
    operand: Expr


@dataclass
class Postfix(Expr):
    op: str  # '++', '--'
    operand: Expr


@dataclass
class Binary(Expr):
    op: str  # '+', '-', '*', '/', '%', '<<', '>>', '<', '>', '<=', '>=', '==', '!=', '&', '^', '|', '&&', '||'
    left: Expr
    right: Expr


@dataclass
class Assign(Expr):
    op: str  # '=', '+=', '-=', '*=', '/=', '%=', '<<=', '>>=', '&=', '|=', '^='
    target: Expr
    value: Expr


@dataclass
class Conditional(Expr):
    cond: Expr
    then: Expr
    otherwise: Expr


@dataclass
class Sequence(Expr):
    """The comma operator: `a, b` (value of the last)."""

    items: list[Expr]


@dataclass
class Cast(Expr):
    """`(float3)x`, `(MyStruct)0`, `(float[2])a`."""

    target: TypeRef
    operand: Expr
    array_dims: list[Expr] = field(default_factory=list)


@dataclass
class Constructor(Expr):
    """`float4(v.xyz, 1)`, `float2x2(1,0,0,1)`."""

    target: TypeRef
    args: list[Expr]


@dataclass
class Call(Expr):
    """A call of a user function or an intrinsic by name: `f(a, b)`, `tex2D(s, uv)`."""

    callee: str
    args: list[Expr]
    callee_span: Span = _meta(NO_SPAN)
    target: Any = _meta()  # resolved function symbol / intrinsic resolution


@dataclass
class MethodCall(Expr):
    """`tex.Sample(samp, uv)`."""

    object: Expr
    method: str
    args: list[Expr]
    target: Any = _meta()


@dataclass
class Member(Expr):
    """`s.field`, or a swizzle `v.xyz`, `m._m00_m11`, `m._11_22` (the checker decides)."""

    object: Expr
    name: str
    swizzle: Any = _meta()  # tuple of component indices (vector) or (row, col) pairs (matrix)


@dataclass
class Index(Expr):
    object: Expr
    index: Expr


@dataclass
class InitList(Expr):
    """A brace initializer `{1, 2, {3, 4},}`: flattened by the checker per HLSL rules."""

    items: list[Expr]


@dataclass
class Compile(Expr):
    """`compile vs_2_0 f(args)` (D3D9) or `CompileShader(vs_4_0, f(args))` (D3D10)."""

    profile: str
    entry: str
    args: list[Expr]
    d3d10: bool = False
    entry_span: Span = _meta(NO_SPAN)


@dataclass
class TextureRef(Expr):
    """`<tex>` in `Texture = <tex>;`. (`(tex)` parses as a plain parenthesised Name.)"""

    name: str


@dataclass
class SamplerStateBlock(Expr):
    """`sampler_state { MinFilter = Linear; Texture = <t>; }`."""

    states: list[StateAssign]


@dataclass
class NullShader(Expr):
    """`NULL` as a shader value (`PixelShader = NULL;`, `SetGeometryShader(NULL)`)."""


# ----------------------------------------------------------------------------- states
@dataclass
class StateAssign(Node):
    """`Name = value;` or `Name[i] = value;` inside a pass, sampler_state or state block."""

    name: str
    value: Expr
    index: Expr | None = None


@dataclass
class StateCall(Node):
    """D3D10 pass statements: `SetVertexShader(CompileShader(vs_4_0, f()))`,
    `SetBlendState(b, float4(0,0,0,0), 0xFFFFFFFF)`."""

    name: str
    args: list[Expr]


# ----------------------------------------------------------------------------- declarations
@dataclass
class Declarator(Node):
    name: str
    array_dims: list[Expr | None] = field(default_factory=list)  # None: `[]`
    semantic: str | None = None
    register: Register | None = None
    packoffset: str | None = None
    annotations: list[Annotation] = field(default_factory=list)
    init: Expr | None = None
    symbol: Any = _meta()


@dataclass
class VarDecl(Node):
    """`static const float a = 1, b[2] = {1, 2};` — globals, locals, cbuffer members, shader
    variables (`vertexshader vs = compile vs_3_0 f();`) and DX9 samplers/textures."""

    modifiers: list[str]  # uniform static const extern shared volatile row_major column_major precise groupshared ...
    type: TypeRef
    declarators: list[Declarator]


@dataclass
class StructField(Node):
    modifiers: list[str]  # interpolation: linear centroid nointerpolation noperspective sample
    type: TypeRef
    name: str
    array_dims: list[Expr | None] = field(default_factory=list)
    semantic: str | None = None


@dataclass
class StructDecl(Node):
    name: str
    fields: list[StructField]
    resolved: Any = _meta()


@dataclass
class Typedef(Node):
    modifiers: list[str]  # e.g. const
    type: TypeRef
    names: list[tuple[str, list]]  # (name, array_dims)


@dataclass
class BufferDecl(Node):
    """`cbuffer Name : register(b0) { float4 a; ... }` / `tbuffer`."""

    kind: str
    name: str
    register: Register | None
    members: list[VarDecl]
    annotations: list[Annotation] = field(default_factory=list)


@dataclass
class Param(Node):
    modifiers: list[str]  # in out inout uniform const + interpolation modifiers
    type: TypeRef
    name: str
    array_dims: list[Expr | None] = field(default_factory=list)
    semantic: str | None = None
    default: Expr | None = None
    symbol: Any = _meta()


@dataclass
class FunctionDecl(Node):
    modifiers: list[str]  # inline static precise ...
    return_type: TypeRef
    name: str
    params: list[Param]
    semantic: str | None = None
    body: Block | None = None  # None: a prototype
    attributes: list[Attribute] = field(default_factory=list)
    name_span: Span = _meta(NO_SPAN)
    symbol: Any = _meta()


@dataclass
class StateObjectDecl(Node):
    """`BlendState NoBlend { BlendEnable[0] = FALSE; };`, `SamplerState s { Filter = ...; };`,
    `DepthStencilState`, `RasterizerState` (optionally an array: `BlendState b[2] {...}`)."""

    kind: str
    name: str
    states: list[StateAssign]
    array_dims: list[Expr | None] = field(default_factory=list)
    annotations: list[Annotation] = field(default_factory=list)


@dataclass
class Pass(Node):
    name: str | None
    annotations: list[Annotation]
    states: list[StateAssign | StateCall]


@dataclass
class Technique(Node):
    keyword: str  # 'technique' | 'technique10' | 'technique11'
    name: str | None
    annotations: list[Annotation]
    passes: list[Pass]


# ----------------------------------------------------------------------------- statements
@dataclass
class Stmt(Node):
    pass


@dataclass
class Block(Stmt):
    stmts: list[Stmt]


@dataclass
class DeclStmt(Stmt):
    decl: VarDecl | StructDecl | Typedef


@dataclass
class ExprStmt(Stmt):
    expr: Expr | None  # None: the empty statement `;`


@dataclass
class If(Stmt):
    cond: Expr
    then: Stmt
    otherwise: Stmt | None = None
    attributes: list[Attribute] = field(default_factory=list)


@dataclass
class For(Stmt):
    init: Stmt | None  # DeclStmt or ExprStmt
    cond: Expr | None
    step: Expr | None
    body: Stmt
    attributes: list[Attribute] = field(default_factory=list)


@dataclass
class While(Stmt):
    cond: Expr
    body: Stmt
    attributes: list[Attribute] = field(default_factory=list)


@dataclass
class DoWhile(Stmt):
    body: Stmt
    cond: Expr
    attributes: list[Attribute] = field(default_factory=list)


@dataclass
class Case(Node):
    labels: list[Expr | None]  # None: `default`
    body: list[Stmt]


@dataclass
class Switch(Stmt):
    expr: Expr
    cases: list[Case]
    attributes: list[Attribute] = field(default_factory=list)


@dataclass
class Return(Stmt):
    value: Expr | None = None


@dataclass
class Break(Stmt):
    pass


@dataclass
class Continue(Stmt):
    pass


@dataclass
class Discard(Stmt):
    pass


# ----------------------------------------------------------------------------- the file
# (annotations only: `from __future__ import annotations` keeps them unevaluated, so no typing import)
TopLevel: TypeAlias = "VarDecl | StructDecl | Typedef | BufferDecl | FunctionDecl | StateObjectDecl | Technique"


@dataclass
class TranslationUnit(Node):
    decls: list[TopLevel]


def _child_fields(cls) -> tuple[str, ...]:
    """The fields of a node class that hold syntax: those compared for equality (spans and
    checker annotations are `compare=False`)."""
    names = _CHILD_FIELDS.get(cls)
    if names is None:
        names = tuple(f.name for f in fields(cls) if f.compare)
        _CHILD_FIELDS[cls] = names
    return names


_CHILD_FIELDS: dict = {}


def walk(node):
    """Yield `node` and every Node below it (depth first, source order)."""
    stack = [node]
    pop = stack.pop
    push = stack.extend
    how = _WALK
    while stack:
        n = pop()
        h = how.get(n.__class__)
        if h is None:
            h = _walk_how(n.__class__)
        if h is _LEAF:
            continue
        if h is _SEQ:
            push(reversed(n))
            continue
        yield n
        push(reversed(h(n)))


_LEAF, _SEQ = object(), object()
_WALK: dict = {}  # class -> _LEAF, _SEQ or a getter of its child fields (a tuple)


def _walk_how(cls):
    """How `walk` treats an instance of `cls`: a Node (a getter of its child fields, in order),
    a list/tuple (its items) or a leaf."""
    if issubclass(cls, Node):
        names = _child_fields(cls)
        if len(names) >= 2:
            h = attrgetter(*names)
        elif names:
            one = attrgetter(names[0])

            def h(n):
                return (one(n),)
        else:
            def h(n):
                return ()
    elif issubclass(cls, (list, tuple)):
        h = _SEQ
    else:
        h = _LEAF
    _WALK[cls] = h
    return h
