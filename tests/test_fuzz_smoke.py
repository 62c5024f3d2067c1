"""Fuzz smoke test: the harness (tools/fuzz.py) for a fixed seed and a fixed number of inputs --
6000 under CI=true (about 70 s on 2 cores), 1000 otherwise, `FXC_FUZZ_COUNT` overrides; a count,
not a time budget, so every run checks the same inputs -- must find nothing but the known bugs
listed in KNOWN_KINDS; the render regressions (tests/fuzz/render/*.fx, `// expect: CODE` or
`rendered`) end so when rendered with effects/ as include folder; and the saved
regression inputs (tests/fuzz/regressions/*.fx, first line `// expect: CODE[|CODE...]`, `output`
or `glsl:CODE` for a clean front end and a located GLSL backend error) each end in located
diagnostics or in output.  tests/fuzz/known/*.fx are reproducers of crashes in code
this suite does not own: strict xfails until they are fixed."""
from __future__ import annotations

import os
import sys
import time
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))
import fuzz  # noqa: E402

from conftest import gl_runtime  # noqa: E402
from fxc.effect.load import run_frontend  # noqa: E402

REGRESSIONS = sorted((ROOT / "tests" / "fuzz" / "regressions").glob("*.fx"))
RENDER = sorted((ROOT / "tests" / "fuzz" / "render").glob("*.fx"))
KNOWN = sorted((ROOT / "tests" / "fuzz" / "known").glob("*.fx"))  # none at present
SEED = 20240611
# Failure kinds of known bugs in code this suite does not own, each with a strict-xfail
# reproducer in tests/fuzz/known/: the campaign reports them but does not fail on them.
# Remove an entry when its reproducer starts passing.
# (The first campaign's five -- parser.py:_int_value, check.py:_e_Index, effect.py:state_value,
# effect.py:_flags, glsl.py FX3001 without a location -- are fixed; their reproducers are now
# regressions.)
KNOWN_KINDS: dict[str, str] = {}


def _count() -> int:
    env = os.environ.get("FXC_FUZZ_COUNT")
    if env:
        return int(env)
    return 6000 if os.environ.get("CI", "").lower() == "true" else 1000


def test_fuzz_campaign_finds_nothing():
    count = _count()
    jobs = max(1, min(2, os.cpu_count() or 1))
    s = fuzz.run(count=count, seed=SEED, stage="all", jobs=jobs, time_limit=None, out=None)
    report = s.text(SEED, "all", jobs)
    print(report)
    new = {k: v for k, v in s.examples.items() if k not in KNOWN_KINDS}
    details = "\n".join(f"--- {k} (input {v[0]}, group {v[1]}) ---\n{str(v[3])[-2000:]}"
                        for k, v in new.items())
    assert not new, report + "\n" + details
    assert s.count == count, report  # it really ran, all of it
    assert s.outcomes.get("glsl-ok", 0) + s.outcomes.get("rendered", 0) > 0, report


def test_known_kinds_have_reproducers():
    for kind, name in KNOWN_KINDS.items():
        assert (ROOT / "tests" / "fuzz" / "known" / name).is_file(), kind


def test_inputs_are_a_function_of_seed_and_index():
    c = fuzz.Corpus.load()
    assert [fuzz.make_input(7, i, c) for i in range(30)] == [fuzz.make_input(7, i, c) for i in range(30)]
    assert fuzz.make_input(7, 1, c) != fuzz.make_input(8, 1, c)


def test_generated_programs_mostly_compile():
    import random
    ok = sum(run_frontend("gen.fx", fuzz.Gen(random.Random(i)).program()).ok for i in range(40))
    assert ok >= 30


def _expect(path: Path) -> list[str]:
    first = path.read_bytes().split(b"\n", 1)[0].decode("latin-1")
    assert first.startswith("// expect: "), f"{path.name}: first line must be '// expect: CODE'"
    return first[len("// expect: "):].strip().split("|")


@pytest.mark.parametrize("path", REGRESSIONS, ids=[p.name for p in REGRESSIONS])
def test_regression_input(path):
    expect = _expect(path)
    data = path.read_bytes()
    t0 = time.process_time()
    res = fuzz.check_input(data, str(path), [], "glsl", False)
    assert time.process_time() - t0 < 10
    assert res["failure"] is None, res["failure"]
    r = run_frontend(str(path), root=str(path.parent))  # hostile input: confined, as check_input runs it
    errs = [d for d in r.diagnostics.items if d.severity == "error"]
    if expect == ["output"]:
        assert not errs and res["outcome"] == "glsl-ok", r.diagnostics.render()
    elif expect[0].startswith("glsl:"):
        from fxc.back.glsl import compile_effect
        from fxc.diagnostics import Diagnostics
        assert not errs and r.effect is not None, r.diagnostics.render()
        d = Diagnostics(r.effect.unit)
        compile_effect(r.effect, "glsl330", diagnostics=d)
        codes = [x.code for x in d.errors]
        assert expect[0][5:] in codes and all(x.loc is not None for x in d.errors), d.render()
    else:
        assert errs and all(d.loc is not None for d in errs), r.diagnostics.render()
        assert any(d.code in expect for d in errs), r.diagnostics.render()[:3000]


@pytest.mark.parametrize("path", [pytest.param(p, marks=pytest.mark.xfail(
    strict=True, reason=p.read_text(errors="replace").split("\n", 1)[0][3:])) for p in KNOWN],
    ids=[p.name for p in KNOWN])
def test_known_crash(path):
    res = fuzz.check_input(path.read_bytes(), str(path), [], "glsl", False)
    assert res["failure"] is None, res["failure"]


@pytest.mark.parametrize("path", RENDER, ids=[p.name for p in RENDER])
def test_render_regression(path):
    """Rendered at 8x8 through the runtime: the located runtime diagnostic it must give, or
    `rendered`, without hanging."""
    import fxc
    from fxc.diagnostics import FxError
    expect = _expect(path)[0].split()[0]
    rt = gl_runtime(size=(8, 8))
    try:
        e = fxc.load(str(path), include_dirs=[str(ROOT / "effects")])
        t0 = time.process_time()
        try:
            frame = rt.render(e)
            got = "rendered"
            assert not np.isnan(np.asarray(frame)).any()
        except FxError as x:
            errs = [d for d in x.diagnostics if d.severity == "error"]
            assert errs and all(d.loc is not None for d in errs), "\n".join(d.render() for d in x.diagnostics)
            got = errs[0].code
        cpu = time.process_time() - t0
    finally:
        rt.release()
    assert got == expect
    assert cpu < 10, cpu


def test_placeholder_textures_have_mips():
    """Missing textures get a checker with a full mip chain (as D3DX loads one): anisotropic
    reads of a mip-less minified texture cost llvmpipe 3.4 s per 8x8 frame (seed 7 input 18802)."""
    rt = gl_runtime(size=(8, 8))
    try:
        with rt.ctx:
            for kind in ("sampler2D", "sampler3D", "samplerCube"):
                t = rt.placeholder(kind)
                assert t.mips, kind
            # the chain really exists: level 1 of the 64x64 checker (8-texel squares) is 32x32,
            # still magenta and black squares
            lvl1 = np.frombuffer(rt.placeholder("sampler2D").tex.read(level=1), np.uint8).reshape(32, 32, 4)
            assert tuple(lvl1[0, 0]) == (255, 0, 255, 255) and tuple(lvl1[0, 4]) == (0, 0, 0, 255)
    finally:
        rt.release()
