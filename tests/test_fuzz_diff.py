"""The differential fuzzer (tools/fuzz_diff.py): random well-typed HLSL cases rendered through
the GLSL path, the SPIR-V path and the float64 reference, each against the tool's own float64
evaluation within its stated error bound.

* a fixed 300-case run (seed 20, five batches of 64 cases) must find nothing;
* every saved reduction in tests/in/fuzz/*.fx (a past disagreement, fixed) renders its expected
  values through all three backends;
* the comparison is not vacuous: a planted error of a few float32 ulps in one pixel is found,
  the evaluator's bounds mark the lanes where float32 rounding may flip a discontinuity, and
  generation is a pure function of (seed, index).
"""

from __future__ import annotations

import sys

import numpy as np
import pytest

from conftest import ROOT, gl_runtime, require_tool

sys.path.insert(0, str(ROOT / "tools"))
import fuzz_diff as fd  # noqa: E402

SAVED = sorted((ROOT / "tests" / "in" / "fuzz").glob("*.fx"))
SEED, COUNT = 20, 300


@pytest.fixture(scope="module")
def renderers():
    require_tool("glslangValidator")
    require_tool("spirv-val")
    gl_runtime(size=(4, 4)).release()  # fails under CI, skips locally, without an EGL context
    rs = fd.Renderers()
    yield rs
    rs.release()


def test_fixed_campaign_finds_nothing(renderers):
    s = fd.run(COUNT, SEED, reduce=False, renderers=renderers)
    assert s.cases == COUNT
    assert not s.findings, s.text()
    # most lanes are defined and stable, so the run compares something
    assert s.compared > 0.6 * s.lanes, s.text()


@pytest.mark.parametrize("path", SAVED, ids=[p.stem for p in SAVED])
def test_saved_case(renderers, path):
    assert fd.check_saved(renderers, path) == []


def test_saved_cases_exist():
    assert len(SAVED) >= 2


def test_planted_error_is_found(renderers):
    """A batch rendered for real, then one GL pixel moved by a few float32 ulps (4x the
    tolerance of a lane whose tolerance is under 16 ulps): the comparison names that case, lane
    and backend, and nothing else."""
    cases = [fd.make_case(SEED, i) for i in range(16)]
    imgs = renderers.render(cases)
    assert all(not fd.compare(c, imgs, k) for k, c in enumerate(cases))
    picked = None
    for k, c in enumerate(cases):
        val, err, bad = fd.evaluate(c)
        ok = np.flatnonzero(~(bad[0] | bad[1]))
        tol = fd.GL_SAFETY * (err[0] + err[1]) + fd.GL_ATOL
        lanes = [i for i in ok if abs(val[i, 0]) > 1e-3 and tol[i, 0] < 16 * 2.0**-23 * abs(val[i, 0])]
        if lanes:
            picked = k, c, lanes[0]
            break
    assert picked is not None, "no lane with a tight bound in 16 cases"
    k, c, i = picked
    bad_gl = imgs["glsl"].copy()
    val, err, _ = fd.evaluate(c)
    tol = fd.GL_SAFETY * (err[0] + err[1]) + fd.GL_ATOL
    bad_gl[i, k, 0] = val[i, 0] + 4 * tol[i, 0]
    found = fd.compare(c, dict(imgs, glsl=bad_gl), k)
    assert [(f.kind, f.lane) for f in found] == [("glsl", i)]


def test_unstable_lanes_are_not_compared():
    """floor() of a value whose float32 error interval holds an integer is undefined for the
    comparison; an exact integer input is not."""
    x = np.zeros((fd.LANES, 4), np.float32)
    y = np.zeros((fd.LANES, 4), np.float32)
    x[:, 0] = [1.0, 1.0, 0.5, 2.0, 3.0, -1.0, 0.25, 7.0]
    y[:, 0] = [3.0, 1e-9, 0.5, 2.0, 3.0, -1.0, 0.25, 7.0]
    third = fd.E("bin", fd.F, [fd.E("in", fd.F, data=("x", "x")), fd.E("in", fd.F, data=("y", "x"))], "/")
    # floor((x / y) * y): exactly x in float64; float32 rounding may land just below
    e = fd.E("call", fd.F, [fd.E("bin", fd.F, [third, fd.E("in", fd.F, data=("y", "x"))], "*")], "floor")
    case = fd.Case([], e, x, y)
    val, err, bad = fd.evaluate(case)
    assert bad[0, 0] and not bad[0, 2]  # 1/3*3 may round below 1; 0.5/0.5*0.5 is exact
    assert val[2, 0] == 0.0 and val[3, 0] == 2.0


def test_generation_is_reproducible():
    a = fd.case_function(fd.make_case(7, 123), "f")
    b = fd.case_function(fd.make_case(7, 123), "f")
    assert a == b and a != fd.case_function(fd.make_case(7, 124), "f")


def test_generator_covers_the_families():
    """The 300 cases of the suite's run use every operation family the docstring promises."""
    seen = set()

    def walk(e):
        seen.add(e.data if e.op == "call" else e.op)
        if e.op == "bin":
            seen.add(e.data)
        for a in e.args:
            walk(a)

    stmts = set()
    for i in range(COUNT):
        c = fd.make_case(SEED, i)
        for p in fd._expr_roots(c):
            walk(fd._get(c, p))
        for lp in fd._stmt_lists(c.stmts, ("stmts",)):
            stmts |= {type(s).__name__ for s in fd._get(c, lp)}
    want = {
        "mul",
        "transpose",
        "determinant",
        "lerp",
        "smoothstep",
        "fmod",
        "frac",
        "pow",
        "sin",
        "normalize",
        "cross",
        "sel",
        "swz",
        "cast",
        "mrow",
        "melem",
        "ctor",
        "cmp",
        "logic",
        "%",
        "/",
        "round",
        "atan2",
        "sign",
        "any",
    }
    assert want <= seen, want - seen
    assert {"Decl", "Assign", "If", "For", "Break"} <= stmts
