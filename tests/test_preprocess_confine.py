"""Where `#include` may read from.

By default nowhere is off limits: `..` and absolute paths work as in every compiler (effect
suites put presets in subfolders that include `../shader/common.fxsub`).  With a root
(`root=` in the API, `--root DIR` on every command) an effect may only read files inside the
root and the -I folders (symlinks resolved); anything else is FX1507, located at the include's
file name.  The runtime side (texture files under a root) is in tests/test_resource_confine.py.
"""
from __future__ import annotations

import os
import subprocess
import sys

import pytest

from fxc.diagnostics import CODES, Diagnostics
from fxc.effect.load import run_frontend
from fxc.front.preprocess import preprocess

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def pp_file(path, **kw):
    d = Diagnostics()
    u = preprocess(str(path), diagnostics=d, **kw)
    return u, d


def codes(d):
    return [x.code for x in d.items]


@pytest.fixture
def tree(tmp_path):
    """tmp/outside/secret.fxh, tmp/proj/main.fx, tmp/proj/sub/a.fxh, tmp/inc/i.fxh"""
    (tmp_path / "outside").mkdir()
    (tmp_path / "outside" / "secret.fxh").write_text("float secret;\n")
    (tmp_path / "proj" / "sub" / "deeper").mkdir(parents=True)
    (tmp_path / "proj" / "sub" / "a.fxh").write_text("float a;\n")
    (tmp_path / "proj" / "top.fxh").write_text("float top;\n")
    (tmp_path / "inc").mkdir()
    (tmp_path / "inc" / "i.fxh").write_text("float i;\n")
    return tmp_path


def write_main(tree, body: str):
    p = tree / "proj" / "main.fx"
    p.write_text(body)
    return p


def proj(tree):
    return str(tree / "proj")


def only_fx1507(d, line: int):
    assert codes(d) == ["FX1507"], d.render()
    x = d.items[0]
    assert x.severity == "error"
    assert x.loc is not None and x.loc.line_col[0] == line
    assert "outside the root" in x.message
    return x


def test_code_is_registered():
    assert "FX1507" in CODES and "root" in CODES["FX1507"]


# -- the default: no confinement -------------------------------------------------------------
def test_dotdot_leaving_the_effect_folder_is_fine_by_default(tree):
    p = write_main(tree, '#include "../outside/secret.fxh"\n#include "../inc/i.fxh"\n')
    u, d = pp_file(p)
    assert not d.items, d.render()
    assert "float secret" in u.text and "float i" in u.text


def test_absolute_path_is_fine_by_default(tree):
    p = write_main(tree, f'#include "{tree / "outside" / "secret.fxh"}"\n')
    u, d = pp_file(p)
    assert not d.items and "float secret" in u.text


def test_preset_suite_including_upwards_checks_with_no_flag(tree):
    """The suite layout of the issue: presets in subfolders include ../shader/common.fxsub."""
    (tree / "suite" / "shader").mkdir(parents=True)
    (tree / "suite" / "presets" / "warm").mkdir(parents=True)
    (tree / "suite" / "shader" / "common.fxsub").write_text(
        "float4 Tint;\nfloat4 PS() : COLOR0 { return Tint; }\n")
    fx = tree / "suite" / "presets" / "warm" / "warm.fx"
    fx.write_text('#include "../../shader/common.fxsub"\n'
                  "technique T { pass P { PixelShader = compile ps_2_0 PS(); } }\n")
    r = run_frontend(str(fx))
    assert r.ok and not r.diagnostics.items, r.diagnostics.render()
    env = dict(os.environ, PYTHONPATH=ROOT)
    c = subprocess.run([sys.executable, "-m", "fxc", "check", str(fx)], capture_output=True, text=True, env=env)
    assert c.returncode == 0 and c.stderr == "", c.stderr


@pytest.mark.skipif(not hasattr(os, "symlink"), reason="no symlinks")
def test_symlink_pointing_outside_is_fine_by_default(tree):
    try:
        os.symlink(tree / "outside" / "secret.fxh", tree / "proj" / "link.fxh")
    except OSError:
        pytest.skip("cannot create symlinks here")
    u, d = pp_file(write_main(tree, '#include "link.fxh"\n'))
    assert not d.items and "float secret" in u.text


# -- with a root ---------------------------------------------------------------------------
def test_inside_the_root_is_fine(tree):
    (tree / "proj" / "sub" / "deeper" / "d.fxh").write_text('#include "../a.fxh"\n'
                                                          '#include "../../top.fxh"\n')
    p = write_main(tree, '#include "sub/a.fxh"\n#include "sub/../top.fxh"\n'
                         '#include "sub/deeper/d.fxh"\n')
    u, d = pp_file(p, root=proj(tree))
    assert not d.items, d.render()
    assert "float a" in u.text
    assert "float top" in u.text


def test_dotdot_escape_is_refused_and_located(tree):
    p = write_main(tree, "float before;\n#include \"../outside/secret.fxh\"\nfloat after;\n")
    u, d = pp_file(p, root=proj(tree))
    x = only_fx1507(d, 2)
    assert x.loc.line_col == (2, 10)  # at the file name
    assert "secret" not in u.text and "float after" in u.text
    assert any("secret.fxh" in n.message for n in x.notes)
    assert any(os.path.realpath(proj(tree)) in n.message for n in x.notes)  # what is allowed
    assert "FX1507" in x.render() and "^" in x.render()


def test_root_can_be_above_the_effect(tree):
    """A root is any folder: the suite's top, with presets in subfolders including upwards."""
    p = write_main(tree, '#include "../outside/secret.fxh"\n')
    u, d = pp_file(p, root=str(tree))
    assert not d.items and "float secret" in u.text


def test_dotdot_from_a_header_escaping_the_root(tree):
    (tree / "proj" / "sub" / "b.fxh").write_text('#include "../../outside/secret.fxh"\n')
    p = write_main(tree, '#include "sub/b.fxh"\n')
    u, d = pp_file(p, root=proj(tree))
    x = only_fx1507(d, 1)
    assert x.loc.file.path.endswith("b.fxh")


def test_absolute_path_outside_the_root_is_refused(tree):
    target = str(tree / "outside" / "secret.fxh")
    p = write_main(tree, f'#include "{target}"\n')
    u, d = pp_file(p, root=proj(tree))
    only_fx1507(d, 1)


def test_absolute_path_inside_the_root_is_fine(tree):
    target = str(tree / "proj" / "sub" / "a.fxh")
    p = write_main(tree, f'#include "{target}"\n')
    u, d = pp_file(p, root=proj(tree))
    assert not d.items and "float a" in u.text


def test_include_dirs_are_allowed_beside_the_root(tree):
    p = write_main(tree, '#include <i.fxh>\n#include "../inc/i.fxh"\n')
    u, d = pp_file(p, include_dirs=[str(tree / "inc")], root=proj(tree))
    # the second spelling leaves proj/ but lands in the -I folder: allowed
    assert not d.items, d.render()
    u, d = pp_file(p, root=proj(tree))  # without -I: <i.fxh> is not found, ../inc/i.fxh is outside
    assert codes(d) == ["X1507", "FX1507"]
    assert all(x.loc is not None for x in d.items)


def test_a_match_outside_is_passed_over_for_one_inside(tree):
    """The search goes on past a folder whose match is refused: `../a.fxh` from proj/ is
    tmp/a.fxh (outside), from the -I folder proj/sub/deeper it is proj/sub/a.fxh (inside)."""
    (tree / "a.fxh").write_text("float outside_copy;\n")
    p = write_main(tree, '#include "../a.fxh"\n')
    u, d = pp_file(p, include_dirs=[str(tree / "proj" / "sub" / "deeper")], root=proj(tree))
    assert not d.items, d.render()
    assert "float a" in u.text and "outside_copy" not in u.text
    u, d = pp_file(p, include_dirs=[str(tree / "proj" / "sub" / "deeper")])
    assert "outside_copy" in u.text  # without a root the first folder's file wins


@pytest.mark.skipif(not hasattr(os, "symlink"), reason="no symlinks")
def test_symlink_pointing_outside_the_root_counts_as_outside(tree):
    link = tree / "proj" / "sub" / "link.fxh"
    try:
        os.symlink(tree / "outside" / "secret.fxh", link)
        os.symlink(tree / "outside", tree / "proj" / "linkdir")
    except OSError:
        pytest.skip("cannot create symlinks here")
    p = write_main(tree, '#include "sub/link.fxh"\n#include "linkdir/secret.fxh"\n')
    u, d = pp_file(p, root=proj(tree))
    assert codes(d) == ["FX1507", "FX1507"], d.render()
    assert [x.loc.line_col[0] for x in d.items] == [1, 2]
    assert "secret" not in u.text


@pytest.mark.skipif(not hasattr(os, "symlink"), reason="no symlinks")
def test_symlink_inside_the_root_is_fine(tree):
    link = tree / "proj" / "alias.fxh"
    try:
        os.symlink(tree / "proj" / "sub" / "a.fxh", link)
    except OSError:
        pytest.skip("cannot create symlinks here")
    p = write_main(tree, '#include "alias.fxh"\n')
    u, d = pp_file(p, root=proj(tree))
    assert not d.items and "float a" in u.text


@pytest.mark.skipif(not hasattr(os, "symlink"), reason="no symlinks")
def test_root_given_through_a_symlink(tree):
    """The root is compared with symlinks resolved on both sides."""
    try:
        os.symlink(tree / "proj", tree / "projlink", target_is_directory=True)
    except OSError:
        pytest.skip("cannot create symlinks here")
    write_main(tree, '#include "sub/a.fxh"\n#include "../outside/secret.fxh"\n')
    u, d = pp_file(tree / "projlink" / "main.fx", root=str(tree / "projlink"))
    only_fx1507(d, 2)
    assert "float a" in u.text


def test_case_insensitive_match_is_confined_too(tree):
    p = write_main(tree, '#include "../OUTSIDE/Secret.fxh"\n#include "SUB/A.fxh"\n')
    u, d = pp_file(p, root=proj(tree))
    assert codes(d) == ["FX1507", "X1510"], d.render()


def test_macro_include_name_is_confined(tree):
    p = write_main(tree, '#define H "../outside/secret.fxh"\n#include H\n')
    u, d = pp_file(p, root=proj(tree))
    only_fx1507(d, 2)


def test_text_without_path_under_a_root(tree, monkeypatch):
    monkeypatch.chdir(tree / "proj")
    d = Diagnostics()
    u = preprocess(None, '#include "sub/a.fxh"\n#include "../outside/secret.fxh"\n', diagnostics=d, root=".")
    assert codes(d) == ["FX1507"]
    assert "float a" in u.text


def test_the_main_file_itself_is_not_checked(tree):
    """The caller chose the main file: only what it pulls in is confined."""
    p = write_main(tree, '#include "sub/a.fxh"\n')
    u, d = pp_file(p, root=str(tree / "inc"))
    assert codes(d) == ["FX1507"]  # sub/a.fxh is not under inc/ ...
    assert "float a" not in u.text  # ... though the main file was read


def test_run_frontend_and_load_take_a_root(tree):
    import fxc
    from fxc.diagnostics import FxError
    (tree / "outside" / "secret.fxh").write_text("float4 secret_color;\n")
    p = write_main(tree, '#include "../outside/secret.fxh"\n'
                         "float4 PS() : COLOR { return secret_color; }\n"
                         "technique T { pass P { PixelShader = compile ps_2_0 PS(); } }\n")
    r = run_frontend(str(p))
    assert r.ok, r.diagnostics.render()
    assert r.effect.root is None
    r = run_frontend(str(p), root=proj(tree))
    assert "FX1507" in codes(r.diagnostics)
    with pytest.raises(FxError):
        fxc.load(str(p), root=proj(tree))
    eff = fxc.load(str(p), root=str(tree), include_dirs=[str(tree / "inc")])
    assert eff.root == str(tree) and eff.include_dirs == (str(tree / "inc"),)
    assert "root" not in eff.to_json()  # machine-specific: not part of the effect model's JSON


def test_cli_root_flag_on_every_command(tmp_path):
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    (tmp_path / "b" / "inc.fxh").write_text("float4 k = 1;\n")
    fx = tmp_path / "a" / "x.fx"
    fx.write_text('#include "../b/inc.fxh"\nfloat4 PS() : COLOR0 { return k; }\n'
                  "technique T { pass P { PixelShader = compile ps_2_0 PS(); } }\n")
    env = dict(os.environ, PYTHONPATH=ROOT, FXC_NO_CACHE="1")

    def fxc_cli(*args):
        return subprocess.run([sys.executable, "-m", "fxc", *args], capture_output=True, text=True, env=env)

    r = fxc_cli("check", str(fx))
    assert r.returncode == 0, r.stderr
    r = fxc_cli("check", "--root", str(tmp_path / "a"), str(fx))
    assert r.returncode == 1 and "FX1507" in r.stderr and "x.fx(1," in r.stderr
    r = fxc_cli("check", f"--root={tmp_path}", str(fx))
    assert r.returncode == 0, r.stderr
    for cmd in (["info"], ["compile", "-o", str(tmp_path / "out")]):
        r = fxc_cli(*cmd, str(fx), "--root", str(tmp_path / "a"))
        assert r.returncode == 1 and "FX1507" in r.stderr, (cmd, r.stderr)
    r = fxc_cli("check", "--allow-outside-includes", str(fx))  # the old flag is gone
    assert r.returncode == 2


def test_every_effect_command_has_the_root_option():
    from fxc.app.cli import build_parser
    ap = build_parser()
    sub = next(a for a in ap._actions if a.dest == "command")
    for name in ("check", "info", "compile", "render", "gallery", "report"):
        opts = {o for a in sub.choices[name]._actions for o in a.option_strings}
        assert "--root" in opts, name
        assert "--allow-outside-includes" not in opts


def test_compile_cache_key_depends_on_the_root(tmp_path, monkeypatch):
    """A compile that succeeded without a root must not be replayed under one that refuses
    its include."""
    monkeypatch.setenv("FXC_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.delenv("FXC_NO_CACHE", raising=False)
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    (tmp_path / "b" / "inc.fxh").write_text("float4 k = 1;\n")
    fx = tmp_path / "a" / "x.fx"
    fx.write_text('#include "../b/inc.fxh"\nfloat4 VS(float4 p : POSITION) : POSITION { return p; }\n'
                  "float4 PS() : COLOR0 { return k; }\n"
                  "technique T { pass P { VertexShader = compile vs_2_0 VS();\n"
                  "                       PixelShader = compile ps_2_0 PS(); } }\n")
    from fxc.app.cli import main
    out = str(tmp_path / "out")
    assert main(["compile", str(fx), "-o", out]) == 0
    assert main(["compile", str(fx), "-o", out]) == 0  # a hit
    assert main(["compile", str(fx), "-o", out, "--root", str(tmp_path / "a")]) == 1
    assert main(["compile", str(fx), "-o", out, "--root", str(tmp_path)]) == 0
