"""`--root` / `root=` against a hostile effect: every way an effect can name a texture file
outside its root, each rendered, and the image must not hold one texel of the outside file's
colour (SECRET, distinctive: no placeholder or default colour is near it).  Where the name
resolves to the outside file, the warning is FX1507 naming the file; where it resolves to
nothing (a `file://` URL, a UNC or Windows path whose tails are not inside), FX4002.  Each case
is rendered once without the root too where the file IS read there, to show that the check
would see a leak (tests/test_resource_confine.py has the plain `../` and absolute cases).

Not covered here, by design: files the user names (`textures=`, `--texture`, `--input`,
`--mesh`) are not confined; hard links inside the root to a file outside cannot be told from
a file of the root (who can make them can write the root); the preview server's root is issue
19's."""
from __future__ import annotations

import json
import os
import re
import struct
import subprocess
import sys

import numpy as np
import pytest

from conftest import ROOT, gl_runtime, missing_tool
from fxc.runtime.images import save_png

SECRET = (0.8, 0.2, 0.4)
SECRET_U8 = tuple(round(c * 255) for c in SECRET) + (255,)


def has_secret(img) -> bool:
    return bool((np.abs(np.asarray(img, np.float64)[..., :3] - SECRET) < 0.05).all(axis=-1).any())


def secret_dds(kind: str) -> bytes:
    """A 4x4 A8R8G8B8 DDS of the secret colour: "2d", "cube" (six faces) or "3d" (4 slices)."""
    b, g, r, a = SECRET_U8[2], SECRET_U8[1], SECRET_U8[0], 255
    faces = {"2d": 1, "cube": 6, "3d": 4}[kind]
    flags = 0x100F | (0x800000 if kind == "3d" else 0)
    pf = struct.pack("<II4sI4I", 32, 0x41, b"\0\0\0\0", 32, 0x00FF0000, 0x0000FF00, 0x000000FF, 0xFF000000)
    caps2 = {"2d": 0, "cube": 0x200 | 0xFC00, "3d": 0x200000}[kind]
    head = struct.pack("<7I", 124, flags, 4, 4, 16, 4 if kind == "3d" else 0, 0) + b"\0" * 44 + pf
    head += struct.pack("<5I", 0x1000, caps2, 0, 0, 0)
    return b"DDS " + head + bytes([b, g, r, a]) * 16 * faces


@pytest.fixture
def tree(tmp_path):
    """tmp/outside/{secret.png, secret.dds, cube.dds, vol.dds}, tmp/proj/fx/ (the effects),
    tmp/proj/media/ with a symlink to the outside file and one to the outside folder."""
    img = np.zeros((4, 4, 4))
    img[..., :3], img[..., 3] = SECRET, 1
    out = tmp_path / "outside"
    out.mkdir()
    save_png(str(out / "secret.png"), img)
    (out / "cube.dds").write_bytes(secret_dds("cube"))
    (out / "vol.dds").write_bytes(secret_dds("3d"))
    (tmp_path / "proj" / "fx").mkdir(parents=True)
    media = tmp_path / "proj" / "media"
    media.mkdir()
    os.symlink(out / "secret.png", media / "link.png")
    os.symlink(out, media / "linked")
    return tmp_path


def textured(decl: str, sampler: str = "sampler2D", lookup: str = "tex2D(Samp, uv)") -> str:
    """An effect drawing texture `Tex` (declared by `decl`) over the whole quad."""
    return f"""{decl}
{sampler} Samp = sampler_state {{ texture = <Tex>; MinFilter = Point; MagFilter = Point; }};
float4 VS(float4 p : POSITION, float2 uv : TEXCOORD0, out float2 o : TEXCOORD0) : POSITION {{ o = uv; return p; }}
float4 PS(float2 uv : TEXCOORD0) : COLOR0 {{ return {lookup}; }}
technique T {{ pass P {{ VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); }} }}
"""


def resource(name: str) -> str:
    return textured(f'texture Tex < string ResourceName = "{name}"; >;')


@pytest.fixture(scope="module")
def rt():
    r = gl_runtime(size=(8, 8))
    yield r
    r.release()


def render(rt, fx, **load):
    import fxc
    eff = fxc.load(str(fx), **load)
    try:
        frame = rt.render(eff, mesh="quad")
    finally:
        rt.release_effect(eff)
    return np.asarray(frame, np.float64), frame.diagnostics


def abs_secret(tree) -> str:
    return str(tree / "outside" / "secret.png")


# (effect text, the warning under the root, whether the file is read without a root)
CASES = {
    # annotation and file name in other letter cases: both matched case-insensitively
    "other case": (lambda t: textured('texture Tex < string RESOURCENAME = "../../OUTSIDE/Secret.PNG"; >;'),
                   "FX1507", True),
    "windows separators": (lambda t: resource("..\\\\..\\\\outside\\\\secret.png"), "FX1507", True),
    "mixed separators": (lambda t: resource("..\\\\../outside/./secret.png"), "FX1507", True),
    "symlinked file": (lambda t: resource("../media/link.png"), "FX1507", True),
    "symlinked folder": (lambda t: resource("../media/linked/secret.png"), "FX1507", True),
    "absolute with ..": (lambda t: resource(str(t / "proj" / ".." / "outside" / "secret.png")), "FX1507", True),
    "absolute, other case": (lambda t: resource(str(t / "OUTSIDE" / "SECRET.png")), "FX1507", True),
    "file url": (lambda t: resource("file://" + abs_secret(t)), "FX4002", False),
    "file url, localhost": (lambda t: resource("file://localhost" + abs_secret(t)), "FX4002", False),
    "unc": (lambda t: resource("\\\\\\\\server\\\\share\\\\outside\\\\secret.png"), "FX4002", False),
    "windows drive": (lambda t: resource("C:\\\\Users\\\\x\\\\outside\\\\secret.png"), "FX4002", False),
    "windows drive, ..": (lambda t: resource("C:..\\\\..\\\\outside\\\\secret.png"), "FX4002", False),
    "animated texture": (lambda t: textured('texture Tex : ANIMATEDTEXTURE < string ResourceName = '
                                            '"../../outside/secret.png"; >;'), "FX1507", True),
    "cube map DDS": (lambda t: textured('texture Tex < string ResourceName = "../../outside/cube.dds"; '
                                        'string ResourceType = "CUBE"; >;', "samplerCUBE",
                                        "texCUBE(Samp, float3(1, uv * 2 - 1))"), "FX1507", True),
    "volume DDS": (lambda t: textured('texture Tex < string ResourceName = "../../outside/vol.dds"; '
                                      'string ResourceType = "3D"; >;', "sampler3D",
                                      "tex3D(Samp, float3(uv, 0.5))"), "FX1507", True),
    "volume DDS through a 2D sampler": (lambda t: resource("../../outside/vol.dds"), "FX1507", True),
    "texture declared in an array element": (lambda t: textured(
        'texture Tex < string ResourceName = "../../outside/secret.png"; >;\n'
        'texture Other[2] < string ResourceName = "../../outside/secret.png"; >;'), "FX1507", True),
}


@pytest.mark.parametrize("case", list(CASES))
def test_hostile_resource_names(rt, tree, case):
    make, code, read_without_root = CASES[case]
    fx = tree / "proj" / "fx" / "t.fx"
    fx.write_text(make(tree))
    if read_without_root:  # the check sees a leak: without the root the file is read
        img, _ = render(rt, fx)
        assert has_secret(img), f"{case}: the outside file was not read even without a root"
    img, diags = render(rt, fx, root=str(tree / "proj"))
    assert not has_secret(img), f"{case}: the outside file's pixels reach the image"
    warned = [d for d in diags if d.code == code and "'Tex'" in d.message]
    assert len(warned) == 1 and warned[0].severity == "warning", [str(d) for d in diags]
    assert warned[0].loc is not None  # at the texture's declaration
    if code == "FX1507":  # names the file the name resolves to (symlinks resolved)
        assert "outside the root folder" in warned[0].message
        assert re.search(r"resolves to '[^']*outside/(secret\.png|cube\.dds|vol\.dds)'", warned[0].message,
                         re.IGNORECASE), warned[0].message


def test_annotations_fxc_does_not_read_as_files(rt, tree):
    """`ResourceName` on a sampler, a string parameter holding a path (UIWidget file picker),
    a `Texture` annotation on a string: fxc reads files only through a texture's ResourceName,
    so none of these reaches the outside file (with or without a root)."""
    fx = tree / "proj" / "fx" / "t.fx"
    fx.write_text(f"""
string TexFile < string UIWidget = "FilePicker"; string ResourceType = "2D"; > = "{abs_secret(tree)}";
string Other < string Texture = "../../outside/secret.png"; string ResourceName = "../../outside/secret.png"; > = "x";
texture Tex;
sampler2D Samp < string ResourceName = "../../outside/secret.png"; > = sampler_state {{ texture = <Tex>; }};
sampler2D Lone < string ResourceName = "{abs_secret(tree)}"; >;
float4 VS(float4 p : POSITION, float2 uv : TEXCOORD0, out float2 o : TEXCOORD0) : POSITION {{ o = uv; return p; }}
float4 PS(float2 uv : TEXCOORD0) : COLOR0 {{ return tex2D(Samp, uv) * 0.5 + tex2D(Lone, uv) * 0.5; }}
technique T {{ pass P {{ VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); }} }}
""")
    for load in ({}, {"root": str(tree / "proj")}):
        img, _ = render(rt, fx, **load)
        assert not has_secret(img)


def test_texture_shader_beside_a_resource_name(rt, tree):
    """A texture with both a texture shader and a ResourceName outside: the shader fills it,
    the file is never read."""
    fx = tree / "proj" / "fx" / "t.fx"
    fx.write_text(textured(
        'float4 Fill(float2 p : POSITION) : COLOR { return float4(0, 0.5, 1, 1); }\n'
        'texture Tex < string function = "Fill"; int width = 8; int height = 8; '
        'string ResourceName = "../../outside/secret.png"; >;'))
    for load in ({}, {"root": str(tree / "proj")}):
        img, _ = render(rt, fx, **load)
        assert not has_secret(img) and np.allclose(img[..., :3], (0, 0.5, 1), atol=1 / 255)


def test_effect_from_text_under_a_root(rt, tree, monkeypatch):
    """`fxc.load(None, text=..., root=)`: names resolve from the working folder, still confined."""
    import fxc
    monkeypatch.chdir(tree / "proj" / "fx")
    eff = fxc.load(None, text=resource("../../outside/secret.png"), root=str(tree / "proj"))
    frame = rt.render(eff, mesh="quad")
    rt.release_effect(eff)
    assert not has_secret(frame) and any(d.code == "FX1507" for d in frame.diagnostics)


def test_root_given_through_a_symlink(rt, tree):
    """The root itself named through a symlink: compared with symlinks resolved, so a file in
    the real root is inside and the outside file is still out."""
    os.symlink(tree / "proj", tree / "alias")
    fx = tree / "proj" / "fx" / "t.fx"
    fx.write_text(resource("../../outside/secret.png"))
    img, diags = render(rt, fx, root=str(tree / "alias"))
    assert not has_secret(img) and any(d.code == "FX1507" for d in diags)


def test_device_and_fifo_textures_are_refused(tree):
    """A FIFO or a device would block or never end.  As a ResourceName it is no file (FX4002
    'not found'); given as a texture path (`textures=`, --texture: not confined, the user's)
    it is refused as not a regular file instead of blocking the render (before: it hung)."""
    fifo = tree / "proj" / "media" / "pipe.png"
    os.mkfifo(fifo)
    fx = tree / "proj" / "fx" / "t.fx"
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    for name in ("../media/pipe.png", "/dev/zero"):
        fx.write_text(resource(name))
        r = subprocess.run([sys.executable, "-m", "fxc", "render", str(fx), "--mesh", "quad", "--size", "8x8",
                            "--root", str(tree / "proj")], capture_output=True, text=True, env=env, timeout=60)
        if "FX4001" in r.stderr:
            missing_tool("no EGL OpenGL context", "CI must provide Mesa EGL")
        assert r.returncode == 0 and "warning FX" in r.stderr and "not found" in r.stderr, r.stderr
    script = ("import fxc, sys; rt = fxc.Runtime(size=(8, 8)); eff = fxc.load(sys.argv[1]); "
              "f = rt.render(eff, mesh='quad', textures={'Tex': sys.argv[2]}); "
              "print([d.message for d in f.diagnostics])")
    for path in (str(fifo), "/dev/zero"):
        r = subprocess.run([sys.executable, "-c", script, str(fx), path], capture_output=True, text=True, env=env,
                           timeout=60)
        if "FX4001" in r.stderr:
            missing_tool("no EGL OpenGL context", "CI must provide Mesa EGL")
        assert r.returncode == 0 and f"{path}: is not a regular file" in r.stdout, r.stdout + r.stderr


# ----------------------------------------------------------------------------- the command line
def fxc_cli(*args, cwd=None):
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    r = subprocess.run([sys.executable, "-m", "fxc", *args], capture_output=True, text=True, env=env, cwd=cwd,
                       timeout=300)
    if "FX4001" in r.stderr:
        missing_tool("no EGL OpenGL context", "CI must provide Mesa EGL")
    return r


POST = """
float Script : STANDARDSGLOBAL < string ScriptClass = "scene"; string ScriptOrder = "postprocess";
    string ScriptOutput = "color"; string Script = "Technique=Main;"; > = 0.8;
texture SceneTex : RENDERCOLORTARGET < float2 ViewPortRatio = {1, 1}; >;
sampler2D SceneSamp = sampler_state { Texture = <SceneTex>; MinFilter = Point; MagFilter = Point; };
float4 VS(float4 p : POSITION, float2 uv : TEXCOORD0, out float2 o : TEXCOORD0) : POSITION { o = uv; return p; }
float4 PS(float2 uv : TEXCOORD0) : COLOR0 { return tex2D(SceneSamp, uv); }
technique Main < string Script = "RenderColorTarget0=SceneTex; ScriptExternal=color; RenderColorTarget0=; Pass=P;"; > {
    pass P < string Script = "Draw=Buffer;"; > { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); } }
"""


def test_cli_scene_effect_is_confined_too(tree):
    """`fxc render POST.fx --scene HOSTILE.fx --root DIR`: the scene effect's textures are
    under the same root."""
    fx_dir = tree / "proj" / "fx"
    (fx_dir / "post.fx").write_text(POST)
    (fx_dir / "hostile.fx").write_text(resource("../../outside/secret.png"))
    raw = tree / "o.npy"
    args = ["render", str(fx_dir / "post.fx"), "--scene", str(fx_dir / "hostile.fx"), "--mesh", "quad",
            "--size", "8x8", "--raw", str(raw)]
    r = fxc_cli(*args)
    assert r.returncode == 0, r.stderr
    assert has_secret(np.load(raw))  # without the root the scene shows the file
    r = fxc_cli(*args, "--root", str(tree / "proj"))
    assert r.returncode == 0, r.stderr
    assert "hostile.fx(" in r.stderr and "warning FX1507" in r.stderr and "secret.png" in r.stderr, r.stderr
    assert not has_secret(np.load(raw))


def test_cli_gallery_with_root(tree):
    from PIL import Image
    fx_dir = tree / "proj" / "fx"
    (fx_dir / "hostile.fx").write_text(resource("../../outside/secret.png"))
    (fx_dir / "sym.fx").write_text(resource("../media/linked/secret.png"))
    out = tree / "gallery"
    r = fxc_cli("gallery", "--effects", str(fx_dir), "-o", str(out), "--size", "16x16", "--frames", "1",
                "--root", str(tree / "proj"))
    assert r.returncode == 0, r.stdout + r.stderr
    files = json.loads((out / "gallery.json").read_text())["files"]
    pngs = [n for n in files if n.endswith(".png")]
    assert len(pngs) >= 3  # two renders and the contact sheet
    for n in pngs:
        img = np.asarray(Image.open(out / n).convert("RGBA"), np.float64) / 255
        assert not has_secret(img), n
    assert (r.stdout + r.stderr).count("FX1507") >= 2


def test_report_with_root(tree):
    """`fxc report --root` (report.run_case): each case's effect is loaded under the root; the
    frames it renders (recorded here on the Runtime it is given) never hold the outside file."""
    from fxc.app.report import Case, run_case
    fx_dir = tree / "proj" / "fx"
    # (drawn on the report's mesh, a sphere: no culling, the texture's centre everywhere)
    (fx_dir / "hostile.fx").write_text(resource("../../outside/secret.png").replace(
        "tex2D(Samp, uv)", "tex2D(Samp, float2(0.5, 0.5))").replace("PixelShader = compile ps_2_0 PS();",
                                                                     "PixelShader = compile ps_2_0 PS(); CullMode = None;"))
    rt = gl_runtime(size=(8, 8))
    frames = []
    render = rt.render

    def recording(*a, **kw):
        frames.append(render(*a, **kw))
        return frames[-1]

    rt.render = recording
    try:
        for root, leaks in ((None, True), (str(tree / "proj"), False)):
            frames.clear()
            row = run_case({"rgba8": rt}, str(fx_dir), Case("t", "hostile.fx", "T", (8, 8)), frames=1, root=root)
            assert not row.error, row.error
            assert frames and all(has_secret(f) is leaks for f in frames), [np.asarray(f)[4, 4] for f in frames]
            # (warned once per effect: on the warm-up frame)
            assert any(d.code == "FX1507" for f in frames for d in f.diagnostics) is not leaks
    finally:
        rt.release()
