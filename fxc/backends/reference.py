"""A float64 numpy *reference backend*: one pass's vertex and pixel shaders interpreted from the
checked HLSL AST, vectorised over N lanes (vertices or pixels).

Takes: an `Effect` (with its checked `Program`), a technique and a pass name -- the same checked
AST the GLSL backend translates (`fxc.backends.glsl`); the pass's entry points and their bound
`uniform` arguments come from `effect.technique(t).passes[i].vertex / .pixel`.  Gives: a
`ReferencePass` whose `run_vertex` / `run_pixel` evaluate the HLSL with HLSL semantics in float64
numpy, or None and a located FX5000 diagnostic ("reference backend: <what> is not supported")
when the pass uses something it cannot evaluate.  `compile_pass_reference` never raises for user
input (an internal failure is FX9999; FXC_DEBUG=1 lets it through).

    rp = compile_pass_reference(effect, "Tech", "P0")
    rp.vertex_inputs   # [("POSITION", 0, 4), ("TEXCOORD", 0, 2)]   (SEMANTIC upper, index, components)
    rp.pixel_inputs    # [("TEXCOORD", 0, 2), ("VPOS", 0, 2)]       (system values included)
    rp.samplers        # effect sampler / texture parameters the pass reads (bound args included)
    rp.uniforms        # numeric / struct uniform parameters the pass reads (an extra)
    out = rp.run_vertex({("POSITION", 0): pos}, {"WorldViewProj": flat16})   # {(SEM, i): (N, k)}
    res = rp.run_pixel({("TEXCOORD", 0): uv_hw2}, uniforms, textures, grid=(H, W))
    res.outputs[("COLOR", 0)], res.depth, res.discarded                         # (H,W,4) (H,W) (H,W)
    evaluate_preshader(effect, state_value.expr, {"Threshold": [0.57]})         # a D3DX preshader
                                                                                # (float32 arithmetic)

Values (the contract with `fxc.backends.reference_intrinsics`).  A value of HLSL type T for N
lanes is a numpy array: scalar (N,), vector (N, k), matrix (N, R, C) (element [n, r, c] is row r,
column c as HLSL indexes it), array of T (N, L, *shape of T); a struct is a dict field -> value,
an array of structs (or samplers) a list; a sampler / texture is the object the caller put in
`textures` under the parameter's name (None when absent).  Kinds: float / half / double /
min16float -> float64; int -> int64 wrapped to the int32 range after every operation; uint ->
int64 wrapped to [0, 2**32); bool -> numpy bool.  Values are never modified in place (a write
makes a new array), so they may be shared freely; intrinsics must not modify their arguments.
Intrinsic calls convert each argument to the `Resolution`'s parameter type, then call
`INTRINSICS[name](ev, args, res, call)`, which returns the result (of `res.ret`'s type), or
`(result, {arg_index: new_value})` for out parameters (sincos, modf, frexp), written back under
the active mask.  Texture methods call `METHODS[name](ev, obj, args, res, call)` (obj: the
texture's object; a SamplerState argument is its object too).  `ev` offers: `n`, `mask` (the
active lanes, (N,) bool), `grid` ((H, W) for pixel runs, lane = y * W + x, row 0 at the top;
None for vertex runs), `stage`, `profile`, `textures`, `effect`, `discard(lanes)` (clip),
`sampler_name(expr)` (the effect sampler an argument names, through bound parameters) and
`warn(code, message, span)`.  Module helpers for intrinsics: `to_kind`, `wrap_int`,
`convert_value`, `zero_value`, `shape_of`.  When `reference_intrinsics` is importable its tables
win; a small private fallback (dot, normalize, lerp, saturate, mul, min, max, abs, pow, sqrt,
frac, fmod, tex2D point sampling ...) fills the names it lacks.

Semantics and documented choices:
- Row-vector `mul` (mul(v, M) = v M; mul(M, v) = M v), row-major constructors
  (`float2x2(a, b, c, d)` rows (a, b), (c, d)), `M[i]` row i, `_m01` row 0 column 1; matrices
  `*` component-wise.
- Every implicit conversion the checker annotates is applied: scalar splat, vector / matrix
  truncation (float4 -> float3 keeps .xyz, float4x4 -> float3x3 the upper-left block),
  vector <-> matrix of the same size in row-major order, kind conversions.  float -> int / uint
  truncates toward zero, NaN gives 0 and out-of-range values clamp to the target range (D3D10
  ftoi / ftou); bool -> number is 1 / 0; number -> bool is `!= 0`.
- int `/` and `%` truncate toward zero (the remainder has the dividend's sign); division or
  remainder by zero gives -1 for int and 0xFFFFFFFF for uint (D3D10 udiv); shifts use the low
  5 bits of the count; float `%` and fmod truncate (sign of x); float division by zero is IEEE.
- Compound assignment `a op= b` is `a = (T)(a op b)` computed in the wider kind of a and b (C
  semantics: `int i = 3; i *= 1.5;` gives 4).
- `?:` evaluates both sides and selects per component (per lane for a scalar condition);
  `&&` / `||` evaluate both sides (no short-circuit, SM <= 5) and are component-wise on vectors.
- Control flow runs under lane masks: if / else, for / while / do with break / continue,
  switch (with fall-through), early `return`, `discard` (the lane's discard flag is set and the
  lane stops), user calls with in / out / inout parameters (copy-in, copy-out left to right;
  an `out` parameter starts at 0).  A loop runs until no lane is active; after 65536 iterations
  it stops and reports FX5001 "reference: loop ran over 65536 iterations" (a warning in
  `rp.diagnostics`, at the loop).
- Assignments write only the active lanes.  Indexing with a lane-varying index: an out-of-range
  read gives 0, an out-of-range write is ignored (D3D10 indexable temporaries / constant
  buffers); an index is converted to int first (a float index truncates).
- Uninitialised locals and `out` parameters start at 0.  `static` globals (in declaration
  order) and `static` locals are initialised once at the start of each run, as the GLSL backend
  does; const globals with a folded value use it.  An effect parameter a function writes (D3D9
  compatibility, SM1-3 only: the effect model rejects it for SM4+) is a copy of its own in each
  run, starting at the uniform's value; the uniforms passed in are never changed.
- Uniforms come as the runtime keeps them: `dict[name] -> flat float64 array` in HLSL element
  order (a floatRxC matrix row-major, r * C + c, whatever the packing pragma; arrays
  concatenated; bool / int parameters as floats, converted by value); a one-value array splats;
  struct-typed uniforms take a dict of flat arrays by field name (nested dicts for nested
  structs, a list of dicts for arrays of structs) or one flat array in field order.  Parameters
  missing from `uniforms` use their folded default (`VarSymbol.value`) or 0.
- Entry inputs: a missing attribute / varying reads as 0; a supplied one with fewer components
  than the input is padded with 0, except that a 4-component POSITION input (any index) gets
  w = 1 (the D3D9 default for a missing w); other semantics get w = 0.  Inputs are converted
  by value to the parameter's kind.
  SV_VertexID is the lane index and SV_InstanceID 0 unless `attributes` gives them.  Pixel
  system values: `frag_coord` is the D3D10 SV_Position of each pixel, (x + 0.5, y + 0.5, z, w)
  with row 0 at the top (None: z = 0, w = 1); SV_Position reads it; VPOS (and POSITION0) reads
  it with xy - 0.5 in SM1-3 profiles (D3D9 pixel centres at integers) as the GLSL backend does;
  VFACE reads varyings[("VFACE", 0)] or +1; SV_IsFrontFace true.  The reported input lists are
  the GLSL backend's view (`PassGen.signature`: the struct fields the stage reads); every field
  with a semantic is filled when given.
- Outputs: `run_vertex` gives each semantic leaf of the return value and out parameters as
  float64 (N, k) (k its component count, a matrix flattened row-major; the first leaf of a
  semantic wins), POSITION / SV_Position included, with no GL y-flip or half-pixel fix-ups.
  `run_pixel` gives COLOR / SV_Target n as ("COLOR", n) (H, W, 4), converted as the GLSL backend
  does (a scalar splats; a shorter vector is padded with 0 and w = 1), DEPTH / SV_Depth as
  `depth`, and `discarded`; outputs at discarded pixels hold whatever the shader had computed.
  A pass without a pixel shader outputs its COLOR0 varying (or 1, 1, 1, 1) like the GLSL
  backend's null fragment shader.
- Not supported (FX5000 at compile time): geometry / hull / domain / compute shaders, passes
  without a vertex shader (fixed function), intrinsics and texture methods neither table
  implements, local sampler / texture variables, unsized arrays, recursion, strings and
  effect-only expressions (compile, sampler_state, state objects) in shader code, static local
  initialisers that read locals, uniform entry parameters without a value.
- Run-time: bad argument shapes raise `ReferenceRunError`; a texture the caller did not supply
  is passed to the intrinsic as None (what happens then is the intrinsic's business); an array
  of samplers indexed per lane uses the first active lane's index.
"""
from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np

from ..ir import reach as dce
from .. import types as T
from ..check import FunctionSymbol, Values, VarSymbol
from ..diagnostics import Diagnostics
from ..intrinsics import Resolution
from ..syntax import ast as A
from ..effect import is_d3d9_profile
from .glsl import VERTEX_ID_SEMANTICS, IOLeaf, PassGen, _ps_builtin_in, find_pass, split_semantic

LOOP_LIMIT = 65536

__all__ = ["compile_pass_reference", "compile_texture_shader_reference", "TextureShaderReference", "ReferencePass",
           "PixelResult", "Evaluator", "INTRINSICS", "METHODS", "to_kind", "wrap_int", "convert_value", "zero_value",
           "shape_of", "LOOP_LIMIT", "evaluate_preshader", "PreshaderError"]


# ============================================================================ value helpers
_FLOAT_KINDS = (T.FLOAT, T.HALF, T.DOUBLE, None)
_DTYPES = {T.FLOAT: np.float64, T.INT: np.int64, T.UINT: np.int64, T.BOOL: np.bool_}


def base_kind(k) -> str:
    """float / int / uint / bool (half, double and None are float)."""
    return T.FLOAT if k in _FLOAT_KINDS else k


def _is_num(t) -> bool:
    return isinstance(t, (T.Scalar, T.Vector, T.Matrix))


def _leaf(t):
    while isinstance(t, T.Array):
        t = t.elem
    return t


def _is_np(t) -> bool:
    """Whether values of `t` are one numpy array (numeric, or arrays of numeric)."""
    return _is_num(_leaf(t))


def shape_of(t) -> tuple:
    """The per-lane shape of a numeric type (or an array of one)."""
    if isinstance(t, T.Scalar):
        return ()
    if isinstance(t, T.Vector):
        return (t.n,)
    if isinstance(t, T.Matrix):
        return (t.rows, t.cols)
    if isinstance(t, T.Array):
        return (t.length or 0,) + shape_of(t.elem)
    raise TypeError(f"'{t.name()}' has no array shape")


def wrap_int(a, kind):
    """An int64 array wrapped to the int32 (int) or uint32 (uint) range."""
    k = base_kind(kind)
    if k == T.UINT:
        return np.bitwise_and(a, 0xFFFFFFFF)
    if k == T.INT:
        return np.bitwise_and(a + 0x80000000, 0xFFFFFFFF) - 0x80000000
    return a


def to_kind(a, kind):
    """Kind conversion by value: to float64, bool (`!= 0`), or int / uint (floats truncate toward
    zero, NaN -> 0, out of range clamps; integers wrap)."""
    d = base_kind(kind)
    a = np.asarray(a)
    if d == T.FLOAT:
        return a.astype(np.float64)
    if d == T.BOOL:
        return a != 0
    if a.dtype.kind == "f":
        f = np.trunc(np.where(np.isnan(a), 0.0, a))
        lo, hi = (-2.0 ** 31, 2.0 ** 31 - 1) if d == T.INT else (0.0, 2.0 ** 32 - 1)
        return np.clip(f, lo, hi).astype(np.int64)
    return wrap_int(a.astype(np.int64), d)


def zero_value(t, n: int):
    """The all-zero value of `t` for n lanes (None for samplers, textures, strings)."""
    if _is_np(t):
        return np.zeros((n,) + shape_of(t), _DTYPES[base_kind(_leaf(t).kind)])
    if isinstance(t, T.StructType):
        return {f.name: zero_value(f.type, n) for f in t.fields}
    if isinstance(t, T.Array):
        return [zero_value(t.elem, n) for _ in range(t.length or 0)]
    return None


def _conv_num(v, src, dst, pad_w=False):
    v = np.asarray(v)
    n = v.shape[0]
    if isinstance(src, T.Matrix) and isinstance(dst, T.Matrix) and src.size > 1:
        out = v[:, :dst.rows, :dst.cols]
        return to_kind(out, dst.kind)
    flat = v.reshape(n, -1)
    m, k = flat.shape[1], dst.size
    if m == 1 and k > 1:
        flat = np.repeat(flat, k, axis=1)
    elif k < m:
        flat = flat[:, :k]
    elif k > m:  # only at the entry boundary (outputs to float4): pad 0, w = 1
        pad = np.zeros((n, k - m), flat.dtype)
        if pad_w:
            pad[:, -1] = 1
        flat = np.concatenate([flat, pad], axis=1)
    return to_kind(flat, dst.kind).reshape((n,) + shape_of(dst))


def convert_value(v, src, dst, pad_w=False):
    """HLSL conversion of a value of type `src` to `dst` (splat, truncation, reshape, kind).
    Non-numeric values (structs of the same type, samplers) pass through."""
    if src is None or dst is None or src == dst or isinstance(src, T.ErrorType) or isinstance(dst, T.ErrorType):
        return v
    if _is_num(src) and _is_num(dst):
        return _conv_num(v, src, dst, pad_w)
    if isinstance(src, T.Array) and isinstance(dst, T.Array):
        if src.elem == dst.elem:
            return v
        if isinstance(v, np.ndarray) and _is_np(src) and _is_np(dst):
            n, L = v.shape[:2]
            inner = convert_value(v.reshape((n * L,) + v.shape[2:]), src.elem, dst.elem)
            return inner.reshape((n, L) + inner.shape[1:])
        return [convert_value(x, src.elem, dst.elem) for x in v]
    return v


def select(mask, a, b):
    """Per lane: a where mask, else b (any value shape)."""
    if mask.all():
        return a
    if not mask.any():
        return b
    if isinstance(b, dict):
        return {k: select(mask, a[k], b[k]) for k in b}
    if isinstance(b, list):
        return [select(mask, x, y) for x, y in zip(a, b)]
    if isinstance(b, np.ndarray) or isinstance(a, np.ndarray):
        nd = max(np.ndim(a), np.ndim(b))
        return np.where(mask.reshape((-1,) + (1,) * (nd - 1)), a, b)
    return a


def _const_flat(values) -> np.ndarray:
    out = []
    for v in values:
        out.append(float(v) if isinstance(v, (bool, int, float)) else 0.0)
    return np.asarray(out, np.float64)


def _json_flat(v, out):
    if isinstance(v, (list, tuple)):
        for x in v:
            _json_flat(x, out)
    elif isinstance(v, dict):
        for x in v.values():
            _json_flat(x, out)
    elif isinstance(v, (bool, int, float)):
        out.append(float(v))
    else:
        out.append(0.0)
    return out


def _from_flat(flat, pos, t, n):
    if _is_np(t):
        size = t.size
        chunk = flat[pos:pos + size]
        if len(chunk) < size:
            chunk = np.concatenate([chunk, np.zeros(size - len(chunk))])
        v = to_kind(chunk, _leaf(t).kind).reshape(shape_of(t))
        return np.ascontiguousarray(np.broadcast_to(v, (n,) + v.shape)), pos + size
    if isinstance(t, T.StructType):
        out = {}
        for f in t.fields:
            out[f.name], pos = _from_flat(flat, pos, f.type, n)
        return out, pos
    if isinstance(t, T.Array):
        out = []
        for _ in range(t.length or 0):
            x, pos = _from_flat(flat, pos, t.elem, n)
            out.append(x)
        return out, pos
    return None, pos


def value_from_flat(flat, t, n):
    """A value of `t` for n lanes from a flat list of numbers in HLSL element order."""
    return _from_flat(np.asarray(flat, np.float64).ravel(), 0, t, n)[0]


def _from_spec(spec, t, n):
    """A uniform's value from what the caller gave: a flat array, or dicts / lists for structs."""
    if isinstance(t, T.StructType) and isinstance(spec, dict):
        return {f.name: _from_spec(spec[f.name], f.type, n) if f.name in spec else zero_value(f.type, n)
                for f in t.fields}
    if isinstance(t, T.Array) and not _is_np(t) and isinstance(spec, (list, tuple)) and spec and \
            isinstance(spec[0], (dict, list, tuple)):
        out = [_from_spec(s, t.elem, n) for s in spec[:t.length or 0]]
        return out + [zero_value(t.elem, n) for _ in range((t.length or 0) - len(out))]
    flat = np.asarray(spec, np.float64).ravel()
    if flat.size == 1 and t.size > 1 and _is_np(t):
        flat = np.full(t.size, flat[0])
    return _from_flat(flat, 0, t, n)[0]


def _components(v, t, out):
    """The scalar components of a value in HLSL order: [(kind, (N,) array)]."""
    if _is_num(t):
        flat = np.asarray(v).reshape(v.shape[0], -1)
        out.extend((t.kind, flat[:, i]) for i in range(flat.shape[1]))
    elif isinstance(t, T.Array):
        for j in range(t.length or 0):
            _components(v[:, j] if isinstance(v, np.ndarray) else v[j], t.elem, out)
    elif isinstance(t, T.StructType):
        for f in t.fields:
            _components(v[f.name], f.type, out)
    return out


def _build(t, it, n):
    """A value of `t` from an iterator of components (brace initialisers, casts to structs)."""
    if _is_num(t):
        comps = [to_kind(next(it)[1], t.kind) for _ in range(t.size)]
        if isinstance(t, T.Scalar):
            return comps[0]
        return np.stack(comps, axis=1).reshape((n,) + shape_of(t))
    if isinstance(t, T.Array):
        elems = [_build(t.elem, it, n) for _ in range(t.length or 0)]
        return np.stack(elems, axis=1) if _is_np(t) else elems
    if isinstance(t, T.StructType):
        return {f.name: _build(f.type, it, n) for f in t.fields}
    return None


# ============================================================================ intrinsics
class _Fallback:
    """The few intrinsics the reference needs before `reference_intrinsics` exists."""

    @staticmethod
    def ret(v, res):
        if _is_num(res.ret):
            k = base_kind(res.ret.kind)
            v = np.asarray(v)
            if k == T.FLOAT:
                return v.astype(np.float64)
            if k == T.BOOL:
                return v.astype(bool)
            return wrap_int(v.astype(np.int64), k)
        return v


def _cw(fn):
    return lambda ev, a, res, call: _Fallback.ret(fn(*a), res)


def _dot(a, b):
    return a * b if a.ndim == 1 else np.sum(a * b, axis=-1)


def _mul(ev, a, res, call):
    x, y = a
    ta, tb = res.params[0].type, res.params[1].type
    if isinstance(ta, T.Scalar) or isinstance(tb, T.Scalar):
        if isinstance(ta, T.Scalar) and not isinstance(tb, T.Scalar):
            x = x.reshape((-1,) + (1,) * (y.ndim - 1))
        elif isinstance(tb, T.Scalar) and not isinstance(ta, T.Scalar):
            y = y.reshape((-1,) + (1,) * (x.ndim - 1))
        r = x * y
    elif isinstance(ta, T.Vector) and isinstance(tb, T.Vector):
        r = np.sum(x * y, axis=1)
    elif isinstance(ta, T.Vector):
        r = np.einsum("nr,nrc->nc", x, y)
    elif isinstance(tb, T.Vector):
        r = np.einsum("nrc,nc->nr", x, y)
    else:
        r = np.einsum("nrk,nkc->nrc", x, y)
    return _Fallback.ret(r, res)


def _normalize(ev, a, res, call):
    v = a[0]
    ln = np.sqrt(np.sum(v * v, axis=-1, keepdims=True)) if v.ndim > 1 else np.abs(v)
    return v / ln


def _tex2d(ev, a, res, call):
    tex, uv = a[0], a[1]
    n = uv.shape[0]
    if tex is None:
        return np.zeros((n, 4))
    img = np.asarray(tex, np.float64)
    if img.ndim == 2:
        img = img[:, :, None]
    h, w = img.shape[:2]
    x = np.clip(np.floor(uv[:, 0] * w), 0, w - 1).astype(np.int64)
    y = np.clip(np.floor(uv[:, 1] * h), 0, h - 1).astype(np.int64)
    t = img[y, x]
    out = np.zeros((n, 4))
    out[:, 3] = 1.0
    out[:, :min(4, t.shape[1])] = t[:, :4]
    return out


def _clip(ev, a, res, call):
    v = a[0]
    ev.discard(np.any(v.reshape(v.shape[0], -1) < 0, axis=1))
    return None


_FALLBACK_INTRINSICS = {
    "abs": _cw(np.abs), "min": _cw(np.minimum), "max": _cw(np.maximum),
    "clamp": _cw(lambda x, lo, hi: np.minimum(np.maximum(x, lo), hi)),
    "saturate": _cw(lambda x: np.clip(x, 0.0, 1.0)), "lerp": _cw(lambda x, y, s: x + s * (y - x)),
    "pow": _cw(np.power), "sqrt": _cw(np.sqrt), "rsqrt": _cw(lambda x: 1.0 / np.sqrt(x)),
    "frac": _cw(lambda x: x - np.floor(x)), "fmod": _cw(np.fmod), "floor": _cw(np.floor),
    "ceil": _cw(np.ceil), "trunc": _cw(np.trunc), "round": _cw(np.rint), "sin": _cw(np.sin),
    "cos": _cw(np.cos), "tan": _cw(np.tan), "exp": _cw(np.exp), "exp2": _cw(np.exp2), "log": _cw(np.log),
    "log2": _cw(np.log2), "step": _cw(lambda e, x: (x >= e).astype(np.float64)),
    "smoothstep": _cw(lambda e0, e1, x: (lambda t: t * t * (3 - 2 * t))(np.clip((x - e0) / (e1 - e0), 0, 1))),
    "dot": _cw(_dot), "cross": _cw(lambda a, b: np.cross(a, b)), "normalize": _normalize,
    "length": _cw(lambda v: np.sqrt(_dot(v, v))), "distance": _cw(lambda a, b: np.sqrt(_dot(a - b, a - b))),
    "reflect": _cw(lambda i, nn: i - 2.0 * _dot(nn, i)[:, None] * nn), "mul": _mul,
    "transpose": _cw(lambda m: np.swapaxes(m, 1, 2)),
    "any": _cw(lambda v: np.any(v.reshape(v.shape[0], -1) != 0, axis=1)),
    "all": _cw(lambda v: np.all(v.reshape(v.shape[0], -1) != 0, axis=1)),
    "clip": _clip, "sincos": lambda ev, a, res, call: (None, {1: np.sin(a[0]), 2: np.cos(a[0])}),
    "tex2D": _tex2d,
}
_FALLBACK_METHODS: dict = {}

try:  # the other half of the reference backend: its tables win, the fallback fills gaps
    from .reference_intrinsics import INTRINSICS as _RI, METHODS as _RM
    INTRINSICS = {**_FALLBACK_INTRINSICS, **_RI}
    METHODS = {**_FALLBACK_METHODS, **_RM}
except ImportError:
    INTRINSICS = dict(_FALLBACK_INTRINSICS)
    METHODS = dict(_FALLBACK_METHODS)


# ============================================================================ records
@dataclass
class PixelResult:
    outputs: dict  # ("COLOR", n) -> (H, W, 4) float64
    depth: np.ndarray | None  # (H, W)
    discarded: np.ndarray  # (H, W) bool


class Unsupported(Exception):
    def __init__(self, what, span=None):
        super().__init__(what)
        self.what, self.span = what, span


class ReferenceRunError(Exception):
    """A bad argument to run_vertex / run_pixel (shapes, sizes)."""


class _Frame:
    __slots__ = ("fn", "env", "ret")

    def __init__(self, fn, env, ret):
        self.fn, self.env, self.ret = fn, env, ret


class _Ctx:
    __slots__ = ("broken", "continued")

    def __init__(self, n):
        self.broken = np.zeros(n, bool)
        self.continued = np.zeros(n, bool)


_COMPARE = {"<": np.less, ">": np.greater, "<=": np.less_equal, ">=": np.greater_equal,
            "==": np.equal, "!=": np.not_equal}
_VALUES = Values()


def _fold_int(e):
    c = _VALUES.fold(e)
    if c is None or not c.values or not isinstance(c.values[0], (bool, int, float)):
        return None
    return int(c.values[0])


# ============================================================================ the evaluator
class Evaluator:
    """One run of one stage over n lanes (the `ev` intrinsics receive)."""

    def __init__(self, rp: "ReferencePass", stage: str, ep, n: int, uniforms, textures, grid):
        self.rp = rp
        self.effect = rp.effect
        self.program = rp.effect.program
        self.stage = stage
        self.entry = ep
        self.profile = ep.profile if ep is not None else None
        self.n = n
        self.grid = grid
        self.mask = np.ones(n, bool)
        self.discarded = np.zeros(n, bool)
        self.uniforms = uniforms or {}
        self.textures = textures or {}
        self.statics: dict = {}  # static globals
        self.static_locals: dict = {}
        self.copies: dict = {}  # written effect parameters (D3D9 compatibility): this run's own copy
        self.ucache: dict = {}
        self.frames: list[_Frame] = []
        self.breaks: list[_Ctx] = []
        self.conts: list[_Ctx] = []
        self._lits: dict = {}
        self._ar = np.arange(n)

    # -- services for intrinsics ------------------------------------------------------------
    def discard(self, lanes=None):
        m = self.mask if lanes is None else (self.mask & np.asarray(lanes, bool))
        if m.any():
            self.discarded = self.discarded | m
            self.mask = self.mask & ~m

    def warn(self, code, message, span=None):
        self.rp.diagnostics.warning(code, message, span)

    def sampler_name(self, e) -> str | None:
        """The effect sampler / texture parameter an argument expression names (bound entry
        parameters resolved), or None."""
        if isinstance(e, A.Name) and isinstance(e.symbol, VarSymbol):
            sym = e.symbol
            if sym.storage in ("global", "cbuffer", "static"):
                return sym.name
            return self.rp._bound_sampler.get(sym)
        return None

    # -- variables --------------------------------------------------------------------------
    def read_var(self, sym):
        if sym in self.static_locals:
            return self.static_locals[sym]
        st = sym.storage
        if st in ("local", "param"):
            env = self.frames[-1].env
            if sym in env:
                return env[sym]
            v = zero_value(sym.type, self.n)
            env[sym] = v
            return v
        base = _leaf(sym.type)
        if isinstance(base, (T.SamplerType, T.TextureType)):
            return self.textures.get(sym.name)
        if st == "static":
            if sym not in self.statics:
                self.init_static(sym)
            return self.statics[sym]
        if sym in self.copies:
            return self.copies[sym]
        return self.uniform_value(sym)

    def write_var(self, sym, v):
        if sym in self.static_locals:
            self.static_locals[sym] = v
        elif sym.storage in ("local", "param"):
            self.frames[-1].env[sym] = v
        elif sym.storage == "static":
            self.statics[sym] = v
        else:  # an effect parameter (D3D9 compatibility): this run's copy, the uniform unchanged
            self.copies[sym] = v

    def uniform_value(self, sym):
        v = self.ucache.get(sym)
        if v is None:
            spec = self.uniforms.get(sym.name)
            if spec is not None:
                v = _from_spec(spec, sym.type, self.n)
            elif sym.value is not None:
                v = value_from_flat(_const_flat(sym.value.values), sym.type, self.n)
            else:
                v = zero_value(sym.type, self.n)
            self.ucache[sym] = v
        return v

    def _init_value(self, sym, init):
        t = sym.type
        if sym.const and sym.value is not None and (_is_np(t) or isinstance(t, T.StructType)):
            return value_from_flat(_const_flat(sym.value.values), t, self.n)
        if init is None:
            return zero_value(t, self.n)
        if isinstance(init, A.InitList):
            return self.init_list(init, t)
        return convert_value(self.eval(init), init.type, t)

    def init_static(self, sym):
        init = sym.declarator.init if isinstance(sym.declarator, A.Declarator) else None
        saved = self.mask
        self.mask = np.ones(self.n, bool)
        self.frames.append(_Frame(None, {}, None))
        try:
            self.statics[sym] = self._init_value(sym, init)
        finally:
            self.frames.pop()
            self.mask = saved

    def init_statics(self):
        for sym in self.rp._statics[self.stage]:
            if sym not in self.statics:
                self.init_static(sym)
        saved = self.mask
        self.mask = np.ones(self.n, bool)
        self.frames.append(_Frame(None, {}, None))
        try:
            for sym, dcl in self.rp._static_locals[self.stage]:
                self.static_locals[sym] = self._init_value(sym, dcl.init)
        finally:
            self.frames.pop()
            self.mask = saved

    # -- lvalues ----------------------------------------------------------------------------
    def index_value(self, ie):
        if isinstance(ie, A.IntLiteral):
            return int(ie.value)
        v = convert_value(self.eval(ie), ie.type, T.INT_T if base_kind(ie.type.kind) != T.UINT else T.UINT_T)
        v = np.asarray(v)
        if v.size and (v == v[0]).all():
            return int(v[0])
        return v

    def lvalue(self, e):
        steps = []
        while True:
            if isinstance(e, A.Member):
                ot = e.object.type
                steps.append(("f", e.name, ot) if isinstance(ot, T.StructType) else ("sw", e.swizzle, ot))
                e = e.object
            elif isinstance(e, A.Index):
                steps.append(("i", self.index_value(e.index), e.object.type))
                e = e.object
            elif isinstance(e, A.Name) and isinstance(e.symbol, VarSymbol):
                break
            else:
                raise Unsupported(f"assignment to {type(e).__name__}", e.span)
        steps.reverse()
        return e.symbol, steps

    def read_lvalue(self, lv):
        sym, steps = lv
        v = self.read_var(sym)
        for st in steps:
            v = self.get_step(v, st)
        return v

    def write_lvalue(self, lv, new, mask=None):
        sym, steps = lv
        m = self.mask if mask is None else mask
        if not m.any():
            return
        cur = self.read_var(sym)
        self.write_var(sym, self._write(cur, steps, new, m))

    def get_step(self, v, st):
        kind, arg, ot = st
        if kind == "f":
            return v[arg]
        if kind == "sw":
            if isinstance(ot, T.Matrix):
                comps = [v[:, r, c] for r, c in arg]
            elif isinstance(ot, T.Scalar):
                comps = [v for _ in arg]
            else:
                return v[:, arg[0]] if len(arg) == 1 else v[:, list(arg)]
            return comps[0] if len(comps) == 1 else np.stack(comps, axis=1)
        # index
        if isinstance(v, list):
            L = len(v)
            if isinstance(arg, int):
                return v[arg] if 0 <= arg < L else zero_value(ot.elem, self.n)
            out = zero_value(ot.elem, self.n)
            for j in range(L):
                out = select(arg == j, v[j], out)
            return out
        if isinstance(ot, T.Scalar) or v is None:
            return v
        L = v.shape[1]
        if isinstance(arg, int):
            return v[:, arg] if 0 <= arg < L else np.zeros((v.shape[0],) + v.shape[2:], v.dtype)
        inb = (arg >= 0) & (arg < L)
        out = v[self._ar, np.clip(arg, 0, L - 1)]
        if not inb.all():
            out = np.where(inb.reshape((-1,) + (1,) * (out.ndim - 1)), out, np.zeros_like(out))
        return out

    def _write(self, cur, steps, new, mask):
        if not steps:
            return select(mask, new, cur)
        st, rest = steps[0], steps[1:]
        kind, arg, ot = st
        if kind == "f":
            out = dict(cur)
            out[arg] = self._write(cur[arg], rest, new, mask)
            return out
        if kind == "sw":
            if isinstance(ot, T.Scalar):
                return self._write(cur, rest, new, mask)
            nsub = self._write(self.get_step(cur, st), rest, new, mask)
            out = cur.copy()
            if isinstance(ot, T.Matrix):
                for j, (r, c) in enumerate(arg):
                    out[:, r, c] = nsub if len(arg) == 1 else nsub[:, j]
            elif len(arg) == 1:
                out[:, arg[0]] = nsub
            else:
                out[:, list(arg)] = nsub
            return out
        if isinstance(cur, list):
            L = len(cur)
            out = list(cur)
            if isinstance(arg, int):
                if 0 <= arg < L:
                    out[arg] = self._write(cur[arg], rest, new, mask)
                return out
            for j in range(L):
                m = mask & (arg == j)
                if m.any():
                    out[j] = self._write(cur[j], rest, new, m)
            return out
        if isinstance(ot, T.Scalar):
            return self._write(cur, rest, new, mask)
        L = cur.shape[1]
        if isinstance(arg, int):
            if not 0 <= arg < L:
                return cur  # out-of-range writes are ignored
            out = cur.copy()
            out[:, arg] = self._write(cur[:, arg], rest, new, mask)
            return out
        inb = (arg >= 0) & (arg < L)
        ic = np.clip(arg, 0, L - 1)
        elem = cur[self._ar, ic]
        nelem = self._write(elem, rest, new, mask & inb)
        out = cur.copy()
        out[self._ar[inb], ic[inb]] = nelem[inb]
        return out

    # -- expressions ------------------------------------------------------------------------
    def eval(self, e):
        m = getattr(self, "_x_" + type(e).__name__, None)
        if m is None:
            raise Unsupported(f"{type(e).__name__} in shader code", e.span)
        return m(e)

    def _lit(self, e, value, dtype):
        v = self._lits.get(id(e))
        if v is None:
            v = self._lits[id(e)] = np.full(self.n, value, dtype)
        return v

    def _x_IntLiteral(self, e):
        k = base_kind((e.type or T.INT_T).kind)
        if k == T.FLOAT:
            return self._lit(e, float(e.value), np.float64)
        if k == T.BOOL:
            return self._lit(e, bool(e.value), bool)
        return self._lit(e, int(wrap_int(np.int64(e.value & 0xFFFFFFFF), k)), np.int64)

    def _x_FloatLiteral(self, e):
        return self._lit(e, float(e.value), np.float64)

    def _x_BoolLiteral(self, e):
        return self._lit(e, bool(e.value), bool)

    def _x_Name(self, e):
        sym = e.symbol
        if not isinstance(sym, VarSymbol):
            raise Unsupported(f"'{e.name}' in shader code", e.span)
        return self.read_var(sym)

    def _x_Unary(self, e):
        if e.op in ("++", "--"):
            return self._incdec(e.operand, e.op, True)
        t = e.type
        v = convert_value(self.eval(e.operand), e.operand.type, t)
        k = base_kind(t.kind)
        if e.op == "!":
            return ~v
        if e.op == "~":
            return wrap_int(~v, k)
        if e.op == "-":
            return -v if k == T.FLOAT else wrap_int(-v, k)
        return v

    def _x_Postfix(self, e):
        return self._incdec(e.operand, e.op, False)

    def _incdec(self, target, op, prefix):
        t = target.type
        lv = self.lvalue(target)
        cur = self.read_lvalue(lv)
        k = base_kind(t.kind)
        one = np.ones_like(cur) if k != T.BOOL else np.ones(cur.shape, np.int64)
        c = cur if k != T.BOOL else cur.astype(np.int64)
        new = arith("+" if op == "++" else "-", c, one, k if k != T.BOOL else T.INT)
        new = to_kind(new, t.kind)
        self.write_lvalue(lv, new)
        return new if prefix else cur

    def _x_Binary(self, e):
        op, t = e.op, e.type
        lt, rt = e.left.type, e.right.type
        a, b = self.eval(e.left), self.eval(e.right)  # both sides: no short-circuit (SM <= 5)
        if op in _COMPARE:
            shape = T.with_kind(t, T.wider_kind(lt.kind, rt.kind))
            return _COMPARE[op](convert_value(a, lt, shape), convert_value(b, rt, shape))
        if op in ("&&", "||"):
            bt = T.with_kind(t, T.BOOL)
            a, b = convert_value(a, lt, bt), convert_value(b, rt, bt)
            return (a & b) if op == "&&" else (a | b)
        if op in ("<<", ">>"):
            rk = rt.kind if rt.kind in (T.INT, T.UINT) else T.INT
            return arith(op, convert_value(a, lt, t), convert_value(b, rt, T.with_kind(t, rk)), base_kind(t.kind))
        return arith(op, convert_value(a, lt, t), convert_value(b, rt, t), base_kind(t.kind))

    def _x_Assign(self, e):
        tt = e.target.type
        lv = self.lvalue(e.target)
        vt = e.value.type
        if e.op == "=":
            new = self.init_list(e.value, tt) if isinstance(e.value, A.InitList) else \
                convert_value(self.eval(e.value), vt, tt)
        else:
            op = e.op[:-1]
            rhs = self.eval(e.value)
            cur = self.read_lvalue(lv)
            if op in ("<<", ">>"):
                rk = vt.kind if vt.kind in (T.INT, T.UINT) else T.INT
                new = arith(op, cur, convert_value(rhs, vt, T.with_kind(tt, rk)), base_kind(tt.kind))
            else:
                kind = T.wider_kind(tt.kind, vt.kind)
                if kind == T.BOOL or (op in ("&", "|", "^") and kind not in (T.INT, T.UINT)):
                    kind = T.INT
                wt = T.with_kind(tt, kind)
                new = arith(op, convert_value(cur, tt, wt), convert_value(rhs, vt, wt), base_kind(kind))
                new = convert_value(new, wt, tt)
        self.write_lvalue(lv, new)
        return new

    def _x_Conditional(self, e):
        t = e.type
        c = self.eval(e.cond)
        a = convert_value(self.eval(e.then), e.then.type, t)
        b = convert_value(self.eval(e.otherwise), e.otherwise.type, t)
        ct = e.cond.type
        if not _is_num(t) or ct.size == 1:
            return select(convert_value(c, ct, T.BOOL_T), a, b)
        cm = convert_value(c, ct, T.with_kind(t, T.BOOL))
        return np.where(cm, a, b)

    def _x_Sequence(self, e):
        v = None
        for x in e.items:
            v = self.eval(x)
        return v

    def _x_Cast(self, e):
        t = e.type
        v = self.eval(e.operand)
        if isinstance(t, T.StructType):
            if e.operand.type == t:
                return v
            c = convert_value(v, e.operand.type, T.Scalar(e.operand.type.kind))
            return _build(t, _Repeat(c, e.operand.type.kind), self.n)
        if isinstance(t, T.Array) != isinstance(e.operand.type, T.Array):  # (int[4])v, (float4)arr
            return _build(t, iter(_components(v, e.operand.type, [])), self.n)
        return convert_value(v, e.operand.type, t)

    def _x_Constructor(self, e):
        t = e.type
        if isinstance(t, T.Scalar) or (len(e.args) == 1 and e.args[0].type.size == 1):
            return convert_value(self.eval(e.args[0]), e.args[0].type, t)
        comps = []
        for a in e.args:
            _components(self.eval(a), a.type, comps)
        return _build(t, iter(comps), self.n)

    def _x_InitList(self, e):
        return self.init_list(e, e.type)

    def init_list(self, il, t):
        comps = []
        self._il_comps(il, comps)
        return _build(t, iter(comps), self.n)

    def _il_comps(self, il, out):
        for it in il.items:
            if isinstance(it, A.InitList):
                self._il_comps(it, out)
            else:
                _components(self.eval(it), it.type, out)

    def _x_Member(self, e):
        ot = e.object.type
        v = self.eval(e.object)
        st = ("f", e.name, ot) if isinstance(ot, T.StructType) else ("sw", e.swizzle, ot)
        return self.get_step(v, st)

    def _x_Index(self, e):
        v = self.eval(e.object)
        idx = self.index_value(e.index)
        if isinstance(v, list) and not isinstance(idx, int) and \
                isinstance(_leaf(e.object.type), (T.SamplerType, T.TextureType)):
            act = np.flatnonzero(self.mask)  # an array of samplers: the first active lane's index
            idx = int(idx[act[0]]) if act.size else 0
        return self.get_step(v, ("i", idx, e.object.type))

    def _x_Call(self, e):
        tgt = e.target
        if isinstance(tgt, FunctionSymbol):
            return self.call_user(e, tgt)
        if isinstance(tgt, Resolution):
            fn = INTRINSICS.get(e.callee)
            if fn is None:
                raise Unsupported(f"intrinsic '{e.callee}'", e.span)
            return self._intrinsic(e, tgt, lambda args: fn(self, args, tgt, e))
        raise Unsupported(f"call of '{e.callee}'", e.span)

    def _x_MethodCall(self, e):
        r = e.target
        fn = METHODS.get(e.method)
        if fn is None or not isinstance(r, Resolution):
            raise Unsupported(f"texture method '{e.method}'", e.span)
        obj = self.eval(e.object)
        return self._intrinsic(e, r, lambda args: fn(self, obj, args, r, e))

    def _intrinsic(self, e, r, call):
        args, lvs = [], {}
        for i, (a, p) in enumerate(zip(e.args, r.params)):
            if isinstance(p.type, (T.SamplerType, T.TextureType)):
                args.append(self.eval(a))
            elif p.out:
                lvs[i] = self.lvalue(a)
                args.append(convert_value(self.read_lvalue(lvs[i]), a.type, p.type))
            else:
                args.append(convert_value(self.eval(a), a.type, p.type))
        res = call(args)
        outs = {}
        if isinstance(res, tuple) and len(res) == 2 and isinstance(res[1], dict):
            res, outs = res
        m = self.mask
        for i, v in sorted(outs.items()):
            if i in lvs:
                self.write_lvalue(lvs[i], convert_value(_fit(v, r.params[i].type, self.n),
                                                        r.params[i].type, e.args[i].type), m)
        if isinstance(r.ret, T.VoidType):
            return None
        return _fit(res, r.ret, self.n)

    # -- user functions ---------------------------------------------------------------------
    def call_user(self, e, f: FunctionSymbol):
        args, outs = [], []
        dparams = f.decl.params
        for i, p in enumerate(f.params):
            if i < len(e.args):
                a = e.args[i]
                if p.is_out:
                    lv = self.lvalue(a)
                    if "inout" in p.modifiers:
                        v = convert_value(self.read_lvalue(lv), a.type, p.type)
                    else:
                        v = zero_value(p.type, self.n)
                    outs.append((i, a, lv))
                else:
                    v = convert_value(self.eval(a), a.type, p.type)
            elif p.default is not None:
                v = value_from_flat(_const_flat(p.default.values), p.type, self.n)
            elif dparams[i].default is not None:
                d = dparams[i].default
                v = convert_value(self.eval(d), d.type, p.type)
            else:
                v = zero_value(p.type, self.n)
            args.append(v)
        ret, env = self.invoke(f, args)
        for i, a, lv in outs:
            self.write_lvalue(lv, convert_value(env[dparams[i].symbol], f.params[i].type, a.type))
        return ret

    def invoke(self, f: FunctionSymbol, args):
        env = {pd.symbol: v for pd, v in zip(f.decl.params, args)}
        frame = _Frame(f, env, None if isinstance(f.ret, T.VoidType) else zero_value(f.ret, self.n))
        saved, sb, sc = self.mask, self.breaks, self.conts
        self.frames.append(frame)
        self.breaks, self.conts = [], []
        try:
            self.block(f.decl.body.stmts)
        finally:
            self.frames.pop()
            self.breaks, self.conts = sb, sc
            self.mask = saved & ~self.discarded
        return frame.ret, frame.env

    # -- statements -------------------------------------------------------------------------
    def block(self, stmts):
        for s in stmts:
            if not self.mask.any():
                return
            self.stmt(s)

    def stmt(self, s):
        if isinstance(s, A.Block):
            self.block(s.stmts)
        elif isinstance(s, A.ExprStmt):
            if s.expr is not None:
                self.eval(s.expr)
        elif isinstance(s, A.DeclStmt):
            if isinstance(s.decl, A.VarDecl):
                for dcl in s.decl.declarators:
                    sym = dcl.symbol
                    if sym in self.static_locals or "static" in sym.modifiers:
                        continue  # initialised at the start of the run
                    self.frames[-1].env[sym] = self._init_value(sym, dcl.init)
        elif isinstance(s, A.If):
            c = self.truth(s.cond)
            m = self.mask
            self.mask = m & c
            if self.mask.any():
                self.stmt(s.then)
            after = self.mask
            self.mask = m & ~c
            if s.otherwise is not None and self.mask.any():
                self.stmt(s.otherwise)
            self.mask = after | self.mask
        elif isinstance(s, A.For):
            if s.init is not None:
                self.stmt(s.init)
            self.loop(s, s.cond, s.body, s.step, False)
        elif isinstance(s, A.While):
            self.loop(s, s.cond, s.body, None, False)
        elif isinstance(s, A.DoWhile):
            self.loop(s, s.cond, s.body, None, True)
        elif isinstance(s, A.Switch):
            self.switch(s)
        elif isinstance(s, A.Return):
            fr = self.frames[-1]
            if s.value is not None:
                v = self.eval(s.value)
                if fr.ret is not None:
                    fr.ret = select(self.mask, convert_value(v, s.value.type, fr.fn.ret), fr.ret)
            self.mask = np.zeros(self.n, bool)
        elif isinstance(s, A.Break):
            self.breaks[-1].broken |= self.mask
            self.mask = np.zeros(self.n, bool)
        elif isinstance(s, A.Continue):
            self.conts[-1].continued |= self.mask
            self.mask = np.zeros(self.n, bool)
        elif isinstance(s, A.Discard):
            self.discard()
        else:
            raise Unsupported(f"{type(s).__name__} statements", s.span)

    def truth(self, e):
        return convert_value(self.eval(e), e.type, T.BOOL_T)

    def loop(self, s, cond, body, step, do_while):
        done = np.zeros(self.n, bool)
        first = True
        count = 0
        while True:
            if cond is not None and not (do_while and first):
                c = self.truth(cond)
                done |= self.mask & ~c
                self.mask = self.mask & c
            first = False
            if not self.mask.any():
                break
            count += 1
            if count > LOOP_LIMIT:
                self.warn("FX5001", f"reference: loop ran over {LOOP_LIMIT} iterations", s.span)
                done |= self.mask
                break
            ctx = _Ctx(self.n)
            self.breaks.append(ctx)
            self.conts.append(ctx)
            try:
                self.stmt(body)
            finally:
                self.breaks.pop()
                self.conts.pop()
            done |= ctx.broken
            self.mask = self.mask | ctx.continued
            if step is not None and self.mask.any():
                self.eval(step)
        self.mask = done

    def switch(self, s):
        st = s.expr.type
        kt = T.UINT_T if st.kind == T.UINT else T.INT_T
        v = convert_value(self.eval(s.expr), st, kt)
        labels = []
        for case in s.cases:
            labels.append([None if lab is None else _fold_int(lab) for lab in case.labels])
        every = [x for labs in labels for x in labs if x is not None]
        m0 = self.mask
        ctx = _Ctx(self.n)
        self.breaks.append(ctx)
        fall = np.zeros(self.n, bool)
        try:
            for case, labs in zip(s.cases, labels):
                hit = np.zeros(self.n, bool)
                for lab in labs:
                    if lab is None:
                        hit |= m0 & ~np.isin(v, every)
                    else:
                        hit |= m0 & (v == int(wrap_int(np.int64(lab & 0xFFFFFFFF), kt.kind)))
                self.mask = fall | hit
                if self.mask.any():
                    self.block(case.body)
                fall = self.mask
        finally:
            self.breaks.pop()
        self.mask = ctx.broken | fall


class _Repeat:
    """An endless stream of one component (`(S)0`: a scalar cast to a struct)."""

    def __init__(self, v, kind):
        self.item = (kind, v)

    def __iter__(self):
        return self

    def __next__(self):
        return self.item


def _fit(v, t, n):
    """An intrinsic's result as a value of `t` (numbers broadcast, kinds converted)."""
    if not _is_np(t) or v is None:
        return v
    shape = (n,) + shape_of(t)
    a = np.asarray(v)
    if a.shape != shape:
        if a.ndim == 1 and a.shape[0] == n and len(shape) > 1:  # one value per lane: splat
            a = a.reshape((n,) + (1,) * (len(shape) - 1))
        a = np.broadcast_to(a, shape)
    k = base_kind(_leaf(t).kind)
    if a.dtype != _DTYPES[k]:
        a = to_kind(a, k)
    return np.ascontiguousarray(a)


def arith(op, a, b, kind):
    """A binary arithmetic / bitwise operation on two values of the same shape and kind."""
    k = base_kind(kind)
    if k == T.FLOAT:
        if op == "+":
            return a + b
        if op == "-":
            return a - b
        if op == "*":
            return a * b
        if op == "/":
            return a / b
        if op == "%":
            return np.fmod(a, b)
        raise Unsupported(f"'{op}' on floats")
    if k == T.BOOL:  # comparisons handled elsewhere; & | ^ on bools
        return {"&": np.logical_and, "|": np.logical_or, "^": np.logical_xor}[op](a, b)
    a = np.asarray(a, np.int64)
    b = np.asarray(b, np.int64)
    if op == "+":
        r = a + b
    elif op == "-":
        r = a - b
    elif op == "*":
        r = (a.astype(np.uint64) * b.astype(np.uint64) & np.uint64(0xFFFFFFFF)).astype(np.int64)
    elif op in ("/", "%"):
        zero = b == 0
        bb = np.where(zero, 1, b)
        q = np.abs(a) // np.abs(bb)
        q = np.where((a < 0) ^ (bb < 0), -q, q)
        r = q if op == "/" else a - bb * q
        r = np.where(zero, -1 if k == T.INT else 0xFFFFFFFF, r)
    elif op == "&":
        r = a & b
    elif op == "|":
        r = a | b
    elif op == "^":
        r = a ^ b
    elif op == "<<":
        r = (a & 0xFFFFFFFF) << (b & 31)
    elif op == ">>":
        r = a >> (b & 31)
    else:
        raise Unsupported(f"operator '{op}'")
    return wrap_int(r, k)


# ============================================================================ the pass
def _io_leaves(t, sem, path, out):
    """Every semantic leaf of an entry parameter / return value (all struct fields)."""
    if isinstance(t, T.StructType):
        for f in t.fields:
            _io_leaves(f.type, f.semantic, path + [f.name], out)
        return out
    if sem is None:
        return out
    base, idx = split_semantic(sem)
    if isinstance(t, T.Array):
        for i in range(t.length or 0):
            _io_leaves(t.elem, f"{base}{idx + i}", path + [i], out)
        return out
    out.append(IOLeaf(base, idx, t, path))
    return out


def _path_steps(v_type, path):
    steps, t = [], v_type
    for p in path:
        if isinstance(p, int):
            steps.append(("i", p, t))
            t = t.elem
        else:
            steps.append(("f", p, t))
            t = t.field(p).type
    return steps


def _pure_out(p) -> bool:
    return "out" in p.modifiers and "inout" not in p.modifiers


class ReferencePass:
    """One pass ready to run; see the module docstring."""

    def __init__(self, effect, tech, ps, diagnostics):
        self.effect = effect
        self.program = effect.program
        self.technique, self.pass_name = tech.name, ps.name
        self.diagnostics = diagnostics
        self.vertex = ps.vertex
        self.pixel = ps.pixel
        self._pg = PassGen(effect, tech, ps, "glsl330", Diagnostics(getattr(effect, "unit", None)))
        self.reach = self._pg.reach
        self._bound_sampler: dict = {}
        self._statics = {}
        self._static_locals = {}
        for stage, ep in (("vertex", self.vertex), ("pixel", self.pixel)):
            if ep is None:
                continue
            self._scan(stage, ep)
        self.vertex_inputs = self._inputs(self.vertex, "vertex")
        self.pixel_inputs = self._inputs(self.pixel, "pixel") if self.pixel is not None else []
        self.vertex_outputs = []
        for _, lv in self._outputs(self.vertex):
            for leaf in lv:
                key = (leaf.sem, leaf.index, max(1, leaf.type.size))
                if key not in self.vertex_outputs:
                    self.vertex_outputs.append(key)
        if self.pixel is None:
            self.pixel_inputs = [("COLOR", 0, 4)] if any(k[:2] == ("COLOR", 0) for k in self.vertex_outputs) else []
        globs = self.reach.all_globals()
        self.samplers = [name for name, sym in self.program.globals.items()
                         if sym in globs and isinstance(_leaf(sym.type), (T.SamplerType, T.TextureType))]
        self.uniforms = [name for name, sym in self.program.globals.items()
                         if sym in globs and dce.global_kind(sym) == "uniform"]

    # -- compile-time checks ----------------------------------------------------------------
    def _scan(self, stage, ep):
        f = ep.symbol
        funcs = self.reach.functions.get(stage, set())
        _check_recursion(f)
        for g in funcs:
            if g.decl is None or g.decl.body is None:
                raise Unsupported(f"a call of '{g.name}', which has no body", getattr(g.decl, "span", None))
            for p, pd in zip(g.params, g.decl.params):
                if isinstance(p.type, T.Array) and p.type.length is None:
                    raise Unsupported(f"unsized array parameter '{p.name}'", pd.span)
            _scan_node(g.decl.body)
        statics = [sym for sym in self.program.globals.values()
                   if sym in self.reach.globals.get(stage, set()) and sym.storage == "static"
                   and not isinstance(_leaf(sym.type), (T.SamplerType, T.TextureType, T.StringType,
                                                          T.ShaderType, T.StateObjectType))]
        for sym in statics:
            init = sym.declarator.init if isinstance(sym.declarator, A.Declarator) else None
            _check_type(sym.type, sym.name, sym.span)
            if init is not None and not (sym.const and sym.value is not None):
                _scan_node(init)
        self._statics[stage] = statics
        for sym in self.reach.globals.get(stage, set()):
            if sym.storage in ("global", "cbuffer"):
                _check_type(sym.type, sym.name, sym.span)
        locals_ = []
        ordered = [d.symbol for d in self.program.tu.decls
                   if isinstance(d, A.FunctionDecl) and d.body is not None and d.symbol in funcs and d.symbol.decl is d]
        for g in ordered:
            for n in _walk(g.decl.body):
                if isinstance(n, A.Declarator) and isinstance(n.symbol, VarSymbol) and \
                        n.symbol.storage == "local" and "static" in n.symbol.modifiers:
                    if n.init is not None:
                        for x in _walk(n.init):
                            if isinstance(x, A.Name) and isinstance(x.symbol, VarSymbol) and \
                                    x.symbol.storage in ("local", "param"):
                                raise Unsupported(f"the initializer of static local '{n.name}' reading "
                                                  f"local '{x.symbol.name}'", n.span)
                    locals_.append((n.symbol, n))
        self._static_locals[stage] = locals_
        for ba in ep.bound_args:
            p = next(pp for pp in f.params if pp.name == ba.param)
            if ba.expr is not None:
                _scan_node(ba.expr)
            elif ba.value is None:
                raise Unsupported(f"uniform parameter '{p.name}' without a value", f.decl.name_span or f.decl.span)
            if isinstance(ba.value, dict) and "sampler" in ba.value:
                sym = next(pd.symbol for pd in f.decl.params if pd.name == ba.param)
                self._bound_sampler[sym] = ba.value["sampler"]

    def _inputs(self, ep, stage):
        ins, _ = self._pg.signature(ep, stage)
        out = []
        for _, lv in ins:
            for leaf in lv:
                if stage == "vertex" and (leaf.sem in VERTEX_ID_SEMANTICS or leaf.sem == "SV_INSTANCEID"):
                    continue
                key = (leaf.sem, leaf.index, max(1, leaf.type.size))
                if key not in out:
                    out.append(key)
        return out

    def _outputs(self, ep):
        f = ep.symbol
        outs = []
        for i, p in enumerate(f.params):
            if not p.is_uniform and p.is_out:
                outs.append((i, _io_leaves(p.type, p.semantic, [], [])))
        if not isinstance(f.ret, T.VoidType):
            outs.append(("ret", _io_leaves(f.ret, f.semantic, [], [])))
        return outs

    # -- running ----------------------------------------------------------------------------
    def _entry_args(self, ev, ep, value_for):
        f = ep.symbol
        bound = {ba.param: ba for ba in ep.bound_args}
        args = []
        for i, (p, pd) in enumerate(zip(f.params, f.decl.params)):
            if p.is_uniform:
                args.append(self._bound_value(ev, p, bound.get(p.name)))
                continue
            v = zero_value(p.type, ev.n)
            if not _pure_out(p):
                for leaf in _io_leaves(p.type, p.semantic, [], []):
                    val = value_for(leaf)
                    if val is not None:
                        v = ev._write(v, _path_steps(p.type, leaf.path), val, np.ones(ev.n, bool))
            args.append(v)
        return args

    def _bound_value(self, ev, p, ba):
        if isinstance(p.type, (T.SamplerType, T.TextureType)):
            v = ba.value if ba is not None else None
            name = v.get("sampler") or v.get("texture") if isinstance(v, dict) else None
            return ev.textures.get(name) if name else None
        if ba is None:
            if p.default is None:
                return zero_value(p.type, ev.n)
            return value_from_flat(_const_flat(p.default.values), p.type, ev.n)
        v = ba.value
        if ba.expr is not None:
            ev.frames.append(_Frame(None, {}, None))
            try:
                return convert_value(ev.eval(ba.expr), ba.expr.type, p.type)
            finally:
                ev.frames.pop()
        if isinstance(v, dict) and ("param" in v or "static" in v):
            gs = self.program.globals.get(v.get("param") or v.get("static"))
            return convert_value(ev.read_var(gs), gs.type, p.type)
        if isinstance(v, dict) and ("sampler" in v or "texture" in v):
            return ev.textures.get(v.get("sampler") or v.get("texture"))
        return value_from_flat(_json_flat(v, []), p.type, ev.n)

    def _call(self, ev, ep, value_for):
        """Run entry point `ep` on evaluator `ev` (statics initialised first, arguments from
        `value_for`): (return value, the parameters' final values)."""
        with np.errstate(all="ignore"):
            ev.init_statics()
            ev.frames.append(_Frame(None, {}, None))
            try:
                args = self._entry_args(ev, ep, value_for)
            finally:
                ev.frames.pop()
            return ev.invoke(ep.symbol, args)

    def _run(self, ev, ep, value_for):
        ret, env = self._call(ev, ep, value_for)
        f = ep.symbol
        vals = []
        for which, lv in self._outputs(ep):
            if which == "ret":
                root, rt = ret, f.ret
            else:
                root, rt = env[f.decl.params[which].symbol], f.params[which].type
            for leaf in lv:
                v = root
                for st in _path_steps(rt, leaf.path):
                    v = ev.get_step(v, st)
                vals.append((leaf, v))
        return vals

    def run_vertex(self, attributes: dict, uniforms: dict | None = None, *, textures: dict | None = None,
                   n: int | None = None) -> dict:
        """The vertex shader over N vertices: {(SEMANTIC, index): (N, k) float64}."""
        attrs = {(str(k[0]).upper(), int(k[1])): np.asarray(v, np.float64) for k, v in (attributes or {}).items()}
        if n is None:
            n = next((len(a) for a in attrs.values()), 1)
        for k, a in attrs.items():
            if a.shape[0] != n:
                raise ReferenceRunError(f"attribute {k} has {a.shape[0]} rows, expected {n}")
        ev = Evaluator(self, "vertex", self.vertex, n, uniforms, textures, None)

        def value_for(leaf):
            key = (leaf.sem, leaf.index)
            if key in attrs:
                return _input_value(attrs[key], leaf, n)
            if leaf.sem in VERTEX_ID_SEMANTICS:
                return to_kind(np.arange(n), leaf.type.kind) if _is_num(leaf.type) else None
            return None

        out = {}
        for leaf, v in self._run(ev, self.vertex, value_for):
            key = (leaf.sem, leaf.index)
            if key not in out and v is not None and _is_np(leaf.type):
                out[key] = to_kind(np.asarray(v).reshape(n, -1), T.FLOAT)
        return out

    def run_pixel(self, varyings: dict, uniforms: dict | None = None, textures: dict | None = None,
                  grid=None, frag_coord=None) -> PixelResult:
        """The pixel shader over an H x W grid (lane = y * W + x, row 0 at the top)."""
        vary = {(str(k[0]).upper(), int(k[1])): np.asarray(v, np.float64) for k, v in (varyings or {}).items()}
        if grid is None:
            shape = next((a.shape[:2] for a in vary.values()), None)
            if shape is None and frag_coord is not None:
                shape = np.asarray(frag_coord).shape[:2]
            if shape is None:
                raise ReferenceRunError("run_pixel needs grid=(H, W) when no varyings are given")
            grid = shape
        h, w = int(grid[0]), int(grid[1])
        n = h * w
        flat = {}
        for k, a in vary.items():
            if a.shape[:2] != (h, w):
                raise ReferenceRunError(f"varying {k} is {a.shape[:2]}, expected {(h, w)}")
            flat[k] = a.reshape(n, -1)
        if frag_coord is None:
            y, x = np.mgrid[0:h, 0:w].astype(np.float64)
            fc = np.stack([x.ravel() + 0.5, y.ravel() + 0.5, np.zeros(n), np.ones(n)], axis=1)
        else:
            fc = np.asarray(frag_coord, np.float64).reshape(n, -1)[:, :4]
            if fc.shape[1] < 4:  # missing z = 0, w = 1
                pad = np.zeros((n, 4 - fc.shape[1]))
                pad[:, -1] = 1.0
                fc = np.concatenate([fc, pad], axis=1)
        if self.pixel is None:  # the GLSL backend's null fragment shader
            col = flat.get(("COLOR", 0))
            c = np.ones((n, 4)) if col is None else \
                convert_value(col, T.Vector(T.FLOAT, col.shape[1]), T.Vector(T.FLOAT, 4), pad_w=True)
            return PixelResult({("COLOR", 0): c.reshape(h, w, 4)}, None, np.zeros((h, w), bool))
        ev = Evaluator(self, "pixel", self.pixel, n, uniforms, textures, (h, w))
        profile = self.pixel.profile

        def value_for(leaf):
            key = (leaf.sem, leaf.index)
            if _ps_builtin_in(leaf, profile) is not None:
                if leaf.sem in ("VPOS", "POSITION", "SV_POSITION"):
                    v = fc.copy()
                    if leaf.sem != "SV_POSITION" and is_d3d9_profile(profile):
                        v[:, :2] -= 0.5
                    return convert_value(v, T.Vector(T.FLOAT, 4), leaf.type) if _is_num(leaf.type) else None
                if leaf.sem == "VFACE":
                    f = flat[key][:, 0] if key in flat else np.ones(n)
                    return convert_value(f, T.FLOAT_T, leaf.type)
                if leaf.sem == "SV_ISFRONTFACE":
                    f = flat[key][:, 0] != 0 if key in flat else np.ones(n, bool)
                    return convert_value(f, T.BOOL_T, leaf.type)
            if key in flat:
                return _input_value(flat[key], leaf, n)
            return None

        outputs, depth = {}, None
        for leaf, v in self._run(ev, self.pixel, value_for):
            if v is None or not _is_num(leaf.type):
                continue
            if leaf.sem in ("COLOR", "SV_TARGET"):
                key = ("COLOR", leaf.index)
                if key not in outputs:
                    lt = leaf.type
                    src = lt if not isinstance(lt, T.Matrix) else T.Vector(lt.kind, lt.size)
                    vv = np.asarray(v).reshape((n,) + shape_of(src))
                    c = convert_value(vv, src, T.Vector(T.FLOAT, 4), pad_w=True)
                    outputs[key] = c.reshape(h, w, 4)
            elif leaf.sem in ("DEPTH", "SV_DEPTH") and depth is None:
                depth = convert_value(v, leaf.type, T.FLOAT_T).reshape(h, w)
        return PixelResult(outputs, depth, ev.discarded.reshape(h, w))


def _input_value(a, leaf, n):
    """An attribute / varying (N, k) as a value of the input's type (padding: see the docstring)."""
    t = leaf.type
    if not _is_num(t):
        return None
    a = np.asarray(a, np.float64).reshape(n, -1)
    k = t.size
    have = a.shape[1]
    if have >= k:
        flat = a[:, :k]
    else:
        flat = np.concatenate([a, np.zeros((n, k - have))], axis=1)
        if leaf.sem == "POSITION" and k == 4 and have < 4:
            flat[:, 3] = 1.0
    return to_kind(flat, t.kind).reshape((n,) + shape_of(t))


class TextureShaderReference(ReferencePass):
    """A texture shader (`fxc.effect.TextureShader`: a D3DX tx_1_0 function) ready to run over
    N texels: `run(position, psize, uniforms)` -> (N, 4) float64.  The function sees the inputs
    as D3DX gives them, 4-component registers (x, y, z, 0) padded with 0 (w is 0, not the
    POSITION w = 1 of vertex inputs); the result becomes float4 as a pixel shader's COLOR does
    (a scalar splats, a shorter vector is padded with 0 and w = 1).  Arithmetic is D3DX's
    virtual machine's, as for preshaders (`_Float32Evaluator`: every float value rounded to
    float32 as it is made; the inputs are float32 too).  The evaluator's profile is the
    shader's target (tx_1_0): `noise` is Perlin noise there.  No textures can be read."""

    def __init__(self, effect, ts, diagnostics):
        self.effect = effect
        self.program = effect.program
        self.technique, self.pass_name = None, None
        self.diagnostics = diagnostics
        self.entry = ts.entry
        self.vertex = self.pixel = None
        self.reach = dce.compute(self.program, {"texture": ts.entry})
        self._bound_sampler, self._statics, self._static_locals = {}, {}, {}
        self._scan("texture", ts.entry)
        globs = self.reach.all_globals()
        self.uniforms = [name for name, sym in self.program.globals.items()
                         if sym in globs and dce.global_kind(sym) == "uniform"]

    def run(self, position, psize, uniforms: dict | None = None) -> np.ndarray:
        pos = np.asarray(position, np.float64)
        n = pos.shape[0]
        inputs = {"POSITION": pos, "PSIZE": np.asarray(psize, np.float64)}
        for k, a in inputs.items():
            if a.ndim != 2 or a.shape[0] != n or a.shape[1] > 4:
                raise ReferenceRunError(f"texture shader input {k} must be (N, <= 4); got {a.shape}")
            if a.shape[1] < 4:
                inputs[k] = np.concatenate([a, np.zeros((n, 4 - a.shape[1]))], axis=1)
            inputs[k] = inputs[k].astype(np.float32).astype(np.float64)  # D3DX's float32 registers
        ep = self.entry
        f = ep.symbol
        ev = _Float32Evaluator(self, "texture", ep, n, uniforms, {}, None)

        def value_for(leaf):
            a = inputs.get(leaf.sem)
            return None if a is None or not _is_num(leaf.type) else \
                to_kind(a[:, :leaf.type.size], leaf.type.kind).reshape((n,) + shape_of(leaf.type))

        ret, _ = self._call(ev, ep, value_for)
        rt = f.ret
        vv = np.asarray(ret, np.float64).reshape((n,) + shape_of(rt))
        return convert_value(vv, rt, T.Vector(T.FLOAT, 4), pad_w=True).astype(np.float64)


def compile_texture_shader_reference(effect, ts, diagnostics: Diagnostics | None = None):
    """A `TextureShaderReference` for `ts` (an `fxc.effect.TextureShader`), or None with a
    located FX5000 diagnostic when the function uses what the evaluator cannot run."""
    d = diagnostics if diagnostics is not None else Diagnostics(getattr(effect, "unit", None))
    decl = ts.entry.symbol.decl
    where = getattr(decl, "name_span", None) or getattr(decl, "span", None)
    try:
        return TextureShaderReference(effect, ts, d)
    except Unsupported as exc:
        d.error("FX5000", f"reference backend: {exc.what} is not supported (texture shader '{ts.function}')",
                exc.span or where)
    except RecursionError:
        d.error("FX5000", "reference backend: shader code nested this deeply is not supported", where)
    return None


# ============================================================================ static checks
_EXPR_OK = (A.IntLiteral, A.FloatLiteral, A.BoolLiteral, A.Name, A.Unary, A.Postfix, A.Binary, A.Assign,
            A.Conditional, A.Sequence, A.Cast, A.Constructor, A.Call, A.MethodCall, A.Member, A.Index,
            A.InitList)


def _walk(node):
    """Syntax nodes below `node`, skipping annotations, attributes and type references."""
    stack = [node]
    while stack:
        x = stack.pop()
        if isinstance(x, (A.Annotation, A.Attribute, A.TypeRef)):
            continue
        if isinstance(x, A.Node):
            yield x
            stack.extend(reversed([getattr(x, nm) for nm in A._child_fields(type(x))]))
        elif isinstance(x, (list, tuple)):
            stack.extend(reversed(x))


def _check_type(t, name, span):
    tt = t
    while isinstance(tt, T.Array):
        if tt.length is None:
            raise Unsupported(f"unsized array '{name}'", span)
        tt = tt.elem
    if isinstance(tt, T.StructType):
        for f in tt.fields:
            _check_type(f.type, f"{name}.{f.name}", span)


_STMT_OK = (A.Block, A.DeclStmt, A.ExprStmt, A.If, A.For, A.While, A.DoWhile, A.Switch, A.Return, A.Break,
            A.Continue, A.Discard, A.Case)


def _scan_node(root):
    for n in _walk(root):
        if isinstance(n, A.Stmt) and not isinstance(n, _STMT_OK):
            raise Unsupported(f"{type(n).__name__} statements", n.span)
        if isinstance(n, A.Expr):
            if not isinstance(n, _EXPR_OK):
                what = {"StringLiteral": "strings", "Compile": "'compile'", "SamplerStateBlock": "sampler_state",
                        "TextureRef": "texture references", "NullShader": "NULL"}.get(type(n).__name__,
                                                                                       type(n).__name__)
                raise Unsupported(f"{what} in shader code", n.span)
            if isinstance(n, A.Name) and not isinstance(n.symbol, VarSymbol):
                raise Unsupported(f"'{n.name}' (not a variable) in shader code", n.span)
            if isinstance(n, A.Call):
                if isinstance(n.target, Resolution):
                    if n.callee not in INTRINSICS:
                        raise Unsupported(f"intrinsic '{n.callee}'", n.callee_span or n.span)
                elif isinstance(n.target, FunctionSymbol):
                    if n.target.decl is None or n.target.decl.body is None:
                        raise Unsupported(f"a call of '{n.callee}', which has no body", n.span)
                else:
                    raise Unsupported(f"the call of '{n.callee}'", n.span)
            if isinstance(n, A.MethodCall) and (n.method not in METHODS or not isinstance(n.target, Resolution)):
                raise Unsupported(f"texture method '{n.method}'", n.span)
        if isinstance(n, A.Declarator) and isinstance(n.symbol, VarSymbol) and n.symbol.storage == "local":
            t = n.symbol.type
            if isinstance(_leaf(t), (T.SamplerType, T.TextureType)):
                raise Unsupported(f"local sampler/texture variable '{n.name}'", n.span)
            if isinstance(_leaf(t), (T.StringType, T.ShaderType, T.StateObjectType)):
                raise Unsupported(f"local '{t.name()}' variable '{n.name}'", n.span)
            _check_type(t, n.name, n.span)


def _check_recursion(f):
    state = {}

    def visit(g):
        state[g] = 1
        for h in g.calls:
            s = state.get(h)
            if s == 1:
                raise Unsupported(f"recursion ('{h.name}' calls itself)", h.decl.name_span or h.decl.span)
            if s is None:
                visit(h)
        state[g] = 2

    visit(f)


# ============================================================================ API
def compile_pass_reference(effect, technique_name: str, pass_name: str,
                           diagnostics: Diagnostics | None = None, select=None) -> ReferencePass | None:
    """A `ReferencePass` for one pass, or None with a located FX5000 diagnostic in
    `diagnostics` (FX3005 for an unknown technique or pass).  `select`: the shader-array
    elements, as in `fxc.backends.glsl.compile_pass`."""
    d = diagnostics if diagnostics is not None else Diagnostics(getattr(effect, "unit", None))
    found = find_pass(effect, technique_name, pass_name, d, select)
    if found is None:
        return None
    tech, ps = found

    def where(ep):
        decl = getattr(getattr(ep, "symbol", None), "decl", None)
        return getattr(decl, "name_span", None) or getattr(decl, "span", None)

    for stage, ep in ps.shaders.items():
        if stage not in ("vertex", "pixel"):
            d.error("FX5000", f"reference backend: a {stage} shader is not supported", where(ep))
            return None
    if ps.vertex is None:
        d.error("FX5000", f"reference backend: fixed-function vertex processing (pass "
                          f"'{tech.name}/{ps.name}' has no vertex shader) is not supported",
                where(ps.pixel) or getattr(getattr(effect.program, "tu", None), "span", None))
        return None
    try:
        return ReferencePass(effect, tech, ps, d)
    except Unsupported as exc:
        d.error("FX5000", f"reference backend: {exc.what} is not supported", exc.span or where(ps.pixel or ps.vertex))
        return None
    except RecursionError:
        d.error("FX5000", "reference backend: shader code nested this deeply is not supported",
                where(ps.pixel or ps.vertex))
        return None
    except Exception as exc:  # noqa: BLE001 - the user never sees a traceback
        if os.environ.get("FXC_DEBUG"):
            raise
        d.error("FX9999", f"internal compiler error in the reference backend: {type(exc).__name__}: {exc} "
                          "(FXC_DEBUG=1 shows the traceback)")
        return None


# ============================================================================ preshaders
class PreshaderError(Exception):
    """An expression the CPU cannot evaluate (what, and where)."""

    def __init__(self, what, span=None):
        super().__init__(what)
        self.what, self.span = what, span


class _PreshaderScope:
    """What an `Evaluator` asks of its pass, for an expression outside any shader."""

    def __init__(self, effect, diagnostics):
        self.effect = effect
        self.program = effect.program
        self.diagnostics = diagnostics
        self._bound_sampler: dict = {}
        self._statics = {"preshader": []}  # statics an expression reads are initialised on first read
        self._static_locals = {"preshader": []}


class _Float32Evaluator(Evaluator):
    """D3DX's preshader arithmetic: every float value rounded to float32 as it is made (each
    operation computed in float64 and stored in float32, as D3DX's virtual machine stores its
    registers; for + - * / that is the correctly rounded float32 result)."""

    def eval(self, e):
        v = super().eval(e)
        if isinstance(v, np.ndarray) and v.dtype == np.float64:
            v = v.astype(np.float32).astype(np.float64)
        return v


def evaluate_preshader(effect, expr, uniforms: dict, diagnostics: Diagnostics | None = None):
    """A D3DX *preshader*: the value of a checked expression over effect parameters (a state
    value such as `AlphaRef = (int)(Threshold * 255)`, a shader-array index), evaluated once on
    the CPU with the HLSL semantics of the rest of this module, user functions included.
    `uniforms`: name -> flat values, as for `run_vertex`.  Returns a numpy array of the
    expression's shape (`shape_of(expr.type)`: () for a scalar) and kind (float64, int64 or
    bool); raises PreshaderError for what it cannot evaluate (textures, shader-only intrinsics).
    Float arithmetic is D3DX's: float32 values, every operation rounded to float32
    (`_Float32Evaluator`), so `(int)(0.57 * 100)` is 57 as on D3DX, where float64 gives 56;
    intrinsics such as sin or exp are float64 results rounded once (D3DX's own approximations
    may differ in the last bits)."""
    d = diagnostics if diagnostics is not None else Diagnostics(getattr(effect, "unit", None))
    ev = _Float32Evaluator(_PreshaderScope(effect, d), "preshader", None, 1, uniforms, {}, None)
    t = expr.type
    if not _is_np(t):
        raise PreshaderError(f"a value of type '{t.name() if t is not None else '?'}'", expr.span)
    try:
        with np.errstate(all="ignore"):
            ev.frames.append(_Frame(None, {}, None))
            v = ev.eval(expr)
    except Unsupported as exc:
        raise PreshaderError(exc.what, exc.span or expr.span) from None
    except (ReferenceRunError, TypeError, ValueError, IndexError, KeyError, AttributeError) as exc:
        raise PreshaderError(f"this expression ({type(exc).__name__}: {exc})", expr.span) from None
    return np.asarray(v)[0]
