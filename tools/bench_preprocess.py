"""Benchmark fxc.front.preprocess against pcpp on generated effect files.

Takes: nothing (optional `--lines N ...`).  Gives: a table of best-of-3 times and lines/s for
effect-like files of 10k and 100k lines (globals with annotations, structs, functions using a
few macros, comments, #if blocks and an include), for `fxc.front.preprocess.preprocess` and, when it
is importable, `pcpp.Preprocessor`; then what each produced on a few tricky cases.  Everything
is generated in a temporary folder that is removed afterwards.

Run:  python tools/bench_preprocess.py
"""
from __future__ import annotations

import argparse
import io
import os
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))

from fxc.diagnostics import Diagnostics  # noqa: E402
from fxc.front.preprocess import preprocess  # noqa: E402

try:
    import pcpp  # type: ignore
except ImportError:  # pragma: no cover - optional
    pcpp = None

HEADER = """// generated effect for benchmarking the preprocessor
#define PI 3.14159265
#define SATURATE(x) clamp((x), 0.0, 1.0)
#define LERP3(a, b, t) lerp((a), (b), SATURATE(t))
#define DECLARE_TEX(Tex, Samp) texture Tex < string ResourceName = "tex.dds"; >; \\
    sampler2D Samp = sampler_state { texture = <Tex>; AddressU = Wrap; };
#define QUALITY 2
#include "common.fxh"
"""

COMMON = """#ifndef COMMON_FXH
#define COMMON_FXH
float4x4 WorldViewProj : WORLDVIEWPROJECTION;
#endif
"""


def block(i: int) -> str:
    """About 25 lines of effect-like code."""
    return f"""
/* block {i}: a light and a shading function
   with a two-line comment */
float3 LightDir{i} : DIRECTION < string UIName = "Light {i}"; > = {{0.5, -1.0, 0.25}};
float Strength{i} = {i % 7}.5; // strength of light {i}
struct VSOut{i} {{
    float4 pos : POSITION;
    float2 uv : TEXCOORD0;
    float3 normal : TEXCOORD1;
}};
DECLARE_TEX(Tex{i}, Samp{i})
float4 shade{i}(VSOut{i} v) : COLOR {{
    float3 n = normalize(v.normal);
    float d = SATURATE(dot(n, -LightDir{i}));
    float4 c = tex2D(Samp{i}, v.uv);
#if QUALITY > 1
    c.rgb = LERP3(c.rgb, c.rgb * d, Strength{i});
#else
    c.rgb *= d;
#endif
    float angle = PI * 0.5 * v.uv.x;
    c.a = sin(angle) * 0.5 + 0.5;
    return c;
}}
"""


def make(lines: int) -> str:
    parts = [HEADER]
    n = HEADER.count("\n")
    i = 0
    while n < lines:
        b = block(i)
        parts.append(b)
        n += b.count("\n")
        i += 1
    return "".join(parts)


def best_of(fn, k=3):
    """Best wall-clock and best CPU seconds of k runs (CPU time is steadier on a busy box)."""
    wall = cpu = None
    for _ in range(k):
        w0, c0 = time.perf_counter(), time.process_time()
        fn()
        w, c = time.perf_counter() - w0, time.process_time() - c0
        wall = w if wall is None else min(wall, w)
        cpu = c if cpu is None else min(cpu, c)
    return wall, cpu


def run_ours(path, text):
    d = Diagnostics()
    u = preprocess(path, text, diagnostics=d)
    return u, d


def run_pcpp(path, text, include_dirs=()):
    p = pcpp.Preprocessor()
    p.line_directive = None
    for inc in include_dirs:
        p.add_path(inc)
    p.add_path(os.path.dirname(path))
    p.parse(text, path)
    out = io.StringIO()
    p.write(out)
    return out.getvalue()


def bench(tmp: str, sizes: list[int]) -> None:
    with open(os.path.join(tmp, "common.fxh"), "w") as f:
        f.write(COMMON)
    rows = []
    for lines in sizes:
        text = make(lines)
        nlines = text.count("\n")
        path = os.path.join(tmp, f"gen{lines}.fx")
        u, d = run_ours(path, text)
        assert not d.has_errors, d.render()
        ours = best_of(lambda path=path, text=text: run_ours(path, text))
        rows.append(("fxc.front.preprocess", nlines, ours, len(u.source_map.segments)))
        if pcpp is not None:
            theirs = best_of(lambda path=path, text=text: run_pcpp(path, text), k=1 if lines > 20000 else 3)
            rows.append(("pcpp", nlines, theirs, None))
    print(f"{'preprocessor':<16}{'lines':>9}{'wall s':>9}{'cpu s':>9}{'lines/s (cpu)':>15}"
          f"{'map segments':>14}")
    for name, nlines, (wall, cpu), segs in rows:
        print(f"{name:<16}{nlines:>9}{wall:>9.3f}{cpu:>9.3f}{nlines / cpu:>15,.0f}"
              f"{segs if segs is not None else '-':>14}")
    if pcpp is not None:
        print("(pcpp: best of 1 for the largest size -- it is slow)")


TRICKY = {
    "location through a macro": (
        "#define SHADE(c) saturate(c * k)\nfloat4 f() {\n    return SHADE(color);\n}\n"),
    "backslash include name": "#include <inc\\\\Quad.fxh>\nfloat after;\n",
    "case-mismatched include": "#include \"INC/quad.FXH\"\n",
    "FX Composer stringify": (
        "#define TEX(N, Fmt) texture N < string Format = #Fmt; >;\nTEX(Scene, A8R8G8B8)\n"),
    "painted blue": "#define f(x) x f\n#define g f\ng(1)(2)\n",
    "#if division by zero": "#if 1/0\nyes\n#else\nno\n#endif\n",
}


if pcpp is not None:
    class _QuietPcpp(pcpp.Preprocessor):
        """pcpp that collects its error messages instead of printing them."""

        def __init__(self):
            super().__init__()
            self.messages: list[str] = []

        def on_error(self, file, line, msg):
            self.messages.append(f"{file}:{line}: {msg}")


def tricky(tmp: str) -> None:
    os.makedirs(os.path.join(tmp, "inc"), exist_ok=True)
    with open(os.path.join(tmp, "inc", "Quad.fxh"), "w") as f:
        f.write("float quad;\n")
    print("\nTricky cases (output with blank lines squeezed; diagnostics after '!!')")
    for title, src in TRICKY.items():
        path = os.path.join(tmp, "tricky.fx")
        u, d = run_ours(path, src)
        print(f"\n== {title}")
        print("  source: " + " | ".join(src.strip().splitlines()))
        ours = " | ".join(x.strip() for x in u.text.splitlines() if x.strip())
        print(f"  fxc   : {ours}")
        for diag in d.items:
            print(f"      !! {diag.headline().replace(tmp, '<tmp>')}")
        if title == "location through a macro":
            i = u.text.index("color")
            j = u.text.index("saturate")
            for what, off in (("color", i), ("saturate", j)):
                loc = u.source_map.resolve(off)
                line, col = loc.line_col
                exps = ", ".join(e.macro for e in loc.expansions) or "-"
                print(f"  fxc   : '{what}' maps to line {line} col {col}, expansions: {exps}")
        if pcpp is not None:
            try:
                p = _QuietPcpp()
                p.add_path(tmp)
                p.parse(src, path)
                out = io.StringIO()
                p.write(out)
                text = out.getvalue()
                squeezed = " | ".join(x.strip() for x in text.splitlines() if x.strip())
                print(f"  pcpp  : {squeezed.replace(tmp, '<tmp>')}")
                for msg in p.messages:
                    print(f"      !! {msg.replace(tmp, '<tmp>')}")
                if title == "location through a macro":
                    print("  pcpp  : no per-token map: only '#line' directives in its output")
            except Exception as e:  # pcpp may raise on inputs it does not handle
                print(f"  pcpp  : raised {type(e).__name__}: {e}")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--lines", type=int, nargs="*", default=[10_000, 100_000])
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory(prefix="fxc-bench-") as tmp:
        bench(tmp, args.lines)
        tricky(tmp)
    return 0


if __name__ == "__main__":
    sys.exit(main())
