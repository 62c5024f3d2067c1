"""Fuzz the compiler: every input must end in output or in located diagnostics, never in a
Python exception, an internal compiler error or a hang.

    python tools/fuzz.py --count N --seed S [--stage all|frontend|glsl|render] [--jobs J]
                         [--time-limit SEC] [--timeout SEC] [--out DIR] [--render-every N]
    python tools/fuzz.py --replay FILE...     # run saved inputs through the same checks

Inputs.  Input i of seed S is a pure function of (S, i), so any failure can be regenerated.
About a quarter are fresh programs from a hand-written, type-directed HLSL/FX generator
(globals with semantics and annotations, structs, helper functions, vertex and pixel shaders
with typed expressions, intrinsics, texture reads, bounded loops, techniques with render states
and SAS Scripts).  A hand-written generator rather than a random walk over `grammar/fx.lark`:
random derivations of the grammar are almost never declare-before-use or type correct (and the
cast/typename post-lexer makes many of them unparsable), so they die at the first checker error
and never reach the GLSL backend or the runtime; the grammar's syntax coverage comes instead from
mutating the real effects, whose every construct the mutators then break.  The rest are the
shipped effects (`effects/*.fx`), the `tests/in/*.fx` files and generated programs with 1-4
mutations: token deletions, swaps, duplications and replacements, truncations, random bytes
(NULs, control characters, invalid UTF-8, a BOM, CRLF), huge literals, deep nesting (10^4
parentheses or unary operators in expression position, 10^3 nested blocks / ifs in a function
body, deep initialiser braces), long identifiers, unbalanced `#if`/`#endif`/`#else`,
recursive and exponential macros, keyword-redefining macros, `#line`/`#error`/`#pragma`
oddities, and includes: cycles, self-includes, 80-deep chains, binary headers, missing files,
`..` and absolute paths outside the tree.  Each input is compiled as a file of a scratch copy
of its folder (with the headers it needs and the fuzz headers above).

Checks, per input, in a worker process (killed when it runs past `--timeout`, 2 s):
preprocess -> parse -> check -> effect (`fxc.effect.load.run_frontend`), then when that has no
errors GLSL for glsl330 and glsl450 (`fxc.back.glsl.compile_effect`), then for one in
`--render-every` (50) of those that compile, a render at 8x8 (`fxc.Runtime(size=(8, 8))`,
the default technique, sphere mesh).  A failure is:

* `exception:<stage>:<Type>` -- any exception out of those calls (for render: other than
  `FxError`);
* `ice:<stage>` -- an FX9999 internal compiler error diagnostic;
* `noloc:<stage>:<code>` -- an error diagnostic without a location, unless its code is in
  `NOLOC_OK` (below);
* `timeout` -- the worker ran past the timeout, and a re-run alone in a fresh worker confirms
  it used more than the timeout of CPU time (a re-run finishing within the limit is counted as
  `slow` in the summary -- the machine was busy -- and is not a failure);
* `crash` -- the worker process died (a segfault from a C stack overflow, say).

Codes that may lack a location (`NOLOC_OK`): they concern a whole technique/pass, the API call
or the machine, not a place in the source -- FX3003 (a pass without a vertex shader: the message
names technique/pass), FX3005 (unknown technique or pass asked for), FX3006 (a SPIR-V tool is
missing), FX4001 (OpenGL context/driver), FX4007 (no such technique/pass/mesh/parameter asked
for), FX4009 (the driver rejected generated GLSL; names the pass).  FX9000 ("input is not
text") is located at the start of the file.  Everything else must carry a location.

Inputs are at most MAX_INPUT (1 MB): a mutation growing one past that is dropped.

`--out DIR` writes each distinct failure (by kind and, for exceptions, the innermost fxc frame)
as `DIR/<kind>-<n>.fx` minimised by a line- then character-level delta-debugging shrink that
keeps the failure kind, `...orig.fx` unshrunk, and `.txt` with the details and how to replay.
The summary gives the count, time, inputs/s, outcomes, and failures by kind; the exit code is
1 when anything failed.  `run()` is the same from Python (tests/test_fuzz_smoke.py).
"""
from __future__ import annotations

import argparse
import hashlib
import multiprocessing as mp
import os
import random
import re
import shutil
import sys
import tempfile
import time
import traceback
from collections import Counter
from dataclasses import dataclass, field
from multiprocessing.connection import wait as mp_wait
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

NOLOC_OK = frozenset({"FX3003", "FX3005", "FX3006", "FX4001", "FX4007", "FX4009"})
STAGES = ("all", "frontend", "glsl", "render")
MAX_INPUT = 1_000_000  # characters (bytes) per input; a mutation making more is dropped
GLSL_TARGETS = ("glsl330", "glsl450")


# =============================================================================== generator
class Gen:
    """A type-directed generator of (mostly) valid D3D9 effects."""

    VEC = ("float", "float2", "float3", "float4")
    SEMS_VS_OUT = ["TEXCOORD0", "TEXCOORD1", "TEXCOORD2", "TEXCOORD3", "COLOR0", "COLOR1"]

    def __init__(self, rng: random.Random):
        self.r = rng
        self.n = 0
        self.funcs: list[tuple[str, str, list[str]]] = []   # (name, return type, param types)
        self.samplers: list[str] = []

    def name(self, base="v"):
        self.n += 1
        return f"{base}{self.n}"

    def lit(self, t):
        r = self.r
        if t == "float":
            return r.choice(["0.5", "1.0", "2.0", "0.25", "3.0f", "1e-3", "0", "1", "0.75h"])
        if t == "int":
            return str(r.randrange(0, 8))
        if t == "bool":
            return r.choice(["true", "false"])
        if t in ("float3x3", "float4x4"):
            n = 9 if t == "float3x3" else 16
            return f"{t}({', '.join(self.lit('float') for _ in range(n))})"
        k = int(t[-1])
        return f"{t}({', '.join(self.lit('float') for _ in range(k))})"

    def expr(self, t, scope, d=0):
        r = self.r
        if t == "float4x4" or t == "float3x3":
            cands = scope.get(t, [])
            return r.choice(cands) if cands and r.random() < 0.9 else self.lit(t)
        if t == "int":
            cands = scope.get("int", [])
            if d > 2 or r.random() < 0.5:
                return r.choice(cands) if cands and r.random() < 0.6 else self.lit("int")
            return f"({self.expr('int', scope, d + 1)} {r.choice('+-*')} {self.expr('int', scope, d + 1)})"
        if t == "bool":
            return f"({self.expr('float', scope, d + 1)} {r.choice(['<', '>', '<=', '>=', '==', '!='])} " \
                   f"{self.expr('float', scope, d + 1)})"
        if d > 3 or r.random() < 0.3:
            return self.leaf(t, scope)
        k = 1 if t == "float" else int(t[-1])
        c = r.randrange(16)
        e = lambda tt=t: self.expr(tt, scope, d + 1)  # noqa: E731
        if c == 0:
            return f"-({e()})"
        if c == 1:
            fn = r.choice(["saturate", "abs", "frac", "sin", "cos", "exp2", "floor", "ceil", "ddx", "ddy"])
            return f"{fn}({e()})"
        if c in (2, 3):
            return f"({e()} {r.choice('+-*')} {e()})"
        if c == 4:
            return f"({e()} / ({e()} + 2.0))"
        if c == 5:
            return f"lerp({e()}, {e()}, {self.expr('float', scope, d + 1)})"
        if c == 6:
            return f"{r.choice(['max', 'min', 'step', 'pow', 'fmod', 'atan2'])}({e()}, {e()})"
        if c == 7 and k == 1:
            vt = r.choice(self.VEC[1:])
            return f"{r.choice(['dot', 'distance'])}({self.expr(vt, scope, d + 1)}, {self.expr(vt, scope, d + 1)})" \
                if r.random() < 0.7 else f"length({self.expr(vt, scope, d + 1)})"
        if c == 7 and k == 3:
            return f"cross({e()}, {e()})"
        if c == 8:
            return f"(({self.expr('bool', scope, d + 1)}) ? {e()} : {e()})"
        if c == 9 and k > 1:
            parts, left = [], k
            while left:
                m = r.randrange(1, left + 1)
                parts.append(self.expr("float" if m == 1 else f"float{m}", scope, d + 1))
                left -= m
            return f"{t}({', '.join(parts)})"
        if c == 10 and k == 4 and scope.get("float4x4"):
            return f"mul({e()}, {self.expr('float4x4', scope, d + 1)})"
        if c == 10 and k == 3:
            return f"normalize({e()} + 0.001)" if r.random() < 0.5 else \
                f"mul({e()}, (float3x3){self.expr('float4x4', scope, d + 1)})"
        if c == 11 and self.samplers and scope.get("_ps"):
            s = r.choice(self.samplers)
            read = f"tex2D({s}, {self.expr('float2', scope, d + 1)})"
            return read if k == 4 else f"{read}.{'xyzw'[:k] if r.random() < 0.5 else 'wzyx'[:k]}"
        if c == 12:
            fs = [f for f in self.funcs if f[1] == t]
            if fs:
                f = r.choice(fs)
                return f"{f[0]}({', '.join(self.expr(p, scope, d + 1) for p in f[2])})"
        if c == 13:
            return f"clamp({e()}, 0.0, 1.0)"
        if c == 14:
            return f"({t})({self.expr('float', scope, d + 1)})"
        return self.leaf(t, scope)

    def leaf(self, t, scope):
        r = self.r
        k = 1 if t == "float" else int(t[-1])
        same = scope.get(t, [])
        wider = [(v, int(tt[-1]) if tt != "float" else 1) for tt in self.VEC for v in scope.get(tt, [])
                 if (int(tt[-1]) if tt != "float" else 1) >= k and tt != "float"]
        x = r.random()
        if same and x < 0.5:
            return r.choice(same)
        if wider and x < 0.8:
            v, n = r.choice(wider)
            return f"{v}.{''.join(r.choice('xyzw'[:n]) for _ in range(k))}"
        if x < 0.9 and scope.get("float") and k > 1:
            return f"{r.choice(scope['float'])}.{'x' * k}"
        return self.lit(t)

    def stmts(self, scope, depth, ret_t, out, indent="    "):
        r = self.r
        for _ in range(r.randrange(1, 5 if depth == 0 else 3)):
            c = r.randrange(7)
            if c <= 1 or depth > 2:
                t = r.choice(self.VEC)
                v = self.name("l")
                out.append(f"{indent}{t} {v} = {self.expr(t, scope)};")
                scope.setdefault(t, []).append(v)
            elif c == 2:
                locs = [(t, v) for t in self.VEC for v in scope.get(t, []) if v.startswith("l")]
                if locs:
                    t, v = r.choice(locs)
                    out.append(f"{indent}{v} {r.choice(['=', '+=', '*=', '-='])} {self.expr(t, scope)};")
            elif c == 3:
                out.append(f"{indent}if ({self.expr('bool', scope)}) {{")
                self.stmts(dict((k, list(v)) for k, v in scope.items()), depth + 1, ret_t, out, indent + "    ")
                if r.random() < 0.5:
                    out.append(f"{indent}}} else {{")
                    self.stmts(dict((k, list(v)) for k, v in scope.items()), depth + 1, ret_t, out, indent + "    ")
                out.append(f"{indent}}}")
            elif c == 4:
                i = self.name("i")
                inner = dict((k, list(v)) for k, v in scope.items())
                inner.setdefault("int", []).append(i)
                attr = r.choice(["", "[unroll] ", "[loop] "])
                out.append(f"{indent}{attr}for (int {i} = 0; {i} < {r.randrange(1, 5)}; {i}++) {{")
                self.stmts(inner, depth + 1, ret_t, out, indent + "    ")
                out.append(f"{indent}}}")
            elif c == 5 and depth > 0 and ret_t is not None and r.random() < 0.3:
                out.append(f"{indent}return {self.expr(ret_t, scope)};")
            else:
                locs = [(t, v) for t in self.VEC for v in scope.get(t, []) if v.startswith("l")]
                if locs:
                    t, v = r.choice(locs)
                    out.append(f"{indent}{v} = {self.expr(t, scope)};")

    def program(self) -> str:
        r = self.r
        out = []
        g: dict[str, list[str]] = {}
        if r.random() < 0.5:
            order = r.choice(["standard", "postprocess"])
            out.append('float Script : STANDARDSGLOBAL < string UIWidget = "none"; string ScriptClass = '
                       f'"{"scene" if order == "postprocess" else "object"}"; string ScriptOrder = "{order}"; '
                       'string ScriptOutput = "color"; string Script = "Technique=T0;"; > = 0.8;')
        for sem in r.sample(["WorldViewProjection", "World", "View", "WorldViewInverseTranspose",
                             "ViewInverse", "Projection"], r.randrange(1, 4)):
            v = self.name("m")
            out.append(f'float4x4 {v} : {sem} < string UIWidget = "None"; >;')
            g.setdefault("float4x4", []).append(v)
        for _ in range(r.randrange(1, 5)):
            t = r.choice(self.VEC)
            v = self.name("p")
            ann = r.choice(["", ' < string UIName = "x"; float UIMin = 0.0; float UIMax = 1.0; >',
                            ' < string UIWidget = "Color"; >'])
            sem = r.choice(["", "", " : Diffuse", " : Position", " : Time", " : Ambient"])
            if sem == " : Position":
                ann = ' < string Object = "PointLight0"; string Space = "World"; >'
            init = f" = {self.lit(t)}" if r.random() < 0.8 else ""
            init = init.replace(f"{t}(", "{").replace(")", "}") if t != "float" and r.random() < 0.5 else init
            out.append(f"{t} {v}{sem}{ann}{init};")
            g.setdefault(t, []).append(v)
        if r.random() < 0.3:
            v = self.name("c")
            out.append(f"static const float {v} = {self.lit('float')} * 2;")
            g.setdefault("float", []).append(v)
        for _ in range(r.randrange(0, 3)):
            tex, s = self.name("tex"), self.name("samp")
            img = r.choice(["media/checker.png", "media/brick.png", "missing.png"])
            out.append(f'texture {tex} < string ResourceName = "{img}"; >;')
            out.append(f"sampler2D {s} = sampler_state {{ Texture = <{tex}>; MinFilter = "
                       f"{r.choice(['Linear', 'Point'])}; MagFilter = Linear; AddressU = "
                       f"{r.choice(['Wrap', 'Clamp', 'Mirror'])}; }};")
            self.samplers.append(s)
        # helper functions
        for _ in range(r.randrange(0, 3)):
            rt = r.choice(self.VEC)
            ps_ = [r.choice(self.VEC) for _ in range(r.randrange(0, 3))]
            fname = self.name("f")
            scope = {k: list(v) for k, v in g.items()}
            params = []
            for pt in ps_:
                pv = self.name("a")
                params.append(f"{pt} {pv}")
                scope.setdefault(pt, []).append(pv)
            body: list[str] = []
            self.stmts(scope, 0, rt, body)
            out.append(f"{rt} {fname}({', '.join(params)})\n{{\n" + "\n".join(body) +
                       f"\n    return {self.expr(rt, scope)};\n}}")
            self.funcs.append((fname, rt, ps_))
        # interface structs
        nvar = r.randrange(1, 4)
        sems = r.sample(self.SEMS_VS_OUT, nvar)
        vtypes = [r.choice(self.VEC[1:]) for _ in sems]
        out.append("struct VSIn { float4 pos : POSITION; float3 nrm : NORMAL; float2 uv : TEXCOORD0; };")
        fields = "".join(f" {t} o{j} : {s};" for j, (t, s) in enumerate(zip(vtypes, sems)))
        out.append(f"struct VSOut {{ float4 pos : POSITION;{fields} }};")
        # vertex shader
        scope = {k: list(v) for k, v in g.items()}
        scope.setdefault("float4", []).append("IN.pos")
        scope.setdefault("float3", []).append("IN.nrm")
        scope.setdefault("float2", []).append("IN.uv")
        body = ["    VSOut OUT;"]
        self.stmts(scope, 0, None, body)
        wvp = g["float4x4"][0]
        body.append(f"    OUT.pos = mul(IN.pos, {wvp});")
        for j, t in enumerate(vtypes):
            body.append(f"    OUT.o{j} = {self.expr(t, scope)};")
        body.append("    return OUT;")
        out.append("VSOut VS(VSIn IN)\n{\n" + "\n".join(body) + "\n}")
        # pixel shader
        scope = {k: list(v) for k, v in g.items()}
        scope["_ps"] = ["1"]
        for j, t in enumerate(vtypes):
            scope.setdefault(t, []).append(f"IN.o{j}")
        body = []
        self.stmts(scope, 0, "float4", body)
        if r.random() < 0.02:
            body.append(r.choice(['    string s = "x";', "    float arr[3] = {1, 2, 3};",
                                  "    static float st = 1.0;", "    const int ci = 2;"]))
        body.append(f"    return {self.expr('float4', scope)};")
        out.append("float4 PS(VSOut IN) : COLOR0\n{\n" + "\n".join(body) + "\n}")
        # techniques
        for ti in range(r.randrange(1, 3)):
            passes = []
            for pi in range(r.randrange(1, 3)):
                states = "".join(r.sample([
                    " ZEnable = true;", " CullMode = None;", " AlphaBlendEnable = false;",
                    " ZWriteEnable = true;", " CullMode = CCW;", " SrcBlend = SrcAlpha;",
                    " DestBlend = InvSrcAlpha;", " ColorWriteEnable = 15;", " FillMode = Solid;"],
                    r.randrange(0, 4)))
                ann = ' < string Script = "Draw=Geometry;"; >' if r.random() < 0.3 else ""
                passes.append(f"    pass p{pi}{ann} {{ VertexShader = compile vs_{r.choice(['2_0', '3_0'])} VS(); "
                              f"PixelShader = compile ps_{r.choice(['2_0', '3_0'])} PS();{states} }}")
            sc = ' < string Script = "Pass=p0;"; >' if r.random() < 0.2 and len(passes) == 1 else ""
            out.append(f"technique T{ti}{sc}\n{{\n" + "\n".join(passes) + "\n}")
        return "\n\n".join(out) + "\n"


# =============================================================================== mutators
_TOKEN = re.compile(r'\s+|//[^\n]*|/\*.*?\*/|"(?:\\.|[^"\\\n])*"|[A-Za-z_]\w*|\d[\w.]*|##|&&|\|\||[<>=!+\-*/]=|\S',
                    re.S)
_WS = re.compile(r"\s+|//[^\n]*|/\*.*?\*/", re.S)
FUZZ_TOKENS = ["(", ")", "{", "}", "[", "]", ";", ",", "<", ">", "=", "#", "##", ".", "?", ":", "float4",
               "struct", "technique", "pass", "compile", "return", "sampler_state", "if", "for", "while",
               "#define", "#if", "#endif", "#else", "#include", "\\\n", '"', "'", "/*", "*/", "//", "0x",
               "1e99999", "-", "!", "~", "...", "__LINE__", "__FILE__", "register(c0)", ": POSITION",
               "packoffset(c0)", "uniform", "static", "const", "inout", "out", "typedef", "cbuffer",
               "discard", "break", "continue", "do", "switch", "case", "default", "@", "$", "`", "\\"]


def _tokens(text: str) -> list[str]:
    return _TOKEN.findall(text)


def _sig_positions(toks):
    return [i for i, t in enumerate(toks) if not _WS.fullmatch(t)]


def _deep(r: random.Random) -> str:
    n = r.choice([200, 1000, 3000, 10000])
    c = r.randrange(7)
    if c == 0:
        return "(" * n + "1" + ")" * n
    if c == 1:
        return "-" * n + "1"
    if c == 2:
        return "(" * n + "1" + "+1)" * n
    if c == 3:
        return "-(" * n + "1" + ")" * n
    if c == 4:
        return "{" * n + "}" * n
    if c == 5:
        return "if (true) " * min(n, 1000) + ";"
    return "f(" * n + "1" + ")" * n


def _macro_bomb(r: random.Random) -> str:
    c = r.randrange(8)
    if c == 0:
        return "#define A B\n#define B A\nA B\n"
    if c == 1:
        return "#define f(x) f(f(x))\nf(1)\n"
    if c == 2:
        n = r.choice([10, 20, 40])
        return "#define E0 x\n" + "".join(f"#define E{i} E{i - 1} E{i - 1}\n" for i in range(1, n)) + f"E{n - 1}\n"
    if c == 3:
        return "#define D(x) x x\n" + "D(" * 30 + "y" + ")" * 30 + "\n"
    if c == 4:
        n = r.choice([100, 300, 1000])
        return "#define M0 1\n" + "".join(f"#define M{i} M{i - 1}\n" for i in range(1, n)) + f"float q = M{n - 1};\n"
    if c == 5:
        return r.choice(["#define float int\n", "#define return\n", "#define { (\n", "#define technique struct\n",
                         "#define PS VS\n", "#define if while\n", "#define ; ,\n"])
    if c == 6:
        return "#define CAT(a,b) a##b\n#define STR(a) #a\nCAT(CAT(flo,at),4) STR(x) CAT(,) CAT(/,/) CAT(1,.)\n"
    return "#define V(...) __VA_ARGS__ , ## __VA_ARGS__\nV() V(1,2) V(\n"


def _includes(r: random.Random) -> str:
    return r.choice([
        '#include "fz_cyc_a.fxh"\n', '#include "fz_self.fxh"\n', '#include "fz_chain0.fxh"\n',
        '#include "fz_bin.fxh"\n', '#include "fz_missing.fxh"\n', '#include "../fz_outside.fxh"\n',
        '#include "/etc/hostname"\n', '#include "../../../../../../etc/passwd"\n', '#include <fz_inc.fxh>\n',
        '#include "fz_guard.fxh"\n#include "fz_guard.fxh"\n', '#include "fz_link_out.fxh"\n',
        '#include\n', '#include "\n', '#include <>\n', '#include "fz_dir"\n', '#include FZ_MACRO\n',
        '#define H "fz_cyc_b.fxh"\n#include H\n', '#include "FZ_CYC_A.FXH"\n', '#include "fz_sub\\\\x.fxh"\n',
    ])


def mutate(text: str, r: random.Random) -> str | bytes:
    """One random mutation (str in, str or bytes out)."""
    c = r.randrange(22)
    toks = _tokens(text)
    sig = _sig_positions(toks)
    if not sig:
        return text + r.choice(FUZZ_TOKENS)
    if c <= 2:  # delete 1..3 tokens
        for _ in range(r.randrange(1, 4)):
            if sig:
                i = r.choice(sig)
                toks[i] = " "
        return "".join(toks)
    if c == 3:  # swap two tokens
        i, j = r.choice(sig), r.choice(sig)
        toks[i], toks[j] = toks[j], toks[i]
        return "".join(toks)
    if c == 4:  # duplicate a run
        i = r.choice(sig)
        k = r.randrange(1, 12)
        toks[i:i] = toks[i:i + k]
        return "".join(toks)
    if c == 5:  # replace a token with another from the text or a fuzz token
        i = r.choice(sig)
        toks[i] = toks[r.choice(sig)] if r.random() < 0.5 else r.choice(FUZZ_TOKENS)
        return "".join(toks)
    if c == 6:  # insert a fuzz token
        i = r.choice(sig)
        toks.insert(i, " " + r.choice(FUZZ_TOKENS) + " ")
        return "".join(toks)
    if c == 7:  # truncate
        return text[:r.randrange(len(text) + 1)]
    if c == 8:  # random bytes
        data = bytearray(text.encode("utf-8"))
        for _ in range(r.randrange(1, 8)):
            p = r.randrange(len(data) + 1)
            kind = r.randrange(4)
            if kind == 0:
                data[p:p] = bytes([r.randrange(256)])
            elif kind == 1 and data:
                data[min(p, len(data) - 1)] = r.randrange(256)
            elif kind == 2:
                data[p:p] = r.choice([b"\0", b"\xff\xfe", b"\xef\xbb\xbf", b"\x1b[0m", b"\xc3\x28", b"\r", b"\x7f",
                                      "é€𝄞".encode(), b"\x0c", b"\\"])
            else:
                data[p:p] = bytes(r.randrange(256) for _ in range(r.randrange(1, 64)))
        return bytes(data)
    if c == 9:  # huge literal
        i = r.choice(sig)
        toks[i] = r.choice(["9" * r.choice([30, 400, 5000]), "0x" + "f" * 5000, "1" + "0" * 400 + ".0",
                            "1e" + "9" * 30, "0." + "0" * 5000 + "1", "1.0e-99999", "0" * 5000,
                            "4294967296", "2147483648u", "-2147483649", "1.#INF", "0b101",
                            "07777777777777777777777777"])
        return "".join(toks)
    if c == 10:  # deep nesting inside a function body or an expression position
        pos = [i for i in sig if toks[i] in ("return", "=", "{", "(", ",")]
        i = r.choice(pos or sig)
        toks.insert(i + 1, " " + _deep(r) + " ")
        return "".join(toks)
    if c == 11:  # long identifier
        ids = [i for i in sig if re.match(r"[A-Za-z_]", toks[i])]
        if ids:
            name = toks[r.choice(ids)]
            n = r.choice([300, 5000, 100000])
            long = (name * (n // max(1, len(name)) + 1))[:n]
            return re.sub(rf"\b{re.escape(name)}\b", long, text, count=r.choice([1, 0]))
        return text
    if c == 12:  # unbalanced conditionals
        lines = text.split("\n")
        p = r.randrange(len(lines) + 1)
        lines.insert(p, r.choice(["#if 1", "#if 0", "#endif", "#else", "#elif 1", "#ifdef X", "#ifndef X",
                                  "#if 1\n#else\n#else", "#elif", "#if", "#if (1", "#if 1/0", "#if 0 && 1/0",
                                  "#if defined", "#if " + "(" * 3000 + "1" + ")" * 3000]))
        return "\n".join(lines)
    if c == 13:  # macros
        lines = text.split("\n")
        p = r.randrange(len(lines) + 1)
        lines.insert(p, _macro_bomb(r))
        return "\n".join(lines)
    if c == 14:  # includes
        lines = text.split("\n")
        p = r.randrange(len(lines) + 1)
        lines.insert(p, _includes(r))
        return "\n".join(lines)
    if c == 15:  # other directives
        lines = text.split("\n")
        p = r.randrange(len(lines) + 1)
        lines.insert(p, r.choice(["#line 0", "#line 4294967296 \"x\"", "#line " + "9" * 5000, "#line 10 \"a\\\\b.fx\"",
                                  "#error boom", "#warning w", "#pragma pack_matrix(row_major)",
                                  "#pragma pack_matrix(", "#pragma once", "#pragma", "#undef", "#define",
                                  "#define F(", "#define F(a,a) a", "#define F(...) #__VA_ARGS__",
                                  "#foo", "# 12 \"x\"", "#define __LINE__ 3", "#undef __FILE__", "#"]))
        return "\n".join(lines)
    if c == 16:  # line endings, splices, BOM
        k = r.randrange(4)
        if k == 0:
            return text.replace("\n", "\r\n")
        if k == 1:
            return "\ufeff" + text
        if k == 2:
            i = r.randrange(len(text) + 1)
            return text[:i] + "\\\n" + text[i:]
        return text.replace("\n", "\r")
    if c == 17:  # delete a line range
        lines = text.split("\n")
        a = r.randrange(len(lines))
        del lines[a:a + r.randrange(1, 6)]
        return "\n".join(lines)
    if c == 18:  # duplicate the whole text (redefinitions everywhere)
        return text + "\n" + text
    if c == 19:  # splice pieces of the text into itself
        a, b = sorted(r.randrange(len(text) + 1) for _ in range(2))
        p = r.randrange(len(text) + 1)
        return text[:p] + text[a:b] + text[p:]
    if c == 20:  # a numeric token to a different number
        nums = [i for i in sig if toks[i][0].isdigit()]
        if nums:
            toks[r.choice(nums)] = r.choice(["0", "-1", "65536", "1.5", "0.0", "1e38", "255", "4096", "100000"])
        return "".join(toks)
    # unicode / odd characters into identifiers and strings
    i = r.choice(sig)
    toks[i] = toks[i] + r.choice(["é", "\u200b", "ß", "∂", "\t", "\v", "\x01", "\u2028"])
    return "".join(toks)


# =============================================================================== corpus, scratch
@dataclass
class Corpus:
    files: list[tuple[str, str, str]]  # (group, name, text): group names the scratch folder

    @staticmethod
    def load() -> Corpus:
        out = []
        for p in sorted((ROOT / "effects").glob("*.fx")):
            out.append(("effects", p.name, p.read_text(encoding="utf-8", errors="replace")))
        for p in sorted((ROOT / "tests" / "in").glob("*.fx")):
            out.append(("tests_in", p.name, p.read_text(encoding="utf-8", errors="replace")))
        return Corpus(out)


def make_scratch() -> str:
    """A folder per group with the headers the corpus needs and the fuzz headers, plus an
    include dir and a file outside every tree."""
    base = tempfile.mkdtemp(prefix="fxc-fuzz-")
    groups = {"effects": ROOT / "effects", "tests_in": ROOT / "tests" / "in", "gen": None}
    (Path(base) / "fz_outside.fxh").write_text("float fz_outside_value;\n")
    inc = Path(base) / "incdir"
    inc.mkdir()
    (inc / "fz_inc.fxh").write_text("float fz_inc_value;\n")
    for g, src in groups.items():
        d = Path(base) / g
        d.mkdir()
        if src is not None:
            for p in src.rglob("*"):
                if p.is_file() and p.suffix.lower() in (".fxh", ".h", ".hlsl", ".inc"):
                    q = d / p.relative_to(src)
                    q.parent.mkdir(parents=True, exist_ok=True)
                    shutil.copyfile(p, q)
        media = ROOT / "effects" / "media"
        if media.is_dir():
            try:
                os.symlink(media, d / "media")
            except OSError:
                pass
        (d / "fz_cyc_a.fxh").write_text('float fz_a;\n#include "fz_cyc_b.fxh"\n')
        (d / "fz_cyc_b.fxh").write_text('float fz_b;\n#include "fz_cyc_a.fxh"\n')
        (d / "fz_self.fxh").write_text('#include "fz_self.fxh"\n')
        for i in range(80):
            (d / f"fz_chain{i}.fxh").write_text(f'float fz_c{i};\n#include "fz_chain{i + 1}.fxh"\n')
        (d / "fz_bin.fxh").write_bytes(bytes(range(256)) * 4)
        (d / "fz_guard.fxh").write_text("#ifndef FZ_GUARD\n#define FZ_GUARD\nfloat fz_g;\n#endif\n")
        (d / "fz_dir").mkdir()
        (d / "fz_sub").mkdir()
        (d / "fz_sub" / "x.fxh").write_text("float fz_sub_x;\n")
        try:
            os.symlink(Path(base) / "fz_outside.fxh", d / "fz_link_out.fxh")
        except OSError:
            pass
    return base


def make_input(seed: int, i: int, corpus: Corpus) -> tuple[str, str | bytes]:
    """Input i of a campaign: (group, data)."""
    r = random.Random(f"fxc-fuzz:{seed}:{i}")
    x = r.random()
    if x < 0.25:
        group, text = "gen", Gen(r).program()
        nmut = 0 if r.random() < 0.6 else r.randrange(1, 3)
    else:
        if x < 0.4:
            group, text = "gen", Gen(r).program()
        else:
            group, _, text = r.choice(corpus.files)
        nmut = r.choice([1, 1, 1, 2, 2, 3, 4])
    data: str | bytes = text
    for _ in range(nmut):
        if isinstance(data, bytes):
            break
        new = mutate(data, r)
        if len(new) <= MAX_INPUT:  # stacked growth mutations could make gigabytes: not a test
            data = new
    return group, data


def wants_render(seed: int, i: int, every: int) -> bool:
    if every <= 0:
        return False
    h = hashlib.blake2b(f"render:{seed}:{i}".encode(), digest_size=4).digest()
    return int.from_bytes(h, "little") % every == 0


# =============================================================================== the checks
_RUNTIME = None
_RUNTIME_ERR = None


def _runtime():
    global _RUNTIME, _RUNTIME_ERR
    if _RUNTIME is None and _RUNTIME_ERR is None:
        try:
            import fxc
            _RUNTIME = fxc.Runtime(size=(8, 8))
        except Exception as e:  # noqa: BLE001 - no GL here: rendering is skipped
            _RUNTIME_ERR = f"{type(e).__name__}: {e}"
    return _RUNTIME


def _fxc_frame(tb) -> str:
    """The innermost frame inside fxc/ of a traceback, as 'fxc/x.py:function'."""
    best = "?"
    for fr in traceback.extract_tb(tb):
        f = fr.filename.replace("\\", "/")
        k = f.rfind("/fxc/")
        if k >= 0:
            best = f"{f[k + 1:]}:{fr.name}"
    return best


def _diag_failure(items, stage, rerun=None):
    """(kind, detail) for the first bad error diagnostic, or None.  `rerun` repeats the stage
    with FXC_DEBUG=1 so an internal error's exception, and where it was raised, is known."""
    for d in items:
        if d.severity != "error":
            continue
        if d.code == "FX9999":
            where, detail = "?", d.message
            if rerun is not None:
                old = os.environ.get("FXC_DEBUG")
                os.environ["FXC_DEBUG"] = "1"
                try:
                    rerun()
                except Exception as e:  # noqa: BLE001
                    where = f"{type(e).__name__}@{_fxc_frame(e.__traceback__)}"
                    detail = d.message + "\n\n" + traceback.format_exc()
                finally:
                    if old is None:
                        os.environ.pop("FXC_DEBUG", None)
                    else:
                        os.environ["FXC_DEBUG"] = old
            return f"ice:{stage}:{where}", detail
        if d.loc is None and d.code not in NOLOC_OK:
            return f"noloc:{stage}:{d.code}", d.message
    return None


def check_input(data, path: str, include_dirs, stage: str, render: bool) -> dict:
    """Run one input; never raises.  Returns {"outcome": ..., "failure": (kind, detail) | None}."""
    from fxc.effect.load import run_frontend
    res = {"outcome": "diagnostics", "failure": None}
    # fuzz inputs are hostile effects: confined to their own folder (and the -I folders), as
    # --root confines them (the "../", absolute and symlinked includes above are refused)
    root = os.path.dirname(path) or "."
    try:
        r = run_frontend(path, data, include_dirs=include_dirs, root=root)
    except BaseException as e:  # noqa: BLE001
        if isinstance(e, KeyboardInterrupt):
            raise
        res["failure"] = (f"exception:frontend:{type(e).__name__}@{_fxc_frame(e.__traceback__)}",
                          traceback.format_exc())
        return res
    f = _diag_failure(r.diagnostics.items, "frontend",
                      lambda: run_frontend(path, data, include_dirs=include_dirs, root=root))
    if f:
        res["failure"] = f
        return res
    if r.diagnostics.has_errors or r.effect is None:
        return res
    res["outcome"] = "frontend-ok"
    if stage == "frontend":
        return res
    from fxc.back.glsl import compile_effect
    from fxc.diagnostics import Diagnostics
    compiled = True
    for target in GLSL_TARGETS:
        d = Diagnostics(getattr(r.effect, "unit", None))
        try:
            progs = compile_effect(r.effect, target, diagnostics=d)
        except BaseException as e:  # noqa: BLE001
            if isinstance(e, KeyboardInterrupt):
                raise
            res["failure"] = (f"exception:glsl:{type(e).__name__}@{_fxc_frame(e.__traceback__)}",
                              traceback.format_exc())
            return res
        f = _diag_failure(d.items, "glsl", lambda target=target: compile_effect(r.effect, target))
        if f:
            res["failure"] = f
            return res
        if d.has_errors or not progs:
            compiled = False
    if not compiled:
        return res
    res["outcome"] = "glsl-ok"
    if not render:
        return res
    rt = _runtime()
    if rt is None:
        res["outcome"] = "render-unavailable"
        return res
    from fxc.diagnostics import FxError
    try:
        rt.render(r.effect)
        res["outcome"] = "rendered"
    except FxError as e:
        f = _diag_failure(e.diagnostics, "render")
        if f:
            res["failure"] = f
        res["outcome"] = "render-diagnostics"
    except BaseException as e:  # noqa: BLE001
        if isinstance(e, KeyboardInterrupt):
            raise
        res["failure"] = (f"exception:render:{type(e).__name__}@{_fxc_frame(e.__traceback__)}",
                          traceback.format_exc())
    finally:
        try:
            rt.release_effect(r.effect)
        except Exception:  # noqa: BLE001
            pass
    return res


def _worker(conn, scratch: str) -> None:
    inc = [os.path.join(scratch, "incdir")]
    # warm up (imports, parser tables) so that an input's time is its own
    check_input("float4 PS() : COLOR { return 1; }\n", os.path.join(scratch, "gen", "warm.fx"), inc,
                "glsl", False)
    conn.send("ready")
    while True:
        try:
            msg = conn.recv()
        except EOFError:
            return
        if msg is None:
            return
        i, group, data, stage, render = msg
        t0 = time.process_time()
        path = os.path.join(scratch, group, f"fuzz_{i}.fx")
        res = check_input(data, path, inc, stage, render)
        res["cpu"] = time.process_time() - t0
        conn.send((i, res))


# =============================================================================== the pool
class _Slot:
    def __init__(self, ctx, scratch):
        self.ctx, self.scratch = ctx, scratch
        self.start()

    def start(self):
        a, b = self.ctx.Pipe()
        self.conn = a
        self.proc = self.ctx.Process(target=_worker, args=(b, self.scratch), daemon=True)
        self.proc.start()
        b.close()
        self.task = None
        self.deadline = None
        # wait for the warm-up, so no input is charged with the worker's start
        if not self.conn.poll(120):
            raise RuntimeError("fuzz worker did not start")
        if self.conn.recv() != "ready":
            raise RuntimeError("fuzz worker did not start")

    def kill(self):
        try:
            self.proc.kill()
        except Exception:  # noqa: BLE001
            pass
        self.proc.join(5)
        try:
            self.conn.close()
        except Exception:  # noqa: BLE001
            pass

    def stop(self):
        try:
            self.conn.send(None)
        except Exception:  # noqa: BLE001
            pass
        self.proc.join(2)
        if self.proc.is_alive():
            self.kill()


def _context():
    return mp.get_context("spawn")


def run_one_isolated(group, data, stage, render, scratch, timeout) -> dict:
    """One input in a fresh worker: {"outcome", "failure", "cpu"}; a timeout or crash is a
    failure of that kind."""
    slot = _Slot(_context(), scratch)
    try:
        slot.conn.send((0, group, data, stage, render))
        if slot.conn.poll(timeout):
            try:
                return slot.conn.recv()[1]
            except EOFError:
                pass
        alive = slot.proc.is_alive()
        return {"outcome": "fail", "failure": ("timeout" if alive else "crash",
                                               f"no result within {timeout:.1f} s ({len(data)} characters)"
                                               if alive else f"worker exit code {slot.proc.exitcode}"),
                "cpu": None}
    finally:
        slot.kill()


@dataclass
class Summary:
    count: int = 0
    seconds: float = 0.0
    outcomes: Counter = field(default_factory=Counter)
    failures: Counter = field(default_factory=Counter)
    examples: dict = field(default_factory=dict)   # kind -> (index, group, data, detail)
    indices: dict = field(default_factory=dict)    # kind -> every failing input index
    slow: int = 0
    written: list = field(default_factory=list)

    @property
    def failed(self) -> int:
        return sum(self.failures.values())

    def text(self, seed, stage, jobs) -> str:
        rate = self.count / self.seconds if self.seconds else 0.0
        lines = [f"fuzz: {self.count} inputs in {self.seconds:.1f} s ({rate:.1f} inputs/s), "
                 f"seed {seed}, stage {stage}, jobs {jobs}",
                 "  outcomes: " + ", ".join(f"{k} {v}" for k, v in sorted(self.outcomes.items()))]
        if self.slow:
            lines.append(f"  slow (over the timeout while the machine was busy, within it alone): {self.slow}")
        if self.failures:
            lines.append(f"  FAILURES: {self.failed}")
            for k, v in self.failures.most_common():
                i = self.examples[k][0]
                lines.append(f"    {v:6d}  {k}   (first: input {i})")
        else:
            lines.append("  failures: 0")
        for p in self.written:
            lines.append(f"  wrote {p}")
        return "\n".join(lines)


def run(count: int | None = 1000, seed: int = 0, stage: str = "all", jobs: int = 1,
        time_limit: float | None = None, timeout: float = 2.0, out: str | None = None,
        render_every: int = 50, shrink: bool = True, progress=None) -> Summary:
    """A campaign: inputs 0..count-1 of `seed` (or until `time_limit` seconds)."""
    if stage not in STAGES:
        raise ValueError(f"stage must be one of {STAGES}")
    corpus = Corpus.load()
    scratch = make_scratch()
    ctx = _context()
    summ = Summary()
    t0 = time.perf_counter()
    slots = [_Slot(ctx, scratch) for _ in range(max(1, jobs))]
    nxt = 0
    last_progress = t0

    def render_flag(i):
        if stage == "render":
            return True
        if stage == "all":
            return wants_render(seed, i, render_every)
        return False

    def give(slot):
        nonlocal nxt
        if (count is not None and nxt >= count) or (time_limit is not None and time.perf_counter() - t0 > time_limit):
            return False
        i = nxt
        nxt += 1
        group, data = make_input(seed, i, corpus)
        slot.task = (i, group, data)
        slot.conn.send((i, group, data, stage, render_flag(i)))
        slot.deadline = time.perf_counter() + timeout
        return True

    def record(i, group, data, res):
        summ.count += 1
        summ.outcomes[res["outcome"]] += 1
        f = res.get("failure")
        if f:
            kind, detail = f
            summ.failures[kind] += 1
            summ.indices.setdefault(kind, []).append(i)
            if kind not in summ.examples:
                summ.examples[kind] = (i, group, data, detail)

    try:
        for s in slots:
            if not give(s):
                s.task = None
        while any(s.task is not None for s in slots):
            now = time.perf_counter()
            busy = [s for s in slots if s.task is not None]
            wait_for = max(0.01, min(s.deadline for s in busy) - now)
            ready = mp_wait([s.conn for s in busy] + [s.proc.sentinel for s in busy], timeout=wait_for)
            now = time.perf_counter()
            for s in busy:
                got = None
                if s.conn in ready or s.conn.poll():
                    try:
                        got = s.conn.recv()
                    except (EOFError, OSError):
                        got = None
                if got is not None:
                    i, group, data = s.task
                    record(i, group, data, got[1])
                    s.task = None
                    if not give(s):
                        s.task = None
                    continue
                dead = not s.proc.is_alive()
                if dead or now > s.deadline:
                    i, group, data = s.task
                    s.kill()
                    if dead:
                        res = {"outcome": "fail", "failure": ("crash", f"worker exit code {s.proc.exitcode}")}
                    else:
                        # confirm alone, with CPU time measured: a busy machine is not a hang
                        res = run_one_isolated(group, data, stage, render_flag(i), scratch, timeout * 3)
                        cpu = res.get("cpu")
                        if cpu is not None:  # it finished
                            if cpu > timeout:
                                res = {"outcome": "fail", "failure": ("timeout", f"{cpu:.2f} s CPU alone")}
                            else:
                                summ.slow += 1
                    record(i, group, data, res)
                    s.start()
                    s.task = None
                    give(s)
            if progress is not None and now - last_progress > 10:
                last_progress = now
                progress(summ, now - t0)
    finally:
        for s in slots:
            s.stop()
        summ.seconds = time.perf_counter() - t0
    if out and summ.examples:
        os.makedirs(out, exist_ok=True)
        for n, (kind, (i, group, data, detail)) in enumerate(sorted(summ.examples.items())):
            small = shrink_input(group, data, kind, stage, render_flag(i), scratch, timeout) if shrink else data
            slug = re.sub(r"[^A-Za-z0-9_.-]+", "_", kind)[:80]
            base = os.path.join(out, f"{slug}-{n}")
            for suffix, d in ((".fx", small), (".orig.fx", data)):
                with open(base + suffix, "wb") as fh:
                    fh.write(d if isinstance(d, bytes) else d.encode("utf-8", "surrogatepass"))
            with open(base + ".txt", "w", encoding="utf-8") as fh:
                fh.write(f"kind: {kind}\nseed: {seed}\ninput: {i}\ngroup: {group} (compiled as "
                         f"<scratch>/{group}/fuzz_{i}.fx with the fuzz headers)\nstage: {stage}\n"
                         f"replay: python tools/fuzz.py --replay {base}.fx --group {group}\n"
                         f"all inputs of this kind: {summ.indices.get(kind)}\n\n{detail}\n")
            summ.written.append(base + ".fx")
    shutil.rmtree(scratch, ignore_errors=True)
    return summ


# =============================================================================== shrinking
def _same_failure(group, data, kind, stage, render, scratch, timeout) -> bool:
    if kind in ("timeout", "crash"):
        res = run_one_isolated(group, data, stage, render, scratch, timeout)
        f = res.get("failure")
        return bool(f) and f[0] == kind
    # in-process is fine (and fast) for everything but hangs and crashes
    inc = [os.path.join(scratch, "incdir")]
    res = check_input(data, os.path.join(scratch, group, "fuzz_shrink.fx"), inc, stage, render)
    f = res.get("failure")
    return bool(f) and f[0] == kind


def shrink_input(group, data, kind, stage, render, scratch, timeout, budget_s: float = 60.0):
    """Delta debugging: drop chunks of lines, then of characters, while the failure stays."""
    t_end = time.perf_counter() + budget_s
    evals = 0
    max_evals = 12 if kind in ("timeout", "crash") else 2000
    is_bytes = isinstance(data, bytes)
    units: list = list(data.splitlines(keepends=True))
    join = (b"".join if is_bytes else "".join)

    def ok(cand):
        nonlocal evals
        if evals >= max_evals or time.perf_counter() > t_end:
            return False
        evals += 1
        try:
            return _same_failure(group, join(cand), kind, stage, render, scratch, timeout)
        except Exception:  # noqa: BLE001
            return False

    for level in ("lines", "chars"):
        if level == "chars":
            units = list(join(units)) if not is_bytes else [bytes([b]) for b in join(units)]
            if len(units) > 20000:
                break
        n = 2
        while len(units) >= 2 and evals < max_evals and time.perf_counter() < t_end:
            chunk = max(1, len(units) // n)
            removed = False
            for start in range(0, len(units), chunk):
                cand = units[:start] + units[start + chunk:]
                if cand and ok(cand):
                    units = cand
                    n = max(n - 1, 2)
                    removed = True
                    break
            if not removed:
                if chunk == 1:
                    break
                n = min(len(units), n * 2)
    return join(units)


# =============================================================================== CLI
def _replay(files, group, stage) -> int:
    scratch = make_scratch()
    bad = 0
    try:
        for f in files:
            data = Path(f).read_bytes()
            res = run_one_isolated(group, data, stage, stage in ("all", "render"), scratch, 2.0)
            fail = res.get("failure")
            print(f"{f}: {res['outcome']}" + (f"  FAILURE {fail[0]}\n{fail[1]}" if fail else "")
                  + (f"  ({res['cpu']:.2f} s CPU)" if res.get("cpu") is not None else ""))
            bad += bool(fail)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    return 1 if bad else 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--count", type=int, default=1000, help="inputs (default 1000; 0 = until --time-limit)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--stage", choices=STAGES, default="all",
                    help="frontend; glsl (+GLSL 330/450); render (+render every compiling input); "
                         "all (+render one in --render-every)")
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--time-limit", type=float, default=None, help="stop starting inputs after SEC seconds")
    ap.add_argument("--timeout", type=float, default=2.0, help="per-input limit in seconds (default 2)")
    ap.add_argument("--render-every", type=int, default=50)
    ap.add_argument("--out", default=None, help="write minimised reproducers here")
    ap.add_argument("--no-shrink", action="store_true")
    ap.add_argument("--replay", nargs="+", metavar="FILE", help="run saved inputs and report")
    ap.add_argument("--group", default="gen", choices=("gen", "effects", "tests_in"),
                    help="for --replay: which scratch folder the input is compiled in")
    ap.add_argument("--quiet", action="store_true")
    a = ap.parse_args(argv)
    if a.replay:
        return _replay(a.replay, a.group, a.stage)
    count = a.count if a.count > 0 else None
    if count is None and a.time_limit is None:
        ap.error("--count 0 needs --time-limit")

    def progress(s, el):
        if not a.quiet:
            kinds = ", ".join(f"{k} {v}" for k, v in s.failures.most_common())
            print(f"  ... {s.count} inputs, {el:.0f} s, {s.count / el:.1f}/s, failures {s.failed}"
                  + (f" ({kinds})" if kinds else ""), file=sys.stderr, flush=True)
    s = run(count, a.seed, a.stage, a.jobs, a.time_limit, a.timeout, a.out, a.render_every,
            not a.no_shrink, progress)
    print(s.text(a.seed, a.stage, a.jobs))
    if s.examples and not a.out:
        for kind, (i, group, _data, detail) in sorted(s.examples.items()):
            print(f"\n--- {kind} (input {i}, group {group}) ---\n{str(detail)[-1500:]}")
    return 1 if s.failed else 0


if __name__ == "__main__":
    sys.exit(main())
