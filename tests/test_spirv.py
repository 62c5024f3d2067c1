"""SPIR-V backends (the direct one from the IR, and glslang from our GLSL; spirv-val): every
module of the corpus validates in both flavours and on both routes and matches its disassembly
snapshot (tests/out/spirv[-vk] direct, tests/out/spirv[-vk]-glslang); the reflection agrees with the decorations in the
modules; output is deterministic; `fxc compile -t spirv|spirv-vk`; missing tools are
diagnostics.

glslang costs ~0.1 s a start, so each (file, defines, flavour) compiles once (`_compiled`)."""
from __future__ import annotations

import glob
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import ROOT, compare_snapshot, require_tool
from fxc.back import spirv as S
from fxc.back.glsl import compile_pass as glsl_compile_pass
from fxc.diagnostics import CODES, Diagnostics
from fxc.effect.load import run_frontend

FILES = sorted(glob.glob(str(ROOT / "tests/in/*.fx"))) + sorted(glob.glob(str(ROOT / "effects/*.fx")))
D3D10 = {"DIRECT3D_VERSION": "0xa00"}
SNAP_DIR = {("opengl", "direct"): "spirv", ("vulkan", "direct"): "spirv-vk",
            ("opengl", "glslang"): "spirv-glslang", ("vulkan", "glslang"): "spirv-vk-glslang"}
STAGES = (("vertex", "vert"), ("fragment", "frag"))

# Modules the GLSL backend still gets wrong for a flavour: (variant name, flavour) -> why.
# Strict: once the backend is fixed the XPASS fails, and the entry must go.
# (variant, flavour) pairs spirv-val is known to reject, with the reason (none now: bool uniforms,
# which OpenGL SPIR-V forbids in UniformConstant storage, are int-backed in glsl450)
KNOWN_INVALID: dict = {}


def _variants(flavour_marks: bool = False):
    out = []
    for f in FILES:
        name = Path(f).stem
        variants = [(f, {}, name)]
        if "DIRECT3D_VERSION" in Path(f).read_text(encoding="utf-8"):
            variants.append((f, D3D10, name + "_d3d10"))
        for path, defines, vname in variants:
            for flavour in S.FLAVOURS:
                for via in S.VIAS:
                    marks = []
                    if flavour_marks and (vname, flavour) in KNOWN_INVALID:
                        marks = [pytest.mark.xfail(strict=True, reason=KNOWN_INVALID[(vname, flavour)])]
                    out.append(pytest.param(path, defines, vname, flavour, via, id=f"{vname}-{flavour}-{via}",
                                            marks=marks))
    return out


def _tools():
    require_tool("glslangValidator")
    require_tool("spirv-val")
    require_tool("spirv-dis")


_CACHE: dict = {}


def _compiled(path, defines, flavour, via="direct"):
    """(passes, {(tech, pass, ext): stable disassembly}) of one variant, compiled once, without
    spirv-val (test_spirv_val runs it per module, so one bad module does not hide the others)."""
    key = (path, tuple(sorted(defines.items())), flavour, via)
    if key not in _CACHE:
        _tools()
        r = run_frontend(path, defines=defines)
        assert r.effect is not None and not r.diagnostics.has_errors, r.diagnostics.render()
        passes = S.compile_effect_spirv(r.effect, flavour, diagnostics=r.diagnostics, check=False, via=via)
        assert not r.diagnostics.has_errors, r.diagnostics.render(caret=False)
        assert passes and len(passes) == sum(len(t.passes) for t in r.effect.techniques)
        asm = {}
        for (tech, ps), sp in passes.items():
            for attr, ext in STAGES:
                asm[(tech, ps, ext)] = S.disassemble(getattr(sp, attr), stable=True)
        _CACHE[key] = (passes, asm)
    return _CACHE[key]


# ----------------------------------------------------------------------------- (a) spirv-val
@pytest.mark.parametrize("path,defines,name,flavour,via", _variants(flavour_marks=True))
def test_spirv_val(path, defines, name, flavour, via):
    passes, _ = _compiled(path, defines, flavour, via)
    bad = []
    for (tech, ps), sp in passes.items():
        assert sp.flavour == flavour and sp.glsl.target == S.GLSL_TARGET[flavour]
        for attr, ext in STAGES:
            mod = getattr(sp, attr)
            assert mod[:4] == S.SPIRV_MAGIC and len(mod) % 4 == 0
            try:
                S.validate(mod, flavour)
            except S.SpirvError as exc:
                assert exc.code == "FX3008"
                bad.append(f"{tech}/{ps}.{ext}: {exc.message}")
    assert not bad, "\n".join(bad)


# ----------------------------------------------------------------------------- (b) snapshots
@pytest.mark.parametrize("path,defines,name,flavour,via", _variants())
def test_spvasm_snapshot(path, defines, name, flavour, via, update_snapshots):
    _, asm = _compiled(path, defines, flavour, via)
    for (tech, ps, ext), text in asm.items():
        assert "; Generator:" not in text and "OpEntryPoint" in text
        compare_snapshot(ROOT / "tests/out" / SNAP_DIR[(flavour, via)] / name / tech / f"{ps}.{ext}.spvasm", text,
                         update_snapshots)


# ----------------------------------------------------------------------------- (c) reflection
_NAME = re.compile(r'^\s*OpName (%\S+) "(.*)"$', re.M)
_MEMBER_NAME = re.compile(r'^\s*OpMemberName (%\S+) (\d+) "(.*)"$', re.M)
_DECO = re.compile(r"^\s*OpDecorate (%\S+) (Location|Binding|DescriptorSet) (\d+)$", re.M)
_MEMBER_OFFSET = re.compile(r"^\s*OpMemberDecorate (%\S+) (\d+) Offset (\d+)$", re.M)
_VAR = re.compile(r"^\s*(%\S+) = OpVariable \S+ (\w+)", re.M)


def _parse(text: str) -> dict:
    """{variable name: {"storage", "Location"/"Binding"/"DescriptorSet": n}} of the module's
    global variables, plus "_block": [(member name, offset)] of the _fxc_Globals type."""
    names = dict(_NAME.findall(text))
    deco: dict = {}
    for ident, what, n in _DECO.findall(text):
        deco.setdefault(ident, {})[what] = int(n)
    out: dict = {}
    for ident, storage in _VAR.findall(text):
        if storage == "Function":
            continue
        out[names.get(ident) or ident] = {"storage": storage, **deco.get(ident, {})}
    block_ids = [i for i, n in names.items() if n == "_fxc_Globals"]
    if block_ids:
        bid = block_ids[0]
        mnames = {int(k): n for i, k, n in _MEMBER_NAME.findall(text) if i == bid}
        offs = {int(k): int(o) for i, k, o in _MEMBER_OFFSET.findall(text) if i == bid}
        out["_block"] = [(mnames[k], offs[k]) for k in sorted(offs)]
        inst = [v for v in out.values() if isinstance(v, dict) and v.get("storage") == "Uniform"]
        out["_block_var"] = inst[0] if len(inst) == 1 else None
    return out


@pytest.mark.parametrize("path,defines,name,flavour,via", _variants())
def test_reflection_matches_decorations(path, defines, name, flavour, via):
    passes, asm = _compiled(path, defines, flavour, via)
    for (tech, ps), sp in passes.items():
        refl = sp.reflection
        where = f"{name} {tech}/{ps}"
        vert, frag = _parse(asm[(tech, ps, "vert")]), _parse(asm[(tech, ps, "frag")])
        samplers = {s["glsl_name"]: s for s in refl["samplers"]}
        for stage, mod in (("vert", vert), ("frag", frag)):
            for var, info in mod.items():
                if var.startswith("_block") or info["storage"] != "UniformConstant":
                    continue
                if var in samplers:  # sampler bindings
                    assert info.get("Binding") == samplers[var]["binding"], (where, stage, var, info)
                    if flavour == "vulkan":
                        assert info.get("DescriptorSet") == 0, (where, stage, var)
                    continue
                assert flavour == "opengl", f"{where} {stage}: loose uniform {var} in Vulkan SPIR-V"
                locs = {u["glsl_name"]: u["location"] for u in refl["uniforms"]}
                for extra in ("half_pixel", "alpha_test"):
                    if refl.get(extra):
                        locs[refl[extra]["uniform"]] = refl[extra]["location"]
                assert var in locs, f"{where} {stage}: uniform {var} is not in the reflection"
                assert info.get("Location") == locs[var], (where, stage, var, info, locs[var])
            if flavour == "vulkan" and stage == "frag" and refl["pixel"] is None and "_block" not in mod:
                pass  # the generated null fragment shader reads no uniforms and declares no block
            elif flavour == "vulkan":  # the block: same std140 offsets in both stages as in the reflection
                block = refl["block"]
                assert mod["_block"] == [(m["glsl_name"], m["offset"]) for m in block["members"]], (where, stage)
                assert mod["_block_var"] is not None, (where, stage)
                assert mod["_block_var"].get("DescriptorSet") == block["set"], (where, stage)
                assert mod["_block_var"].get("Binding") == block["binding"], (where, stage)
        for s in refl["samplers"]:  # every reflected sampler is in some module
            assert s["glsl_name"] in vert or s["glsl_name"] in frag, (where, s["glsl_name"])
        if flavour == "opengl":
            for u in refl["uniforms"]:
                assert u["glsl_name"] in vert or u["glsl_name"] in frag, (where, u["glsl_name"])
        # attribute / varying / output locations
        for a in refl["attributes"]:
            v = vert.get(a["glsl_name"])
            if v is not None:  # builtin-mapped inputs (SV_VertexID) are not variables
                assert v["storage"] == "Input" and v.get("Location") == a["location"], (where, a)
        for v in refl["varyings"]:
            for stage, mod, storage in (("vert", vert, "Output"), ("frag", frag, "Input")):
                got = mod.get(v["glsl_name"])
                if got is not None:
                    assert got["storage"] == storage and got.get("Location") == v["location"], (where, stage, v)
        for o in refl["outputs"]:  # (the null fragment shader's output has no glsl_name in the reflection)
            got = frag.get(o.get("glsl_name", "_fxc_o_" + o["semantic"]))
            assert got is not None and got["storage"] == "Output" and got.get("Location") == o["location"], \
                (where, o)


# ----------------------------------------------------------------------------- (d) determinism
@pytest.mark.parametrize("via", S.VIAS)
@pytest.mark.parametrize("flavour", S.FLAVOURS)
@pytest.mark.parametrize("rel", ["tests/in/techniques_d3d9.fx", "effects/bloom.fx", "effects/parallax.fx"])
def test_deterministic(rel, flavour, via):
    path = str(ROOT / rel)
    passes, _ = _compiled(path, {}, flavour, via)
    r = run_frontend(path)
    again = S.compile_effect_spirv(r.effect, flavour, check=False, via=via)
    assert list(again) == list(passes)
    for k, sp in passes.items():
        assert (again[k].vertex, again[k].fragment) == (sp.vertex, sp.fragment), k
        assert again[k].reflection == sp.reflection, k


def test_compile_pass_spirv_validates_and_matches_effect_compile():
    _tools()
    r = run_frontend(str(ROOT / "effects/texture.fx"))
    tech = r.effect.techniques[0]
    for flavour in S.FLAVOURS:
        d = Diagnostics(r.effect.unit)
        sp = S.compile_pass_spirv(r.effect, tech.name, tech.passes[0].name, flavour, d)
        assert sp is not None and not d.items, d.render()
        whole = S.compile_effect_spirv(r.effect, flavour, technique=tech.name, check=False)
        assert whole[(tech.name, tech.passes[0].name)].fragment == sp.fragment
        assert sp.reflection == sp.glsl.reflection and sp.glsl.target == S.GLSL_TARGET[flavour]
        if flavour == "vulkan":
            assert sp.reflection["block"]["name"] == "_fxc_Globals"


# ----------------------------------------------------------------------------- tools, errors
def test_codes_registered():
    for code in ("FX3006", "FX3007", "FX3008"):
        assert code in CODES


def test_validate_and_disassemble_errors():
    _tools()
    with pytest.raises(S.SpirvError) as e:
        S.validate(S.SPIRV_MAGIC + bytes(16), "opengl")
    assert e.value.code == "FX3008" and e.value.message
    with pytest.raises(ValueError):
        S.validate(b"", "metal")
    mod = S.compile_glsl("#version 450 core\nlayout(location = 0) out vec4 c;\nvoid main() { c = vec4(1.0); }\n",
                         "pixel", "vulkan")
    S.validate(mod, "vulkan")
    full, stable = S.disassemble(mod), S.disassemble(mod, stable=True)
    assert "; Generator:" in full and "; Generator:" not in stable
    assert stable == "".join(ln for ln in full.splitlines(True) if not ln.startswith("; Generator:"))


def test_glslang_error_is_located(monkeypatch):
    """A GLSL line glslang rejects is reported at the HLSL function it came from, with the line."""
    _tools()

    def broken(effect, tech, ps, target, d, alpha=None, **kw):
        pp = glsl_compile_pass(effect, tech, ps, target, d, alpha, **kw)
        pp.fragment = pp.fragment.replace("return vec4(rgb, 1.0);", "return vec4(rgb, undeclared_thing);")
        return pp

    monkeypatch.setattr(S, "compile_pass", broken)
    r = run_frontend(str(ROOT / "effects/phong.fx"))
    for flavour in S.FLAVOURS:
        d = Diagnostics(r.effect.unit)
        assert S.compile_pass_spirv(r.effect, "Phong", "p0", flavour, d, via="glslang") is None
        (err,) = d.errors
        assert err.code == "FX3007" and "undeclared_thing" in err.message and "Phong/p0 frag" in err.message
        line = next(i for i, t in enumerate(Path(ROOT / "effects/phong.fx").read_text().splitlines(), 1)
                    if t.startswith("float4 LightingPS("))
        assert err.loc is not None and err.loc.line_col[0] == line
        assert any("undeclared_thing" in n.message for n in err.notes)


def test_missing_glslang_is_fx3006(monkeypatch, tmp_path):
    monkeypatch.setenv("PATH", str(tmp_path))
    assert S.glslang_path() is None
    with pytest.raises(S.SpirvError) as e:
        S.compile_glsl("#version 450 core\nvoid main() {}\n", "vertex")
    assert e.value.code == "FX3006" and "glslang-tools" in e.value.message
    with pytest.raises(S.SpirvError) as e:
        S.validate(S.SPIRV_MAGIC, "opengl")
    assert e.value.code == "FX3006" and "spirv-tools" in e.value.message
    r = run_frontend(str(ROOT / "effects/phong.fx"))
    d = Diagnostics(r.effect.unit)
    assert S.compile_effect_spirv(r.effect, "opengl", diagnostics=d, via="glslang") == {}
    assert [x.code for x in d.errors] == ["FX3006"]  # once, not per pass and stage
    # the direct route needs no tool: SPIR-V all the same, with one warning that it is not validated
    d = Diagnostics(r.effect.unit)
    passes = S.compile_effect_spirv(r.effect, "opengl", diagnostics=d)
    assert len(passes) == sum(len(t.passes) for t in r.effect.techniques) and not d.errors
    assert [x.code for x in d.warnings] == ["FX3010"] and "not validated" in d.warnings[0].message
    assert all(sp.vertex[:4] == S.SPIRV_MAGIC for sp in passes.values())


# ----------------------------------------------------------------------------- (e) CLI
def fxc(*args, env=None):
    env = {k: v for k, v in (env or os.environ).items() if k != "FXC_DEBUG"}
    env["PYTHONPATH"] = str(ROOT)
    return subprocess.run([sys.executable, "-m", "fxc", *args], capture_output=True, text=True, cwd=ROOT, env=env)


@pytest.mark.parametrize("target,flavour", [("spirv", "opengl"), ("spirv-vk", "vulkan")])
def test_cli_compile_spirv(target, flavour, tmp_path):
    _tools()
    out = tmp_path / "o"
    p = fxc("compile", "effects/texture.fx", "-t", target, "-o", str(out), "--report")
    assert p.returncode == 0, p.stderr
    assert "left out" in p.stdout and "Traceback" not in p.stderr
    m = json.loads((out / "manifest.json").read_text())
    assert m["target"] == target and m["flavour"] == flavour and m["glsl_target"] == S.GLSL_TARGET[flavour]
    r = run_frontend(str(ROOT / "effects/texture.fx"))
    assert {(x["technique"], x["pass"]) for x in m["passes"]} == {
        (t.name, p.name) for t in r.effect.techniques for p in t.passes}
    assert m["d3d_registers"]["d3d9"]
    for entry in m["passes"]:
        for key in ("vertex", "fragment"):
            mod = (out / entry[key]).read_bytes()
            assert mod[:4] == S.SPIRV_MAGIC
            S.validate(mod, flavour)
            asm = (out / entry[key + "_asm"]).read_text()
            assert asm == S.disassemble(mod)
        refl = entry["reflection"]
        assert refl["target"] == S.GLSL_TARGET[flavour] and refl["attributes"] and refl["samplers"]
        if flavour == "vulkan":
            assert refl["block"]["members"] and all(s["binding"] >= 1 for s in refl["samplers"])
        else:
            assert all(u["location"] is not None for u in refl["uniforms"])
    assert not list(out.rglob("*.vert")) and not list(out.rglob("*.frag"))  # no GLSL files


def test_cli_unknown_target_lists_spirv(tmp_path):
    p = fxc("compile", "effects/phong.fx", "-t", "dxil", "-o", str(tmp_path / "x"))
    assert p.returncode == 2 and "spirv-vk" in p.stderr


@pytest.mark.parametrize("target", ["spirv", "spirv-vk"])
def test_cli_without_glslang(target, tmp_path, monkeypatch):
    empty = tmp_path / "bin"
    empty.mkdir()
    monkeypatch.setenv("PATH", str(empty))
    out = tmp_path / "o"
    p = fxc("compile", "effects/phong.fx", "-t", target, "-o", str(out), "--spirv-via", "glslang",
            env=dict(os.environ))
    assert p.returncode == 1, p.stderr
    assert "FX3006" in p.stderr and "glslang-tools" in p.stderr and "Traceback" not in p.stderr
    assert not out.exists()
    # the direct route needs neither glslang nor spirv-tools: the SPIR-V and its text, not validated
    p = fxc("compile", "effects/phong.fx", "-t", target, "-o", str(out), env=dict(os.environ))
    assert p.returncode == 0 and "FX3010" in p.stderr and "not validated" in p.stderr, p.stderr
    m = json.loads((out / "manifest.json").read_text())
    assert m["via"] == "direct" and m["validated_with"] is None
    assert (out / "Phong" / "p0.frag.spv").read_bytes()[:4] == S.SPIRV_MAGIC
    assert "OpEntryPoint Fragment" in (out / "Phong" / "p0.frag.spvasm").read_text()


def test_cli_spirv_asm_is_text_only(tmp_path):
    out = tmp_path / "o"
    p = fxc("compile", "effects/phong.fx", "-t", "spirv-vk-asm", "-o", str(out))
    assert p.returncode == 0, p.stderr
    assert not list(out.rglob("*.spv")) and (out / "Phong" / "p0.vert.spvasm").is_file()
    m = json.loads((out / "manifest.json").read_text())
    assert m["flavour"] == "vulkan" and "vertex" not in m["passes"][0] and m["passes"][0]["vertex_asm"]


def test_cli_spirv_val_rejection_is_located(tmp_path, monkeypatch):
    """A module spirv-val refuses (a stand-in spirv-val first on PATH) is a located FX3008, exit
    1, and nothing is written."""
    _tools()
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    fake = bin_dir / "spirv-val"
    fake.write_text("#!/bin/sh\ncat > /dev/null\necho 'error: line 42: made-up rejection' >&2\n"
                    "echo '  %matWVP = OpVariable %_ptr_UniformConstant_mat4v4float UniformConstant' >&2\nexit 1\n")
    fake.chmod(0o755)
    monkeypatch.setenv("PATH", f"{bin_dir}{os.pathsep}{os.environ['PATH']}")
    out = tmp_path / "o"
    p = fxc("compile", "effects/phong.fx", "-t", "spirv", "-o", str(out), env=dict(os.environ))
    assert p.returncode == 1 and "Traceback" not in p.stderr
    line = next(i for i, t in enumerate((ROOT / "effects/phong.fx").read_text().splitlines(), 1)
                if t.startswith("float4x4 matWVP"))
    assert f"effects/phong.fx({line}," in p.stderr and "FX3008" in p.stderr and "made-up rejection" in p.stderr
    assert "line 42" not in p.stderr  # spirv-val's instruction count is no source line
    assert not out.exists()
