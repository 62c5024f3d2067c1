"""The HLSL conformance suite: small pixel-shader cases of our own, each with the value D3D
computes (worked out by hand or in float64) or the error Microsoft's fxc reports.

Takes the case files `tests/in/hlsl/<topic>.hlsl` (valid HLSL: values, warnings) and
`tests/in/invalid/<topic>.hlsl` (HLSL fxc must reject); gives, per case and path, pass or fail
with the reason, and the README's conformance table.  `tests/test_hlsl_conformance.py` runs
every case on every path; this script prints the same results for people:

    python tools/conformance.py                 # every case, every path; failures and the table
    python tools/conformance.py -k round        # the cases whose topic/name contains "round"
    python tools/conformance.py --paths glsl    # one path (check, glsl, spirv, reference)
    python tools/conformance.py --readme        # rewrite the README's table from the case files
    python tools/conformance.py -j 1            # in this process (default: one worker process per CPU)

## A case file
Cases follow each other; a line `// ==== NAME` starts one, and `//` lines right after it are
its header (anything else ends the header):

    // ==== round_half_to_even
    // expect: 0, 2, -2, 2            the float4 `main` returns (fewer than four: those compared)
    // ulps: 1                        tolerance per component in float32 ulps (default 0: exact)
    // abs: 1e-6                      or an absolute tolerance (both given: either passes)
    // profile: ps_3_0                the pixel-shader profile (default ps_4_0)
    // fx_profile: fx_2_0             the effect profile (fxc.exe's /T; default none: `--fx-profile`)
    // warns: X3206                   warnings the front end must give (comma separated)
    // nowarns: X3571                 warnings it must not give
    // deviation: glsl: REASON        a path where the case is known to fail, and why (README)
    float4 main(float4 pos : SV_Position) : SV_Target { return round(float4(0.5, 1.5, -2.5, 2.5)); }

`expect:` takes numbers, `nan`, `inf`, `-inf`, and `bits 0x7f800001, ...` to compare the float32
bit patterns a shader returns (through `asfloat`).  An error case says
`// expect: error X3004 undeclared identifier` (the code, then text the message must contain).
The case's source is a plain pixel shader whose entry point is `main`; the runner adds a vertex
shader and a technique for its profile.  A case whose source holds a `technique` is a whole
effect file (its first technique renders).  Each path renders into a 1x1 RGBA32F target, so
`SV_Position` is (0.5, 0.5); uniforms with default values stay uniforms (nothing folds them),
the way to hide a value from the constant folder.

## Paths
- check: the front end (`fxc check`): no error for a valid case; for an error case, its code and
  message, at a line inside the case.
- glsl: the GL runtime (GLSL 330 core on the EGL context), the value within the case's ulps.
- spirv: the same through SPIR-V (glslang from our GLSL, GL_ARB_gl_spirv).
- reference: the float64 reference backend's value of the same frame, rounded to float32.
"""

from __future__ import annotations

import argparse
import math
import re
import struct
import sys
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DIRS = (ROOT / "tests" / "in" / "hlsl", ROOT / "tests" / "in" / "invalid")
PATHS = ("check", "glsl", "spirv", "reference")
RENDER_PATHS = ("glsl", "spirv", "reference")

_START = re.compile(r"^//\s*====\s*(\S+)\s*$")
_HEADER = re.compile(r"^//\s*(expect|ulps|abs|profile|fx_profile|warns|nowarns|deviation|technique)\s*:\s*(.*?)\s*$")


@dataclass
class Case:
    topic: str  # the file's stem
    kind: str  # "valid" (tests/in/hlsl) or "invalid" (tests/in/invalid)
    name: str
    path: Path
    line: int  # of the `// ====` line
    source: str  # the case's lines (header included: line numbers stay the file's)
    expect: list = field(default_factory=list)  # floats, or ints with `bits`
    bits: bool = False
    error: tuple[str, str] | None = None  # (code, message text)
    ulps: int = 0
    abs_tol: float = 0.0
    profile: str = "ps_4_0"
    fx_profile: str | None = None
    warns: list = field(default_factory=list)
    nowarns: list = field(default_factory=list)
    deviations: dict = field(default_factory=dict)  # path -> reason
    technique: str | None = None

    @property
    def id(self) -> str:
        return f"{self.kind}/{self.topic}/{self.name}"

    @property
    def paths(self) -> tuple[str, ...]:
        return ("check",) if self.error is not None else PATHS


class CaseFileError(ValueError):
    pass


def _number(tok: str) -> float:
    t = tok.strip().lower()
    if t in ("nan", "-nan"):
        return math.nan
    if t in ("inf", "+inf"):
        return math.inf
    if t == "-inf":
        return -math.inf
    return float(t)


def parse_file(path: Path, kind: str) -> list[Case]:
    lines = path.read_text(encoding="utf-8").splitlines()
    starts = [i for i, line in enumerate(lines) if _START.match(line)]
    cases = []
    for k, i in enumerate(starts):
        end = starts[k + 1] if k + 1 < len(starts) else len(lines)
        name = _START.match(lines[i]).group(1)
        case = Case(path.stem, kind, name, path, i + 1, "\n".join(lines[i:end]) + "\n")
        where = f"{path.relative_to(ROOT)}:{i + 1}: case {name}"
        j = i + 1
        while j < end and lines[j].startswith("//"):
            m = _HEADER.match(lines[j])
            j += 1
            if m is None:
                continue  # a comment: what the case is about
            key, value = m.groups()
            if key == "expect":
                if value.startswith("error "):
                    code, _, text = value[6:].strip().partition(" ")
                    case.error = (code, text.strip())
                elif value.startswith("bits "):
                    case.bits = True
                    case.expect = [int(t, 0) for t in value[5:].split(",")]
                else:
                    case.expect = [_number(t) for t in value.split(",")]
            elif key == "ulps":
                case.ulps = int(value)
            elif key == "abs":
                case.abs_tol = float(value)
            elif key == "profile":
                case.profile = value
            elif key == "fx_profile":
                case.fx_profile = value
            elif key in ("warns", "nowarns"):
                setattr(case, key, [w.strip() for w in value.split(",") if w.strip()])
            elif key == "technique":
                case.technique = value
            elif key == "deviation":
                p, _, reason = value.partition(":")
                if p.strip() not in PATHS or not reason.strip():
                    raise CaseFileError(f"{where}: deviation must be 'PATH: reason' (PATH one of {PATHS})")
                case.deviations[p.strip()] = reason.strip()
        if case.error is None and not case.expect:
            raise CaseFileError(f"{where}: no `// expect:` line")
        if kind == "invalid" and case.error is None:
            raise CaseFileError(f"{where}: a case in tests/in/invalid must expect an error")
        if not 1 <= len(case.expect or [0]) <= 4:
            raise CaseFileError(f"{where}: expect 1 to 4 components")
        cases.append(case)
    names = [c.name for c in cases]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise CaseFileError(f"{path.relative_to(ROOT)}: cases named twice: {', '.join(dup)}")
    return cases


def all_cases() -> list[Case]:
    out = []
    for d, kind in zip(DIRS, ("valid", "invalid")):
        for p in sorted(d.glob("*.hlsl")):
            out += parse_file(p, kind)
    return out


# ----------------------------------------------------------------------------- the effect
_SM3_WRAP = """
float4 FxcConformanceVS(float4 p : POSITION) : POSITION { return p; }
technique FxcConformance { pass P { VertexShader = compile vs_3_0 FxcConformanceVS();
    PixelShader = compile %s main(); } }
"""
_SM4_WRAP = """
float4 FxcConformanceVS(float4 p : POSITION) : SV_Position { return p; }
technique11 FxcConformance { pass P { SetVertexShader(CompileShader(vs_%s, FxcConformanceVS()));
    SetPixelShader(CompileShader(%s, main())); } }
"""


def is_effect(case: Case) -> bool:
    return re.search(r"^\s*technique(1[01])?\b", case.source, re.M) is not None


def effect_text(case: Case) -> str:
    """The case as an effect file, its lines where they are in the case file."""
    text = "\n" * (case.line - 1) + case.source
    if is_effect(case):
        return text
    prof = case.profile
    if prof.startswith(("ps_2", "ps_3")):
        return text + _SM3_WRAP % prof
    model = prof[3:]  # "4_0", "5_0", "4_0_level_9_3"
    return text + _SM4_WRAP % ("4_0" if model.startswith("4_0_level") else model, prof)


def technique_of(case: Case) -> str:
    if case.technique:
        return case.technique
    if is_effect(case):
        m = re.search(r"^\s*technique(?:1[01])?\s+(\w+)", case.source, re.M)
        return m.group(1) if m else None
    return "FxcConformance"


# ----------------------------------------------------------------------------- comparing
def _ordered(x: float) -> int:
    """float32 bits as an integer that orders like the number (-0 and +0 both 0)."""
    (b,) = struct.unpack("<i", struct.pack("<f", x))
    return b if b >= 0 else -(b & 0x7FFFFFFF)


def f32_bits(x: float) -> int:
    return struct.unpack("<I", struct.pack("<f", x))[0]


def compare(case: Case, got) -> str | None:
    """None when `got` (four float32 values) is the case's expectation; else why not."""
    got = [float(v) for v in got]
    bad = []
    for i, want in enumerate(case.expect):
        g = got[i]
        if case.bits:
            if f32_bits(g) != want:
                bad.append(f"[{i}] 0x{f32_bits(g):08x} != 0x{want:08x}")
            continue
        if math.isnan(want) or math.isnan(g):
            if not (math.isnan(want) and math.isnan(g)):
                bad.append(f"[{i}] {g!r} != {want!r}")
            continue
        if math.isinf(want) or math.isinf(g):
            if g != want:
                bad.append(f"[{i}] {g!r} != {want!r}")
            continue
        w32 = struct.unpack("<f", struct.pack("<f", want))[0]
        ulps = abs(_ordered(g) - _ordered(w32))
        if ulps <= case.ulps or abs(g - want) <= case.abs_tol:
            continue
        bad.append(f"[{i}] {g!r} != {want!r} ({ulps} ulps)")
    if not bad:
        return None
    return f"got ({', '.join(repr(v) for v in got)}): " + "; ".join(bad)


# ----------------------------------------------------------------------------- running
def front_end(case: Case):
    from fxc.effect.load import run_frontend

    return run_frontend(str(case.path.relative_to(ROOT)), text=effect_text(case), fx_profile=case.fx_profile)


def check(case: Case) -> str | None:
    """The front end's verdict on the case: None if it is what the case says."""
    r = front_end(case)
    items = r.diagnostics.sorted()
    errors = [d for d in items if d.severity == "error"]
    if case.error is not None:
        code, text = case.error
        first, last = case.line, case.line + case.source.count("\n")
        for d in errors:
            line = d.loc.line_col[0] if d.loc is not None else None
            if d.code == code and text in d.message and line is not None and first <= line <= last:
                return None
        shown = "; ".join(d.render(caret=False) for d in errors) or "no error"
        return f"expected error {code} '{text}' in lines {first}-{last}, got: {shown}"
    if errors or r.effect is None:
        return "; ".join(d.render(caret=False) for d in errors) or "no effect"
    codes = {d.code for d in items if d.severity == "warning"}
    missing = [w for w in case.warns if w not in codes]
    if missing:
        return f"expected warning {', '.join(missing)}; got {sorted(codes) or 'none'}"
    unwanted = [w for w in case.nowarns if w in codes]
    if unwanted:
        return f"expected no warning {', '.join(unwanted)}; got {sorted(codes)}"
    return None


class Renderer:
    """One EGL context and one 1x1 RGBA32F Runtime per backend, released explicitly."""

    def __init__(self) -> None:
        import moderngl

        from fxc.runtime.runtime import Runtime

        self.ctx = moderngl.create_standalone_context(backend="egl")
        self.rts = {
            "glsl": Runtime(size=(1, 1), ctx=self.ctx, format="rgba32f"),
            "spirv": Runtime(size=(1, 1), ctx=self.ctx, format="rgba32f", backend="spirv"),
        }

    def value(self, case: Case, path: str):
        """The four float32 components the case's shader gives on `path`."""
        import numpy as np

        r = front_end(case)
        if r.effect is None or r.diagnostics.has_errors:
            raise RuntimeError(r.diagnostics.render())
        rt = self.rts["glsl" if path == "reference" else path]
        try:
            frame = rt.render(r.effect, technique_of(case), mesh="quad", reference=path == "reference")
            if path == "reference":
                img = np.asarray(frame.reference.image, np.float64).astype(np.float32)
            else:
                img = np.asarray(frame, np.float32)
        finally:
            rt.release_effect(r.effect)
        return [float(v) for v in img.reshape(-1, 4)[0]]

    def run(self, case: Case, path: str) -> str | None:
        """None if the case holds on `path`; else what went wrong."""
        from fxc.diagnostics import FxError

        if path == "check":
            return check(case)
        problem = check(case)
        if problem is not None:
            return f"front end: {problem}"
        try:
            got = self.value(case, path)
        except FxError as exc:
            return "; ".join(d.render(caret=False) for d in exc.diagnostics)
        except RuntimeError as exc:
            return str(exc)
        return compare(case, got)

    def release(self) -> None:
        for rt in self.rts.values():
            rt.release()
        self.ctx.release()


# ----------------------------------------------------------------------------- the table
TABLE_START = "<!-- conformance table: tools/conformance.py --readme -->"
TABLE_END = "<!-- end of the conformance table -->"


def table(cases: list[Case]) -> str:
    """The README's table from the case files: every case passes on every path but the
    deviations its file declares (tests/test_hlsl_conformance.py holds both to that)."""
    topics: dict = {}
    for c in cases:
        topics.setdefault((c.kind, c.topic), []).append(c)
    rows = ["| topic | cases | check | GL (GLSL) | GL (SPIR-V) | float64 reference |", "|---|---|---|---|---|---|"]
    total = {p: [0, 0] for p in PATHS}
    for (kind, topic), cs in sorted(topics.items()):
        cells = []
        for p in PATHS:
            run = [c for c in cs if p in c.paths]
            ok = [c for c in run if p not in c.deviations]
            total[p][0] += len(ok)
            total[p][1] += len(run)
            cells.append(f"{len(ok)}/{len(run)}" if run else "-")
        where = "tests/in/hlsl" if kind == "valid" else "tests/in/invalid"
        rows.append(f"| `{where}/{topic}.hlsl` | {len(cs)} | " + " | ".join(cells) + " |")
    rows.append(
        f"| **all** | **{len(cases)}** | " + " | ".join(f"**{a}/{b}**" for a, b in (total[p] for p in PATHS)) + " |"
    )
    devs = [(c, p, r) for c in cases for p, r in sorted(c.deviations.items())]
    out = "\n".join(rows) + "\n"
    loose = [c for c in cases if c.error is None and (c.ulps or c.abs_tol)]
    exact = sum(1 for c in cases if c.error is None) - len(loose)
    out += (
        f"\nTolerances: {exact} valid cases compare exactly (0 ulps, bit patterns where they say `bits`); "
        f"the {len(loose)} others, with what each computes:\n\n| case | tolerance | what |\n|---|---|---|\n"
    )
    for c in sorted(loose, key=lambda c: (c.topic, c.name)):
        tol = f"{c.ulps} ulp{'s' if c.ulps != 1 else ''}" if c.ulps else f"abs {c.abs_tol:g}"
        if c.ulps and c.abs_tol:
            tol += f" or abs {c.abs_tol:g}"
        out += f"| `{c.topic}/{c.name}` | {tol} | {_summary(c)} |\n"
    if devs:
        out += "\nKnown deviations (the case fails on that path; the test expects it to):\n\n"
        for c, p, r in devs:
            out += f"- `{c.topic}/{c.name}` on {p}: {r}\n"
    return out


def _summary(case: Case) -> str:
    """The first sentence of the case's comment (the lines between `// ====` and its headers),
    or its return statement when it has no comment."""
    words, code = [], []
    for line in case.source.splitlines()[1:]:
        if line.startswith("//"):
            if not _HEADER.match(line):
                words.append(line[2:].strip())
        else:
            code.append(line.strip())
    text = " ".join(words)
    cut = re.search(r"\.(\s|$)", text)
    text = text[: cut.start()] if cut else text
    if not text:
        ret = next((line for line in code if "return " in line), "")
        text = f"`{ret[ret.index('return ') + 7 :].rstrip(';} ')}`" if ret else ""
    return text.replace("|", "\\|")


# ----------------------------------------------------------------------------- the pool's jobs
_renderer: Renderer | None = None  # this process's (a worker's), made by its first render
_cases: dict = {}  # id -> Case, this process's


def release_renderer() -> None:
    global _renderer
    if _renderer is not None:
        r, _renderer = _renderer, None
        r.release()


def run_case(job: tuple[str, tuple[str, ...]]) -> list[tuple[str, str | None]]:
    """[(path, None or what went wrong)] of one case (by id) on `paths`, in a worker process
    (fxc.app.pool) or in this one; the case files are read once per process."""
    global _renderer
    case_id, paths = job
    if not _cases:
        _cases.update((c.id, c) for c in all_cases())
    c = _cases[case_id]
    out = []
    for p in paths:
        if p not in c.paths:
            continue
        if p == "check":
            out.append((p, check(c)))
            continue
        if _renderer is None:
            from multiprocessing import util

            _renderer = Renderer()
            util.Finalize(_renderer, release_renderer, exitpriority=10)  # (a worker ends with os._exit)
        out.append((p, _renderer.run(c, p)))
    return out


def readme_with_table(readme: str, cases: list[Case]) -> str:
    start, end = readme.index(TABLE_START), readme.index(TABLE_END)
    return readme[: start + len(TABLE_START)] + "\n\n" + table(cases) + "\n" + readme[end:]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("-k", default="", help="only cases whose id (kind/topic/name) contains this")
    ap.add_argument("--paths", default=",".join(PATHS), help="comma-separated paths (default all)")
    ap.add_argument("--readme", action="store_true", help="rewrite the README's conformance table")
    ap.add_argument(
        "-j",
        "--jobs",
        type=int,
        default=None,
        metavar="N",
        help="cases on N worker processes, each with its own EGL context (default: the CPU count; "
        "1: in this process); the output is the same either way",
    )
    args = ap.parse_args(argv)
    sys.path.insert(0, str(ROOT))
    cases = all_cases()
    if args.readme:
        p = ROOT / "README.md"
        p.write_text(readme_with_table(p.read_text(encoding="utf-8"), cases), encoding="utf-8")
        print(f"README.md: conformance table of {len(cases)} cases")
        return 0
    paths = [p for p in args.paths.split(",") if p]
    chosen = [c for c in cases if args.k in c.id]
    from fxc.app.pool import run_pool

    counts: dict = {}
    unexpected = 0
    results = run_pool(run_case, [(c.id, tuple(paths)) for c in chosen], args.jobs, preload=("fxc.effect.load",))
    try:
        for c, ((_, _), found) in zip(chosen, results):
            if isinstance(found, BaseException):  # (a worker that died: every path of the case fails)
                found = [(p, f"{type(found).__name__}: {found}") for p in paths if p in c.paths]
            for p, why in found:
                n = counts.setdefault((c.kind, c.topic, p), [0, 0])
                n[1] += 1
                if why is None:
                    n[0] += 1
                    if p in c.deviations:
                        unexpected += 1
                        print(f"PASS (declared a deviation) {c.id} [{p}]")
                else:
                    if p not in c.deviations:
                        unexpected += 1
                    tag = "deviation" if p in c.deviations else "FAIL"
                    print(f"{tag} {c.id} [{p}] ({c.path.relative_to(ROOT)}:{c.line}): {why}")
    finally:
        results.close()
        release_renderer()
    for (kind, topic, p), (ok, n) in sorted(counts.items()):
        print(f"{kind}/{topic:24s} {p:10s} {ok}/{n}")
    print(f"{len(chosen)} cases; {unexpected} results differ from the case files")
    return 1 if unexpected else 0


if __name__ == "__main__":
    sys.exit(main())
