#!/usr/bin/env python3
"""Front-end benchmark: preprocess + parse + check (+ effect model) time and lines per second,
for the largest shipped effect and for generated effects of 10k and 100k lines.

    python tools/bench_frontend.py [--sizes 10000,100000] [--repeat 3]

Generated files are built in memory and never written to disk.  Each figure is the best of
`--repeat` runs in one process (the parser is set up once before timing and reported
separately).
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def generate(lines: int) -> str:
    """A valid effect of about `lines` lines: globals, a struct, many small functions that
    call each other and use macros, and one technique."""
    head = [
        "// generated benchmark effect",
        "#define SCALE(x) ((x) * 0.5)",
        "#define MIXV(a, b) lerp(a, b, 0.25)",
        "float4x4 gWVP : WorldViewProjection;",
        "float4 gTint < string UIName = \"Tint\"; > = {1, 1, 1, 1};",
        "texture gTex < string ResourceName = \"x.png\"; >;",
        "sampler2D gSamp = sampler_state { Texture = <gTex>; MinFilter = Linear; MagFilter = Linear; };",
        "struct VSOut { float4 pos : POSITION; float2 uv : TEXCOORD0; float3 n : TEXCOORD1; };",
    ]
    body = []
    i = 0
    while len(head) + len(body) < lines - 30:
        prev = f"f{i - 1}(v, t * 0.5)" if i else "v"
        body += [
            f"/* function {i} */",
            f"float3 f{i}(float3 v, float t)",
            "{",
            f"    float3 a = SCALE(v) + float3(t, {i % 7}.0, 1.0);",
            "    float3 b = normalize(a + 0.001);",
            "    if (dot(a, b) > 0.5)",
            "        a = MIXV(a, b);",
            "    for (int k = 0; k < 4; ++k) { a += b * (float)k; }",
            f"    return saturate(a * gTint.rgb) + {prev} * 0.0;" if i % 50 else "    return saturate(a * gTint.rgb);",
            "}",
        ]
        i += 1
    last = i - 1
    tail = [
        "VSOut VS(float4 p : POSITION, float2 uv : TEXCOORD0, float3 n : NORMAL)",
        "{",
        "    VSOut o; o.pos = mul(p, gWVP); o.uv = uv; o.n = n; return o;",
        "}",
        "float4 PS(VSOut i) : COLOR0",
        "{",
        f"    float3 c = f{last}(i.n, 1.0) + tex2D(gSamp, i.uv).rgb;",
        "    return float4(c, 1);",
        "}",
        "technique Main { pass p0 { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_3_0 PS(); } }",
    ]
    return "\n".join(head + body + tail) + "\n"


def time_stages(text: str, path: str, repeat: int) -> dict:
    import gc

    from fxc.diagnostics import Diagnostics
    from fxc.effect.model import build_effect
    from fxc.front.preprocess import preprocess
    from fxc.front.syntax.parser import parse
    from fxc.sema.check import check
    best = {}
    for _ in range(repeat):
        gc.collect()
        gc.disable()  # as fxc.effect.load.run_frontend does
        d = Diagnostics()
        t0 = time.perf_counter()
        unit = preprocess(path, text, diagnostics=d)
        d.unit = unit
        t1 = time.perf_counter()
        tu = parse(unit, d)
        t2 = time.perf_counter()
        prog = check(tu, d, unit.pragmas)
        t3 = time.perf_counter()
        build_effect(prog, d, path, unit)
        t4 = time.perf_counter()
        gc.enable()
        if d.has_errors:
            raise SystemExit("benchmark input has errors:\n" + d.render()[:2000])
        for k, v in (("preprocess", t1 - t0), ("parse", t2 - t1), ("check", t3 - t2), ("effect", t4 - t3),
                     ("total", t4 - t0)):
            best[k] = min(best.get(k, 1e9), v)
    return best


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--sizes", default="10000,100000")
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()

    t0 = time.perf_counter()
    from fxc.front.syntax import parser as P
    P.get_parser() if hasattr(P, "get_parser") else P.parse_text("float x;")
    build = time.perf_counter() - t0
    print(f"# fxc front-end benchmark (python {sys.version.split()[0]})")
    print(f"parser construction (import + tables): {build * 1000:.0f} ms\n")

    cases = []
    shipped = sorted((ROOT / "effects").glob("*.fx"), key=lambda p: p.stat().st_size)
    if shipped:
        big = shipped[-1]
        cases.append((f"effects/{big.name}", big.read_text(), str(big)))
    for n in (int(s) for s in args.sizes.split(",") if s):
        cases.append((f"generated {n // 1000}k lines", generate(n), f"<generated-{n}>"))

    print("| input | lines | preprocess ms | parse ms | check ms | effect ms | total ms | lines/s |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    for name, text, path in cases:
        r = time_stages(text, path, args.repeat)
        n = text.count("\n")
        print(f"| {name} | {n} | {r['preprocess'] * 1e3:.1f} | {r['parse'] * 1e3:.1f} | {r['check'] * 1e3:.1f} "
              f"| {r['effect'] * 1e3:.1f} | {r['total'] * 1e3:.1f} | {n / r['total']:,.0f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
