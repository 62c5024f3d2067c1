"""The reference backend interprets the lowered IR (issue 15 item 2): it imports no other
backend, its pass is the `fxc.ir` PassModule, the IR's conversion nodes are what it applies,
and the pass lookup both backends need lives in the effect model (`Effect.find_pass`)."""
from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import numpy as np

import fxc
from fxc.back import reference as R
from fxc.diagnostics import Diagnostics
from fxc.ir import nodes as N

ROOT = Path(__file__).resolve().parent.parent
SRC = """
float4 VS(float4 p : POSITION) : POSITION { return p; }
float4 PS(float4 v : TEXCOORD0) : COLOR0 { int i = v.x; float3 s = v.y; return float4(s, i); }
float4 PS2(float4 v : TEXCOORD0) : COLOR0 { return 1; }
PixelShader arr[2] = { compile ps_3_0 PS(), compile ps_3_0 PS2() };
int Which = 1;
technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }
technique A { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = (arr[Which]); } }
"""


def test_the_reference_backend_imports_no_other_backend():
    tree = ast.parse((ROOT / "fxc" / "back" / "reference.py").read_text())
    froms = {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.level >= 1}
    assert not {m for m in froms if m and m.split(".")[0] in ("glsl", "glsl_stage", "spirv")}
    code = "import sys, fxc.back.reference; print(sorted(m for m in sys.modules if m.startswith('fxc.back.')))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert "glsl" not in out, out


def test_the_pass_is_the_ir_module_and_its_conversions_are_applied(monkeypatch):
    e = fxc.load(None, text=SRC)
    rp = R.compile_pass_reference(e, "T", "P")
    assert isinstance(rp.module, N.PassModule)
    seen = []
    for cls in (N.Convert, N.Splat):
        impl = R._CONVERSION[cls]
        monkeypatch.setitem(R._CONVERSION, cls, lambda v, s, d, impl=impl, cls=cls: seen.append(cls) or impl(v, s, d))
    v = np.array([[2.75, 0.5, 0, 0], [-1.5, 0.25, 0, 0]]).reshape(1, 2, 4)
    out = rp.run_pixel({("TEXCOORD", 0): v}, grid=(1, 2)).outputs[("COLOR", 0)].reshape(2, 4)
    np.testing.assert_array_equal(out, [[0.5, 0.5, 0.5, 2.0], [0.25, 0.25, 0.25, -1.0]])  # ftoi truncates
    assert N.Convert in seen and N.Splat in seen


def test_convert_value_is_the_irs_coerce_chain():
    from fxc import types as T
    v = np.array([[1.9, -2.5, 3.0, 4.0]])
    np.testing.assert_array_equal(R.convert_value(v, T.Vector(T.FLOAT, 4), T.Vector(T.INT, 2)), [[1, -2]])
    m = np.arange(9.0).reshape(1, 3, 3)
    np.testing.assert_array_equal(R.convert_value(m, T.Matrix(T.FLOAT, 3, 3), T.Matrix(T.FLOAT, 2, 2)),
                                  [[[0, 1], [3, 4]]])
    np.testing.assert_array_equal(R.convert_value(np.array([2.0]), T.FLOAT_T, T.Vector(T.FLOAT, 3)), [[2, 2, 2]])


def test_effect_find_pass_selects_shader_array_elements():
    e = fxc.load(None, text=SRC)
    d = Diagnostics(e.unit)
    tech, ps = e.find_pass("A", "P", d)
    assert ps.pixel.function == "PS2" and ps.selection == (("pixel", 1),)
    assert e.find_pass("A", "P", d, {"pixel": 0})[1].pixel.function == "PS"
    assert e.find_pass("A", "P", d, {"pixel": 5}) is None
    assert e.find_pass("T", "P", d, {"pixel": 0}) is None
    assert e.find_pass("Nope", "P", d) is None
    assert [x.code for x in d.errors] == ["FX3005"] * 3
    rp = R.compile_pass_reference(e, "A", "P", select={"pixel": 1})
    out = rp.run_pixel({("TEXCOORD", 0): np.zeros((1, 1, 4))}, grid=(1, 1)).outputs[("COLOR", 0)]
    np.testing.assert_array_equal(out.reshape(4), [1, 1, 1, 1])


def test_preshader_through_the_ir_calls_user_functions_and_reads_statics():
    src = """
    float Threshold = 0.57;
    static const float Scale = 100;
    static float Offset = Scale * 0.0;
    int f(float x) { return (int)(x * Scale) + Offset; }
    float4 VS(float4 p : POSITION) : POSITION { return p; }
    technique T { pass P { AlphaRef = (f(Threshold)); VertexShader = compile vs_3_0 VS(); } }
    """
    e = fxc.load(None, text=src)
    sv = next(s for s in e.techniques[0].passes[0].states if s.name.lower() == "alpharef")
    assert int(R.evaluate_preshader(e, sv.expr, {"Threshold": [0.57]})) == 57  # float32 arithmetic (D3DX)
    assert int(R.evaluate_preshader(e, sv.expr, {"Threshold": [0.25]})) == 25
