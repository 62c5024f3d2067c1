"""The direct SPIR-V backend (fxc/back/spirv_direct.py, from the IR): the module builder's
invariants, and the differential check against glslang's SPIR-V of our GLSL and against the
GLSL runtime (tools/spirv_diff.py): every conformance case gives the same value on both SPIR-V
routes (within the case's ulps; they are bit-identical today), every technique of every effect
renders within 1 level of 255 of the GLSL runtime.  Under CI=true a missing GL context,
glslang or spirv-val fails."""

from __future__ import annotations

import struct
import sys

import pytest

from conftest import ROOT, missing_tool, require_tool
from fxc.back import spirv as S
from fxc.back.spirv_module import MAGIC, OPCODES, Module
from fxc.effect.load import run_frontend

sys.path.insert(0, str(ROOT / "tools"))
import spirv_diff as SD  # noqa: E402


def test_types_and_constants_are_made_once():
    m = Module()
    f = m.float()
    assert m.float() == f and m.vector(f, 4) == m.vector(f, 4) and m.vector(f, 1) == f
    assert m.const_float(0.5) == m.const_float(0.5) != m.const_float(-0.5)
    assert m.const_int(-1) != m.const_uint(0xFFFFFFFF)  # same bits, different types
    v4 = m.vector(f, 4)
    c = m.const_composite(v4, [m.const_float(1.0)] * 4)
    assert m.const_composite(v4, [m.const_float(1.0)] * 4) == c


def test_binary_header_and_words():
    m = Module()
    m.capability("Shader")
    m.capability("Shader")  # once
    words = m.words()
    assert words[0] == MAGIC and words[1] == 0x00010000 and words[3] == m.bound and words[4] == 0
    assert words[5] == (2 << 16) | OPCODES["OpCapability"] and len(words) == 7
    blob = m.binary()
    assert blob[:4] == S.SPIRV_MAGIC and struct.unpack("<7I", blob) == tuple(words)
    assert Module.inst("OpName", 3, "ab") == [(3 << 16) | 5, 3, 0x00006261]  # "ab\0" padded to a word


@pytest.mark.parametrize("flavour", S.FLAVOURS)
def test_direct_is_deterministic_and_needs_no_glslang(flavour, monkeypatch, tmp_path):
    """Byte-identical modules run to run, and made with glslang off the PATH."""
    r = run_frontend(str(ROOT / "effects/parallax.fx"))
    first = S.compile_effect_spirv(r.effect, flavour, check=False)
    monkeypatch.setenv("PATH", str(tmp_path))
    assert S.glslang_path() is None
    again = S.compile_effect_spirv(r.effect, flavour, check=False)
    assert list(first) == list(again)
    for k, sp in first.items():
        assert (sp.vertex, sp.fragment) == (again[k].vertex, again[k].fragment), k


def test_direct_reflection_is_the_glsl_reflection():
    r = run_frontend(str(ROOT / "effects/bump.fx"))
    for flavour in S.FLAVOURS:
        for via in S.VIAS:
            if via == "glslang":
                require_tool("glslangValidator")
            passes = S.compile_effect_spirv(r.effect, flavour, check=False, via=via)
            for sp in passes.values():
                assert sp.reflection == sp.glsl.reflection and sp.glsl.target == S.GLSL_TARGET[flavour]


def test_unknown_route_is_an_error():
    r = run_frontend(str(ROOT / "effects/phong.fx"))
    with pytest.raises(ValueError, match="direct, glslang"):
        S.compile_effect_spirv(r.effect, "opengl", via="naga")


def _context():
    try:
        import moderngl

        return moderngl.create_standalone_context(backend="egl")
    except Exception as exc:  # noqa: BLE001
        missing_tool(f"no EGL OpenGL context ({exc})", "CI must provide Mesa EGL")


def test_differential_conformance_cases():
    """Every conformance case that renders, both SPIR-V routes: the same float32 values."""
    require_tool("glslangValidator")
    require_tool("spirv-val")
    ctx = _context()
    try:
        s = SD.compare_cases(ctx)
    finally:
        ctx.release()
    print(s.line("ulps"))
    assert not s.failures, s.failures[:5]
    assert s.compared >= 400, s.line("ulps")
    assert s.worst == 0, s.line("ulps")  # bit-identical today; a difference is worth a look


def test_differential_effects():
    """Every technique of the shipped effects, tests/in/ and the library: the direct SPIR-V
    within 1 level of 255 of the GLSL runtime, and equal to glslang's SPIR-V."""
    require_tool("glslangValidator")
    require_tool("spirv-val")
    _context().release()
    vs_glslang, vs_glsl = SD.compare_effects()
    print(vs_glslang.line("levels"), vs_glsl.line("levels"), sep="\n")
    assert not vs_glslang.failures and not vs_glsl.failures, (vs_glslang.failures + vs_glsl.failures)[:5]
    assert vs_glsl.compared >= 80, vs_glsl.line("levels")
    assert vs_glsl.worst <= 1, vs_glsl.line("levels")
    assert vs_glslang.worst <= 1, vs_glslang.line("levels")


MS_LOAD = """
Texture2DMS<float4, 4> MS;
float4 PS(float4 p : SV_Position) : SV_Target { return MS.Load(int2(p.xy), 2) + MS.Load(int2(p.xy), 1, int2(1, 0)); }
float4 VS(float4 p : POSITION) : SV_Position { return p; }
technique10 T { pass P { SetVertexShader(CompileShader(vs_4_0, VS())); SetPixelShader(CompileShader(ps_4_0, PS())); } }
"""


def test_texture2dms_load_takes_a_sample_index(tmp_path):
    """Texture2DMS.Load(location, sampleIndex[, offset]): texelFetch(s, location (+ offset),
    sample) in GLSL, OpImageFetch ... Sample in SPIR-V (the index was once taken for an offset)."""
    from fxc.back.glsl import compile_effect
    from fxc.diagnostics import Diagnostics

    f = tmp_path / "ms.fx"
    f.write_text(MS_LOAD)
    r = run_frontend(str(f))
    assert not r.diagnostics.has_errors, r.diagnostics.render()
    frag = compile_effect(r.effect, "glsl450")[("T", "P")].fragment
    assert "texelFetch(_fxc_MS, ivec2(p.xy).xy, 2)" in frag.replace("_fxc_p0", "p")
    assert "texelFetch(_fxc_MS, (ivec2(p.xy).xy + ivec2(1, 0)), 1)" in frag.replace("_fxc_p0", "p")
    for via in S.VIAS:
        if via == "glslang":
            require_tool("glslangValidator")
        for flavour in S.FLAVOURS:
            d = Diagnostics(r.effect.unit)
            out = S.compile_effect_spirv(r.effect, flavour, diagnostics=d, via=via)
            assert out and not d.errors, d.render()
    from fxc.back.spirv_text import disassemble

    sp = S.compile_effect_spirv(r.effect, "opengl", via="direct")[("T", "P")]
    assert disassemble(sp.fragment).count("OpImageFetch") == 2 and " Sample " in disassemble(sp.fragment)
