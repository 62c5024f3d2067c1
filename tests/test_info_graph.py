"""`fxc info --graph` (fxc/app/script_graph.py): the chain of passes and render targets of each
technique's Script as text (snapshots of effects/bloom.fx and blur.fx under tests/out/graph/),
as SVG (well-formed XML with a box per step and a lane per target) and as PNG; passes the
Script never runs and targets no step touches are left out; errors on the picture's path."""
from __future__ import annotations

import os
import subprocess
import sys
import xml.etree.ElementTree as ET

import pytest

from conftest import ROOT, compare_snapshot
from fxc.app import script_graph as sg
from fxc.effect.load import run_frontend

SVG = "{http://www.w3.org/2000/svg}"


def fxc(*args, cwd=ROOT):
    env = dict(os.environ)
    env.pop("FXC_DEBUG", None)
    return subprocess.run([sys.executable, "-m", "fxc", *args], capture_output=True, text=True, cwd=cwd, env=env)


def load(path):
    r = run_frontend(str(path))
    assert r.effect is not None and not r.diagnostics.has_errors, r.diagnostics.render()
    return r.effect


@pytest.mark.parametrize("name", ["bloom", "blur"])
def test_graph_text_snapshot(name, update_snapshots):
    p = fxc("info", f"effects/{name}.fx", "--graph")
    assert p.returncode == 0, p.stderr
    assert p.stdout == sg.format_graph(load(ROOT / "effects" / f"{name}.fx")) + "\n"
    compare_snapshot(ROOT / "tests" / "out" / "graph" / f"{name}.txt", p.stdout, update_snapshots)


def test_bloom_graph_steps():
    g = sg.graphs(load(ROOT / "effects" / "bloom.fx"))[0]
    assert g.technique == "Bloom" and g.scripted and g.default
    kinds = [s.kind for s in g.steps]
    assert kinds == ["clear", "external", "draw", "draw", "loop", "draw"]
    clear, ext, bright, copy, loop, comp = g.steps
    assert clear.writes == ["SceneTexture", "DepthBuffer"]
    assert clear.clears == "Color = ClearColor, Depth = ClearDepth"
    assert ext.writes == ["SceneTexture", "DepthBuffer"]
    assert (bright.name, bright.what, bright.reads, bright.writes) == ("Bright", "Buffer", ["SceneTexture"], ["BrightTexture"])
    assert (copy.reads, copy.writes) == (["BrightTexture"], ["BlurTexture"])
    assert (loop.name, loop.count) == ("BloomRepeats", "4")
    assert [(s.name, s.reads, s.writes) for s in loop.body] == [
        ("BlurH", ["BlurTexture"], ["BlurTempTexture"]), ("BlurV", ["BlurTempTexture"], ["BlurTexture"])]
    assert (comp.reads, comp.writes) == (["SceneTexture", "BlurTexture"], [sg.BACK])
    assert list(g.resources) == ["SceneTexture", "DepthBuffer", "BrightTexture", "BlurTexture",
                                 "BlurTempTexture", sg.BACK]
    assert g.resources["BrightTexture"] == "color target, A16B16G16R16F, viewport x0.25"


def test_unused_passes_and_targets_are_left_out():
    """blur.fx declares BlurTexture, used only by Repeated: Separable's graph does not show it.
    An effect whose Script skips a pass and declares a target nothing binds: neither shows."""
    blur = {g.technique: g for g in sg.graphs(load(ROOT / "effects" / "blur.fx"))}
    assert "BlurTexture" not in blur["Separable"].resources
    assert "BlurTexture" in blur["Repeated"].resources


def test_unreached_pass_and_unbound_target(tmp_path):
    f = tmp_path / "x.fx"
    f.write_text(r"""
texture Used : RENDERCOLORTARGET < float2 ViewPortRatio = {1, 1}; >;
texture Unused : RENDERCOLORTARGET < float2 ViewPortRatio = {1, 1}; >;
texture Tex < string ResourceName = "checker.png"; >;
sampler2D UsedS = sampler_state { Texture = <Used>; };
sampler2D TexS = sampler_state { Texture = <Tex>; };
int Which = 1;
float4 A() : COLOR0 { return tex2D(TexS, float2(0.5, 0.5)); }
float4 B(float2 uv : TEXCOORD0) : COLOR0 { return tex2D(UsedS, uv); }
technique T < string Script = "RenderColorTarget0=Used; Pass=p0; RenderColorTarget0=;"
                               "Pass=Which?never:p1;"; > {
    pass p0 { PixelShader = compile ps_2_0 A(); }
    pass never { PixelShader = compile ps_2_0 A(); }
    pass p1 { PixelShader = compile ps_2_0 B(); }
}
technique Plain { pass a { PixelShader = compile ps_2_0 A(); } pass b { PixelShader = compile ps_2_0 B(); } }
""")
    eff = load(f)
    text = sg.format_graph(eff, "T")
    assert text.splitlines()[:3] == [
        "technique T: Script",
        "  pass p0 [Draw=Geometry]: Tex -> Used",
        "  pass p1 [Draw=Geometry]: Used -> (back buffer)",  # Which = 1 picks p1
    ]
    assert "never" not in text and "Unused" not in text
    assert "    Tex            file checker.png" in text.splitlines()
    plain = sg.format_graph(eff, "Plain")
    assert plain.splitlines()[:3] == ["technique Plain: passes in order (no Script)",
                                      "  pass a [Draw=Geometry]: Tex -> (back buffer)",
                                      "  pass b [Draw=Geometry]: Used -> (back buffer)"]


def test_graph_svg_is_valid_xml(tmp_path):
    p = fxc("info", "effects/bloom.fx", "--graph", str(tmp_path / "g" / "bloom.svg"))
    assert p.returncode == 0, p.stderr
    assert p.stdout.strip() == f"graph: {tmp_path / 'g' / 'bloom.svg'}"
    root = ET.parse(tmp_path / "g" / "bloom.svg").getroot()
    assert root.tag == SVG + "svg"
    texts = [t.text for t in root.iter(SVG + "text")]
    for word in ("technique Bloom (STANDARDSGLOBAL default)", "pass Bright", "pass Composite",
                 "ScriptExternal", "loop BloomRepeats times (default 4)", "BlurTempTexture", "(back buffer)"):
        assert word in texts, word
    circles = list(root.iter(SVG + "circle"))
    # reads: Bright 1, Copy 1, BlurH 1, BlurV 1, Composite 2; writes: external 2, then 1 each (5);
    # the legend's two circles
    assert len(circles) == 6 + 7 + 2
    w, h = int(root.get("width")), int(root.get("height"))
    assert root.get("viewBox") == f"0 0 {w} {h}"
    # deterministic
    assert sg.graph_svg(load(ROOT / "effects" / "bloom.fx")) == (tmp_path / "g" / "bloom.svg").read_text()
    blur = tmp_path / "blur.svg"
    assert fxc("info", "effects/blur.fx", "--graph", str(blur)).returncode == 0
    titles = [t.text for t in ET.parse(blur).getroot().iter(SVG + "text") if (t.text or "").startswith("technique")]
    assert titles == ["technique Box3x3 (STANDARDSGLOBAL default)", "technique Gaussian3x3", "technique Gaussian5x5",
                      "technique Separable", "technique Repeated"]


def test_graph_png(tmp_path):
    from PIL import Image
    p = fxc("info", "effects/blur.fx", "--graph", str(tmp_path / "g.png"), "--technique", "Repeated")
    assert p.returncode == 0, p.stderr
    im = Image.open(tmp_path / "g.png")
    _, w, h = sg.layout(sg.graphs(load(ROOT / "effects" / "blur.fx"), "Repeated"))
    assert im.format == "PNG" and im.size == (w, h)
    colours = {c for _, c in im.convert("RGB").getcolors(1 << 20)}
    assert (0xd3, 0x54, 0x00) in colours      # the written markers are drawn


def test_graph_usage_and_output_errors(tmp_path):
    p = fxc("info", "effects/bloom.fx", "--graph", str(tmp_path / "g.gif"))
    assert p.returncode == 2 and "the picture is .svg or .png" in p.stderr
    p = fxc("info", "effects/bloom.fx", "--graph", "--technique", "Blom")
    assert p.returncode == 1 and "no technique 'Blom'" in p.stderr and "(techniques: Bloom)" in p.stderr
    (tmp_path / "afile").write_text("")
    out = tmp_path / "afile" / "g.svg"
    p = fxc("info", "effects/bloom.fx", "--graph", str(out))
    assert p.returncode == 1
    assert p.stderr.strip() == f"fxc: error: cannot write '{tmp_path / 'afile'}': Not a directory"
    p = fxc("info", "effects/bloom.fx", "--graph", "--json")
    assert p.returncode == 2
