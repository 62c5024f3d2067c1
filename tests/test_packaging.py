"""The wheel ships the grammar and the parser loads it from there (not only from a checkout)."""
from __future__ import annotations

import os
import subprocess
import sys
import zipfile

from conftest import ROOT


def test_wheel_contains_grammar_and_parses_from_it(tmp_path):
    out = tmp_path / "wheel"
    p = subprocess.run([sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "--no-build-isolation",
                        "-w", str(out), str(ROOT)], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr[-3000:]
    whl = next(out.glob("fxc-*.whl"))
    site = tmp_path / "site"
    with zipfile.ZipFile(whl) as z:
        assert z.read("fxc/grammar/fx.lark") == (ROOT / "grammar" / "fx.lark").read_bytes()
        assert z.read("fxc/front/syntax/fx_tables.py") == (ROOT / "fxc" / "front" / "syntax" / "fx_tables.py").read_bytes()
        names = set(z.namelist())
        # the `fxc` command is a console-script entry point; Lark (which only computes the parser
        # tables) is a development extra, not a dependency
        assert z.read("fxc-0.1.0.dist-info/entry_points.txt").decode().split() == \
            ["[console_scripts]", "fxc", "=", "fxc.app.cli:run"]
        requires = [line for line in z.read("fxc-0.1.0.dist-info/METADATA").decode().splitlines()
                    if line.startswith("Requires-Dist:")]
        assert [r for r in requires if "lark" in r] == [
            'Requires-Dist: lark<2,>=1.1; extra == "dev"', 'Requires-Dist: lark<2,>=1.1; extra == "test"'], requires
        assert not any(n.startswith("fxc-0.1.0.data/scripts/") for n in names)
        # the shipped effects, their include and generated media travel too (fxc gallery's default)
        for f in (ROOT / "effects").rglob("*"):
            if f.is_file() and f.suffix in (".fx", ".fxh", ".png"):
                assert "fxc/effects/" + f.relative_to(ROOT / "effects").as_posix() in names, f
        z.extractall(site)
    # run from elsewhere with only the unpacked wheel on the path: the checkout's grammar/ is
    # not reachable, so the package data must be what loads
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(site)
    code = ("import fxc.front.syntax.parser as p, pathlib; assert 'site' in p.__file__; "
            "tu, d = p.parse_text('float4 f() : COLOR { return 1; }'); assert not d.has_errors; "
            "assert p._shipped_tables() is not None; import sys; assert 'lark' not in sys.modules; "
            "import fxc.app.gallery as g; d = g.default_effects_dir(); assert 'site' in d, d; "
            "import fxc; e = fxc.load(d + '/bump.fx'); print('ok')")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=tmp_path, env=env)
    assert r.returncode == 0 and r.stdout.strip() == "ok", r.stderr[-3000:]


def test_build_makes_sdist_and_wheel_without_warnings(tmp_path):
    """`python -m build` (offline: --no-isolation, the test venv's setuptools) makes an sdist and a
    wheel with the SPDX licence, the LICENSE file and every package declared: setuptools prints no
    warning (a package it would ignore, a deprecated licence table)."""
    out = tmp_path / "dist"
    # (without PYTHONDONTWRITEBYTECODE, whose "byte-compiling is disabled" notes are not the package's)
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    p = subprocess.run([sys.executable, "-m", "build", "--no-isolation", "--outdir", str(out), str(ROOT)],
                       capture_output=True, text=True, cwd=tmp_path, env=env)
    assert p.returncode == 0, (p.stdout + p.stderr)[-3000:]
    log = p.stdout + p.stderr
    assert "warning" not in log.lower(), log[-3000:]
    sdist = next(out.glob("fxc-*.tar.gz"))
    whl = next(out.glob("fxc-*.whl"))
    import tarfile

    with tarfile.open(sdist) as t:
        names = {n.split("/", 1)[1] for n in t.getnames() if "/" in n}
    for need in ("LICENSE", "pyproject.toml", "README.md", "grammar/fx.lark", "effects/include/Quad.fxh",
                 "effects/media/brick.png", "fxc/front/syntax/fx_tables.py"):
        assert need in names, need
    with zipfile.ZipFile(whl) as z:
        meta = z.read("fxc-0.1.0.dist-info/METADATA").decode()
        assert "License-Expression: MIT" in meta, meta[:800]
        assert "fxc-0.1.0.dist-info/licenses/LICENSE" in z.namelist()
