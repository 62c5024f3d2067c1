"""The `fxc compile` cache (fxc/app/cache.py): hits and misses, what the key covers, includes,
corrupted entries, concurrent writers, the ways to turn it off, an unwritable folder."""
from __future__ import annotations

import multiprocessing
import os
import stat
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import ROOT

PHONG = ROOT / "effects" / "phong.fx"


def run(args, cache_dir, cwd=ROOT, extra_env=None):
    env = {k: v for k, v in os.environ.items() if k not in ("FXC_DEBUG", "FXC_NO_CACHE", "XDG_CACHE_HOME")}
    env["PYTHONPATH"] = str(ROOT) + os.pathsep + env.get("PYTHONPATH", "")
    if cache_dir is not None:
        env["FXC_CACHE_DIR"] = str(cache_dir)
    env.update(extra_env or {})
    return subprocess.run([sys.executable, "-m", "fxc", *map(str, args)], capture_output=True, text=True,
                          cwd=cwd, env=env)


def entries(d: Path) -> list[Path]:
    return sorted(p for p in d.rglob("*.fxcc")) if d.exists() else []


def tree(d: Path) -> dict:
    return {p.relative_to(d).as_posix(): p.read_bytes() for p in sorted(d.rglob("*")) if p.is_file()}


def in_process(args, cache_dir, monkeypatch):
    """Run the CLI in this process; returns (rc, whether the front end ran)."""
    import fxc.effect.load as fe
    from fxc.app import cache, cli
    monkeypatch.setenv("FXC_CACHE_DIR", str(cache_dir))
    monkeypatch.delenv("FXC_NO_CACHE", raising=False)
    ran = []
    real = fe.run_frontend

    def spy(*a, **k):
        ran.append(1)
        return real(*a, **k)
    monkeypatch.setattr(fe, "run_frontend", spy)
    monkeypatch.setattr(cache, "_FINGERPRINT", None)
    rc = cli.main([str(a) for a in args])
    return rc, bool(ran)


def test_hit_replays_identical_outputs_and_skips_the_front_end(tmp_path, monkeypatch):
    c = tmp_path / "cache"
    rc, ran = in_process(["compile", PHONG, "-o", tmp_path / "a", "--report"], c, monkeypatch)
    assert rc == 0 and ran and len(entries(c)) == 1
    rc, ran = in_process(["compile", PHONG, "-o", tmp_path / "b", "--report"], c, monkeypatch)
    assert rc == 0 and not ran  # a hit: nothing preprocessed, parsed or compiled
    assert tree(tmp_path / "a") == tree(tmp_path / "b")


def test_hit_in_a_fresh_process_prints_the_same(tmp_path):
    c = tmp_path / "cache"
    p1 = run(["compile", "effects/phong.fx", "-o", tmp_path / "a", "--report"], c)
    p2 = run(["compile", "effects/phong.fx", "-o", tmp_path / "b", "--report"], c)
    assert p1.returncode == p2.returncode == 0, p1.stderr + p2.stderr
    assert (p1.stdout, p1.stderr) == (p2.stdout, p2.stderr) and "left out" in p2.stdout
    assert tree(tmp_path / "a") == tree(tmp_path / "b")
    assert len(entries(c)) == 1


@pytest.mark.parametrize("extra", [["-t", "glsl450"], ["--technique", "BlinnPhong"], ["-D", "X=1"],
                                   ["-I", "effects"], ["--report"], ["--no-caret"]])
def test_options_change_the_key(tmp_path, monkeypatch, extra):
    c = tmp_path / "cache"
    assert in_process(["compile", PHONG, "-o", tmp_path / "a"], c, monkeypatch) == (0, True)
    rc, ran = in_process(["compile", PHONG, "-o", tmp_path / "b", *extra], c, monkeypatch)
    assert rc == 0 and ran and len(entries(c)) == 2


def test_output_folder_is_not_part_of_the_key(tmp_path, monkeypatch):
    c = tmp_path / "cache"
    in_process(["compile", PHONG, "-o", tmp_path / "a"], c, monkeypatch)
    assert in_process(["compile", PHONG, "-o", tmp_path / "elsewhere"], c, monkeypatch) == (0, False)
    assert (tmp_path / "elsewhere" / "manifest.json").is_file()


def test_include_change_invalidates(tmp_path, monkeypatch):
    c = tmp_path / "cache"
    (tmp_path / "inc").mkdir()
    inc = tmp_path / "inc" / "colour.fxh"
    inc.write_text("#define TINT float4(1, 0, 0, 1)\n")
    fx = tmp_path / "e.fx"
    fx.write_text('#include "inc/colour.fxh"\n'
                  "float4 PS() : COLOR0 { return TINT; }\n"
                  "float4 VS(float4 p : POSITION) : POSITION { return p; }\n"
                  "technique T { pass p0 { VertexShader = compile vs_2_0 VS(); "
                  "PixelShader = compile ps_2_0 PS(); } }\n")
    out = tmp_path / "o"
    assert in_process(["compile", fx, "-o", out], c, monkeypatch) == (0, True)
    assert in_process(["compile", fx, "-o", out], c, monkeypatch) == (0, False)
    first = (out / "T" / "p0.frag").read_text()
    inc.write_text("#define TINT float4(0, 0, 1, 1)\n")
    assert in_process(["compile", fx, "-o", out], c, monkeypatch) == (0, True)
    second = (out / "T" / "p0.frag").read_text()
    assert first != second
    assert in_process(["compile", fx, "-o", out], c, monkeypatch) == (0, False)  # the new entry
    fx.write_text(fx.read_text() + "\n// edited\n")
    assert in_process(["compile", fx, "-o", out], c, monkeypatch) == (0, True)


@pytest.mark.parametrize("damage", ["truncate", "garble", "empty", "junk"])
def test_corrupted_entry_is_ignored_and_rewritten(tmp_path, monkeypatch, damage):
    c = tmp_path / "cache"
    in_process(["compile", PHONG, "-o", tmp_path / "a"], c, monkeypatch)
    (entry,) = entries(c)
    good = entry.read_bytes()
    data = {"truncate": good[: len(good) // 2], "garble": good[:-40] + bytes(40), "empty": b"",
            "junk": b"FXCC1\n" + os.urandom(100)}[damage]
    entry.write_bytes(data)
    rc, ran = in_process(["compile", PHONG, "-o", tmp_path / "b"], c, monkeypatch)
    assert rc == 0 and ran
    assert tree(tmp_path / "a") == tree(tmp_path / "b")
    assert entry.read_bytes() == good  # rewritten
    assert in_process(["compile", PHONG, "-o", tmp_path / "c"], c, monkeypatch) == (0, False)


def _worker(args):
    cache_dir, out = args
    p = run(["compile", "effects/phong.fx", "-o", out], cache_dir)
    return p.returncode, p.stderr


def test_concurrent_writers(tmp_path):
    c = tmp_path / "cache"
    outs = [tmp_path / f"o{i}" for i in range(4)]
    with multiprocessing.get_context("spawn").Pool(4) as pool:
        results = pool.map(_worker, [(c, o) for o in outs])
    assert all(rc == 0 for rc, _ in results), results
    trees = [tree(o) for o in outs]
    assert all(t == trees[0] for t in trees) and trees[0]
    assert len(entries(c)) == 1
    assert not [p for p in c.rglob("*") if p.is_file() and not p.name.endswith(".fxcc")]  # no temp files left
    p = run(["compile", "effects/phong.fx", "-o", tmp_path / "again"], c)
    assert p.returncode == 0 and tree(tmp_path / "again") == trees[0]


def test_disabled_modes_write_nothing(tmp_path):
    c = tmp_path / "cache"
    assert run(["compile", "effects/phong.fx", "-o", tmp_path / "a", "--no-cache"], c).returncode == 0
    assert run(["compile", "effects/phong.fx", "-o", tmp_path / "b"], c,
               extra_env={"FXC_NO_CACHE": "1"}).returncode == 0
    assert not c.exists()
    assert tree(tmp_path / "a") == tree(tmp_path / "b")


def test_location_follows_xdg_then_home(tmp_path, monkeypatch):
    from fxc.app import cache
    monkeypatch.delenv("FXC_NO_CACHE", raising=False)
    monkeypatch.setenv("FXC_CACHE_DIR", str(tmp_path / "explicit"))
    assert cache.cache_dir() == str(tmp_path / "explicit")
    monkeypatch.delenv("FXC_CACHE_DIR")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert cache.cache_dir() == os.path.join(str(tmp_path / "xdg"), "fxc")
    monkeypatch.delenv("XDG_CACHE_HOME")
    monkeypatch.setenv("HOME", str(tmp_path / "home"))
    assert cache.cache_dir() == os.path.join(str(tmp_path / "home"), ".cache", "fxc")
    monkeypatch.setenv("FXC_NO_CACHE", "1")
    assert cache.cache_dir() is None


@pytest.mark.skipif(hasattr(os, "geteuid") and os.geteuid() == 0, reason="root ignores permissions")
def test_unwritable_cache_dir_is_silent(tmp_path):
    c = tmp_path / "ro"
    c.mkdir()
    c.chmod(stat.S_IRUSR | stat.S_IXUSR)
    try:
        p = run(["compile", "effects/phong.fx", "-o", tmp_path / "a"], c)
        assert p.returncode == 0 and p.stderr == "" and not entries(c)
    finally:
        c.chmod(stat.S_IRWXU)


def test_uncreatable_cache_dir_is_silent(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    p = run(["compile", "effects/phong.fx", "-o", tmp_path / "a"], blocker / "cache")
    assert p.returncode == 0 and p.stderr == ""
    assert (tmp_path / "a" / "manifest.json").is_file() and blocker.read_text() == "not a folder"


def test_errors_are_not_cached(tmp_path):
    c = tmp_path / "cache"
    for _ in range(2):
        p = run(["compile", "tests/errors/undeclared_identifier.fx", "-o", tmp_path / "o"], c)
        assert p.returncode == 1 and "X3004" in p.stderr
    assert not entries(c)
