"""#include confinement: an effect may only include files inside its own folder tree and the -I
folders (symlinks resolved); anything else is FX1507, located at the include's file name,
unless `allow_outside_includes=True`."""
from __future__ import annotations

import os

import pytest

from fxc.diagnostics import CODES, Diagnostics
from fxc.frontend import run_frontend
from fxc.preprocess import preprocess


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


def only_fx1507(d, line: int):
    assert codes(d) == ["FX1507"], d.render()
    x = d.items[0]
    assert x.loc is not None and x.loc.line_col[0] == line
    assert "outside" in x.message
    return x


def test_code_is_registered():
    assert "FX1507" in CODES


def test_inside_the_tree_is_fine(tree):
    (tree / "proj" / "sub" / "deeper" / "d.fxh").write_text('#include "../a.fxh"\n'
                                                          '#include "../../top.fxh"\n')
    p = write_main(tree, '#include "sub/a.fxh"\n#include "sub/../top.fxh"\n'
                         '#include "sub/deeper/d.fxh"\n')
    u, d = pp_file(p)
    assert not d.items, d.render()
    assert "float a" in u.text
    assert "float top" in u.text


def test_dotdot_escape_is_refused_and_located(tree):
    p = write_main(tree, "float before;\n#include \"../outside/secret.fxh\"\nfloat after;\n")
    u, d = pp_file(p)
    x = only_fx1507(d, 2)
    assert x.loc.line_col == (2, 10)  # at the file name
    assert "secret" not in u.text and "float after" in u.text
    assert any("secret.fxh" in n.message for n in x.notes)
    assert "FX1507" in x.render() and "^" in x.render()


def test_dotdot_from_a_header_escaping_the_tree(tree):
    (tree / "proj" / "sub" / "b.fxh").write_text('#include "../../outside/secret.fxh"\n')
    p = write_main(tree, '#include "sub/b.fxh"\n')
    u, d = pp_file(p)
    x = only_fx1507(d, 1)
    assert x.loc.file.path.endswith("b.fxh")


def test_absolute_path_outside_is_refused(tree):
    target = str(tree / "outside" / "secret.fxh")
    p = write_main(tree, f'#include "{target}"\n')
    u, d = pp_file(p)
    only_fx1507(d, 1)
    # with the option it is read
    u, d = pp_file(p, allow_outside_includes=True)
    assert not d.items and "float secret" in u.text


def test_absolute_path_inside_is_fine(tree):
    target = str(tree / "proj" / "sub" / "a.fxh")
    p = write_main(tree, f'#include "{target}"\n')
    u, d = pp_file(p)
    assert not d.items and "float a" in u.text


def test_include_dirs_are_allowed_roots(tree):
    p = write_main(tree, '#include <i.fxh>\n#include "../inc/i.fxh"\n')
    u, d = pp_file(p, include_dirs=[str(tree / "inc")])
    # the second spelling leaves proj/ but lands in the -I folder: allowed
    assert not d.items, d.render()
    u, d = pp_file(p)  # without -I: <i.fxh> is not found, ../inc/i.fxh is outside
    assert codes(d) == ["X1507", "FX1507"]
    assert all(x.loc is not None for x in d.items)


def test_option_allows_dotdot(tree):
    p = write_main(tree, '#include "../outside/secret.fxh"\n')
    u, d = pp_file(p, allow_outside_includes=True)
    assert not d.items and "float secret" in u.text


@pytest.mark.skipif(not hasattr(os, "symlink"), reason="no symlinks")
def test_symlink_pointing_outside_counts_as_outside(tree):
    link = tree / "proj" / "sub" / "link.fxh"
    try:
        os.symlink(tree / "outside" / "secret.fxh", link)
        os.symlink(tree / "outside", tree / "proj" / "linkdir")
    except OSError:
        pytest.skip("cannot create symlinks here")
    p = write_main(tree, '#include "sub/link.fxh"\n#include "linkdir/secret.fxh"\n')
    u, d = pp_file(p)
    assert codes(d) == ["FX1507", "FX1507"], d.render()
    assert [x.loc.line_col[0] for x in d.items] == [1, 2]
    assert "secret" not in u.text
    u, d = pp_file(p, allow_outside_includes=True)
    assert not d.items


@pytest.mark.skipif(not hasattr(os, "symlink"), reason="no symlinks")
def test_symlink_inside_the_tree_is_fine(tree):
    link = tree / "proj" / "alias.fxh"
    try:
        os.symlink(tree / "proj" / "sub" / "a.fxh", link)
    except OSError:
        pytest.skip("cannot create symlinks here")
    p = write_main(tree, '#include "alias.fxh"\n')
    u, d = pp_file(p)
    assert not d.items and "float a" in u.text


@pytest.mark.skipif(not hasattr(os, "symlink"), reason="no symlinks")
def test_effect_folder_reached_through_a_symlink(tree):
    """The main file's folder is itself a symlink: its tree is the resolved one."""
    try:
        os.symlink(tree / "proj", tree / "projlink", target_is_directory=True)
    except OSError:
        pytest.skip("cannot create symlinks here")
    write_main(tree, '#include "sub/a.fxh"\n#include "../outside/secret.fxh"\n')
    u, d = pp_file(tree / "projlink" / "main.fx")
    only_fx1507(d, 2)
    assert "float a" in u.text


def test_case_insensitive_match_is_confined_too(tree):
    p = write_main(tree, '#include "../OUTSIDE/Secret.fxh"\n#include "SUB/A.fxh"\n')
    u, d = pp_file(p)
    assert codes(d) == ["FX1507", "X1510"], d.render()


def test_macro_include_name_is_confined(tree):
    p = write_main(tree, '#define H "../outside/secret.fxh"\n#include H\n')
    u, d = pp_file(p)
    only_fx1507(d, 2)


def test_text_without_path_is_confined_to_the_working_directory(tree, monkeypatch):
    monkeypatch.chdir(tree / "proj")
    d = Diagnostics()
    u = preprocess(None, '#include "sub/a.fxh"\n#include "../outside/secret.fxh"\n', diagnostics=d)
    assert codes(d) == ["FX1507"]
    assert "float a" in u.text


def test_run_frontend_passes_the_option_through(tree):
    (tree / "outside" / "secret.fxh").write_text("float4 secret_color;\n")
    p = write_main(tree, '#include "../outside/secret.fxh"\n'
                         "float4 PS() : COLOR { return secret_color; }\n"
                         "technique T { pass P { PixelShader = compile ps_2_0 PS(); } }\n")
    r = run_frontend(str(p))
    assert "FX1507" in [x.code for x in r.diagnostics.items]
    r = run_frontend(str(p), allow_outside_includes=True)
    assert r.ok, r.diagnostics.render()


def test_cli_flag_allows_outside_includes(tmp_path):
    import subprocess
    import sys
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    (tmp_path / "b" / "inc.fxh").write_text("float4 k = 1;\n")
    fx = tmp_path / "a" / "x.fx"
    fx.write_text('#include "../b/inc.fxh"\nfloat4 PS() : COLOR0 { return k; }\n')
    env = dict(os.environ, PYTHONPATH=root)
    r = subprocess.run([sys.executable, "-m", "fxc", "check", str(fx)], capture_output=True, text=True, env=env)
    assert r.returncode == 1 and "FX1507" in r.stderr and "x.fx(1," in r.stderr
    r = subprocess.run([sys.executable, "-m", "fxc", "check", "--allow-outside-includes", str(fx)],
                       capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stderr
    import fxc
    from fxc.diagnostics import FxError
    with pytest.raises(FxError):
        fxc.load(str(fx))
    assert fxc.load(str(fx), allow_outside_includes=True).parameter("k") is not None
