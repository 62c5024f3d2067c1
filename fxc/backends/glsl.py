"""GLSL 330 core / 450 core generation for one pass of an effect.

Takes: an `Effect` (with its checked `Program`), a technique and pass name, a target
("glsl330" | "glsl450" | "essl300").  Gives: a `PassProgram` with the vertex and fragment source, the
reflection dict the runtime binds by, and the dead-code report.  Problems the backend cannot
express become diagnostics (FX3xxx), never exceptions.

Conventions (see README "GLSL backend"; DESIGN.md section 3):
- HLSL `floatRxC` is GLSL `matRxC` (R columns, each an HLSL row): `M[i]` row i is `G[i]`;
  `mul(v, M)` = `G * v`; `mul(M, v)` = `v * G`; `mul(A, B)` = `GB * GA`; constructors unchanged;
  `_mRC` = `G[R][C]`.  Matrices with one row or column (and 1x1) become vectors (scalars).
- half and double are emitted as float; int/bool matrices as float matrices.
- Every implicit HLSL conversion is written out (splat, truncation, kind constructors).
- 1D textures are W x 1 `sampler2D`s (ModernGL and ES have no 1D textures).  HLSL `static`
  locals become module-scope variables (they keep their value across calls).  An effect
  parameter a stage writes (D3D9 compatibility, SM1-3) stays a uniform; the stage's code works
  on a module-scope copy `_fxc_w_<name>` that main() sets from the uniform before anything else.
- glsl450: uniforms get `layout(location)` (by GLSL name, both stages alike) and samplers
  `layout(binding)` (= the reflection's `unit`); glsl330 / essl300 leave both to the runtime.
- Vertex shaders end with `gl_Position.y = -gl_Position.y` ("render upside down"); SM1-3
  vertex shaders then add `gl_Position.xy += _fxc_half_pixel * gl_Position.w`, the runtime
  setting `_fxc_half_pixel = (+1/W, +1/H)` for a W x H target (D3D9 pixel centres).
- `Gather*` (2D): glsl450 `textureGather[Offset]`; glsl330 / essl300 (no textureGather) four
  `texelFetch`es of level 0 clamped to the edge whatever the sampler's address mode.
  `GatherCmp*` / `CalculateLevelOfDetail*` are still FX3001.
"""
from __future__ import annotations

import math
from .._dataclasses import dataclass, field  # the stdlib module costs ~10 ms to import (fxc/_dataclasses.py)

from ..ir import reach as dce
from .. import types as T
from ..check import FunctionSymbol, VarSymbol
from ..diagnostics import Diagnostics
from ..effect import is_d3d9_profile
from ..intrinsics import Resolution
from .._lazy import lazy_compile
from ..syntax import ast as A

TARGETS = ("glsl330", "glsl450", "essl300", "glsl450vk")
_T450 = ("glsl450", "glsl450vk")  # GLSL 4.50 features (textureGather, textureQueryLevels, explicit locations)

# Fixed vertex attribute locations by semantic (the runtime uploads meshes by this table).
ATTRIBUTE_LOCATIONS = {("POSITION", 0): 0, ("NORMAL", 0): 1, **{("TEXCOORD", i): 2 + i for i in range(8)},
                       ("TANGENT", 0): 10, ("BINORMAL", 0): 11, ("COLOR", 0): 12, ("COLOR", 1): 13,
                       ("BLENDWEIGHT", 0): 14, ("BLENDINDICES", 0): 15}
EXTRA_ATTRIBUTE_BASE = 16  # other vertex input semantics: 16, 17, ... in order of appearance
# Vertex inputs that are the vertex's index, not an attribute: D3D10's SV_VertexID and
# MikuMikuEffect's `_INDEX` (the model's vertex number, for the same indexed draws).
VERTEX_ID_SEMANTICS = frozenset(("SV_VERTEXID", "_INDEX"))

_KEYWORDS = set("""
attribute const uniform varying layout centroid flat smooth noperspective patch sample break continue do
for while switch case default if else subroutine in out inout float double int void bool true false
invariant precise discard return mat2 mat3 mat4 dmat2 dmat3 dmat4 mat2x2 mat2x3 mat2x4 mat3x2 mat3x3 mat3x4
mat4x2 mat4x3 mat4x4 dmat2x2 dmat2x3 dmat2x4 dmat3x2 dmat3x3 dmat3x4 dmat4x2 dmat4x3 dmat4x4 vec2 vec3 vec4
ivec2 ivec3 ivec4 bvec2 bvec3 bvec4 dvec2 dvec3 dvec4 uint uvec2 uvec3 uvec4 lowp mediump highp precision
sampler1D sampler2D sampler3D samplerCube sampler1DShadow sampler2DShadow samplerCubeShadow sampler1DArray
sampler2DArray sampler1DArrayShadow sampler2DArrayShadow isampler1D isampler2D isampler3D isamplerCube
isampler1DArray isampler2DArray usampler1D usampler2D usampler3D usamplerCube usampler1DArray usampler2DArray
sampler2DRect sampler2DRectShadow isampler2DRect usampler2DRect samplerBuffer isamplerBuffer usamplerBuffer
sampler2DMS isampler2DMS usampler2DMS sampler2DMSArray isampler2DMSArray usampler2DMSArray samplerCubeArray
samplerCubeArrayShadow isamplerCubeArray usamplerCubeArray image1D image2D image3D imageCube struct
common partition active asm class union enum typedef template this resource goto inline noinline public
static extern external interface long short half fixed unsigned superp input output hvec2 hvec3 hvec4
fvec2 fvec3 fvec4 sampler3DRect filter sizeof cast namespace using buffer shared coherent volatile restrict
readonly writeonly atomic_uint main packed row_major iimage1D iimage2D iimage3D iimageCube uimage1D uimage2D
uimage3D uimageCube image1DArray image2DArray iimage1DArray iimage2DArray uimage1DArray uimage2DArray
image2DRect iimage2DRect uimage2DRect imageBuffer iimageBuffer uimageBuffer image2DMS iimage2DMS uimage2DMS
image2DMSArray iimage2DMSArray uimage2DMSArray imageCubeArray iimageCubeArray uimageCubeArray
samplerExternalOES sampler2DMSArray isampler2DMSArray usampler2DMSArray dvec2 dvec3 dvec4
radians degrees sin cos tan asin acos atan sinh cosh tanh asinh acosh atanh pow exp log exp2 log2 sqrt
inversesqrt abs sign floor trunc round roundEven ceil fract mod min max clamp mix step smoothstep isnan
isinf floatBitsToInt floatBitsToUint intBitsToFloat uintBitsToFloat fma frexp ldexp length distance dot
cross normalize faceforward reflect refract matrixCompMult outerProduct transpose determinant inverse
lessThan lessThanEqual greaterThan greaterThanEqual equal notEqual any all not textureSize texture
textureProj textureLod textureOffset texelFetch texelFetchOffset textureProjOffset textureLodOffset
textureProjLod textureProjLodOffset textureGrad textureGradOffset textureProjGrad textureProjGradOffset
textureGather textureGatherOffset textureQueryLevels textureQueryLod dFdx dFdy dFdxCoarse dFdyCoarse
dFdxFine dFdyFine fwidth noise1 noise2 noise3 noise4 bitCount findLSB findMSB bitfieldReverse
bitfieldExtract bitfieldInsert packHalf2x16 unpackHalf2x16 EmitVertex EndPrimitive
""".split())


_UNDERSCORES = lazy_compile(r"_{2,}")
_TEX_CALL = lazy_compile(r"tex(1D|2D|3D|CUBE)(|bias|grad|lod|proj)$")
_TEX_DIM = lazy_compile(r"tex(1D|2D|3D|CUBE)")
_BINDING_MARK = lazy_compile("\x00([^\x00]*)\x00")


def ident(name: str) -> str:
    """A GLSL-safe spelling of an HLSL identifier: reserved words get a `_h` suffix, and so do
    names that already end in `_h` (which keeps the mapping one-to-one: `input` -> `input_h`,
    `input_h` -> `input_h_h`)."""
    n = name
    if n in _KEYWORDS or n.startswith("gl_") or n.startswith("_fxc") or n.endswith("_h"):
        n = n + "_h"
    if "__" in n:
        n = _UNDERSCORES.sub(lambda m: "_" + "x" * (len(m.group(0)) - 1) + "_", n)
    return n


# ----------------------------------------------------------------------------- records
@dataclass
class PassProgram:
    technique: str
    pass_name: str
    target: str
    vertex: str
    fragment: str
    reflection: dict
    report: dict
    diagnostics: list = field(default_factory=list)
    statement_spans: list | None = None
    selection: dict = field(default_factory=dict)  # shader-array elements compiled ({stage: index})
    variants: list = field(default_factory=list, repr=False, compare=False)  # compile_effect: every combination

    @property
    def ok(self) -> bool:
        return not any(d.severity == "error" for d in self.diagnostics)


class BackendError(Exception):
    def __init__(self, code, message, span=None):
        super().__init__(message)
        self.code, self.message, self.span = code, message, span


def split_semantic(sem: str) -> tuple[str, int]:
    s = sem.upper()
    i = len(s)
    while i and s[i - 1] in "0123456789":  # `re.match(r"^(.*?)(\d+)$", s)` (semantics are ASCII)
        i -= 1
    return (s[:i], int(s[i:])) if i < len(s) else (s, 0)


def _is_num(t) -> bool:
    return isinstance(t, (T.Scalar, T.Vector, T.Matrix))


def _kind(k: str | None) -> str:
    return {T.HALF: T.FLOAT, T.DOUBLE: T.FLOAT, None: T.FLOAT}.get(k, k)


def norm(t):
    """Canonical shape of a numeric type as emitted: 1-component types are scalars, one-row /
    one-column matrices vectors; half/double are float."""
    if isinstance(t, T.Scalar):
        return T.Scalar(_kind(t.k))
    if isinstance(t, T.Vector):
        return T.Scalar(_kind(t.k)) if t.n == 1 else T.Vector(_kind(t.k), t.n)
    if isinstance(t, T.Matrix):
        if t.rows == 1 and t.cols == 1:
            return T.Scalar(_kind(t.k))
        if t.rows == 1 or t.cols == 1:
            return T.Vector(_kind(t.k), t.rows * t.cols)
        return T.Matrix(T.FLOAT, t.rows, t.cols)
    return t


_VEC_PREFIX = {T.FLOAT: "vec", T.INT: "ivec", T.UINT: "uvec", T.BOOL: "bvec"}


def _sampler_glsl(dim: str) -> str:
    # 1D textures are emulated with W x 1 2D textures (ModernGL and GLSL ES have no 1D
    # textures): coordinates become (u, 0.5), texel coordinates (x, 0).
    return {"1D": "sampler2D", "2D": "sampler2D", "3D": "sampler3D", "CUBE": "samplerCube",
            "2DArray": "sampler2DArray", "1DArray": "sampler2DArray", "CUBEArray": "samplerCubeArray",
            "2DMS": "sampler2DMS"}.get(dim or "2D", "sampler2D")


def _shadow_glsl(dim: str) -> str:
    """The GLSL type of a texture sampled through a SamplerComparisonState (SampleCmp*)."""
    return {"2D": "sampler2DShadow", "CUBE": "samplerCubeShadow",
            "2DArray": "sampler2DArrayShadow"}.get(dim or "2D", "sampler2DShadow")


# ----------------------------------------------------------------------------- the generator
class StageGen:
    """Emits one stage.  Bodies are generated first (discovering helpers, samplers), the
    header is assembled afterwards."""

    def __init__(self, pg: "PassGen", stage: str, entry):
        self.pg = pg
        self.stage = stage
        self.entry = entry
        self.prog = pg.prog
        self.target = pg.target
        self.helpers: dict[str, str] = {}
        self.combined: dict[tuple, str] = {}  # (texture, sampler|None) -> glsl name
        self.sampler_dims: dict[str, str] = {}
        self.local_map: dict = {}  # VarSymbol -> glsl text (bound entry parameters)
        self.fn_names: dict = {}
        self.level_uniforms: dict = {}  # combined sampler -> uniform holding its mip level count
        self.static_locals: list = []  # (global declaration, initialisation statement for main or None)
        self.copies: dict = {}  # written effect parameter (D3D9 compatibility) -> its per-invocation copy
        self.cur_fn = None
        self.indent = 1

    # -- types ----------------------------------------------------------------------------
    def tname(self, t) -> str:
        t = norm(t)
        if isinstance(t, T.Scalar):
            return t.k
        if isinstance(t, T.Vector):
            return f"{_VEC_PREFIX[t.k]}{t.n}"
        if isinstance(t, T.Matrix):
            return f"mat{t.rows}" if t.rows == t.cols else f"mat{t.rows}x{t.cols}"
        if isinstance(t, T.StructType):
            return ident(t.sname)
        if isinstance(t, T.Array):
            return self.tname(t.elem) + f"[{t.length}]"
        if isinstance(t, T.SamplerType):
            return _sampler_glsl(t.dim)
        raise BackendError("FX3001", f"type '{t.name()}' cannot be used in GLSL")

    def decl(self, t, name: str) -> str:
        dims = ""
        while isinstance(t, T.Array):
            dims += f"[{t.length}]"
            t = t.elem
        return f"{self.tname(t)} {name}{dims}"

    # -- literals -------------------------------------------------------------------------
    @staticmethod
    def flit(v: float) -> str:
        v = float(v)
        if math.isnan(v):
            return "(0.0 / 0.0)"
        if math.isinf(v):
            return "(1.0 / 0.0)" if v > 0 else "(-1.0 / 0.0)"
        s = repr(v)
        if "e" not in s and "." not in s:
            s += ".0"
        if "e" in s and "." not in s.split("e")[0]:
            a, b = s.split("e")
            s = a + ".0e" + b
        return s

    def scalar_lit(self, v, kind) -> str:
        kind = _kind(kind)
        if kind == T.BOOL:
            return "true" if v else "false"
        if kind == T.INT:
            v = int(v)
            return str(v) if v >= 0 else f"({v})" if v > -2 ** 31 else "(-2147483647 - 1)"
        if kind == T.UINT:
            return f"{int(v) & 0xFFFFFFFF}u"
        return self.flit(v) if float(v) >= 0 or math.isnan(float(v)) else f"({self.flit(v)})"

    def const_value(self, t, values) -> str:
        """A constructor expression for a folded constant (flat component list)."""
        it = iter(values)
        return self._const(t, it)

    def _const(self, t, it) -> str:
        if isinstance(t, T.Array):
            return f"{self.tname(t)}(" + ", ".join(self._const(t.elem, it) for _ in range(t.length)) + ")"
        if isinstance(t, T.StructType):
            parts = []
            for f in t.fields:
                s = self._const(f.type, it)
                if f in self.pg.kept_fields(t):
                    parts.append(s)
            return f"{self.tname(t)}(" + ", ".join(parts) + ")"
        nt = norm(t)
        comps = [self.scalar_lit(next(it), nt.kind) for _ in range(t.size)]
        if isinstance(nt, T.Scalar):
            return comps[0]
        return f"{self.tname(nt)}(" + ", ".join(comps) + ")"

    def zero(self, t) -> str:
        if isinstance(t, (T.Array, T.StructType)) or _is_num(t):
            return self.const_value(t, [0] * max(1, _flat_size(t)))
        raise BackendError("FX3001", f"cannot zero-initialise '{t.name()}'")

    # -- conversions ----------------------------------------------------------------------
    def conv(self, text: str, src, dst) -> str:
        if src is None or dst is None or isinstance(src, T.ErrorType) or isinstance(dst, T.ErrorType):
            return text
        if not (_is_num(src) and _is_num(dst)):
            return text
        s, d = norm(src), norm(dst)
        if s == d:
            return text
        dn = self.tname(d)
        if isinstance(s, T.Scalar):
            if isinstance(d, T.Scalar):
                return f"{dn}({text})"
            if isinstance(d, T.Vector):
                return f"{dn}({text})"
            col = self.tname(T.Vector(T.FLOAT, d.cols))
            x = text if s.k == T.FLOAT else f"float({text})"
            return f"{dn}(" + ", ".join([f"{col}({x})"] * d.rows) + ")"
        if isinstance(d, T.Scalar):
            first = f"{text}[0][0]" if isinstance(s, T.Matrix) else f"{text}.x"
            return first if s.k == d.k else f"{dn}({first})"
        if isinstance(s, T.Vector) and isinstance(d, T.Vector):
            if d.n < s.n:
                text = f"{text}." + "xyzw"[:d.n]
            elif d.n > s.n:
                pad = ", ".join([self.scalar_lit(0, d.k)] * (d.n - s.n - 1) + [self.scalar_lit(1, d.k)])
                return f"{dn}({text}, {pad})"
            return text if s.k == d.k else f"{dn}({text})"
        if isinstance(s, T.Matrix) and isinstance(d, T.Matrix):
            return f"{dn}({text})"
        if isinstance(s, T.Vector) and isinstance(d, T.Matrix):
            return f"{dn}({text})"  # same component count: GLSL columns = HLSL rows, in order
        if isinstance(s, T.Matrix) and isinstance(d, T.Vector):
            parts = ", ".join(f"{text}[{i}]" for i in range(s.rows))
            v = f"{self.tname(T.Vector(T.FLOAT, s.rows * s.cols))}({parts})"
            return self.conv(v, T.Vector(T.FLOAT, s.rows * s.cols), d)
        return f"{dn}({text})"

    def cexpr(self, e, dst) -> str:
        return self.conv(self.expr(e), e.type, dst)

    def helper(self, name: str, code: str) -> str:
        self.helpers.setdefault(name, code)
        return name

    # -- names ----------------------------------------------------------------------------
    def var_name(self, sym) -> str:
        if sym in self.local_map:
            return self.local_map[sym]
        if isinstance(sym, VarSymbol) and sym.storage in ("global", "static", "cbuffer"):
            return self.copies.get(sym) or self.pg.global_name(sym)
        return ident(sym.name)

    def func_name(self, f: FunctionSymbol) -> str:
        return self.pg.func_name(f)

    # -- expressions ----------------------------------------------------------------------
    def expr(self, e) -> str:
        m = getattr(self, "_x_" + type(e).__name__, None)
        if m is None:
            raise BackendError("FX3001", f"{type(e).__name__} is not supported in shader code", e.span)
        return m(e)

    def _x_IntLiteral(self, e):
        t = norm(e.type or T.INT_T)
        return self.scalar_lit(e.value, t.kind)

    def _x_FloatLiteral(self, e):
        return self.flit(e.value)

    def _x_BoolLiteral(self, e):
        return "true" if e.value else "false"

    def _x_Name(self, e):
        sym = e.symbol
        if isinstance(sym, VarSymbol):
            if isinstance(sym.type, T.TextureType):
                raise BackendError("FX3001", f"texture object '{sym.name}' can only be used through its methods", e.span)
            return self.var_name(sym)
        raise BackendError("FX3001", f"'{e.name}' cannot be used in shader code", e.span)

    def _x_Unary(self, e):
        t = e.type
        if e.op in ("++", "--"):
            return f"{e.op}{self.expr(e.operand)}"
        if e.op == "!":
            if isinstance(norm(t), T.Scalar):
                return f"(!{self.cexpr(e.operand, T.BOOL_T)})"
            return f"not({self.cexpr(e.operand, t)})"
        if e.op == "~":
            return f"(~{self.cexpr(e.operand, t)})"
        return f"({e.op}{self.cexpr(e.operand, t)})"

    def _x_Postfix(self, e):
        return f"{self.expr(e.operand)}{e.op}"

    def _operand(self, x, shape, kind) -> str:
        if isinstance(norm(x.type), T.Scalar) and not isinstance(norm(shape), T.Scalar) and \
                not isinstance(norm(shape), T.Matrix):
            return self.cexpr(x, T.Scalar(kind))
        return self.cexpr(x, T.with_kind(shape, kind))

    def _x_Binary(self, e):
        op, t = e.op, e.type
        lt, rt = e.left.type, e.right.type
        if op in ("<", ">", "<=", ">=", "==", "!="):
            kind = _kind(T.wider_kind(lt.kind, rt.kind))
            if isinstance(norm(t), T.Scalar):
                return f"({self.cexpr(e.left, T.Scalar(kind))} {op} {self.cexpr(e.right, T.Scalar(kind))})"
            shape = T.with_kind(t, kind)
            fn = {"<": "lessThan", ">": "greaterThan", "<=": "lessThanEqual", ">=": "greaterThanEqual",
                  "==": "equal", "!=": "notEqual"}[op]
            return f"{fn}({self.cexpr(e.left, shape)}, {self.cexpr(e.right, shape)})"
        if op in ("&&", "||"):
            if isinstance(norm(t), T.Scalar):
                return f"({self.cexpr(e.left, T.BOOL_T)} {op} {self.cexpr(e.right, T.BOOL_T)})"
            # component-wise on vectors: each side to bool first (x != 0, as HLSL), then as
            # 0/1 bits, since GLSL's && and || take scalars only
            u, b = self.tname(T.with_kind(t, T.UINT)), T.with_kind(t, T.BOOL)
            bop = "&" if op == "&&" else "|"
            return f"{self.tname(t)}({u}({self.cexpr(e.left, b)}) {bop} {u}({self.cexpr(e.right, b)}))"
        kind = _kind(t.kind)
        if op in ("<<", ">>"):
            return f"({self.cexpr(e.left, t)} {op} {self._operand(e.right, t, _kind(rt.kind) if rt.kind in (T.INT, T.UINT) else T.INT)})"
        a, b = self._operand(e.left, t, kind), self._operand(e.right, t, kind)
        nt = norm(t)
        if op == "%":
            if kind == T.FLOAT:
                return f"{self._fmod()}({self.cexpr(e.left, t)}, {self.cexpr(e.right, t)})"
            if kind == T.INT:
                return f"{self._imod(nt)}({self.cexpr(e.left, t)}, {self.cexpr(e.right, t)})"
            return f"({a} % {b})"
        if op == "*" and isinstance(nt, T.Matrix) and isinstance(norm(lt), T.Matrix) and isinstance(norm(rt), T.Matrix):
            return f"matrixCompMult({a}, {b})"
        return f"({a} {op} {b})"

    def _fmod(self) -> str:
        for n in (1, 2, 3, 4):
            ty = "float" if n == 1 else f"vec{n}"
            if self.pg.safe_math:  # see _math_helper: 0 where a finite a over a non-zero b has |q| >= 2^23
                if n == 1:
                    zero = "abs(q) >= 8388608.0 && abs(a) <= 3.40282347e38 && b != 0.0"
                    pick = f"({zero}) ? 0.0 : a - b * trunc(q)"
                else:
                    zero = (f"bvec{n}({ty}(greaterThanEqual(abs(q), {ty}(8388608.0))) * "
                            f"{ty}(lessThanEqual(abs(a), {ty}(3.40282347e38))) * {ty}(notEqual(b, {ty}(0.0))))")
                    pick = f"mix(a - b * trunc(q), {ty}(0.0), {zero})"
                self.helpers.setdefault(f"_fxc_fmod{n}", f"{ty} _fxc_fmod({ty} a, {ty} b) {{ {ty} q = a / b; "
                                                         f"return {pick}; }}")
                continue
            self.helpers.setdefault(f"_fxc_fmod{n}",
                                    f"{ty} _fxc_fmod({ty} a, {ty} b) {{ return a - b * trunc(a / b); }}")
        return "_fxc_fmod"

    def _imod(self, t) -> str:
        n = 1 if isinstance(t, T.Scalar) else t.n
        ty = "int" if n == 1 else f"ivec{n}"
        self.helpers.setdefault(f"_fxc_imod{n}", f"{ty} _fxc_imod({ty} a, {ty} b) {{ return a - b * (a / b); }}")
        return "_fxc_imod"

    def _math_helper(self, name: str, ret, args) -> str | None:
        """`smoothstep`, and with `safe_math` `normalize`, `pow` and `frac`, as helper calls
        (None: the plain GLSL built-in; `fmod`'s safe variant is in `_fmod`).  Float scalars
        and vectors only.

        smoothstep(a, b, x) is HLSL's formula t = saturate((x - a) / (b - a)), t*t*(3 - 2t),
        with equal edges selected explicitly (HLSL: 0 below, 1 above; at x == a 0, what the
        formula's saturate(0/0) gives on D3D10+): GLSL leaves a >= b undefined and Mesa folds
        b - a of one value to 0 and returns values outside [0, 1] (2.0 on llvmpipe).

        safe_math guards only what HLSL leaves undefined, and keeps the driver's built-in for
        every other argument (same bits): normalize(v) with dot(v, v) == 0 (a zero vector,
        or one so short that its squared length flushes to 0) is the zero vector (D3D9's
        `nrm` reference gives 0; D3D10+ hardware NaN; GLSL undefined), and pow(x, y) with
        x == 0 and y == 0 is 1 (HLSL: "0, 1 or NaN depending on the GPU"; llvmpipe gives 0;
        1 is the limit of x^0 and IEEE 754's pow).  Everything HLSL defines is left alone:
        pow of x < 0 (NaN), rsqrt(0) (+inf), x / 0 (+-inf) and 0 / 0 (NaN, IEEE as D3D10
        requires).

        safe_math also keeps two results inside the range HLSL documents for them where
        float32 rounding takes the plain formula out of it: frac(x) is below 1 (x - floor(x)
        rounds to 1.0 for a tiny negative x; 1 - 2^-24 instead), and fmod(a, b) = a - b *
        trunc(a / b) is 0 where |a / b| >= 2^23 (the quotient has no fraction bits left, as
        D3D's own y * frac(x / y) expansion gives; plain: up to one ulp of a, or +-inf when
        the quotient overflows); b == 0 and a non-finite a stay NaN (`_fmod`)."""
        if not isinstance(ret, (T.Scalar, T.Vector)) or ret.kind != T.FLOAT:
            return None
        n = 1 if isinstance(ret, T.Scalar) else ret.n
        ty = "float" if n == 1 else f"vec{n}"
        safe = self.pg.safe_math
        if name == "smoothstep":
            sel = "(a == b) ? float(x > a) : t * t * (3.0 - 2.0 * t)" if n == 1 else \
                f"mix(t * t * (3.0 - 2.0 * t), {ty}(greaterThan(x, a)), equal(a, b))"
            self.helper(f"_fxc_smoothstep{n}", f"{ty} _fxc_smoothstep({ty} a, {ty} b, {ty} x) {{ "
                                               f"{ty} t = clamp((x - a) / (b - a), 0.0, 1.0); return {sel}; }}")
            return f"_fxc_smoothstep({', '.join(args)})"
        if not safe:
            return None
        if name == "normalize":
            zero = "0.0" if n == 1 else f"{ty}(0.0)"
            self.helper(f"_fxc_safe_normalize{n}", f"{ty} _fxc_safe_normalize({ty} v) {{ "
                                                   f"return dot(v, v) == 0.0 ? {zero} : normalize(v); }}")
            return f"_fxc_safe_normalize({args[0]})"
        if name == "frac":
            body = "f == 1.0 ? 0.99999994 : f" if n == 1 else f"mix(f, {ty}(0.99999994), equal(f, {ty}(1.0)))"
            self.helper(f"_fxc_safe_frac{n}", f"{ty} _fxc_safe_frac({ty} x) {{ {ty} f = fract(x); return {body}; }}")
            return f"_fxc_safe_frac({args[0]})"
        if name == "pow":
            body = "(x == 0.0 && y == 0.0) ? 1.0 : pow(x, y)" if n == 1 else \
                f"mix(pow(x, y), {ty}(1.0), equal(abs(x) + abs(y), {ty}(0.0)))"
            self.helper(f"_fxc_safe_pow{n}", f"{ty} _fxc_safe_pow({ty} x, {ty} y) {{ return {body}; }}")
            return f"_fxc_safe_pow({args[0]}, {args[1]})"
        return None

    def _x_Assign(self, e):
        tt = e.target.type
        target = self.expr(e.target)
        if e.op == "=":
            return f"{target} = {self.cexpr(e.value, tt)}"
        op = e.op[:-1]
        nt = norm(tt)
        kind = _kind(tt.kind)
        if op == "%" and kind in (T.FLOAT, T.INT):
            fn = self._fmod() if kind == T.FLOAT else self._imod(nt)
            return f"{target} = {fn}({target}, {self.cexpr(e.value, tt)})"
        if op == "*" and isinstance(nt, T.Matrix) and isinstance(norm(e.value.type), T.Matrix):
            return f"{target} = matrixCompMult({target}, {self.cexpr(e.value, tt)})"
        if op in ("<<", ">>"):
            return f"{target} {e.op} {self._operand(e.value, tt, _kind(e.value.type.kind) if e.value.type.kind in (T.INT, T.UINT) else T.INT)}"
        vt = norm(e.value.type) if e.value.type is not None else None
        if op in "+-*/" and kind in (T.INT, T.UINT) and isinstance(vt, (T.Scalar, T.Vector, T.Matrix)) \
                and _kind(vt.kind) == T.FLOAT and not isinstance(nt, T.Matrix):
            # HLSL (as C): `i *= 1.5` is `i = i * 1.5` computed in float, then truncated
            wt = T.with_kind(tt, T.FLOAT)
            return (f"{target} = {self.tname(nt)}({self.tname(norm(wt))}({target}) {op} "
                    f"{self._operand(e.value, wt, T.FLOAT)})")
        return f"{target} {e.op} {self._operand(e.value, tt, kind)}"

    def _x_Conditional(self, e):
        t = e.type
        a, b = self.cexpr(e.then, t), self.cexpr(e.otherwise, t)
        nt = norm(t)
        if isinstance(norm(e.cond.type), T.Scalar) or not _is_num(t):
            return f"({self.cexpr(e.cond, T.BOOL_T)} ? {a} : {b})"
        c = self.cexpr(e.cond, T.with_kind(t, T.BOOL))
        if isinstance(nt, T.Vector) and nt.k == T.FLOAT:
            return f"mix({b}, {a}, {c})"  # selects per component; both sides evaluated (as HLSL)
        if isinstance(nt, T.Vector):
            ty, bt = self.tname(nt), f"bvec{nt.n}"
            comps = ", ".join(f"c[{i}] ? a[{i}] : b[{i}]" for i in range(nt.n))
            self.helpers.setdefault(f"_fxc_select_{ty}",
                                    f"{ty} _fxc_select({bt} c, {ty} a, {ty} b) {{ return {ty}({comps}); }}")
            return f"_fxc_select({c}, {a}, {b})"
        raise BackendError("FX3001", "component-wise ?: on matrices is not supported", e.span)

    def _x_Sequence(self, e):
        return "(" + ", ".join(self.expr(x) for x in e.items) + ")"

    def _x_Cast(self, e):
        t = e.type
        if isinstance(t, T.StructType):
            if e.operand.type == t:
                return self.expr(e.operand)
            return self.zero_struct_from(e.operand, t)
        ot = e.operand.type
        if isinstance(t, T.Array) != isinstance(ot, T.Array):
            return self.array_cast(e.operand, ot, t)
        if isinstance(t, T.Array):
            return self.expr(e.operand)
        return self.cexpr(e.operand, t)

    def _components(self, v: str, t) -> list[tuple[str, T.Type]]:
        """GLSL expressions for the scalar components of `v` (of HLSL type `t`) in HLSL order."""
        n = norm(t)
        if isinstance(n, T.Scalar):
            return [(v, n)]
        if isinstance(n, T.Vector):
            return [(f"{v}[{i}]", T.Scalar(n.k)) for i in range(n.n)]
        if isinstance(n, T.Matrix):  # GLSL column r is HLSL row r
            return [(f"{v}[{r}][{c}]", T.Scalar(n.k)) for r in range(n.rows) for c in range(n.cols)]
        if isinstance(t, T.Array):
            return [c for j in range(t.length) for c in self._components(f"{v}[{j}]", t.elem)]
        raise BackendError("FX3001", f"components of '{t.name()}'")

    def array_cast(self, operand, src, dst) -> str:
        """`(int[4])v` / `(float4)arr`: a helper function that rebuilds the value from the
        operand's components, each converted (the checker allows equal component counts)."""
        comps = self._components("v", src)
        if isinstance(dst, T.Array):
            out = []
            for j in range(dst.length):
                et = norm(dst.elem)
                part = comps[j * et.size:(j + 1) * et.size]
                args = ", ".join(self.conv(c, ct, T.Scalar(et.k)) for c, ct in part)
                out.append(args if isinstance(et, T.Scalar) else f"{self.tname(et)}({args})")
        else:
            out = [self.conv(c, ct, T.Scalar(norm(dst).k)) for c, ct in comps]
        body = f"{self.tname(dst)}({', '.join(out)})"
        mangle = lambda t: self.tname(t).replace("[", "_").replace("]", "")  # noqa: E731
        name = f"_fxc_as_{mangle(dst)}_from_{mangle(src)}"
        self.helper(name, f"{self.tname(dst)} {name}({self.decl(src, 'v')}) {{ return {body}; }}")
        return f"{name}({self.expr(operand)})"

    def zero_struct_from(self, operand, t) -> str:
        from ..check import Values
        c = Values().fold(operand)
        if c is None:
            raise BackendError("FX3001", f"cast of a non-constant scalar to struct '{t.name()}'", operand.span)
        return self.const_value(t, [c.values[0]] * _flat_size(t))

    def _x_Constructor(self, e):
        t = norm(e.type)
        if isinstance(t, T.Scalar):
            return self.cexpr(e.args[0], t)
        if len(e.args) == 1 and isinstance(norm(e.args[0].type), T.Scalar):
            return self.cexpr(e.args[0], e.type)
        if isinstance(t, T.Matrix):
            return f"{self.tname(t)}(" + ", ".join(self._ctor_arg(a, T.FLOAT) for a in e.args) + ")"
        return f"{self.tname(t)}(" + ", ".join(self._ctor_arg(a, t.kind) for a in e.args) + ")"

    def _ctor_arg(self, a, kind) -> str:
        at = norm(a.type)
        if isinstance(at, T.Matrix):  # HLSL order = GLSL column-major order of our mapping
            return ", ".join(f"{self.expr(a)}[{i}]" for i in range(at.rows))
        return self.expr(a)

    def _x_Member(self, e):
        ot = e.object.type
        if isinstance(ot, T.StructType):
            return f"{self.expr(e.object)}.{ident(e.name)}"
        obj = self.expr(e.object)
        sw = e.swizzle
        n_ot = norm(ot)
        if isinstance(ot, T.Matrix):
            if isinstance(n_ot, T.Matrix):
                comps = [f"{obj}[{r}][{c}]" for r, c in sw]
            elif isinstance(n_ot, T.Scalar):
                comps = [obj for _ in sw]
            else:
                comps = [f"{obj}.{'xyzw'[r * ot.cols + c]}" for r, c in sw]
            if len(comps) == 1:
                return comps[0]
            return f"{self.tname(norm(e.type))}(" + ", ".join(comps) + ")"
        if isinstance(n_ot, T.Scalar):
            if len(sw) == 1:
                return obj
            return f"{self.tname(norm(e.type))}({obj})"
        return f"{obj}." + "".join("xyzw"[i] for i in sw)

    def _x_Index(self, e):
        ot = norm(e.object.type)
        idx = self.cexpr(e.index, T.INT_T) if norm(e.index.type) != T.UINT_T else self.expr(e.index)
        if isinstance(ot, T.Scalar):
            return self.expr(e.object)
        return f"{self.expr(e.object)}[{idx}]"

    def _x_InitList(self, e):
        return self.init_list(e, e.type)

    def init_list(self, il, t) -> str:
        leaves = []
        _leaves(il, leaves)
        stream = _CompStream(self, leaves)
        return self._build(t, stream)

    def _build(self, t, stream) -> str:
        if isinstance(t, T.Array):
            return f"{self.tname(t)}(" + ", ".join(self._build(t.elem, stream) for _ in range(t.length)) + ")"
        if isinstance(t, T.StructType):
            parts = []
            kept = self.pg.kept_fields(t)
            for f in t.fields:
                s = self._build(f.type, stream)
                if f in kept:
                    parts.append(s)
            return f"{self.tname(t)}(" + ", ".join(parts) + ")"
        nt = norm(t)
        whole = stream.take_whole(t)
        if whole is not None:
            return whole
        comps = [self.conv(c, ct, T.Scalar(nt.kind)) for c, ct in stream.take(t.size)]
        if isinstance(nt, T.Scalar):
            return comps[0]
        return f"{self.tname(nt)}(" + ", ".join(comps) + ")"

    def _x_Call(self, e):
        tgt = e.target
        if isinstance(tgt, FunctionSymbol):
            args = []
            for a, p in zip(e.args, tgt.params):
                if p.is_out:
                    args.append(self.expr(a))
                else:
                    args.append(self.cexpr(a, p.type))
            for p in tgt.params[len(e.args):]:
                if p.default is None:
                    raise BackendError("FX3001", f"default argument of '{p.name}' is not a constant", e.span)
                args.append(self.const_value(p.type, p.default.values))
            return f"{self.func_name(tgt)}(" + ", ".join(args) + ")"
        if isinstance(tgt, Resolution):
            return self.intrinsic(e, tgt)
        raise BackendError("FX3001", f"call of '{e.callee}' cannot be translated", e.span)

    def _x_MethodCall(self, e):
        return self.method(e, e.target)

    # -- intrinsics -----------------------------------------------------------------------
    def intrinsic(self, e, r: Resolution) -> str:
        name = e.callee
        ps = r.params
        args = [self.expr(a) if p.out else self.cexpr(a, p.type) for a, p in zip(e.args, ps)]
        ret = norm(r.ret)
        a0 = args[0] if args else ""
        simple = {"abs": "abs", "acos": "acos", "asin": "asin", "atan": "atan", "ceil": "ceil", "cos": "cos",
                  "cosh": "cosh", "degrees": "degrees", "exp": "exp", "exp2": "exp2", "floor": "floor",
                  "log": "log", "log2": "log2", "radians": "radians", "round": "round", "sin": "sin",
                  "sinh": "sinh", "sqrt": "sqrt", "tan": "tan", "tanh": "tanh", "trunc": "trunc",
                  "normalize": "normalize", "length": "length", "distance": "distance", "cross": "cross",
                  "reflect": "reflect", "refract": "refract", "faceforward": "faceforward", "pow": "pow",
                  "min": "min", "max": "max", "clamp": "clamp", "step": "step", "smoothstep": "smoothstep",
                  "lerp": "mix", "frac": "fract", "rsqrt": "inversesqrt", "atan2": "atan", "ddx": "dFdx",
                  "ddy": "dFdy", "fwidth": "fwidth", "determinant": "determinant", "transpose": "transpose",
                  "isnan": "isnan", "isinf": "isinf", "modf": "modf", "frexp": "frexp",
                  "countbits": "bitCount", "firstbithigh": "findMSB", "firstbitlow": "findLSB",
                  "reversebits": "bitfieldReverse"}
        if name in ("ddx_coarse", "ddy_coarse", "ddx_fine", "ddy_fine"):
            base = "dFdx" if name.startswith("ddx") else "dFdy"
            if self.target in _T450:
                base += "Coarse" if name.endswith("coarse") else "Fine"
            return f"{base}({a0})"
        if name in ("abs", "min", "max", "clamp") and ret.kind == T.BOOL:
            raise BackendError("FX3001", f"'{name}' on bool values is not supported", e.span)
        if name in ("smoothstep", "normalize", "pow", "frac"):
            guarded = self._math_helper(name, ret, args)
            if guarded is not None:
                return guarded
        if name in simple:
            return f"{simple[name]}(" + ", ".join(args) + ")"
        if name == "saturate":
            z, o = ("0.0", "1.0")
            return f"clamp({a0}, {z}, {o})"
        if name == "rcp":
            return f"(1.0 / {a0})"
        if name == "fmod":
            if isinstance(ret, T.Matrix):
                raise BackendError("FX3001", "fmod on matrices is not supported", e.span)
            return f"{self._fmod()}({args[0]}, {args[1]})"
        if name == "log10":
            return f"(log2({a0}) * 0.30102999566398120)"
        if name == "ldexp":
            return f"({args[0]} * exp2({args[1]}))"
        if name == "mad":
            return f"({args[0]} * {args[1]} + {args[2]})" if not isinstance(ret, T.Matrix) else \
                f"(matrixCompMult({args[0]}, {args[1]}) + {args[2]})"
        if name == "sign":
            return self.conv(f"sign({a0})", T.with_kind(ps[0].type, _kind(ps[0].type.kind)), r.ret)
        if name == "dot":
            if isinstance(norm(ps[0].type), T.Scalar):
                return f"({args[0]} * {args[1]})"
            if ps[0].type.kind in (T.INT, T.UINT):
                n = ps[0].type.n
                return "(" + " + ".join(f"{args[0]}[{i}] * {args[1]}[{i}]" for i in range(n)) + ")"
            return f"dot({args[0]}, {args[1]})"
        if name in ("all", "any"):
            pt = norm(ps[0].type)
            if isinstance(pt, T.Scalar):
                return self.conv(a0, pt, T.BOOL_T)
            if isinstance(pt, T.Matrix):
                raise BackendError("FX3001", f"'{name}' on a matrix is not supported", e.span)
            return f"{name}({self.conv(a0, pt, T.with_kind(pt, T.BOOL))})"
        if name == "isfinite":
            return f"not(isnan({a0}) || isinf({a0}))" if not isinstance(ret, T.Scalar) else \
                f"(!(isnan({a0}) || isinf({a0})))"
        if name == "mul":
            return self.mul(e, r, args)
        if name == "clip":
            pt = norm(ps[0].type)
            if isinstance(pt, T.Scalar):
                return f"if ({a0} < 0.0) discard"
            return f"if (any(lessThan({a0}, {self.tname(pt)}(0.0)))) discard"
        if name == "sincos":
            return f"{args[1]} = sin({a0}), {args[2]} = cos({a0})"
        if name == "lit":
            self.helpers.setdefault("_fxc_lit", "vec4 _fxc_lit(float n_dot_l, float n_dot_h, float m) {\n"
                                    "    return vec4(1.0, max(n_dot_l, 0.0), (n_dot_l < 0.0 || n_dot_h < 0.0) ? 0.0 : "
                                    "pow(n_dot_h, m), 1.0);\n}")
            return f"_fxc_lit({', '.join(args)})"
        if name == "dst":
            return f"vec4(1.0, {args[0]}.y * {args[1]}.y, {args[0]}.z, {args[1]}.w)"
        if name == "noise":
            return "0.0"
        if name in ("asfloat", "asint", "asuint") and len(args) == 1:
            src = _kind(ps[0].type.kind)
            if name == "asfloat":
                fn = {T.INT: "intBitsToFloat", T.UINT: "uintBitsToFloat"}.get(src)
            elif name == "asint":
                fn = {T.FLOAT: "floatBitsToInt"}.get(src) or (self.tname(ret) if src != T.INT else "")
            else:
                fn = {T.FLOAT: "floatBitsToUint"}.get(src) or (self.tname(ret) if src != T.UINT else "")
            return f"{fn}({a0})" if fn else a0
        if name == "D3DCOLORtoUBYTE4":
            return f"ivec4({a0}.zyxw * 255.001953)"
        if name.startswith("tex"):
            return self.tex(e, name, args)
        raise BackendError("FX3001", f"intrinsic '{name}' is not supported by the GLSL backend", e.span)

    def mul(self, e, r, args) -> str:
        a, b = norm(r.params[0].type), norm(r.params[1].type)
        if isinstance(a, T.Scalar) or isinstance(b, T.Scalar):
            return f"({args[0]} * {args[1]})"
        if isinstance(a, T.Vector) and isinstance(b, T.Vector):
            ra, rb = r.params[0].type, r.params[1].type
            if isinstance(ra, T.Matrix) or isinstance(rb, T.Matrix):
                # a 1xN / Nx1 matrix took part: outer or inner product by the HLSL shapes
                if isinstance(ra, T.Matrix) and ra.cols == 1 and isinstance(rb, T.Matrix) and rb.rows == 1:
                    return f"outerProduct({args[1]}, {args[0]})"
            if a.kind in (T.INT, T.UINT):
                return "(" + " + ".join(f"{args[0]}[{i}] * {args[1]}[{i}]" for i in range(a.n)) + ")"
            return f"dot({args[0]}, {args[1]})"
        if a.kind != T.FLOAT or b.kind != T.FLOAT:
            raise BackendError("FX3001", "mul on integer matrices is not supported", e.span)
        if isinstance(a, T.Vector):  # mul(v, M) = G * v
            return f"({args[1]} * {args[0]})"
        if isinstance(b, T.Vector):  # mul(M, v) = v * G
            return f"({args[1]} * {args[0]})"
        return f"({args[1]} * {args[0]})"  # mul(A, B) = GB * GA

    def sampler_of(self, a) -> str:
        if isinstance(a, A.Name) and isinstance(a.symbol, VarSymbol):
            sym = a.symbol
            if sym in self.local_map:
                return self.local_map[sym]
            if sym.storage == "param":
                return ident(sym.name)
            return self.pg.global_name(sym)
        raise BackendError("FX3001", "a sampler argument must name a sampler", a.span)

    def tex(self, e, name, args) -> str:
        s = self.sampler_of(e.args[0])
        m = _TEX_CALL.match(name)
        if not m:
            raise BackendError("FX3001", f"intrinsic '{name}' is not supported", e.span)
        dim, kind = m.groups()
        if len(args) == 4 and kind == "":
            kind = "grad"
        st = _sampler_glsl(dim)
        if dim == "1D":  # emulated: a W x 1 sampler2D read at v = 0.5
            if kind == "":
                return f"texture({s}, vec2({args[1]}, 0.5))"
            if kind == "grad":
                return f"textureGrad({s}, vec2({args[1]}, 0.5), vec2({args[2]}, 0.0), vec2({args[3]}, 0.0))"
            body = {"bias": "texture(s, vec2(c.x, 0.5), c.w)", "lod": "textureLod(s, vec2(c.x, 0.5), c.w)",
                    "proj": "texture(s, vec2(c.x / c.w, 0.5))"}[kind]
        else:
            n = {"2D": 2, "3D": 3, "CUBE": 3}[dim]
            sw = "xyzw"[:n]
            if kind == "":
                return f"texture({s}, {args[1]})"
            if kind == "grad":
                return f"textureGrad({s}, {args[1]}, {args[2]}, {args[3]})"
            if kind == "proj" and dim != "2D":
                body = f"texture(s, c.{sw} / c.w)" if dim == "3D" else "texture(s, c.xyz)"
            else:
                body = {"bias": f"texture(s, c.{sw}, c.w)", "lod": f"textureLod(s, c.{sw}, c.w)",
                        "proj": "textureProj(s, c)"}[kind]
        fn = f"_fxc_tex{dim}{kind}"
        self.helper(fn, f"vec4 {fn}({st} s, vec4 c) {{ return {body}; }}")
        return f"{fn}({s}, {args[1]})"

    def method(self, e, r: Resolution) -> str:
        obj = e.object
        if not (isinstance(obj, A.Name) and isinstance(obj.symbol, VarSymbol) and obj.symbol.storage in ("global", "cbuffer")):
            raise BackendError("FX3001", f"'{e.method}' needs a global texture object", e.span)
        tex = obj.symbol
        ps = r.params
        m = e.method
        takes_sampler = ps and isinstance(ps[0].type, T.SamplerType)
        samp = None
        rest = list(zip(e.args, ps))
        if takes_sampler:
            sa = e.args[0]
            if not (isinstance(sa, A.Name) and isinstance(sa.symbol, VarSymbol)):
                raise BackendError("FX3001", "the sampler argument must name a SamplerState", sa.span)
            samp = sa.symbol.name
            rest = rest[1:]
        if m.startswith("GatherCmp") or m.startswith("CalculateLevelOfDetail"):
            raise BackendError("FX3001", f"texture method '{m}' is not supported by the GLSL backend yet", e.span)
        dim = tex.type.dim or "2D"
        if m.startswith("SampleCmp"):
            return self.sample_cmp(e, tex, samp, m, dim, rest)
        if m.startswith("Gather"):
            return self.gather(e, tex, samp, m, dim, rest)
        cs = self.pg.combined_sampler(tex, samp if m.startswith("Sample") else None, self)
        args = [self.expr(a) if p.out else self.cexpr(a, p.type) for a, p in rest]
        if dim in ("1D", "1DArray") and m.startswith("Sample"):  # emulated with 2D textures
            c = f"vec2({args[0]}, 0.5)" if dim == "1D" else f"_fxc_c1da({args[0]})"
            if dim == "1DArray":
                self.helper("_fxc_c1da", "vec3 _fxc_c1da(vec2 c) { return vec3(c.x, 0.5, c.y); }")
            args[0] = c
            if m == "SampleGrad":
                args[1], args[2] = f"vec2({args[1]}, 0.0)", f"vec2({args[2]}, 0.0)"
            off = {"Sample": 1, "SampleLevel": 2, "SampleBias": 2, "SampleGrad": 3}.get(m)
            if off is not None and len(args) > off:
                args[off] = f"ivec2({args[off]}, 0)"
        if m == "Sample":
            if len(args) >= 2:
                return f"textureOffset({cs}, {args[0]}, {args[1]})"
            return f"texture({cs}, {args[0]})"
        if m == "SampleLevel":
            if len(args) == 3:
                return f"textureLodOffset({cs}, {args[0]}, {args[1]}, {args[2]})"
            return f"textureLod({cs}, {args[0]}, {args[1]})"
        if m == "SampleBias":
            if len(args) == 3:
                return f"textureOffset({cs}, {args[0]}, {args[2]}, {args[1]})"
            return f"texture({cs}, {args[0]}, {args[1]})"
        if m == "SampleGrad":
            if len(args) == 4:
                return f"textureGradOffset({cs}, {args[0]}, {args[1]}, {args[2]}, {args[3]})"
            return f"textureGrad({cs}, {args[0]}, {args[1]}, {args[2]})"
        if m == "Load":
            n = {"1D": 1, "2D": 2, "3D": 3, "1DArray": 2, "2DArray": 3}.get(dim, 2)
            st = _sampler_glsl(dim)
            coord = {"1D": "ivec2(l.x, 0)", "1DArray": "ivec3(l.x, 0, l.y)"}.get(dim, f"l.{'xyzw'[:n]}")
            lod = f"l.{'xyzw'[n]}"
            if len(args) == 2:  # the offset must stay a constant expression: inline
                lc = coord.replace("l.", f"{args[0]}.") if dim in ("1D", "1DArray") else f"{args[0]}.{'xyzw'[:n]}"
                ofs = f"ivec2({args[1]}, 0)" if dim in ("1D", "1DArray") else args[1]
                return f"texelFetchOffset({cs}, {lc}, {args[0]}.{'xyzw'[n]}, {ofs})"
            fn = self.helper(f"_fxc_load{dim}", f"vec4 _fxc_load{dim}({st} s, ivec{n + 1} l) "
                                                f"{{ return texelFetch(s, {coord}, {lod}); }}")
            return f"{fn}({cs}, {args[0]})"
        if m == "GetDimensions":
            outs = [(a, p) for a, p in rest if p.out]
            ins = [x for (a, p), x in zip(rest, args) if not p.out]
            mip = f"int({ins[0]})" if ins else "0"
            size = f"textureSize({cs}, {mip})"
            parts = []
            comps = "xzw" if dim == "1DArray" else "xyzw"
            for i, (a, p) in enumerate(outs):
                if p.name == "numberOfLevels":
                    if self.target in _T450:
                        v = f"textureQueryLevels({cs})"
                    else:  # no textureQueryLevels before GLSL 4.30 / in ES 3.00: the runtime sets it
                        v = f"_fxc_levels{cs[4:]}"
                        self.level_uniforms[cs] = v
                    parts.append(f"{self.expr(a)} = {self.conv(v, T.INT_T, a.type)}")
                elif p.name == "samples":
                    parts.append(f"{self.expr(a)} = {self.conv('1', T.INT_T, a.type)}")
                else:
                    v = f"{size}.{comps[i]}"
                    parts.append(f"{self.expr(a)} = {self.conv(v, T.INT_T, a.type)}")
            return ", ".join(parts)
        raise BackendError("FX3001", f"texture method '{m}' is not supported", e.span)

    def sample_cmp(self, e, tex, samp, m, dim, rest) -> str:
        """SampleCmp / SampleCmpLevelZero through a shadow sampler: the reference value goes in
        the coordinate's last component and GL compares `ref <func> texel`, as D3D compares the
        reference against the texel (the runtime sets GL_TEXTURE_COMPARE_FUNC from the
        SamplerComparisonState's ComparisonFunc, reflected as `compare`)."""
        if dim not in ("2D", "CUBE", "2DArray"):
            raise BackendError("FX3001", f"'{m}' on a {tex.type.name()} is not supported", e.span)
        cs = self.pg.combined_sampler(tex, samp, self)
        args = [self.cexpr(a, p.type) for a, p in rest]
        n = {"2D": 2, "CUBE": 3, "2DArray": 3}[dim]
        coord = f"vec{n + 1}({args[0]}, {args[1]})"
        offset = args[2] if len(args) > 2 else None
        if m == "SampleCmp":
            return f"textureOffset({cs}, {coord}, {offset})" if offset else f"texture({cs}, {coord})"
        # SampleCmpLevelZero: mip 0 (textureLod has no cube/array shadow form: zero gradients)
        if dim == "2D":
            return f"textureLodOffset({cs}, {coord}, 0.0, {offset})" if offset else f"textureLod({cs}, {coord}, 0.0)"
        z = f"vec{n}(0.0)" if dim == "CUBE" else "vec2(0.0)"
        return f"textureGrad({cs}, {coord}, {z}, {z})"

    def gather(self, e, tex, samp, m, dim, rest) -> str:
        """Gather / GatherRed / GatherGreen / GatherBlue / GatherAlpha.  D3D and GL return the
        same texel order: x = (i0, j1), y = (i1, j1), z = (i1, j0), w = (i0, j0), with
        i0 = floor(u * W - 0.5), j0 = floor(v * H - 0.5), i1 = i0 + 1, j1 = j0 + 1; images are
        uploaded first row first, so GL's j axis is D3D's v axis.  glsl450: `textureGather`
        (which honours the sampler's address mode).  glsl330 / essl300 have no textureGather:
        four `texelFetch`es of level 0, the quad clamped to the edge whatever the address mode."""
        comp = {"Gather": 0, "GatherRed": 0, "GatherGreen": 1, "GatherBlue": 2, "GatherAlpha": 3}.get(m)
        if comp is None:
            raise BackendError("FX3001", f"texture method '{m}' is not supported", e.span)
        args = [self.cexpr(a, p.type) for a, p in rest]
        if self.target in _T450:
            if dim not in ("2D", "2DArray", "CUBE", "CUBEArray"):
                raise BackendError("FX3001", f"'{m}' on a {dim} texture is not supported", e.span)
            cs = self.pg.combined_sampler(tex, samp, self)
            if len(args) >= 2:
                return f"textureGatherOffset({cs}, {args[0]}, {args[1]}, {comp})"
            return f"textureGather({cs}, {args[0]}, {comp})"
        if dim != "2D":
            raise BackendError("FX3001", f"'{m}' on a {dim} texture needs textureGather (glsl450)", e.span)
        cs = self.pg.combined_sampler(tex, None, self)
        fn = self.helper("_fxc_gather2D",
                         "vec4 _fxc_gather2D(sampler2D s, vec2 uv, ivec2 o, int c)\n{\n"
                         "    ivec2 hi = textureSize(s, 0) - 1;\n"
                         "    ivec2 p0 = ivec2(floor(uv * vec2(hi + 1) - 0.5)) + o;\n"
                         "    ivec2 a = clamp(p0, ivec2(0), hi), b = clamp(p0 + 1, ivec2(0), hi);\n"
                         "    return vec4(texelFetch(s, ivec2(a.x, b.y), 0)[c], texelFetch(s, b, 0)[c],\n"
                         "                texelFetch(s, ivec2(b.x, a.y), 0)[c], texelFetch(s, a, 0)[c]);\n}")
        off = args[1] if len(args) >= 2 else "ivec2(0)"
        return f"{fn}({cs}, {args[0]}, {off}, {comp})"

    # -- statements -----------------------------------------------------------------------
    def line(self, out: list, text: str):
        out.append("    " * self.indent + text)

    def block(self, stmts, out):
        for s in stmts:
            self.stmt(s, out)

    def stmt(self, s, out):
        start = len(out)
        self._stmt(s, out)
        spans = self.pg.statement_spans
        if spans is not None and len(out) > start and getattr(s, "span", None) is not None:
            # a marker comment on the statement's first GLSL line (same line count as unmarked
            # output): a driver error at line N maps back to the HLSL statement
            out[start] += f" /*@fxc:{len(spans)}*/"
            spans.append(s.span)

    def _stmt(self, s, out):
        if isinstance(s, A.Block):
            self.line(out, "{")
            self.indent += 1
            self.block(s.stmts, out)
            self.indent -= 1
            self.line(out, "}")
        elif isinstance(s, A.DeclStmt):
            d = s.decl
            if isinstance(d, A.VarDecl):
                for text in self.local_decls(d):
                    self.line(out, text + ";")
            elif isinstance(d, A.StructDecl):
                raise BackendError("FX3001", "struct declarations inside functions are not supported", d.span)
        elif isinstance(s, A.ExprStmt):
            if s.expr is not None:
                self.line(out, self.expr_stmt(s.expr) + ";")
        elif isinstance(s, A.If):
            self.line(out, f"if ({self.cond(s.cond)})")
            self.sub(s.then, out)
            if s.otherwise is not None:
                self.line(out, "else")
                self.sub(s.otherwise, out)
        elif isinstance(s, A.For):
            pre, init = [], ""
            if isinstance(s.init, A.DeclStmt) and isinstance(s.init.decl, A.VarDecl):
                ds = self.local_decls(s.init.decl)
                if len(ds) == 1:
                    init = ds[0]
                else:
                    pre = ds
            elif isinstance(s.init, A.ExprStmt) and s.init.expr is not None:
                init = self.expr_stmt(s.init.expr)
            cond = self.cond(s.cond) if s.cond is not None else ""
            step = self.expr(s.step) if s.step is not None else ""
            if pre:
                self.line(out, "{")
                self.indent += 1
                for p in pre:
                    self.line(out, p + ";")
            self.line(out, f"for ({init}; {cond}; {step})")
            self.sub(s.body, out)
            if pre:
                self.indent -= 1
                self.line(out, "}")
        elif isinstance(s, A.While):
            self.line(out, f"while ({self.cond(s.cond)})")
            self.sub(s.body, out)
        elif isinstance(s, A.DoWhile):
            self.line(out, "do")
            self.sub(s.body, out, force_block=True)
            self.line(out, f"while ({self.cond(s.cond)});")
        elif isinstance(s, A.Switch):
            st = norm(s.expr.type)
            kind = T.UINT if st.kind == T.UINT else T.INT
            self.line(out, f"switch ({self.cexpr(s.expr, T.Scalar(kind))})")
            self.line(out, "{")
            from ..check import Values
            for case in s.cases:
                for lab in case.labels:
                    if lab is None:
                        self.line(out, "default:")
                    else:
                        c = Values().fold(lab)
                        self.line(out, f"case {self.scalar_lit(c.values[0], kind)}:")
                self.indent += 1
                if case.body:
                    self.line(out, "{")
                    self.indent += 1
                    self.block(case.body, out)
                    self.indent -= 1
                    self.line(out, "}")
                self.indent -= 1
            self.line(out, "}")
        elif isinstance(s, A.Return):
            if s.value is None:
                self.line(out, "return;")
            else:
                self.line(out, f"return {self.cexpr(s.value, self.cur_ret)};")
        elif isinstance(s, A.Break):
            self.line(out, "break;")
        elif isinstance(s, A.Continue):
            self.line(out, "continue;")
        elif isinstance(s, A.Discard):
            self.line(out, "discard;")

    def sub(self, s, out, force_block=False):
        if isinstance(s, A.Block):
            self.stmt(s, out)
            return
        self.line(out, "{")
        self.indent += 1
        self.stmt(s, out)
        self.indent -= 1
        self.line(out, "}")

    def cond(self, e) -> str:
        return self.cexpr(e, T.BOOL_T)

    def expr_stmt(self, e) -> str:
        if isinstance(e, A.Call) and e.callee in ("clip", "sincos") and isinstance(e.target, Resolution):
            return self.intrinsic(e, e.target)
        return self.expr(e)

    def static_local(self, dcl, sym):
        """HLSL `static` locals keep their value across calls (within one invocation): they
        become module-scope variables initialised once (a constant initialiser in the
        declaration, anything else at the start of main)."""
        base = f"_fxc_s_{self.func_name(self.cur_fn) if self.cur_fn else 'main'}_{ident(dcl.name)}"
        name, k = base, 1
        taken = {n for n in self.local_map.values()}
        while name in taken:
            k += 1
            name = f"{base}_{k}"
        self.local_map[sym] = name
        t = sym.type
        text = self.decl(t, name)
        if dcl.init is None:
            self.static_locals.append((f"{text} = {self.zero(t)};", None))
            return
        from ..check import Values
        c = Values().fold_init(dcl.init, t)
        if c is not None and _is_num(t) or c is not None and isinstance(t, T.Array) and _is_num(t.elem):
            self.static_locals.append((f"{text} = {self.const_value(t, c.values)};", None))
            return
        for n in dce.walk(dcl.init):
            if isinstance(n, A.Name) and isinstance(n.symbol, VarSymbol) and n.symbol.storage in ("local", "param") \
                    and n.symbol not in self.local_map:
                raise BackendError("FX3001", f"the initializer of static local '{dcl.name}' reads local "
                                             f"'{n.symbol.name}'", dcl.span)
        v = self.init_list(dcl.init, t) if isinstance(dcl.init, A.InitList) else self.cexpr(dcl.init, t)
        self.static_locals.append((f"{text};", f"    {name} = {v};"))

    def local_decls(self, d: A.VarDecl) -> list[str]:
        out = []
        for dcl in d.declarators:
            sym = dcl.symbol
            t = sym.type
            name = ident(dcl.name)
            if "static" in sym.modifiers and sym.storage == "local":
                self.static_local(dcl, sym)
                continue
            const = "const " if sym.const and sym.value is not None and _is_num(t) else ""
            if isinstance(t, (T.SamplerType, T.TextureType)):
                raise BackendError("FX3001", "local sampler/texture variables are not supported", dcl.span)
            text = self.decl(t, name)
            if dcl.init is not None:
                if const:
                    text += " = " + self.const_value(t, sym.value.values)
                elif isinstance(dcl.init, A.InitList):
                    text += " = " + self.init_list(dcl.init, t)
                else:
                    text += " = " + self.cexpr(dcl.init, t)
            out.append(const + text)
        return out

    # -- functions ------------------------------------------------------------------------
    def proto(self, f: FunctionSymbol, entry=False) -> str:
        ps = []
        for p, pd in zip(f.params, f.decl.params):
            if entry and p.is_uniform:
                continue
            q = "inout " if "inout" in p.modifiers else "out " if "out" in p.modifiers else ""
            if isinstance(p.type, T.TextureType):
                raise BackendError("FX3001", f"texture parameter '{p.name}' is not supported", pd.span)
            ps.append(q + self.decl(p.type, ident(p.name)))
        ret = "void" if isinstance(f.ret, T.VoidType) else self.tname(f.ret)
        return f"{ret} {self.func_name(f)}({', '.join(ps)})"

    def function(self, f: FunctionSymbol, entry=None) -> list[str]:
        out = [self.proto(f, entry is not None)]
        out.append("{")
        self.indent = 1
        self.cur_ret = f.ret
        self.cur_fn = f
        if entry is not None:
            for ba in entry.bound_args:
                p = next(pp for pp in f.params if pp.name == ba.param)
                sym = next(pd.symbol for pd in f.decl.params if pd.name == ba.param)
                v = ba.value
                if isinstance(p.type, T.SamplerType):
                    if isinstance(v, dict) and "sampler" in v:
                        gs = self.prog.globals.get(v["sampler"])
                        self.local_map[sym] = self.pg.global_name(gs)
                        continue
                    raise BackendError("FX3001", f"sampler parameter '{p.name}' is not bound to a sampler", f.decl.span)
                name = ident(p.name)
                if ba.expr is not None:
                    self.line(out, f"{self.decl(p.type, name)} = {self.cexpr(ba.expr, p.type)};")
                elif isinstance(v, dict) and ("param" in v or "static" in v):
                    gs = self.prog.globals.get(v.get("param") or v.get("static"))
                    self.line(out, f"{self.decl(p.type, name)} = {self.conv(self.pg.global_name(gs), gs.type, p.type)};")
                elif v is None:
                    raise BackendError("FX3001", f"uniform parameter '{p.name}' has no value", f.decl.span)
                else:
                    vals = _flat_json(v)
                    self.line(out, f"const {self.decl(p.type, name)} = {self.const_value(p.type, vals)};")
        self.block(f.decl.body.stmts, out)
        out.append("}")
        return out


def _flat_json(v) -> list:
    if isinstance(v, (list, tuple)):
        out = []
        for x in v:
            out += _flat_json(x)
        return out
    return [v]


def _flat_size(t) -> int:
    if isinstance(t, T.Array):
        return _flat_size(t.elem) * t.length
    if isinstance(t, T.StructType):
        return sum(_flat_size(f.type) for f in t.fields)
    return max(1, t.size)


def _leaves(il, out):
    for it in il.items:
        if isinstance(it, A.InitList):
            _leaves(it, out)
        else:
            out.append(it)


class _CompStream:
    """Components of an initializer list's leaves, consumed in order."""

    def __init__(self, gen: StageGen, leaves):
        self.gen = gen
        self.items = []  # (text, type, size)
        for lf in leaves:
            self.items.append([gen.expr(lf), lf.type, _flat_size(lf.type), 0])
        self.i = 0

    def take_whole(self, t):
        if self.i < len(self.items):
            text, ty, n, used = self.items[self.i]
            if used == 0 and n == t.size and _is_num(ty) and (norm(ty) == norm(t) or n == 1):
                self.i += 1
                return self.gen.conv(text, ty, t)
        return None

    def take(self, n):
        out = []
        while len(out) < n:
            if self.i >= len(self.items):
                raise BackendError("FX3001", "initializer list too short")
            item = self.items[self.i]
            text, ty, size, used = item
            nt = norm(ty)
            if isinstance(nt, T.Scalar):
                out.append((text, nt))
            elif isinstance(nt, T.Vector):
                out.append((f"{text}.{'xyzw'[used]}", T.Scalar(nt.k)))
            elif isinstance(nt, T.Matrix):
                out.append((f"{text}[{used // nt.cols}][{used % nt.cols}]", T.Scalar(nt.k)))
            else:
                raise BackendError("FX3001", "initializer lists of structs/arrays inside lists are not supported")
            item[3] += 1
            if item[3] >= size:
                self.i += 1
        return out


# ----------------------------------------------------------------------------- per pass
@dataclass
class IOLeaf:
    sem: str
    index: int
    type: object
    path: list  # access path from the parameter / return value: field names and [i]
    interp: tuple = ()
    span: object = None  # the parameter (or entry point) that declares it

    @property
    def key(self) -> str:
        return f"{self.sem}{self.index}"


class PassGen:
    def __init__(self, effect, tech, ps, target: str, diags: Diagnostics, alpha_test: str | None = None,
                 mark_statements: bool = False, safe_math: bool = False):
        self.alpha_test = alpha_test
        self.safe_math = bool(safe_math)  # StageGen._math_helper / _fmod: normalize, pow, frac, fmod guards
        self.statement_spans = [] if mark_statements else None
        self.effect = effect
        self.prog = effect.program
        self.tech, self.ps = tech, ps
        self.target = target
        self.d = diags
        self.vs, self.fs = ps.shaders.get("vertex"), ps.shaders.get("pixel")
        self.reach = dce.compute(self.prog, {"vertex": self.vs, "pixel": self.fs})
        self.combined: dict = {}
        self._gnames: dict = {}
        self._fnames: dict = {}
        self.sampler_dims: dict = {}

    _ALPHA_OPS = {"never": "never", "less": "<", "equal": "==", "lessequal": "<=", "greater": ">",
                  "notequal": "!=", "greaterequal": ">="}

    def alpha_test_op(self) -> str | None:
        """The GLSL comparison of the emulated D3D9 alpha test, None when off or `always`."""
        if self.alpha_test is None or self.fs is None:
            return None
        return self._ALPHA_OPS.get(self.alpha_test.lower().replace("_", ""))

    def kept_fields(self, st):
        return self.reach.kept_fields(st)

    def global_name(self, sym) -> str:
        return ident(sym.name)

    def func_name(self, f: FunctionSymbol) -> str:
        n = self._fnames.get(f)
        if n is None:
            overloads = [g for g in self.prog.function(f.name) if g.defined]
            n = ident(f.name)
            if len(overloads) > 1:
                n = f"{n}_{overloads.index(f) + 1}" if f in overloads else n
                n = ident(n)
            self._fnames[f] = n
        return n

    def combined_sampler(self, tex, samp, gen) -> str:
        key = (tex.name, samp)
        n = self.combined.get(key)
        if n is None:
            n = f"_fxc_{ident(tex.name)}" + (f"_{ident(samp)}" if samp else "")
            n = _UNDERSCORES.sub("_", n) if not n.startswith("_fxc_") else "_fxc_" + _UNDERSCORES.sub("_", n[5:])
            self.combined[key] = n
        gen.combined[key] = n
        return n

    # -- io -------------------------------------------------------------------------------
    def leaves(self, t, sem, interp, path, out, stage_in, stage=None):
        """Semantic leaves of a signature value.  `stage_in`: an input of `stage` -- only the
        struct fields that stage's code reads are inputs."""
        if isinstance(t, T.StructType):
            kept = self.kept_fields(t)
            sf = self.reach.stage_fields.get(stage, set())
            for f in t.fields:
                if f not in kept or (stage_in and (id(t), f.name) not in sf):
                    continue
                self.leaves(f.type, f.semantic, f.interpolation, path + [f.name], out, stage_in, stage)
            return
        if sem is None:
            return
        base, idx = split_semantic(sem)
        if isinstance(t, T.Array):
            for i in range(t.length):
                self.leaves(t.elem, f"{base}{idx + i}", interp, path + [i], out, stage_in, stage)
            return
        out.append(IOLeaf(base, idx, t, path, tuple(interp)))

    def signature(self, ep, stage):
        """(inputs, outputs): lists of (param index | 'ret', [IOLeaf])."""
        f = ep.symbol
        ins, outs = [], []
        for i, p in enumerate(f.params):
            if p.is_uniform:
                continue
            mods = p.modifiers
            interp = tuple(m for m in mods if m in ("linear", "centroid", "nointerpolation", "noperspective", "sample"))
            if "out" in mods or "inout" in mods:
                lv = []
                self.leaves(p.type, p.semantic, interp, [], lv, False)
                outs.append((i, lv))
            if "out" not in mods:
                lv = []
                self.leaves(p.type, p.semantic, interp, [], lv, True, stage)
                for leaf in lv:
                    leaf.span = f.decl.params[i].span
                ins.append((i, lv))
        if not isinstance(f.ret, T.VoidType):
            lv = []
            self.leaves(f.ret, f.semantic, (), [], lv, False)
            outs.append(("ret", lv))
        return ins, outs

    def generate(self):
        if self.vs is None:
            raise BackendError("FX3003", f"pass '{self.tech.name}/{self.ps.name}' has no vertex shader: "
                                         "fixed-function vertex processing is not supported")
        vin, vout = self.signature(self.vs, "vertex")
        if self.fs is not None:
            fin, fout = self.signature(self.fs, "pixel")
        else:
            fin, fout = [], []
        # varyings: fragment inputs (not system values) matched by semantic with vertex outputs
        written = {}
        for _, lv in vout:
            for leaf in lv:
                if not _vs_builtin_out(leaf):
                    written[leaf.key] = leaf
        read = {}
        for _, lv in fin:
            for leaf in lv:
                if _ps_builtin_in(leaf, self.fs.profile) is None:
                    read[leaf.key] = leaf
        if self.fs is None and "COLOR0" in written:
            read["COLOR0"] = written["COLOR0"]
        missing = sorted(set(read) - set(written))
        for k in missing:
            # the one home of this rule (the reference backend reads a missing varying as 0
            # too): D3D9 (an SM1-3 pixel shader) links by semantic and an input no vertex
            # output feeds reads 0 -- a warning, main() sets it to 0; D3D10+ links by register
            # and its debug layer rejects the draw -- an error
            d3d9 = is_d3d9_profile(self.fs.profile)
            msg = f"pixel shader '{self.fs.function}' reads {k}, which vertex shader '{self.vs.function}' does not write"
            (self.d.warning if d3d9 else self.d.error)(
                "FX3009" if d3d9 else "FX3002", msg + ("; it reads 0 (D3D9)" if d3d9 else ""),
                read[k].span or self.fs.symbol.decl.name_span or self.fs.symbol.decl.span,
                [self.d.note(f"vertex shader '{self.vs.function}' (the pass's other stage) is here",
                             self.vs.symbol.decl.name_span or self.vs.symbol.decl.span)])
        keys = sorted(set(read) & set(written), key=_sem_sort)
        self.varyings = {k: (i, written[k]) for i, k in enumerate(keys)}
        self.dropped_varyings = sorted(set(written) - set(read), key=_sem_sort)
        self.assign_locations()
        vsrc, vrefl = self.stage_source("vertex", self.vs, vin, vout)
        if self.fs is not None:
            fsrc, frefl = self.stage_source("pixel", self.fs, fin, fout)
        else:
            fsrc, frefl = self.null_fragment(), {"outputs": [{"semantic": "COLOR0", "location": 0}]}
        vsrc, fsrc = self.fill_bindings([vsrc, fsrc], [s["glsl_name"] for s in vrefl["samplers"] + frefl.get("samplers", [])])
        return vsrc, fsrc, vrefl, frefl

    def null_fragment(self):
        lines = [self.version(), "", "layout(location = 0) out vec4 _fxc_o_COLOR0;"]
        body = "vec4(1.0)"
        if "COLOR0" in self.varyings:
            loc, leaf = self.varyings["COLOR0"]
            lines.append(self.varying_decl("in", leaf, loc))
            body = self.gen_null_conv(leaf)
        lines += ["", "void main()", "{", f"    _fxc_o_COLOR0 = {body};", "}", ""]
        return "\n".join(lines)

    def gen_null_conv(self, leaf):
        g = StageGen(self, "pixel", None)
        return g.conv(f"_fxc_v_{leaf.key}", leaf.type, T.Vector(T.FLOAT, 4))

    def version(self):
        if self.target == "essl300":  # GLSL ES 3.00: highp everywhere (D3D computes in fp32)
            return ("#version 300 es\nprecision highp float;\nprecision highp int;\nprecision highp sampler2D;\n"
                    "precision highp sampler3D;\nprecision highp samplerCube;\nprecision highp sampler2DArray;\n"
                    "precision highp sampler2DShadow;\nprecision highp samplerCubeShadow;\n"
                    "precision highp sampler2DArrayShadow;")
        return "#version 330 core" if self.target == "glsl330" else "#version 450 core"

    def varying_decl(self, direction, leaf, loc) -> str:
        g = StageGen(self, "", None)
        t = norm(leaf.type)
        q = []
        if t.kind in (T.INT, T.UINT, T.BOOL) or "nointerpolation" in leaf.interp:
            q.append("flat")
        elif "noperspective" in leaf.interp and self.target != "essl300":  # ES has no noperspective
            q.append("noperspective")
        if "centroid" in leaf.interp and "flat" not in q:
            q.append("centroid")
        if t.kind == T.BOOL:
            t = T.with_kind(t, T.INT) if not isinstance(t, T.Scalar) else T.INT_T
        lay = f"layout(location = {loc}) " if self.target in _T450 else ""
        return f"{lay}{' '.join(q + [direction])} {g.tname(t)} _fxc_v_{leaf.key};"

    def stage_source(self, stage, ep, ins, outs):
        g = StageGen(self, stage, ep)
        # an effect parameter this stage writes (D3D9 compatibility): the uniform stays, the
        # code works on a private copy that main() initialises from it before anything runs
        written = dce.written_parameters(self.reach, stage)
        g.copies = {sym: "_fxc_w_" + self.global_name(sym) for sym in written}
        funcs = self.reach.functions[stage]
        entry_fn = ep.symbol
        order = []
        for d in self.prog.tu.decls:
            if isinstance(d, A.FunctionDecl) and d.body is not None and d.symbol in funcs:
                if d.symbol.decl is d and d.symbol not in order:
                    order.append(d.symbol)
        bodies = []
        for f in order:
            bodies += g.function(f, ep if f is entry_fn else None) + [""]
        protos = [g.proto(f, f is entry_fn) + ";" for f in order if f is not entry_fn]
        main, io_decls, refl = self.main(g, stage, ep, ins, outs)
        # globals
        globs = self.reach.globals[stage]
        uni, statics, samplers = [], [], []
        lists = {"uniform": uni, "static": statics, "sampler": samplers}
        for name, sym in self.prog.globals.items():
            kind = dce.global_kind(sym)
            if sym not in globs or kind not in lists:
                continue
            base = sym.type.elem if isinstance(sym.type, T.Array) else sym.type
            if kind == "sampler" and base.dim in ("State", "CmpState"):
                continue  # SM4 sampler states live on in the combined samplers
            lists[kind].append(sym)
        lines = [self.version(), ""]
        bool_inits: list[str] = []
        vk = self.target == "glsl450vk"
        structs = self.structs_for(stage, ep, uni + statics + (self.block_syms if vk else []))
        for st in structs:
            lines.append(f"struct {ident(st.sname)}")
            lines.append("{")
            for f in self.kept_fields(st):
                lines.append(f"    {g.decl(f.type, ident(f.name))};")
            lines.append("};")
            lines.append("")
        if vk:
            # Vulkan has no free uniforms: every non-opaque uniform of the pass lives in one std140
            # block at set 0, binding 0, declared alike in both stages (the same offsets)
            members = [g.decl(sym.type, self.global_name(sym)) for sym in self.block_syms]
            if is_d3d9_profile(self.vs.profile):
                members.append("vec2 _fxc_half_pixel")
            if self.alpha_test_op() is not None:
                members.append("float _fxc_alpha_ref")
            if members:
                lines.append("layout(std140, set = 0, binding = 0) uniform _fxc_Globals")
                lines.append("{")
                lines += [f"    {m};" for m in members]
                lines.append("};")
        else:
            for sym in uni:
                name = self.global_name(sym)
                if self.int_backed(sym):
                    # OpenGL SPIR-V has no bool in externally visible storage: the uniform is an int
                    # (what D3D stores in a register, too) and main() makes the bool the code reads
                    lines.append(f"{self.uniform_layout(sym)}uniform {g.decl(_int_type(sym.type), '_fxc_b_' + name)};")
                    lines.append(f"{g.decl(sym.type, name)};")
                    bool_inits.append(f"    {name} = {_to_bool(sym.type, '_fxc_b_' + name, g)};")
                else:
                    lines.append(f"{self.uniform_layout(sym)}uniform {g.decl(sym.type, name)};")
        for sym in samplers:
            name = self.global_name(sym)
            lines.append(f"{self.binding_layout(name)}uniform {self.sampler_type(sym)} {name};")
        for key in sorted(g.combined, key=_ckey):
            tex = self.prog.globals[key[0]]
            name = g.combined[key]
            lines.append(f"{self.binding_layout(name)}uniform {self.combined_type(key)} {name};")
        for cs in sorted(g.level_uniforms):
            lines.append(f"uniform int {g.level_uniforms[cs]};")
        static_init = list(bool_inits)
        for sym in written:
            lines.append(f"{g.decl(sym.type, g.copies[sym])};")
            static_init.append(f"    {g.copies[sym]} = {self.global_name(sym)};")
        for sym in statics:
            init = sym.declarator.init if isinstance(sym.declarator, A.Declarator) else None
            if sym.const and sym.value is not None and _is_num(sym.type) or (
                    sym.const and sym.value is not None and isinstance(sym.type, T.Array)):
                lines.append(f"const {g.decl(sym.type, self.global_name(sym))} = {g.const_value(sym.type, sym.value.values)};")
                continue
            lines.append(f"{g.decl(sym.type, self.global_name(sym))};")
            if init is not None:
                g.indent = 1
                if isinstance(init, A.InitList):
                    v = g.init_list(init, sym.type)
                else:
                    v = g.cexpr(init, sym.type)
                static_init.append(f"    {self.global_name(sym)} = {v};")
        for decl, init in g.static_locals:
            lines.append(decl)
            if init is not None:
                static_init.append(init)
        if stage == "vertex" and is_d3d9_profile(ep.profile) and not vk:
            lines.append(f"{self.uniform_layout(None)}uniform vec2 _fxc_half_pixel;")
        if stage == "pixel" and self.alpha_test_op() is not None and not vk:
            loc = f"layout(location = {self.uniform_locs[None] + 1}) " if self.target == "glsl450" else ""
            lines.append(f"{loc}uniform float _fxc_alpha_ref;")
        if uni or samplers or g.combined or statics or g.static_locals or written:
            lines.append("")
        lines += io_decls
        if io_decls:
            lines.append("")
        for name in sorted(g.helpers):
            lines.append(g.helpers[name])
        if g.helpers:
            lines.append("")
        if protos:
            lines += protos + [""]
        lines += bodies
        lines += ["void main()", "{"] + static_init + main + ["}", ""]
        refl["uniforms"] = [self.uniform_refl(g, s) for s in uni]
        refl["samplers"] = [self.sampler_refl(s) for s in samplers] + [
            self.combined_refl(k, g.combined[k]) for k in sorted(g.combined, key=_ckey)]
        for sr in refl["samplers"]:
            # glsl330 / essl300 GetDimensions(..., numberOfLevels): an int uniform the runtime
            # sets to the bound texture's mip level count
            sr["levels_uniform"] = g.level_uniforms.get(sr["glsl_name"])
        refl["structs"] = structs
        return "\n".join(lines), refl

    def structs_for(self, stage, ep, globs):
        seen = []

        def add(t):
            while isinstance(t, T.Array):
                t = t.elem
            if isinstance(t, T.StructType) and t not in seen:
                for f in self.kept_fields(t):
                    add(f.type)
                seen.append(t)

        funcs = self.reach.functions[stage]
        ordered = [d.symbol for d in self.prog.tu.decls
                   if isinstance(d, A.FunctionDecl) and d.body is not None and d.symbol in funcs and d.symbol.decl is d]
        for f in ordered:
            add(f.ret)
            for p in f.params:
                add(p.type)
            for n in dce.walk(f.decl.body):
                if isinstance(n, A.Expr):
                    add(n.type)
                elif isinstance(n, A.Declarator) and n.symbol is not None:
                    add(n.symbol.type)
        for s in globs:
            add(s.type)
        return seen

    def sampler_type(self, sym) -> str:
        t = sym.type.elem if isinstance(sym.type, T.Array) else sym.type
        dim = t.dim
        if dim == "":
            dim = self.infer_sampler_dim(sym)
        return _sampler_glsl(dim)

    def infer_sampler_dim(self, sym) -> str:
        for f in self.reach.all_functions():
            for n in dce.walk(f.decl.body):
                if isinstance(n, A.Call) and isinstance(n.target, Resolution) and n.callee.startswith("tex") and n.args:
                    a = n.args[0]
                    if isinstance(a, A.Name) and a.symbol is sym:
                        m = _TEX_DIM.match(n.callee)
                        if m:
                            return m.group(1)
        for ep in (self.vs, self.fs):
            if ep is None:
                continue
            for ba in ep.bound_args:
                if isinstance(ba.value, dict) and ba.value.get("sampler") == sym.name:
                    t = T.builtin_type(ba.type)
                    if isinstance(t, T.SamplerType) and t.dim:
                        return t.dim
        return "2D"

    # -- explicit locations (glsl450) --------------------------------------------------------
    def assign_locations(self):
        """glsl450: every non-opaque uniform the pass uses gets `layout(location = N)`, in
        order of GLSL name, the same in both stages (a scalar, vector or matrix takes one
        location, an array one per element, a struct one per emitted member); the runtime's
        `_fxc_half_pixel` comes last.  Samplers get `layout(binding = N)` in order of GLSL name
        (the reflection's `unit`), filled in once both stages are generated."""
        self.uniform_locs = {}
        used = set()
        for stage in ("vertex", "pixel"):
            used |= self.reach.globals.get(stage, set())
        syms = []
        for sym in self.prog.globals.values():
            base = sym.type.elem if isinstance(sym.type, T.Array) else sym.type
            if sym in used and sym.storage != "static" and _is_num(base) or \
                    sym in used and sym.storage != "static" and isinstance(base, T.StructType):
                syms.append(sym)
        nxt = 0
        self.block_syms = sorted(syms, key=self.global_name)  # glsl450vk: the uniform block's members
        for sym in sorted(syms, key=self.global_name):
            self.uniform_locs[sym.name] = nxt
            nxt += self.loc_count(sym.type)
        self.uniform_locs[None] = nxt

    def loc_count(self, t) -> int:
        if isinstance(t, T.Array):
            if t.length is None:  # e.g. `float4 rows[];` in a tbuffer, never given a size
                raise BackendError("FX3001", f"an unsized array ('{t.name()}') cannot be a uniform")
            return t.length * self.loc_count(t.elem)
        if isinstance(t, T.StructType):
            return sum(self.loc_count(f.type) for f in self.kept_fields(t))
        return 1

    def uniform_layout(self, sym) -> str:
        if self.target != "glsl450":
            return ""
        return f"layout(location = {self.uniform_locs[sym.name if sym is not None else None]}) "

    def binding_layout(self, glsl_name) -> str:
        if self.target == "glsl450vk":
            return f"layout(set = 0, binding = \x00{glsl_name}\x00) "
        return f"layout(binding = \x00{glsl_name}\x00) " if self.target == "glsl450" else ""

    def fill_bindings(self, srcs, names):
        first = 1 if self.target == "glsl450vk" else 0  # vk: binding 0 is the uniform block
        units = {n: i + first for i, n in enumerate(sorted(set(names)))}
        return [_BINDING_MARK.sub(lambda m: str(units[m.group(1)]), src) for src in srcs]

    def int_backed(self, sym) -> bool:
        """glsl450 bool / boolN uniforms are declared as int / ivecN (`_fxc_b_<name>`)."""
        base = sym.type.elem if isinstance(sym.type, T.Array) else sym.type
        return self.target == "glsl450" and isinstance(base, (T.Scalar, T.Vector)) and base.kind == T.BOOL

    def uniform_refl(self, g, s):
        t = s.type
        ib = self.int_backed(s)
        base = t.elem if isinstance(t, T.Array) else t
        return {"name": s.name, "glsl_name": ("_fxc_b_" if ib else "") + self.global_name(s), "type": t.name(),
                "glsl_type": g.tname(_int_type(base) if ib else base),
                "semantic": s.semantic, "array_size": t.length if isinstance(t, T.Array) else None,
                "packing": self.prog.matrix_packing.get(s.name),
                "location": self.uniform_locs.get(s.name) if self.target == "glsl450" else None}

    def sampler_refl(self, s):
        es = next((x for x in self.effect.samplers if x.name == s.name), None)
        return {"glsl_name": self.global_name(s), "glsl_type": self.sampler_type(s), "sampler": s.name,
                "texture": es.texture if es else None,
                "states": [{"name": v.name, "index": v.index, "value": v.value} for v in (es.states if es else [])]}

    def is_comparison(self, samp) -> bool:
        sym = self.prog.globals.get(samp) if samp else None
        return sym is not None and sym.type == T.SamplerType("CmpState")

    def combined_type(self, key) -> str:
        dim = self.prog.globals[key[0]].type.dim
        return _shadow_glsl(dim) if self.is_comparison(key[1]) else _sampler_glsl(dim)

    def combined_refl(self, key, name):
        tex, samp = key
        es = next((x for x in self.effect.samplers if x.name == samp), None) if samp else None
        out = {"glsl_name": name, "glsl_type": self.combined_type(key), "sampler": samp, "texture": tex,
               "states": [{"name": v.name, "index": v.index, "value": v.value} for v in (es.states if es else [])]}
        if self.is_comparison(samp):
            func = next((v.value for v in (es.states if es else []) if v.name.lower() == "comparisonfunc"), "less_equal")
            out["compare"] = func
        return out

    # -- main wrapper ---------------------------------------------------------------------
    def main(self, g: StageGen, stage, ep, ins, outs):
        f = ep.symbol
        body, decls = [], []
        refl = {"attributes": [], "outputs": []}
        extra_loc = EXTRA_ATTRIBUTE_BASE
        args = {}
        for i, p in enumerate(f.params):
            if p.is_uniform:
                continue
            local = f"_fxc_p{i}"
            args[i] = local
            body.append(f"    {g.decl(p.type, local)};")
        in_by_param = dict(ins)
        attr_seen = {}
        for i, lv in ins:
            if not lv and not isinstance(f.params[i].type, T.StructType):
                continue
            p = f.params[i]
            if isinstance(p.type, T.StructType):
                body.append(f"    {args[i]} = {g.zero(p.type)};")
            for leaf in lv:
                dst = args[i] + _path(leaf.path)
                if stage == "vertex":
                    src = _vs_builtin_in(leaf)
                    if src is not None and self.target == "glsl450vk":  # Vulkan GLSL spellings
                        src = ({"gl_VertexID": "gl_VertexIndex", "gl_InstanceID": "gl_InstanceIndex"}
                               .get(src[0], src[0]), src[1])
                    if src is None:
                        key = (leaf.sem, leaf.index)
                        if key not in attr_seen:
                            loc = ATTRIBUTE_LOCATIONS.get(key)
                            if loc is None:
                                loc = extra_loc
                                extra_loc += 1
                            t = norm(leaf.type)
                            if t.kind == T.BOOL:
                                t = T.with_kind(t, T.INT) if not isinstance(t, T.Scalar) else T.INT_T
                            name = f"_fxc_a_{leaf.key}"
                            attr_seen[key] = (name, t)
                            decls.append(f"layout(location = {loc}) in {g.tname(t)} {name};")
                            refl["attributes"].append({"semantic": leaf.key, "location": loc, "glsl_name": name,
                                                       "type": g.tname(t)})
                        name, t = attr_seen[key]
                        body.append(f"    {dst} = {g.conv(name, t, leaf.type)};")
                    else:
                        body.append(f"    {dst} = {g.conv(src[0], src[1], leaf.type)};")
                else:
                    bi = _ps_builtin_in(leaf, ep.profile)
                    if bi is not None:
                        body.append(f"    {dst} = {g.conv(bi[0], bi[1], leaf.type)};")
                    elif leaf.key in self.varyings:
                        loc, wleaf = self.varyings[leaf.key]
                        wt = norm(wleaf.type)
                        if wt.kind == T.BOOL:
                            wt = T.with_kind(wt, T.INT) if not isinstance(wt, T.Scalar) else T.INT_T
                        body.append(f"    {dst} = {g.conv(f'_fxc_v_{leaf.key}', wt, leaf.type)};")
                        decls.append(self.varying_decl("in", wleaf, loc))
                    else:
                        body.append(f"    {dst} = {g.zero(leaf.type)};")
        call_args = ", ".join(args[i] for i in sorted(args))
        fname = g.func_name(f)
        if isinstance(f.ret, T.VoidType):
            body.append(f"    {fname}({call_args});")
        else:
            body.append(f"    {g.decl(f.ret, '_fxc_r')} = {fname}({call_args});")
        frag_out = set()
        for which, lv in outs:
            base = "_fxc_r" if which == "ret" else args[which]
            for leaf in lv:
                src = base + _path(leaf.path)
                if stage == "vertex":
                    if _vs_builtin_out(leaf):
                        if leaf.sem in ("POSITION", "SV_POSITION"):
                            body.append(f"    gl_Position = {g.conv(src, leaf.type, T.Vector(T.FLOAT, 4))};")
                        elif leaf.sem == "PSIZE":
                            body.append(f"    gl_PointSize = {g.conv(src, leaf.type, T.FLOAT_T)};")
                        continue
                    if leaf.key in self.varyings:
                        loc, wleaf = self.varyings[leaf.key]
                        if wleaf is not leaf:
                            continue
                        t = norm(leaf.type)
                        dt = (T.with_kind(t, T.INT) if not isinstance(t, T.Scalar) else T.INT_T) if t.kind == T.BOOL else t
                        decls.append(self.varying_decl("out", leaf, loc))
                        body.append(f"    _fxc_v_{leaf.key} = {g.conv(src, leaf.type, dt)};")
                else:
                    if leaf.sem in ("COLOR", "SV_TARGET"):
                        if leaf.key in frag_out:
                            continue
                        frag_out.add(leaf.key)
                        t = norm(leaf.type)
                        ot = T.Vector(T.FLOAT, 4) if t.kind != T.FLOAT else t
                        if isinstance(ot, T.Matrix):
                            ot = T.Vector(T.FLOAT, 4)
                        name = f"_fxc_o_{leaf.sem}{leaf.index}"
                        decls.append(f"layout(location = {leaf.index}) out {g.tname(ot)} {name};")
                        refl["outputs"].append({"semantic": leaf.key, "location": leaf.index, "glsl_name": name,
                                                "type": g.tname(ot)})
                        body.append(f"    {name} = {g.conv(src, leaf.type, ot)};")
                    elif leaf.sem in ("DEPTH", "SV_DEPTH"):
                        body.append(f"    gl_FragDepth = {g.conv(src, leaf.type, T.FLOAT_T)};")
                        refl["outputs"].append({"semantic": "DEPTH", "location": None, "glsl_name": "gl_FragDepth",
                                                "type": "float"})
                    else:
                        self.d.warning("FX3004", f"pixel shader output semantic '{leaf.key}' is ignored",
                                       f.decl.name_span or f.decl.span)
        op = self.alpha_test_op() if stage == "pixel" else None
        if op is not None and "COLOR0" in frag_out:
            # D3D9 AlphaTestEnable: the fragment survives when `alpha AlphaFunc AlphaRef/255`
            # (alpha as the target stores it: clamped to [0, 1])
            body.append("    discard;" if op == "never" else
                        f"    if (!(clamp(_fxc_o_COLOR0.a, 0.0, 1.0) {op} _fxc_alpha_ref)) discard;")
        if stage == "vertex":
            body.append("    gl_Position.y = -gl_Position.y;")
            if is_d3d9_profile(ep.profile):
                body.append("    gl_Position.xy += _fxc_half_pixel * gl_Position.w;")
        decls = sorted(set(decls), key=decls.index)
        return body, decls, refl


def _int_type(t):
    if isinstance(t, T.Array):
        return T.Array(_int_type(t.elem), t.length)
    return T.INT_T if isinstance(t, T.Scalar) else T.with_kind(t, T.INT)


def _to_bool(t, src: str, g) -> str:
    if isinstance(t, T.Array):
        elems = ", ".join(_to_bool(t.elem, f"{src}[{i}]", g) for i in range(t.length or 0))
        return f"{g.tname(t.elem)}[{t.length}]({elems})"
    return f"{g.tname(t)}({src})"


def _std140(t, pg) -> tuple[int, int]:
    """(size, alignment) in bytes of a GLSL-emitted HLSL type under std140."""
    t = norm(t)
    if isinstance(t, T.Array):
        size, align = _std140(t.elem, pg)
        stride = -(-size // 16) * 16
        return stride * (t.length or 0), 16
    if isinstance(t, T.StructType):
        off, align = 0, 16
        for f in pg.kept_fields(t):
            fs, fa = _std140(f.type, pg)
            off = -(-off // fa) * fa + fs
            align = max(align, fa)
        return -(-off // align) * align, align
    if isinstance(t, T.Matrix):  # HLSL RxC is GLSL matRxC: R columns of vecC, 16-byte stride
        r, _ = T.dims(t)
        return 16 * r, 16
    if isinstance(t, T.Vector):
        n = t.size
        return 4 * n, 8 if n == 2 else 16
    return 4, 4


def _block_layout(pg) -> dict:
    """glsl450vk's uniform block: each member's std140 offset (what spirv-dis shows)."""
    members, off = [], 0
    entries = [(sym.name, pg.global_name(sym), sym.type) for sym in pg.block_syms]
    if is_d3d9_profile(pg.vs.profile):
        entries.append((None, "_fxc_half_pixel", T.Vector(T.FLOAT, 2)))
    if pg.alpha_test_op() is not None:
        entries.append((None, "_fxc_alpha_ref", T.FLOAT_T))
    for name, gname, t in entries:
        size, align = _std140(t, pg)
        off = -(-off // align) * align
        members.append({"name": name, "glsl_name": gname, "offset": off, "size": size})
        off += size
    return {"name": "_fxc_Globals", "set": 0, "binding": 0, "layout": "std140",
            "size": -(-off // 16) * 16, "members": members}


def _ckey(k):
    return (k[0], k[1] or "")


def _path(path) -> str:
    s = ""
    for p in path:
        s += f"[{p}]" if isinstance(p, int) else f".{ident(p)}"
    return s


def _sem_sort(k: str):
    base, idx = split_semantic(k)
    return (base, idx)


def _vs_builtin_out(leaf) -> bool:
    return (leaf.sem in ("POSITION", "SV_POSITION") and leaf.index == 0) or leaf.sem == "PSIZE"


def _vs_builtin_in(leaf):
    if leaf.sem in VERTEX_ID_SEMANTICS:
        return ("gl_VertexID", T.INT_T)
    if leaf.sem == "SV_INSTANCEID":
        return ("gl_InstanceID", T.INT_T)
    return None


def _ps_builtin_in(leaf, profile):
    if leaf.sem == "VPOS" or (leaf.sem == "POSITION" and leaf.index == 0):
        if is_d3d9_profile(profile):  # D3D9: pixel centres at integer coordinates
            return ("vec4(gl_FragCoord.xy - 0.5, gl_FragCoord.zw)", T.Vector(T.FLOAT, 4))
        return ("gl_FragCoord", T.Vector(T.FLOAT, 4))
    if leaf.sem == "SV_POSITION":
        return ("gl_FragCoord", T.Vector(T.FLOAT, 4))
    if leaf.sem == "VFACE":
        return ("(gl_FrontFacing ? 1.0 : -1.0)", T.FLOAT_T)
    if leaf.sem == "SV_ISFRONTFACE":
        return ("gl_FrontFacing", T.BOOL_T)
    return None


# ----------------------------------------------------------------------------- API
def find_pass(effect, technique_name: str, pass_name: str, d: Diagnostics, select=None):
    """(technique, pass) of an effect by name, or None after an FX3005 in `d` (shared by the
    backends).  `select` ({stage: element}) picks shader-array elements (`PassModel.variant`);
    a pass with shader-array selectors without it gets the elements its defaults select."""
    tech = effect.technique(technique_name)
    if tech is None:
        d.error("FX3005", f"no technique '{technique_name}'")
        return None
    ps = next((p for p in tech.passes if p.name == pass_name), None)
    if ps is None:
        d.error("FX3005", f"technique '{technique_name}' has no pass '{pass_name}'")
        return None
    if ps.selectors:
        choice = dict(ps.default_selection())
        for stage, i in dict(select or {}).items():
            sel = ps.selectors.get(stage)
            if sel is None or not (isinstance(i, int) and 0 <= i < len(sel.elements)):
                d.error("FX3005", f"pass '{technique_name}/{pass_name}' has no {stage} shader element {i!r}")
                return None
            choice[stage] = i
        ps = ps.variant(choice)
    elif select:
        d.error("FX3005", f"pass '{technique_name}/{pass_name}' selects no shader from an array")
        return None
    return tech, ps


def compile_pass(effect, technique_name: str, pass_name: str, target: str = "glsl330",
                 diagnostics: Diagnostics | None = None, alpha_test: str | None = None,
                 mark_statements: bool = False, safe_math: bool = False,
                 select: dict | tuple | None = None) -> PassProgram | None:
    """GLSL for one pass, or None when it cannot be generated (the reason is a diagnostic in
    `diagnostics`, and in the returned PassProgram's `diagnostics` when there is one).

    `safe_math`: guard what HLSL leaves undefined (`normalize` of a zero vector -> 0,
    `pow(0, 0)` -> 1) and keep `frac` below 1 and `fmod` of a quotient past 2^23 at 0, as HLSL
    documents them (`StageGen._math_helper`, `StageGen._fmod`); every defined result stays as
    it is.  Off, the output is unchanged by this option; on, the reflection says
    `"safe_math": true`.

    `alpha_test`: a D3D9 AlphaFunc name ("greater", ...) to emulate the fixed-function alpha
    test with `discard` against the uniform `_fxc_alpha_ref` (AlphaRef / 255); the runtime
    asks for this variant when the pass runs with AlphaTestEnable.

    `select`: for a pass whose shader is an element of a shader array (`VertexShader =
    (vsArray[CurNumBones]);`), the element per stage ({"vertex": 2}); without it the element
    the parameters' defaults select.  The result's `selection` records the choice."""
    if target not in TARGETS:
        raise ValueError(f"unknown target {target!r} (expected one of {', '.join(TARGETS)})")
    d = diagnostics if diagnostics is not None else Diagnostics(getattr(effect, "unit", None))
    found = find_pass(effect, technique_name, pass_name, d, select)
    if found is None:
        return None
    tech, ps = found
    before = len(d.items) if hasattr(d, "items") else 0
    try:
        pg = PassGen(effect, tech, ps, target, d, alpha_test, mark_statements, safe_math)
        vsrc, fsrc, vrefl, frefl = pg.generate()
    except BackendError as exc:
        span = exc.span
        if span is None:  # no node at hand where it was raised: point at the pass's entry point
            ep = ps.shaders.get("pixel") or ps.shaders.get("vertex")
            decl = getattr(getattr(ep, "symbol", None), "decl", None)
            span = getattr(decl, "name_span", None) or getattr(decl, "span", None)
        d.error(exc.code, exc.message, span)
        return None
    except RecursionError:
        d.error("FX3001", "shader code nested too deeply to translate")
        return None
    except Exception as exc:  # noqa: BLE001 - the user never sees a traceback
        import os
        if os.environ.get("FXC_DEBUG"):
            raise
        d.error("FX9999", f"internal compiler error in the GLSL backend: {type(exc).__name__}: {exc} "
                          "(FXC_DEBUG=1 shows the traceback)")
        return None
    structs = []
    for s in vrefl.pop("structs") + frefl.pop("structs", []):
        if s not in structs:
            structs.append(s)
    uniforms, seen = [], set()
    for u in vrefl["uniforms"] + frefl.get("uniforms", []):
        if u["glsl_name"] not in seen:
            seen.add(u["glsl_name"])
            uniforms.append(u)
    samplers, seen = [], set()
    for s in vrefl["samplers"] + frefl.get("samplers", []):
        if s["glsl_name"] not in seen:
            seen.add(s["glsl_name"])
            samplers.append(s)
        elif s.get("levels_uniform"):
            next(x for x in samplers if x["glsl_name"] == s["glsl_name"])["levels_uniform"] = s["levels_uniform"]
    samplers.sort(key=lambda s: s["glsl_name"])
    for unit, s in enumerate(samplers):
        s["unit"] = unit
        s["binding"] = unit if target == "glsl450" else unit + 1 if target == "glsl450vk" else None
        # 330 / ES: the runtime sets the sampler uniform to `unit`; vk: set 0, binding unit + 1
    uniforms.sort(key=lambda u: u["glsl_name"])
    half_pixel = is_d3d9_profile(pg.vs.profile)
    refl = {
        "technique": tech.name, "pass": ps.name, "target": target,
        "vertex": {"function": pg.vs.function, "profile": pg.vs.profile},
        "pixel": {"function": pg.fs.function, "profile": pg.fs.profile} if pg.fs else None,
        "uniforms": uniforms, "samplers": samplers,
        "attributes": vrefl["attributes"], "outputs": frefl["outputs"],
        "varyings": [{"semantic": k, "location": loc, "glsl_name": f"_fxc_v_{k}"}
                     for k, (loc, _) in sorted(pg.varyings.items(), key=lambda kv: kv[1][0])],
        "half_pixel": {"uniform": "_fxc_half_pixel", "value": "(+1/width, +1/height)",
                       "location": pg.uniform_locs[None] if target == "glsl450" else None} if half_pixel else None,
        "flip_y": True,
        "alpha_test": {"func": alpha_test, "uniform": "_fxc_alpha_ref",
                       "location": pg.uniform_locs[None] + 1 if target == "glsl450" else None}
        if pg.alpha_test_op() is not None else None,
    }
    if target == "glsl450vk":
        refl["block"] = _block_layout(pg)
    if safe_math:
        refl["safe_math"] = True
    cpu = frozenset().union(*(t.texture_shader.symbols for t in effect.textures
                               if t.texture_shader is not None and t.texture_shader.symbols))
    report = dce.left_out(pg.prog, pg.reach, structs, cpu)
    report["varyings"] = pg.dropped_varyings
    items = d.items[before:] if hasattr(d, "items") else []
    out = PassProgram(tech.name, ps.name, target, vsrc, fsrc, refl, report, list(items), selection=dict(ps.selection))
    out.statement_spans = pg.statement_spans  # mark_statements: marker N -> the HLSL statement's span
    return out


def compile_effect(effect, target: str = "glsl330", technique: str | None = None,
                   diagnostics: Diagnostics | None = None, safe_math: bool = False) -> dict:
    """{(technique, pass): PassProgram} for every pass (of one technique when given);
    `safe_math` as in `compile_pass`.  A pass that selects its shaders from shader arrays is
    compiled once per combination of elements: its entry is the combination the defaults
    select, with every combination (itself included) in `variants`."""
    d = diagnostics if diagnostics is not None else Diagnostics(getattr(effect, "unit", None))
    out = {}
    techs = effect.techniques if technique is None else [t for t in effect.techniques if t.name == technique]
    if technique is not None and not techs:
        d.error("FX3005", f"no technique '{technique}'")
    for t in techs:
        for p in t.passes:
            if p.selectors:
                variants = [compile_pass(effect, t.name, p.name, target, d, safe_math=safe_math, select=c)
                            for c in p.variants()]
                if any(v is None for v in variants):
                    continue
                pp = next(v for v in variants if v.selection == p.default_selection())
                pp.variants = variants
            else:
                pp = compile_pass(effect, t.name, p.name, target, d, safe_math=safe_math)
            if pp is not None:
                out[(t.name, p.name)] = pp
    return out
