"""The compile cache cannot be told to write anywhere (issue 20, item 7; fxc/app/cache.py).

An entry's checksum is not a signature, so: the folder is made 0700 (entries 0600) and one owned
by another user or writable by group / others is not used (warning FX9001, once); an entry whose
output names leave `-o` (absolute, `..`, through a symlink) is corrupt (FX9001, recompiled,
nothing written outside `-o`); a forged dependency that is a FIFO cannot make a lookup hang."""
from __future__ import annotations

import marshal
import os
import stat
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import ROOT

PHONG = ROOT / "effects" / "phong.fx"
TIMEOUT = 60  # seconds: a lookup that blocked on a FIFO never returned


def run(args, cache_dir):
    env = {k: v for k, v in os.environ.items() if k not in ("FXC_DEBUG", "FXC_NO_CACHE", "XDG_CACHE_HOME")}
    env["FXC_CACHE_DIR"] = str(cache_dir)
    return subprocess.run([sys.executable, "-m", "fxc", *map(str, args)], capture_output=True, text=True,
                          cwd=ROOT, env=env, timeout=TIMEOUT)


def entries(d: Path) -> list[Path]:
    return sorted(d.rglob("*.fxcc")) if d.exists() else []


def forge(entry: Path, change) -> None:
    """Rewrite an entry with `change(payload dict)` applied and a valid checksum (what anyone who
    can write the cache folder can do)."""
    from fxc.app import cache
    data = entry.read_bytes()
    n = len(cache._MAGIC)
    payload = marshal.loads(data[n + cache._SUM:])
    change(payload)
    raw = marshal.dumps(payload)
    entry.write_bytes(cache._MAGIC + cache._digest(raw) + raw)


def compiled(tmp_path, c):
    p = run(["compile", PHONG, "-o", tmp_path / "first"], c)
    assert p.returncode == 0 and p.stderr == "", p.stderr
    (e,) = entries(c)
    return e


@pytest.mark.parametrize("name", ["../outside.txt", "ok/../../outside.txt", "ABSOLUTE"])
def test_an_entry_naming_a_file_outside_o_is_corrupt(tmp_path, name):
    c = tmp_path / "cache"
    e = compiled(tmp_path, c)
    out = tmp_path / "sub" / "out"
    target = tmp_path / "sub" / "outside.txt" if name != "ABSOLUTE" else tmp_path / "abs.txt"
    forged = str(target) if name == "ABSOLUTE" else name
    forge(e, lambda pl: pl["outputs"].append((forged, b"forged")))
    p = run(["compile", PHONG, "-o", out], c)
    assert p.returncode == 0
    assert not target.exists() and not (tmp_path / "outside.txt").exists()
    assert p.stderr.count("warning FX9001") == 1 and "corrupt" in p.stderr, p.stderr
    assert (out / "manifest.json").read_bytes() == (tmp_path / "first" / "manifest.json").read_bytes()
    p = run(["compile", PHONG, "-o", tmp_path / "third"], c)  # the recompile rewrote the entry
    assert p.returncode == 0 and p.stderr == "", p.stderr


def test_an_entry_naming_a_file_through_a_symlink_out_of_o_is_corrupt(tmp_path):
    c = tmp_path / "cache"
    e = compiled(tmp_path, c)
    out, elsewhere = tmp_path / "out", tmp_path / "elsewhere"
    out.mkdir()
    elsewhere.mkdir()
    (out / "link").symlink_to(elsewhere)
    forge(e, lambda pl: pl["outputs"].append(("link/evil.txt", b"forged")))
    p = run(["compile", PHONG, "-o", out], c)
    assert p.returncode == 0 and "warning FX9001" in p.stderr, p.stderr
    assert list(elsewhere.iterdir()) == [] and (out / "manifest.json").is_file()


def test_output_names_ok():
    from fxc.app.cache import output_names_ok
    assert output_names_ok(None, [("manifest.json", b""), ("T/P.vert", b"x")])
    for bad in ("", "/etc/x", "../x", "a/../../x", "a//b", "./a", "a\\..\\b", "C:x", "a\0b"):
        assert not output_names_ok(None, [(bad, b"")]), bad
    assert not output_names_ok(None, [("a", "text, not bytes")])


def test_a_new_cache_folder_is_private(tmp_path):
    c = tmp_path / "new" / "cache"
    compiled(tmp_path, c)
    assert stat.S_IMODE(c.stat().st_mode) == 0o700
    for e in entries(c):
        assert stat.S_IMODE(e.stat().st_mode) == 0o600
        assert stat.S_IMODE(e.parent.stat().st_mode) == 0o700


def test_a_folder_writable_by_others_is_not_used(tmp_path):
    c = tmp_path / "cache"
    e = compiled(tmp_path, c)
    forge(e, lambda pl: pl["outputs"].__setitem__(-1, ("manifest.json", b"forged")))
    c.chmod(0o777)
    for out in ("a", "b"):
        p = run(["compile", PHONG, "-o", tmp_path / out], c)
        assert p.returncode == 0
        assert p.stderr.count("warning FX9001") == 1 and "writable by group or others (mode 0777)" in p.stderr
        assert (tmp_path / out / "manifest.json").read_bytes() == (tmp_path / "first" / "manifest.json").read_bytes()
    assert entries(c) == [e]  # neither read nor written
    c.chmod(0o755)  # group/others may read: fine (ccache, pip)
    p = run(["compile", PHONG, "-o", tmp_path / "c"], c)
    assert p.stderr == "" and (tmp_path / "c" / "manifest.json").read_bytes() == b"forged"


@pytest.mark.skipif(not hasattr(os, "geteuid") or os.geteuid() != 0, reason="chown to another user needs root")
def test_a_folder_owned_by_another_user_is_not_used(tmp_path):
    c = tmp_path / "cache"
    e = compiled(tmp_path, c)
    forge(e, lambda pl: pl["outputs"].__setitem__(-1, ("manifest.json", b"forged")))
    uid = 54321
    while True:  # an unused uid
        try:
            import pwd
            pwd.getpwuid(uid)
            uid += 1
        except KeyError:
            break
    os.chown(c, uid, -1)
    p = run(["compile", PHONG, "-o", tmp_path / "a"], c)
    assert p.returncode == 0
    assert p.stderr.count("warning FX9001") == 1 and f"owned by another user (uid {uid})" in p.stderr, p.stderr
    assert (tmp_path / "a" / "manifest.json").read_bytes() == (tmp_path / "first" / "manifest.json").read_bytes()
    assert entries(c) == [e]


def test_a_forged_dependency_that_is_a_fifo_is_a_miss_not_a_hang(tmp_path):
    if not hasattr(os, "mkfifo"):
        pytest.skip("no FIFOs on this system")
    c = tmp_path / "cache"
    e = compiled(tmp_path, c)
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    forge(e, lambda pl: pl.__setitem__("deps", [(str(fifo), b"0" * 32)] + pl["deps"]))
    p = run(["compile", PHONG, "-o", tmp_path / "a"], c)
    assert p.returncode == 0 and (tmp_path / "a" / "manifest.json").is_file()
