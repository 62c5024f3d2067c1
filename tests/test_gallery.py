"""`fxc gallery` (fxc/app/gallery.py) run through the command line in a subprocess, on small images:
the PNGs (names, sizes, content), the parameter sweeps, the contact sheet, index.html (every
image referenced, parameters and times shown, well-formed, self-contained), the progress lines
on stderr, exit codes, and an effect with errors (reported, the others still rendered)."""
from __future__ import annotations

import html.parser
import os
import re
import shutil
import subprocess
import sys

import numpy as np

from conftest import missing_tool
from effects_util import EFFECTS, ROOT, assert_close

PROGRESS = re.compile(r"^\[\s*(\d+)/(\d+)\] (\S+\.fx) (\S+) (\S+)((?: \S+=\S+)*) \.\.\. "
                      r"(?:(\d+\.\d\d) ms|FAILED.*)$")
VOID = {"meta", "img", "br", "link", "hr", "input"}


def gallery(*args, cwd):
    env = dict(os.environ, PYTHONPATH=ROOT + os.pathsep + os.environ.get("PYTHONPATH", ""))
    return subprocess.run([sys.executable, "-m", "fxc", "gallery", *args], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=120)


def egl_or_skip(proc):
    if "FX4001" in proc.stderr:
        missing_tool("no EGL OpenGL context", "CI must provide Mesa EGL")


class Checker(html.parser.HTMLParser):
    """Tags balanced, no scripts, no external resources; collects img src and text."""

    def __init__(self):
        super().__init__()
        self.stack, self.srcs, self.text, self.errors = [], [], [], []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "script" or any(k.startswith("on") for k in a):
            self.errors.append(f"script: <{tag}>")
        for k in ("src", "href"):
            if k in a and re.match(r"^[a-z]+:|^//", a[k] or ""):
                self.errors.append(f"external {k}={a[k]}")
        if tag == "img":
            self.srcs.append(a.get("src"))
        if tag not in VOID:
            self.stack.append(tag)

    def handle_endtag(self, tag):
        if not self.stack or self.stack[-1] != tag:
            self.errors.append(f"unbalanced </{tag}> (open: {self.stack})")
        else:
            self.stack.pop()

    def handle_data(self, data):
        self.text.append(data)


def check_html(path):
    text = open(path, encoding="utf-8").read()
    assert text.startswith("<!DOCTYPE html>")
    p = Checker()
    p.feed(text)
    p.close()
    assert not p.errors, p.errors
    assert not p.stack, f"unclosed {p.stack}"
    assert "http://" not in text and "https://" not in text
    return text, p


def load_png(path):
    from fxc.runtime.images import load_image
    return np.asarray(load_image(str(path)), np.float64)


def test_gallery_toon_and_phong(tmp_path):
    proc = gallery("-o", "out", "--size", "48x40", "--only", "toon", "--only", "phong:Phong",
                   "--frames", "2", cwd=tmp_path)
    egl_or_skip(proc)
    assert proc.returncode == 0, proc.stderr
    assert os.listdir(tmp_path) == ["out"]           # nothing written outside DIR
    out = tmp_path / "out"
    expected = {f"toon-{t}-{m}.png" for t in ("Toon1", "Toon2", "Toon3", "ToonEdges")
                for m in ("sphere", "torus")}
    expected |= {f"toon-ToonEdges-sphere-Tones={n}.png" for n in (1, 2, 3)}
    expected |= {"phong-Phong-sphere.png", "phong-Phong-torus.png"}
    pngs = {f for f in os.listdir(out) if f.endswith(".png")} - {"contact_sheet.png"}
    assert pngs == expected
    assert set(os.listdir(out)) == expected | {"contact_sheet.png", "index.html", "gallery.json"}
    imgs = {f: load_png(out / f) for f in expected}
    for f, img in imgs.items():
        assert img.shape == (40, 48, 4), f
        assert np.isfinite(img).all()
        assert img[..., :3].std() > 0.05, f"{f} is flat"       # an object is drawn
    # the sweep changes the image: 1 tone is one flat colour inside the outline, 3 are not
    t1, t3 = imgs["toon-ToonEdges-sphere-Tones=1.png"], imgs["toon-ToonEdges-sphere-Tones=3.png"]
    assert np.abs(t1 - t3).max() > 0.1
    assert len({tuple(c) for c in (t3[..., :3] * 255).round().reshape(-1, 3)}) > \
        len({tuple(c) for c in (t1[..., :3] * 255).round().reshape(-1, 3)})
    # the default ToonEdges render is the Tones=3 one (3 is the default)
    assert np.array_equal(imgs["toon-ToonEdges-sphere.png"], t3)

    # contact sheet: 13 images, 6 columns, cells of 128 + a 20-pixel label strip
    sheet = load_png(out / "contact_sheet.png")
    assert sheet.shape[:2] == (3 * (128 + 20), 6 * 128)

    # progress: one line per render, numbered 1..N, with the median time
    lines = [ln for ln in proc.stderr.splitlines() if ln.startswith("[")]
    assert len(lines) == len(expected)
    seen = set()
    for k, ln in enumerate(lines, 1):
        m = PROGRESS.match(ln)
        assert m and int(m.group(1)) == k and int(m.group(2)) == len(expected), ln
        assert m.group(7) is not None, ln
        name = "-".join([m.group(3)[:-3], m.group(4), m.group(5)] + m.group(6).split()) + ".png"
        seen.add(name)
    assert seen == expected
    assert "[ 1/13] phong.fx Phong sphere ... " in proc.stderr
    assert "toon.fx ToonEdges sphere Tones=2 ... " in proc.stderr
    assert "13 of 13 rendered, 0 failed" in proc.stderr

    # index.html: every image, its effect/technique/mesh/parameters and a time
    text, p = check_html(out / "index.html")
    assert sorted(p.srcs) == sorted(expected)
    assert 'href="contact_sheet.png"' in text
    body = " ".join(p.text)
    assert body.count(" ms (median of 2)") == len(expected)
    assert "Tones: 1 / 2 / 3 (Fig. 32)" in body          # the knob row's heading
    for n in (1, 2, 3):
        assert f"<b>Tones={n}</b>" in text
    for word in ("toon.fx", "phong.fx", "ToonEdges", "Toon2", "mesh: torus", "mesh: sphere"):
        assert word in body
    assert "BlinnPhong" not in text


BROKEN = """// a mistake: undeclared identifier
float4 PS() : COLOR0 { return colour; }
technique T { pass p0 { PixelShader = compile ps_2_0 PS(); } }
"""

# a fake color.fx: a post-process with Brightness but no Contrast, and a technique that fails at
# run time (a loop over the 4096-iteration limit) next to one that works
COLOR = r"""#include <include\\Quad.fxh>
float Script : STANDARDSGLOBAL < string UIWidget = "none"; string ScriptClass = "scene";
    string ScriptOrder = "postprocess"; string ScriptOutput = "color";
    string Script = "Technique=Shift;"; > = 0.8;
float Brightness < string UIName = "Brightness"; string UIWidget = "Slider";
    float UIMin = -1; float UIMax = 1; > = 0.0;
int Many < string UIWidget = "None"; > = 5000;
float4 ClearColor < string UIWidget = "None"; > = { 0, 0, 0, 0 };
float2 ViewportPixelSize : VIEWPORTPIXELSIZE < string UIWidget = "None"; >;
DECLARE_QUAD_TEX(SceneTexture, SceneSampler, A8R8G8B8)
float4 ShiftPS(float2 UV : TEXCOORD0) : COLOR0
{ return float4(tex2D(SceneSamplerPoint, UV).rgb + Brightness, 1); }
technique Shift < string Script = "RenderColorTarget0=SceneTexture; ClearSetColor=ClearColor;"
    "Clear=Color; ScriptExternal=color; Pass=p0;"; > {
    pass p0 < string Script = "RenderColorTarget0=; Draw=Buffer;"; > {
        VertexShader = compile vs_3_0 ScreenQuadVS2(QUAD_TEXEL_OFFSET / ViewportPixelSize);
        PixelShader = compile ps_3_0 ShiftPS(); ZEnable = false; } }
technique Broken < string Script = "LoopByCount=Many; Pass=p0; LoopEnd=;"; > {
    pass p0 < string Script = "Draw=Buffer;"; > {
        VertexShader = compile vs_3_0 ScreenQuadVS2(QUAD_TEXEL_OFFSET / ViewportPixelSize);
        PixelShader = compile ps_3_0 ShiftPS(); ZEnable = false; } }
"""


def test_gallery_errors_are_reported_and_the_rest_renders(tmp_path):
    fx = tmp_path / "fx"
    fx.mkdir()
    shutil.copy(os.path.join(EFFECTS, "phong.fx"), fx / "phong.fx")
    shutil.copytree(os.path.join(EFFECTS, "include"), fx / "include")
    (fx / "broken.fx").write_text(BROKEN)
    (fx / "color.fx").write_text(COLOR)
    proc = gallery("--effects", str(fx), "-o", str(tmp_path / "g"), "--size", "32x32", "--frames", "1",
                   "--no-caret", cwd=tmp_path)
    egl_or_skip(proc)
    err = proc.stderr
    assert proc.returncode == 1, err
    # load error: the diagnostics, located
    assert re.search(r"broken\.fx\(2,\d+\): error X3004: undeclared identifier 'colour'", err), err
    assert re.search(r"\] broken\.fx \.\.\. FAILED", err)
    # run-time error in one technique: reported, the effect's other technique renders
    assert re.search(r"color\.fx Broken torus \.\.\. FAILED", err)
    assert "FX4008" in err
    out = tmp_path / "g"
    files = set(os.listdir(out))
    assert files == {"phong-Phong-sphere.png", "phong-Phong-torus.png", "phong-BlinnPhong-sphere.png",
                     "phong-BlinnPhong-torus.png", "color-Shift-torus.png",
                     "color-Shift-torus-Brightness=-0.2.png", "color-Shift-torus-Brightness=0.2.png",
                     "contact_sheet.png", "index.html", "gallery.json"}
    # sweep rows without their effect or parameter are skipped with a note
    assert "note: sweep procedural.fx freq (Fig. 13) skipped: no effect procedural.fx" in err
    assert "note: sweep color.fx Contrast (Fig. 23) skipped: color.fx has no parameter Contrast" in err
    # the post-process ran over the scene (phong.fx from the same folder): Brightness moves it
    lo, hi = (load_png(out / f"color-Shift-torus-Brightness={v}.png") for v in ("-0.2", "0.2"))
    mid = load_png(out / "color-Shift-torus.png")
    unclipped = (mid[..., :3] > 0.25) & (mid[..., :3] < 0.75)   # +-0.2 stays inside [0, 1]
    assert unclipped.sum() > 20
    assert_close((hi - mid)[..., :3][unclipped], 0.2, 1.01 / 255, "Brightness=0.2")
    assert_close((mid - lo)[..., :3][unclipped], 0.2, 1.01 / 255, "Brightness=-0.2")
    assert "7 of 11 rendered, 4 failed" in err   # Broken, and its two Brightness sweeps
    text, p = check_html(out / "index.html")
    assert len(p.srcs) == 7
    body = " ".join(p.text)
    assert "Failures (4)" in body and "undeclared identifier &#x27;colour&#x27;" in text
    assert "phong.fx on a torus" in body


def test_gallery_usage_errors(tmp_path):
    for args in (["--only", "nosuch"], ["--only", "phong:NoTechnique"], ["--size", "12"],
                 ["--frames", "0"]):
        proc = gallery("-o", "g", *args, cwd=tmp_path)
        assert proc.returncode == 2, (args, proc.stderr)
        assert proc.stderr.strip()
        assert not (tmp_path / "g").exists()


def test_gallery_recurses_into_subfolders(tmp_path):
    """Effect suites keep presets in subfolders: every .fx below --effects renders, named by its
    relative path; --only takes a relative path or a unique file name."""
    fx = tmp_path / "fx"
    (fx / "presets" / "Red").mkdir(parents=True)
    shutil.copy(os.path.join(EFFECTS, "phong.fx"), fx / "phong.fx")
    shutil.copy(os.path.join(EFFECTS, "phong.fx"), fx / "presets" / "Red" / "shiny.fx")
    (fx / "presets" / "edges.fx").write_text(
        "float4 VS(float4 p : POSITION) : POSITION { return p; }\n"
        "float4 PS() : COLOR { return float4(1, 0.5, 0, 1); }\n"
        "technique MainTec < string MMDPass = \"object\"; > { pass P { VertexShader = compile vs_2_0 VS();"
        " PixelShader = compile ps_2_0 PS(); } }\n"
        "technique EdgeTec < string MMDPass = \"edge\"; > { }\n")
    (fx / ".hidden").mkdir()
    shutil.copy(os.path.join(EFFECTS, "phong.fx"), fx / ".hidden" / "skip.fx")
    proc = gallery("--effects", str(fx), "-o", str(tmp_path / "g"), "--size", "16x16", "--frames", "1",
                   cwd=tmp_path)
    egl_or_skip(proc)
    assert proc.returncode == 0, proc.stderr
    files = set(os.listdir(tmp_path / "g"))
    assert "presets_Red_shiny-Phong-sphere.png" in files and "phong-Phong-sphere.png" in files
    assert not any("skip" in f for f in files)
    # a technique without passes draws nothing: noted, not rendered
    assert "presets_edges-MainTec-sphere.png" in files and not any("EdgeTec" in f for f in files)
    assert "note: presets/edges.fx: EdgeTec draw nothing (no passes), not rendered" in proc.stderr
    assert "presets/Red/shiny.fx Phong sphere" in proc.stderr
    assert "note: sweep" not in proc.stderr  # none of the paper's effects: no sweep notes
    proc = gallery("--effects", str(fx), "-o", str(tmp_path / "h"), "--size", "16x16", "--frames", "1",
                   "--only", "shiny:BlinnPhong", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert sorted(f for f in os.listdir(tmp_path / "h") if f.endswith("sphere.png")) == [
        "presets_Red_shiny-BlinnPhong-sphere.png"]
