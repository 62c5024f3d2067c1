"""Bounded Script work (issue 20, item 5): a frame's passes are counted from its Scripts' loops
before anything runs (fxc.runtime.script.frame_cost) and a frame over the limit is FX4012, located
at the loop nest, with the loop structure in the message; the default is 100,000
(Runtime(max_passes_per_frame=), fxc render --max-passes).  Passes a count could not foresee (a
scene effect drawn at ScriptExternal) are counted as they run.  `render(timeout=)` /
`fxc render --timeout` stop at the first pass boundary after the time limit (FX4013, exit 1).

Bounds on time are the subprocess timeouts: the old code ran these Scripts for ever."""
from __future__ import annotations

import os
import subprocess
import sys

import numpy as np
import pytest

import fxc
from conftest import ROOT, gl_runtime
from fxc.diagnostics import FxError
from fxc.runtime.script import MAX_PASSES_PER_FRAME, frame_cost

TIMEOUT = 60  # seconds, for a loaded machine; the old code never finished these renders


def effect(tech_script, pass_script="Draw=Buffer;", extra=""):
    """A post-process effect whose technique runs `tech_script`; pass Add adds a tiny value."""
    ps = f'< string Script = "{pass_script}"; >' if pass_script is not None else ""
    return f"""
float Script : STANDARDSGLOBAL < string ScriptClass = "scene"; string ScriptOrder = "postprocess";
    string ScriptOutput = "color"; string Script = "Technique=Main;"; > = 0.8;
float4 Zero4 = {{0, 0, 0, 0}};
int Count = 3;
float I = 0;
{extra}
struct VO {{ float4 Pos : POSITION; float2 UV : TEXCOORD0; }};
VO QuadVS(float3 p : POSITION, float2 uv : TEXCOORD0) {{ VO o; o.Pos = float4(p, 1); o.UV = uv; return o; }}
float4 Acc() : COLOR0 {{ return float4(1, 1, 1, 1) / 1048576.0; }}
technique Main < string Script = "ClearSetColor=Zero4; Clear=Color; {tech_script}"; > {{
  pass Add {ps} {{ VertexShader = compile vs_3_0 QuadVS(); PixelShader = compile ps_3_0 Acc();
    ZEnable = false; CullMode = None; AlphaBlendEnable = true; SrcBlend = One; DestBlend = One; }}
}}
"""


def nest(counts, body="Pass=Add; "):
    return "".join(f"LoopByCount={n}; " for n in counts) + body + "LoopEnd=; " * len(counts)


def cost(src, values=None):
    eff = fxc.load(None, text=src)
    tech = eff.technique("Main")
    vals = {"Count": np.array([3.0]), "I": np.array([0.0])}
    vals.update({k: np.array([float(v)]) for k, v in (values or {}).items()})
    return frame_cost(tech, {p.name: p for p in tech.passes}, vals)


def fxc_cli(*args, timeout=TIMEOUT):
    env = dict(os.environ)
    env.pop("FXC_DEBUG", None)
    return subprocess.run([sys.executable, "-m", "fxc", *map(str, args)], capture_output=True, text=True,
                          cwd=ROOT, env=env, timeout=timeout)


def needs_gl():
    gl_runtime(size=(4, 4)).release()  # skip locally, fail under CI, without a GL context


# -- counting before running (no GL) -----------------------------------------------------------
def test_nested_loops_multiply_and_the_message_shows_the_structure():
    c = cost(effect(nest([50, 50, 50, 50])))
    assert c.passes == 6_250_000 and c.loops == [50, 50, 50, 50]
    assert c.message(100_000) == ("LoopByCount 50 x 50 x 50 x 50 = 6,250,000 passes > limit 100,000 "
                                  "(Runtime(max_passes_per_frame=), fxc render --max-passes)")
    assert c.outer.name == "LoopByCount" and c.outer.span is not None


def test_a_5000_deep_nest_is_counted_without_recursion():
    c = cost(effect(nest([2] * 5000)))
    assert c.passes == 2 ** 5000
    assert c.message(100_000).startswith("LoopByCount 2 x 2 x 2 x ... (5,000 nested loops) = about 10^1505 passes")


@pytest.mark.parametrize("script, passes", [
    ("Pass=Add; Pass=Add;", 2),
    (nest([3]) + "Pass=Add;", 4),
    (nest(["Count"]), 3),  # a parameter's value
    (nest([0]) + "Pass=Add;", 1),  # a zero count skips its body
    (nest([5], "LoopGetIndex=I; " + nest(["I"])), 5 * 4),  # an index parameter: at most count - 1
    (nest([7], "ClearSetColor=Zero4; Clear=Color; "), 7),  # iterations that draw nothing count
    ("LoopByCount=9; Pass=Add;", 1),  # no LoopEnd: the body runs once
    (nest([5000]) + "Pass=Add;", 1),  # over 4096: the executor stops there (FX4008)
    (nest([2], "Pass=Missing; ") + "Pass=Add;", 3),  # a missing pass is skipped: empty iterations
])
def test_what_counts(script, passes):
    assert cost(effect(script)).passes == passes


def test_pass_script_loops_multiply_with_the_technique_loops():
    c = cost(effect(nest([10]), pass_script=nest([20], "Draw=Buffer; ")))
    assert c.passes == 200 and c.loops == [10, 20]


def test_parameter_values_change_the_count():
    assert cost(effect(nest(["Count", 100])), {"Count": 2000}).passes == 200_000


def test_technique_without_script_counts_its_passes():
    src = effect("").replace('technique Main < string Script = "ClearSetColor=Zero4; Clear=Color; "; >',
                             "technique Main")
    assert cost(src).passes == 1


def test_default_limit():
    import inspect

    from fxc.app.cli import build_parser
    from fxc.runtime.runtime import Runtime
    assert MAX_PASSES_PER_FRAME == 100_000
    assert inspect.signature(Runtime).parameters["max_passes_per_frame"].default == MAX_PASSES_PER_FRAME
    args = build_parser("render").parse_args(["render", "x.fx"])
    assert args.max_passes == MAX_PASSES_PER_FRAME and args.timeout is None


# -- fxc render (GL) -----------------------------------------------------------------------------
@pytest.mark.parametrize("counts, text", [
    ([50, 50, 50, 50], "LoopByCount 50 x 50 x 50 x 50 = 6,250,000 passes > limit 100,000"),
    ([2] * 5000, "LoopByCount 2 x 2 x 2 x ... (5,000 nested loops) = about 10^1505 passes > limit 100,000"),
])
def test_render_refuses_a_frame_over_the_limit_at_once(tmp_path, counts, text):
    needs_gl()
    f = tmp_path / "loops.fx"
    f.write_text(effect(nest(counts)))
    out = tmp_path / "o.png"
    p = fxc_cli("render", f, "--size", "8x8", "-o", out, "--no-caret")
    assert p.returncode == 1
    line = p.stderr.strip()
    assert line.startswith(f"{f}(11,69): ") and f"error FX4012: {text}" in line, p.stderr
    assert len(p.stderr.strip().splitlines()) == 1 and not out.exists()


def test_max_passes_flag(tmp_path):
    needs_gl()
    f = tmp_path / "loops.fx"
    f.write_text(effect(nest([4, 5])))
    p = fxc_cli("render", f, "--size", "8x8", "--max-passes", "19", "--no-caret")
    assert p.returncode == 1 and "FX4012: LoopByCount 4 x 5 = 20 passes > limit 19" in p.stderr, p.stderr
    p = fxc_cli("render", f, "--size", "8x8", "--max-passes", "20")
    assert p.returncode == 0, p.stderr


def test_timeout_stops_at_a_pass_boundary(tmp_path):
    """98,304 passes a frame for 1000 frames: hours without the limit."""
    needs_gl()
    f = tmp_path / "long.fx"
    f.write_text(effect(nest([4096, 24])))
    out = tmp_path / "o.png"
    p = fxc_cli("render", f, "--size", "128x128", "--frames", "1000", "--timeout", "1", "-o", out)
    assert p.returncode == 1
    line = p.stderr.strip()
    assert line.startswith("fxc: error FX4013: render stopped: its time limit of 1 s ran out (frame 1, after "), line
    assert len(p.stderr.strip().splitlines()) == 1 and not out.exists()


# -- the API ---------------------------------------------------------------------------------------
def test_runtime_limit_and_timeout_in_the_api():
    rt = gl_runtime(size=(4, 4), format="rgba32f", max_passes_per_frame=6)
    try:
        eff = fxc.load(None, text=effect(nest([2, 3])))
        frame = rt.render(eff)  # 6 passes: the limit itself is fine
        np.testing.assert_allclose(np.asarray(frame)[..., 0], 6 / 1048576.0, rtol=0, atol=1e-9)
        with pytest.raises(FxError) as e:
            rt.render(fxc.load(None, text=effect(nest([7]))))
        (d,) = e.value.diagnostics
        assert d.code == "FX4012" and d.loc is not None and "LoopByCount 7 = 7 passes > limit 6" in d.message
        with pytest.raises(FxError) as e:
            rt.render(eff, frames=10 ** 9, timeout=0.2)
        assert [d.code for d in e.value.diagnostics] == ["FX4013"]
        assert rt.render(eff, frames=2, timeout=60).shape == (4, 4, 4)  # the runtime goes on working
        for bad in (-1, float("nan")):
            with pytest.raises(FxError) as e:
                rt.render(eff, timeout=bad)
            assert e.value.diagnostics[0].code == "FX4006"
    finally:
        rt.release()
    with pytest.raises(FxError) as e:
        fxc.Runtime(size=(4, 4), max_passes_per_frame=0)
    assert e.value.diagnostics[0].code == "FX4006"


def test_a_scene_effect_at_script_external_counts_as_it_runs():
    """frame_cost counts a ScriptExternal as one pass; the scene effect's own passes are counted
    as they run, against the same limit."""
    rt = gl_runtime(size=(4, 4), max_passes_per_frame=10)
    try:
        post = fxc.load(None, text=effect("ScriptExternal=color; Pass=Add;"))
        scene = fxc.load(None, text=effect(nest([12])))  # 12 passes of its own
        with pytest.raises(FxError) as e:
            rt.render(post, input=scene)
        (d,) = e.value.diagnostics
        assert d.code == "FX4012" and "frame stopped after 10 passes" in d.message
        assert rt.render(post, input=fxc.load(None, text=effect(nest([5])))).shape == (4, 4, 4)
    finally:
        rt.release()
