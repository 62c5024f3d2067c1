"""Where the commands write and read: outputs through fxc/app/outputs.py (one line
`fxc: error: cannot write 'PATH': REASON`, exit 1, for a path the file system refuses; whole
files or none, the manifest last), `fxc compile` into the working folder, paths on the
command line relative to the working folder, a missing --texture / --input file an error."""
from __future__ import annotations

import errno
import json
import os
import subprocess
import sys

import numpy as np
import pytest

from conftest import ROOT, gl_runtime

PHONG = str(ROOT / "effects" / "phong.fx")
TEXTURE = str(ROOT / "effects" / "texture.fx")
GLOW = str(ROOT / "tests" / "in" / "nvidia_glow.fx")


def fxc_cli(*args, cwd=ROOT):
    env = {k: v for k, v in os.environ.items() if k != "FXC_DEBUG"}
    env.update({"PYTHONPATH": str(ROOT), "FXC_NO_CACHE": "1"})
    return subprocess.run([sys.executable, "-m", "fxc", *map(str, args)], capture_output=True, text=True,
                          cwd=cwd, env=env)


@pytest.fixture(scope="module")
def gl():
    gl_runtime(size=(8, 8)).release()


def unwritable_folder(tmp_path) -> str:
    """A folder nobody may create files in: a chmod 0555 folder, or (as root, whom modes do
    not stop) a sysfs folder, which refuses new files to everyone."""
    if os.geteuid() != 0:
        d = tmp_path / "readonly"
        d.mkdir()
        d.chmod(0o555)
        return str(d)
    assert os.path.isdir("/sys/fs"), "a Linux /sys is needed to test an unwritable folder as root"
    return "/sys/fs"


def one_error_line(p, path: str, reason: str | None = None):
    assert p.returncode == 1, (p.returncode, p.stderr)
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1, p.stderr
    assert lines[0].startswith(f"fxc: error: cannot write '{path}': "), p.stderr
    if reason:
        assert lines[0].endswith(reason), p.stderr
    assert "Traceback" not in p.stderr and "FX9999" not in p.stderr


def _bad_places(tmp_path):
    afile = tmp_path / "afile"
    afile.write_text("in the way")
    ro = unwritable_folder(tmp_path)
    return [
        (str(afile), str(afile), os.strerror(errno.ENOTDIR)),  # a file where the folder goes
        (str(afile / "sub"), str(afile), os.strerror(errno.ENOTDIR)),  # under a file
        ("/proc/fxc-out", "/proc/fxc-out", None),
        (os.path.join(ro, "fxc-out"), os.path.join(ro, "fxc-out"), None),
    ]


def test_compile_output_folder_the_file_system_refuses(tmp_path):
    for out, named, reason in _bad_places(tmp_path):
        p = fxc_cli("compile", PHONG, "-o", out)
        one_error_line(p, named, reason)
    assert (tmp_path / "afile").read_text() == "in the way"


def test_compile_several_files_into_a_refused_folder(tmp_path):
    (tmp_path / "afile").write_text("x")
    p = fxc_cli("compile", PHONG, TEXTURE, "-o", tmp_path / "afile")
    one_error_line(p, str(tmp_path / "afile"), os.strerror(errno.ENOTDIR))


def test_gallery_and_report_folders_the_file_system_refuses(tmp_path):
    for out, named, reason in _bad_places(tmp_path):
        p = fxc_cli("gallery", "-o", out, "--only", "phong", "--size", "8x8", "--frames", "1")
        one_error_line(p, named, reason)
        p = fxc_cli("report", "-o", out, "--only", "phong:Phong", "--sizes", "8x8", "--no-knobs", "--frames", "1")
        one_error_line(p, named, reason)


def test_render_outputs_the_file_system_refuses(tmp_path, gl):
    for out, named, reason in _bad_places(tmp_path):
        one_error_line(fxc_cli("render", PHONG, "--size", "8x8", "-o", out + "/x.png"), named, reason)
        one_error_line(fxc_cli("render", PHONG, "--size", "8x8", "--raw", out + "/x.npy"), named, reason)
    p = fxc_cli("render", PHONG, "--size", "8x8", "-o", tmp_path / "x.xyz")  # not an image type
    one_error_line(p, str(tmp_path / "x.xyz"))
    assert "unknown image extension" in p.stderr and not list(tmp_path.glob("*x.xyz*"))
    p = fxc_cli("render", PHONG, "--size", "8x8", "-o", tmp_path / "a" / "b" / "p.png", "--raw", tmp_path / "r.npy")
    assert p.returncode == 0, p.stderr  # folders made, the files whole, no temporaries left
    assert np.load(tmp_path / "r.npy").shape == (8, 8, 4) and sorted(os.listdir(tmp_path / "a" / "b")) == ["p.png"]


# ----------------------------------------------------------------------------- outputs.py
FILES = [("T/p0.vert", b"vertex"), ("manifest.json", b"{}"), ("T/p0.frag", b"fragment")]


def _listing(root):
    return sorted(os.path.relpath(os.path.join(d, f), root) for d, _, fs in os.walk(root) for f in fs)


def test_write_tree_renames_the_manifest_last(tmp_path, monkeypatch):
    from fxc.app import outputs

    order = []
    real = os.replace
    monkeypatch.setattr(outputs.os, "replace", lambda a, b: (order.append(os.path.basename(b)), real(a, b)))
    assert outputs.write_tree(str(tmp_path / "o"), FILES) == str(tmp_path / "o" / "manifest.json")
    assert order == ["p0.vert", "p0.frag", "manifest.json"]
    assert _listing(tmp_path / "o") == ["T/p0.frag", "T/p0.vert", "manifest.json"]
    assert (tmp_path / "o" / "T" / "p0.frag").read_bytes() == b"fragment"


def test_a_full_disk_leaves_the_previous_outputs_and_no_partial_file(tmp_path, monkeypatch):
    from fxc.app import outputs

    out = tmp_path / "o"
    outputs.write_tree(str(out), [("T/p0.vert", b"old vertex"), ("manifest.json", b"old")])
    calls = []
    real = os.write

    def full(fd, data):
        calls.append(len(data))
        if len(calls) == 2:
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        return real(fd, data)
    monkeypatch.setattr(outputs.os, "write", full)
    with pytest.raises(outputs.OutputError) as ei:
        outputs.write_tree(str(out), FILES + [("U/p1.vert", b"new folder")])
    assert str(ei.value) == f"cannot write '{out / 'T' / 'p0.frag'}': No space left on device"
    assert _listing(out) == ["T/p0.vert", "manifest.json"]  # no temporaries, no half files
    assert (out / "T" / "p0.vert").read_bytes() == b"old vertex" and (out / "manifest.json").read_bytes() == b"old"


def test_a_failed_tree_removes_the_folders_it_made(tmp_path, monkeypatch):
    from fxc.app import outputs

    (tmp_path / "o").mkdir()
    (tmp_path / "o" / "T").write_text("a file where a folder goes")
    with pytest.raises(outputs.OutputError) as ei:
        outputs.write_tree(str(tmp_path / "o"), [("Z/a", b"1"), ("T/p0.vert", b"2")])
    assert ei.value.path == str(tmp_path / "o" / "T") and ei.value.reason == os.strerror(errno.ENOTDIR)
    assert _listing(tmp_path / "o") == ["T"] and not (tmp_path / "o" / "Z").exists()  # Z/ made, removed

    def failing(fd, data):
        raise OSError(errno.EIO, os.strerror(errno.EIO))
    monkeypatch.setattr(outputs.os, "write", failing)
    with pytest.raises(outputs.OutputError, match="Input/output error"):
        outputs.write_tree(str(tmp_path / "new" / "deeper"), FILES)
    assert sorted(os.listdir(tmp_path)) == ["o"]  # new/deeper/T made by the write, all removed


def test_write_tree_refuses_names_outside_the_folder(tmp_path):
    from fxc.app import outputs

    for rel in ("../escape.txt", "a/../../escape.txt", str(tmp_path / "abs.txt")):
        with pytest.raises(outputs.OutputError, match="leaves the output folder"):
            outputs.write_tree(str(tmp_path / "o"), [(rel, b"x")])
    assert not (tmp_path / "escape.txt").exists() and not (tmp_path / "abs.txt").exists()


def test_staged_writer_errors(tmp_path):
    from fxc.app import outputs
    from fxc.runtime.errors import ImageError

    target = tmp_path / "x.png"
    with pytest.raises(ValueError):
        with outputs.staged(str(target)) as tmp:
            assert tmp.endswith(".png") and os.path.dirname(tmp) == str(tmp_path)
            open(tmp, "wb").write(b"half")
            raise ValueError("the writer broke")
    assert not list(tmp_path.iterdir())
    with pytest.raises(outputs.OutputError) as ei:  # fxc's image writer failing on the temporary file
        with outputs.staged(str(target)) as tmp:
            raise ImageError(tmp, "cannot write: No space left on device")
    assert str(ei.value) == f"cannot write '{target}': No space left on device" and not list(tmp_path.iterdir())
    (tmp_path / "d.png").mkdir()
    with pytest.raises(outputs.OutputError, match="Is a directory"):
        outputs.write_file(str(tmp_path / "d.png"), b"x")
    outputs.write_text(str(tmp_path / "new" / "t.txt"), "text")
    assert (tmp_path / "new" / "t.txt").read_text() == "text"


# ----------------------------------------------------------------------------- the working folder
def _copy_effect(folder, name="phong.fx"):
    folder.mkdir(parents=True, exist_ok=True)
    (folder / name).write_text((ROOT / "effects" / "phong.fx").read_text())
    return folder / name


def test_compile_without_o_writes_into_the_working_folder_and_says_so(tmp_path):
    src = _copy_effect(tmp_path / "src")
    work = tmp_path / "work"
    work.mkdir()
    p = fxc_cli("compile", src, cwd=work)
    assert p.returncode == 0, p.stderr
    man = json.loads((work / "phong.glsl" / "manifest.json").read_text())
    assert {x["technique"] for x in man["passes"]} == {"Phong", "BlinnPhong"}
    assert sorted(os.listdir(tmp_path / "src")) == ["phong.fx"]  # nothing beside the source
    assert f"{src}: wrote {os.path.join('phong.glsl', '')} (manifest.json)" in p.stderr, p.stderr
    p = fxc_cli("compile", src, "-t", "essl300", "-o", "given", cwd=work)  # -o: the user said where
    assert p.returncode == 0 and p.stderr == "" and (work / "given" / "manifest.json").is_file()


def test_compile_of_several_files(tmp_path):
    a = _copy_effect(tmp_path / "src", "a.fx")
    b = _copy_effect(tmp_path / "src", "b.fx")
    p = fxc_cli("compile", a, b, cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    assert (tmp_path / "a.glsl" / "manifest.json").is_file() and (tmp_path / "b.glsl" / "manifest.json").is_file()
    p = fxc_cli("compile", a, b, "-o", "out", cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    assert sorted(os.listdir(tmp_path / "out")) == ["a.glsl", "b.glsl"]
    bad = tmp_path / "src" / "bad.fx"
    bad.write_text("float4 PS() : COLOR { return nope; }\n")
    p = fxc_cli("compile", a, bad, b, "-o", "out2", cwd=tmp_path)
    assert p.returncode == 1 and "X3004" in p.stderr
    assert sorted(os.listdir(tmp_path / "out2")) == ["a.glsl", "b.glsl"]  # the others still compiled


def test_paths_are_relative_to_the_working_folder(tmp_path, gl):
    """--texture, --input, --mesh and --scene name files from the working folder, not from the
    effect's folder (files of the same names there hold something else)."""
    from PIL import Image

    work, elsewhere = tmp_path / "work", tmp_path / "fx"
    work.mkdir()
    elsewhere.mkdir()

    def solid(path, rgb):
        Image.fromarray(np.full((4, 4, 4), (*rgb, 255), np.uint8)).save(path)
    solid(work / "t.png", (255, 0, 0))
    solid(elsewhere / "t.png", (0, 0, 255))
    for f in ("texture.fx",):
        (elsewhere / f).write_text((ROOT / "effects" / f).read_text())
    p = fxc_cli("render", "../fx/texture.fx", "--size", "16x16", "--texture", "tex1=t.png", "--raw", "t.npy",
                cwd=work)
    assert p.returncode == 0, p.stderr
    a = np.load(work / "t.npy")
    lit = a[..., :3].max(axis=2) > 0.05
    assert lit.any() and (a[lit][:, 0] > a[lit][:, 2]).all()  # the working folder's red texture
    p = fxc_cli("render", GLOW, "--size", "16x16", "--input", "t.png", "--set", "Glow=0", "--raw", "g.npy", cwd=work)
    assert p.returncode == 0, p.stderr
    assert np.allclose(np.load(work / "g.npy")[..., :3], [1, 0, 0], atol=1 / 255)
    (work / "tri.obj").write_text("v -1 -1 0\nv 3 -1 0\nv -1 3 0\nf 1 2 3\n")
    (work / "scene.fx").write_text((ROOT / "effects" / "phong.fx").read_text())
    p = fxc_cli("render", GLOW, "--size", "16x16", "--scene", "scene.fx:BlinnPhong", "--mesh", "tri.obj",
                "--raw", "s.npy", cwd=work)
    assert p.returncode == 0, p.stderr
    assert np.load(work / "s.npy")[..., :3].max() > 0.05


def test_missing_texture_or_input_file_is_an_error(tmp_path):
    p = fxc_cli("render", TEXTURE, "--texture", "tex1=nope.png", "-o", "x.png", cwd=tmp_path)
    assert p.returncode == 1 and p.stderr.strip() == \
        "fxc: error FX4010: --texture tex1: cannot read 'nope.png': No such file or directory", p.stderr
    p = fxc_cli("render", GLOW, "--input", "nope.png", "--texture", f"tex1={tmp_path}", "-o", "x.png", cwd=tmp_path)
    assert p.returncode == 1
    assert p.stderr.strip().splitlines() == [
        f"fxc: error FX4010: --texture tex1: cannot read '{tmp_path}': Is a directory",
        "fxc: error FX4010: --input: cannot read 'nope.png': No such file or directory",
    ], p.stderr
    assert not list(tmp_path.iterdir())


def test_fifo_texture_file_is_refused_not_waited_on(tmp_path):
    os.mkfifo(tmp_path / "pipe.png")  # no writer: an open() of it would block for ever
    p = subprocess.run([sys.executable, "-m", "fxc", "render", TEXTURE, "--texture", "tex1=pipe.png",
                        "-o", "x.png"], capture_output=True, text=True, cwd=tmp_path, timeout=60,
                       env={**{k: v for k, v in os.environ.items() if k != "FXC_DEBUG"},
                            "PYTHONPATH": str(ROOT), "FXC_NO_CACHE": "1"})
    assert p.returncode == 1 and p.stderr.strip() == \
        "fxc: error FX4010: --texture tex1: cannot read 'pipe.png': not a regular file (a FIFO)", p.stderr


# ----------------------------------------------------------------------------- killed, full disk
def _popen(*args, cwd=ROOT, **kw):
    env = {k: v for k, v in os.environ.items() if k != "FXC_DEBUG"}
    env.update({"PYTHONPATH": str(ROOT), "FXC_NO_CACHE": "1"})
    return subprocess.Popen([sys.executable, "-m", "fxc", *map(str, args)], cwd=cwd, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kw)


def _temporaries(folder):
    return sorted(n for n in os.listdir(folder) if ".fxc-tmp-" in n)


def _gallery_is_whole(out):
    """Every image under its final name decodes to the end and gallery.json lists it with its
    SHA-256 (hidden temporaries aside)."""
    import hashlib

    from PIL import Image

    if not out.exists():
        return 0
    listed = {}
    if (out / "gallery.json").exists():  # renamed into place: whole whenever it is there
        listed = json.loads((out / "gallery.json").read_text())["files"]
    pngs = [n for n in os.listdir(out) if n.endswith(".png") and not n.startswith(".")]
    for n in pngs:
        with Image.open(out / n) as im:
            im.load()  # a truncated PNG raises here
        assert listed.get(n) == hashlib.sha256((out / n).read_bytes()).hexdigest(), (n, sorted(listed))
    return len(pngs)


def test_gallery_killed_at_any_moment_leaves_only_whole_listed_images(tmp_path, gl):
    """SIGKILL after t seconds, t spread over a whole run (stratified, seeded): never a truncated
    PNG under its final name, never one gallery.json does not list; the hidden temporaries a
    killed process cannot remove are removed by the next run into the folder."""
    import random
    import time

    out = tmp_path / "g"

    def args(i):  # two sizes by turns: each run's images differ from the last run's
        return ["gallery", "-o", out, "--only", "phong", "--only", "toon", "--size", f"{40 + 8 * (i % 2)}x48",
                "--frames", "1"]
    t0 = time.monotonic()
    p = fxc_cli(*args(0))
    whole = time.monotonic() - t0
    assert p.returncode == 0, p.stderr
    expected = _gallery_is_whole(out)
    assert expected >= 5 and _temporaries(out) == []
    rng = random.Random(20)
    kills = 6
    for i in range(kills):  # after t seconds, t stratified over a whole run's time
        proc = _popen(*args(i + 1))
        time.sleep(whole * (i + rng.random()) / kills)
        proc.kill()
        proc.communicate(timeout=60)
        _gallery_is_whole(out)
    for i in range(1, expected, 3):  # and 0-30 ms after the i-th render's line: while images are written
        proc = _popen(*args(i))
        for _ in range(i):
            proc.stderr.readline()
        time.sleep(rng.random() * 0.03)
        proc.kill()
        proc.communicate(timeout=60)
        _gallery_is_whole(out)
    p = fxc_cli(*args(0))
    assert p.returncode == 0, p.stderr
    assert _gallery_is_whole(out) == expected and _temporaries(out) == []  # the stale ones removed


def test_stale_temporaries_of_dead_processes_are_removed_by_the_next_write(tmp_path):
    from fxc.app import outputs

    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True, text=True)
    pid = int(dead.stdout)
    (tmp_path / f".x.png.fxc-tmp-{pid}-3.png").write_bytes(b"half")  # a killed fxc's
    (tmp_path / f".manifest.json.fxc-tmp-{pid}-1.json").write_bytes(b"{")
    (tmp_path / f".y.png.fxc-tmp-{os.getppid()}-1.png").write_bytes(b"live")  # a running process's: kept
    (tmp_path / "mine.fxc-tmp-1-1.png").write_bytes(b"not the pattern")  # the user's
    outputs._swept.discard(os.path.abspath(tmp_path))
    outputs.write_file(str(tmp_path / "z.txt"), b"z")
    assert sorted(os.listdir(tmp_path)) == [f".y.png.fxc-tmp-{os.getppid()}-1.png", "mine.fxc-tmp-1-1.png", "z.txt"]


def _fill(folder):
    """Fill the file system of `folder` to the last byte."""
    with open(folder / "filler", "wb", buffering=0) as f:
        for chunk in (4096, 1):
            try:
                while f.write(b"\0" * chunk):
                    pass
            except OSError as exc:
                assert exc.errno == errno.ENOSPC


def _snapshot(folder):
    return {os.path.relpath(os.path.join(d, f), folder): open(os.path.join(d, f), "rb").read()
            for d, _, fs in os.walk(folder) for f in fs}


def _full_disk_leaves_old_outputs(p, out, before, reason):
    assert p.returncode == 1, p.stderr
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"fxc: error: cannot write '{out}") and \
        lines[0].endswith(f"': {reason}"), p.stderr
    assert _snapshot(out) == before  # the old files as they were: no 0-byte file, no temporaries


def test_compile_onto_a_full_disk_tmpfs(tmp_path, gl):
    """A 64 KiB tmpfs filled up: the old outputs stay, no new folder or file stays, one line.
    (Needs mount -t tmpfs, i.e. root with CAP_SYS_ADMIN; the RLIMIT_FSIZE test below runs
    everywhere.)"""
    disk = tmp_path / "disk"
    disk.mkdir()
    m = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", str(disk)], capture_output=True, text=True)
    if m.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here ({m.stderr.strip() or m.returncode}); the RLIMIT_FSIZE test covers it")
    try:
        out = disk / "out"
        assert fxc_cli("compile", PHONG, "-o", out).returncode == 0
        before = _snapshot(out)
        _fill(disk)
        enospc = os.strerror(errno.ENOSPC)
        _full_disk_leaves_old_outputs(fxc_cli("compile", PHONG, "-t", "glsl450", "-o", out), out, before, enospc)
        p = fxc_cli("compile", PHONG, "-o", disk / "new" / "deeper")  # (mkdir may succeed, a file not)
        lines = p.stderr.strip().splitlines()
        assert p.returncode == 1 and len(lines) == 1 and lines[0].startswith(
            f"fxc: error: cannot write '{disk / 'new' / 'deeper'}") and lines[0].endswith(enospc), p.stderr
        assert not (disk / "new").exists()  # the folders it made, removed
        p = fxc_cli("gallery", "-o", disk / "g", "--only", "phong", "--size", "8x8", "--frames", "1")
        assert p.returncode == 1 and p.stderr.strip().splitlines()[-1].endswith(enospc), p.stderr
        assert sum("error" in line for line in p.stderr.splitlines()) == 1 and not (disk / "g").exists()
        p = fxc_cli("render", PHONG, "--size", "8x8", "-o", disk / "x.png", "--raw", disk / "x.npy")
        assert p.returncode == 1 and p.stderr.strip().endswith(enospc), p.stderr
        assert sorted(os.listdir(disk)) == ["filler", "out"]
    finally:
        subprocess.run(["umount", str(disk)])


def _file_size_limit(limit):
    def preexec():
        import resource
        import signal

        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # a write past the limit fails (EFBIG)
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))
    return preexec


def test_compile_past_the_file_size_limit(tmp_path):
    """ENOSPC's twin that needs no mount: RLIMIT_FSIZE in the child makes a write past the limit
    fail (EFBIG, "File too large"): the old outputs stay whole, no 0-byte p0.vert, no manifest."""
    out = tmp_path / "out"
    assert fxc_cli("compile", PHONG, "-o", out).returncode == 0
    before = _snapshot(out)
    env = {k: v for k, v in os.environ.items() if k != "FXC_DEBUG"}
    env.update({"PYTHONPATH": str(ROOT), "FXC_NO_CACHE": "1", "PYTHONDONTWRITEBYTECODE": "1"})
    for limit in (0, 600, 4000):  # the first file, a later pass, the manifest (15 KB)
        p = subprocess.run([sys.executable, "-m", "fxc", "compile", PHONG, "-t", "glsl450", "-o", str(out)],
                           capture_output=True, text=True, env=env, cwd=ROOT, preexec_fn=_file_size_limit(limit))
        _full_disk_leaves_old_outputs(p, out, before, os.strerror(errno.EFBIG))
    p = subprocess.run([sys.executable, "-m", "fxc", "compile", PHONG, "-o", str(tmp_path / "new")],
                       capture_output=True, text=True, env=env, cwd=ROOT, preexec_fn=_file_size_limit(4000))
    one_error_line(p, str(tmp_path / "new" / "manifest.json"), os.strerror(errno.EFBIG))
    assert sorted(os.listdir(tmp_path)) == ["out"]  # new/ and its technique folders removed


# ----------------------------------------------------------------------------- every output flag
def test_render_outputs_are_checked_before_rendering(tmp_path):
    """-o with an unknown extension (or none), -o / --raw under a file, --keep-targets on a file:
    one line, exit 1, before the 100,000 frames (the subprocess limit would stop them)."""
    afile = tmp_path / "afile"
    afile.write_text("in the way")
    long = ["--size", "8x8", "--frames", "100000"]
    cases = [
        (["-o", tmp_path / "x.xyz"], str(tmp_path / "x.xyz"), "unknown image extension '.xyz'"),
        (["-o", afile], str(afile), "unknown image extension '(none)'"),
        (["-o", afile / "x.png"], str(afile), os.strerror(errno.ENOTDIR)),
        (["--raw", afile / "sub" / "x.npy"], str(afile), os.strerror(errno.ENOTDIR)),
        (["--keep-targets", afile], str(afile), os.strerror(errno.ENOTDIR)),
        (["--raw", tmp_path], str(tmp_path), os.strerror(errno.EISDIR)),
        (["--reference", "-o", tmp_path / "e.png"], str(tmp_path / "e.error.png"), os.strerror(errno.EISDIR)),
    ]
    (tmp_path / "e.error.png").mkdir()  # where the error map goes
    for opts, named, reason in cases:
        p = subprocess.run([sys.executable, "-m", "fxc", "render", PHONG, *long, *map(str, opts)],
                           capture_output=True, text=True, timeout=60, cwd=ROOT,
                           env={**os.environ, "PYTHONPATH": str(ROOT)})
        one_error_line(p, named)
        assert reason in p.stderr, p.stderr
    assert afile.read_text() == "in the way" and sorted(os.listdir(tmp_path)) == ["afile", "e.error.png"]


def test_raw_onto_an_existing_file_without_extension(tmp_path, gl):
    """--raw NAME (no .npy): NAME itself holds the array (numpy.save appends .npy to a bare name:
    the old code left NAME empty and a stray temporary beside it)."""
    (tmp_path / "raw").write_text("old")
    p = fxc_cli("render", PHONG, "--size", "8x8", "--raw", tmp_path / "raw")
    assert p.returncode == 0, p.stderr
    assert np.load(tmp_path / "raw").shape == (8, 8, 4) and os.listdir(tmp_path) == ["raw"]


def test_info_graph_output_the_file_system_refuses(tmp_path):
    for out, named, reason in _bad_places(tmp_path):
        for ext in (".svg", ".png"):
            one_error_line(fxc_cli("info", PHONG, "--graph", out + "/g" + ext), named, reason)
