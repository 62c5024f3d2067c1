"""Source input an effect cannot make fxc hang on or exhaust memory with (issue 20, items 1-2).

* The main effect file (fxc check / info / compile / render, `fxc.load`) is read like an
  include, by `fxc.source.read_source_file`: only a regular file, opened without waiting for a
  FIFO writer and checked on the open descriptor; a directory, FIFO or device (/dev/zero) is
  one located X1507 line, at once.
* The source read (main file and includes together) is capped: 16 MiB by default,
  `--max-source-bytes N` / `max_source_bytes=`; over it is X1519, refused before reading.
* A preprocessor limit that cuts the unit short (output or macro expansion too large) ends the
  compile there: the cut-off text is not parsed (that took minutes and GBs).

Bounds on time are the subprocess timeouts (the old code never returned from /dev/zero or a
FIFO, and took minutes on the big inputs); peak memory is measured in a child's child
(`resource.getrusage(RUSAGE_CHILDREN)`), so other tests' subprocesses do not count."""
from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

import fxc
from conftest import ROOT
from fxc.diagnostics import FxError
from fxc.source import DEFAULT_MAX_SOURCE_BYTES, read_source_file

TIMEOUT = 30  # seconds: generous for a loaded machine; the old code ran for minutes or for ever
CLEAN = (ROOT / "effects" / "phong.fx").read_text()


def child_env(**extra) -> dict:
    """This checkout's fxc in a child, whatever its working folder."""
    e = dict(os.environ, **extra)
    e["PYTHONPATH"] = str(ROOT) + os.pathsep + e.get("PYTHONPATH", "")
    e.pop("FXC_DEBUG", None)
    return e


def fxc_cli(*args, timeout=TIMEOUT, cwd=ROOT, env=None):
    e = child_env(**(env or {}))
    return subprocess.run([sys.executable, "-m", "fxc", *args], capture_output=True, text=True, cwd=cwd,
                          env=e, timeout=timeout)


def peak_rss_mb(*args, timeout=TIMEOUT) -> tuple[subprocess.CompletedProcess, float]:
    """Run `fxc ARGS` as the child of a fresh Python and return (its result, its peak RSS in MB)."""
    code = ("import json, resource, subprocess, sys\n"
            "p = subprocess.run([sys.executable, '-m', 'fxc', *sys.argv[1:]], capture_output=True, text=True)\n"
            "print(json.dumps([p.returncode, p.stderr, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss]))\n")
    w = subprocess.run([sys.executable, "-c", code, *args], capture_output=True, text=True, cwd=ROOT,
                       env=child_env(), timeout=timeout)
    rc, err, kb = json.loads(w.stdout)
    return subprocess.CompletedProcess(args, rc, "", err), kb / 1024


@pytest.fixture
def fifo(tmp_path):
    if not hasattr(os, "mkfifo"):
        pytest.skip("no FIFOs on this system")
    p = tmp_path / "pipe.fx"
    os.mkfifo(p)  # nobody ever writes to it: reading it would wait for ever
    return p


def not_files(tmp_path, fifo):
    d = tmp_path / "folder.fx"
    d.mkdir()
    out = {"fifo": (fifo.name, "a FIFO"), "directory": (d.name, "")}  # short names: not shortened
    if os.path.exists("/dev/zero"):
        out["device"] = ("/dev/zero", "a character device")
    return out


# -- item 1: the main file must be a regular file ----------------------------------------------
@pytest.mark.parametrize("command", ["check", "info", "compile", "render"])
def test_main_file_that_is_not_a_file_is_one_located_error_at_once(tmp_path, fifo, command):
    extra = ["-o", str(tmp_path / "out")] if command == "compile" else []
    for kind, (path, what) in not_files(tmp_path, fifo).items():
        p = fxc_cli(command, str(path), *extra, cwd=tmp_path, env={"FXC_CACHE_DIR": str(tmp_path / "cache")})
        assert p.returncode == 1, (kind, p.stderr)
        lines = p.stderr.strip().splitlines()
        assert len(lines) == 1, (kind, p.stderr)
        assert lines[0].startswith(f"{path}(1,1): error X1507: failed to open source file: '{path}': "), lines
        assert what in lines[0], lines
    assert not (tmp_path / "out").exists()


def test_api_load_refuses_what_is_not_a_file(tmp_path, fifo):
    code = ("import sys, fxc\n"
            "try:\n    fxc.load(sys.argv[1])\n"
            "except fxc.diagnostics.FxError as e:\n    print(e.diagnostics[0].code, e.diagnostics[0].message)\n")
    for kind, (path, what) in not_files(tmp_path, fifo).items():
        p = subprocess.run([sys.executable, "-c", code, str(path)], capture_output=True, text=True, cwd=tmp_path,
                           env=child_env(), timeout=TIMEOUT)
        assert p.stdout.startswith("X1507 failed to open source file") and what in p.stdout, (kind, p.stdout, p.stderr)


def test_read_source_file_is_the_one_reader(tmp_path, fifo):
    f = tmp_path / "a.fx"
    f.write_bytes(b"float x;\n")
    assert read_source_file(f) == b"float x;\n"
    with pytest.raises(OSError, match="a FIFO"):
        read_source_file(fifo)
    with pytest.raises(OSError, match="9 bytes, over the source size limit of 8 bytes") as e:
        read_source_file(f, 8)
    import errno
    assert e.value.errno == errno.EFBIG
    assert read_source_file(f, 9) == b"float x;\n" and read_source_file(f, None) == b"float x;\n"


def test_an_include_that_is_a_fifo_or_device_is_refused(tmp_path, fifo):
    main = tmp_path / "main.fx"
    main.write_text(f'#include "{fifo.name}"\n#include "/dev/zero"\n' + CLEAN)
    p = fxc_cli("check", str(main))
    assert p.returncode == 1 and p.stderr.count("error X1507") == 2, p.stderr


# -- item 2: the source size cap --------------------------------------------------------------
def test_the_default_cap_is_16_mib_everywhere():
    import inspect

    from fxc.app.cli import build_parser
    from fxc.effect.load import load_effect, run_frontend
    from fxc.front.preprocess import preprocess

    assert DEFAULT_MAX_SOURCE_BYTES == 16 * 1024 * 1024
    for f in (fxc.load, load_effect, run_frontend, preprocess):
        assert inspect.signature(f).parameters["max_source_bytes"].default == DEFAULT_MAX_SOURCE_BYTES, f
    for cmd in ("check", "info", "compile", "render"):
        args = build_parser(cmd).parse_args([cmd, "x.fx"])
        assert args.max_source_bytes == DEFAULT_MAX_SOURCE_BYTES


def test_a_file_just_over_the_default_cap_fails_at_once(tmp_path):
    """16 MiB + 1 bytes of declarations: the old code preprocessed them, stopped at 16 million
    characters of output and then parsed those for minutes in GBs."""
    big = tmp_path / "big.fx"
    line = b"float x;\n"
    n = DEFAULT_MAX_SOURCE_BYTES // len(line)
    big.write_bytes(line * n + b"\n" * (DEFAULT_MAX_SOURCE_BYTES + 1 - len(line) * n))
    assert big.stat().st_size == DEFAULT_MAX_SOURCE_BYTES + 1
    p, mb = peak_rss_mb("check", "--no-caret", str(big))
    assert p.returncode == 1
    assert p.stderr.strip() == (
        f"{big}(1,1): error X1519: source file too large: 16,777,217 bytes, over the source "
        "size limit of 16,777,216 bytes (--max-source-bytes, max_source_bytes=)"), p.stderr
    assert mb < 200, mb  # not read: the interpreter and the compiler's imports


def test_max_source_bytes_flag_sets_the_cap(tmp_path):
    f = tmp_path / "phong.fx"
    f.write_text(CLEAN)
    size = f.stat().st_size
    assert fxc_cli("check", "--max-source-bytes", str(size), str(f)).returncode == 0  # the cap itself is fine
    p = fxc_cli("check", "--max-source-bytes", str(size - 1), str(f))
    assert p.returncode == 1 and "error X1519" in p.stderr and f"{size:,} bytes, over" in p.stderr, p.stderr
    p = fxc_cli("compile", "--max-source-bytes", str(size - 1), str(f), "-o", str(tmp_path / "o"))
    assert p.returncode == 1 and "error X1519" in p.stderr and not (tmp_path / "o").exists()


def test_api_max_source_bytes(tmp_path):
    f = tmp_path / "phong.fx"
    f.write_text(CLEAN)
    assert fxc.load(str(f), max_source_bytes=None).techniques
    with pytest.raises(FxError) as e:
        fxc.load(str(f), max_source_bytes=100)
    assert [d.code for d in e.value.diagnostics] == ["X1519"]
    with pytest.raises(FxError) as e:
        fxc.load(None, text=CLEAN, max_source_bytes=100)
    d = e.value.diagnostics[0]
    assert d.code == "X1519" and f"{len(CLEAN):,} characters, over the source size limit of 100 bytes" in d.message


def test_includes_count_towards_the_cap(tmp_path):
    (tmp_path / "a.fxh").write_text("// " + "a" * 97 + "\n")  # 101 bytes
    main = tmp_path / "main.fx"
    main.write_text('#include "a.fxh"\n' + CLEAN)
    cap = main.stat().st_size + 100  # the main file fits; with the include it does not
    with pytest.raises(FxError) as e:
        fxc.load(str(main), max_source_bytes=cap)
    d = e.value.diagnostics[0]
    assert d.code == "X1519" and d.message.startswith("#include 'a.fxh' is too large: the source files read"), d
    assert d.loc.line_col == (1, 10)
    assert fxc.load(str(main), max_source_bytes=cap + 1).techniques


def test_output_over_the_cap_stops_the_compile_with_bounded_memory(tmp_path):
    """A source under the cap whose preprocessed text passes 16 million characters: one X1519,
    and the cut-off text is not parsed (the old code: 131 s and 2.5 GB for this file)."""
    f = tmp_path / "decls.fx"
    f.write_bytes(b"float x;\n" * 1_800_000)  # 16.2 MB
    p, mb = peak_rss_mb("check", "--no-caret", str(f))
    assert p.returncode == 1
    assert p.stderr.strip() == f"{f}(1,1): error X1519: preprocessed output too large (more than 16000000 characters)"
    assert mb < 500, mb


def test_macro_bomb_in_a_big_file_fails_fast_with_bounded_memory(tmp_path):
    """A doubling macro at the end of 15 MB of comments: the big file earns a big substitution
    budget (1 token per character, at most 2 million), which still ends in X1519 quickly."""
    f = tmp_path / "bomb.fx"
    bomb = "#define E0 x\n" + "".join(f"#define E{i} E{i - 1} E{i - 1}\n" for i in range(1, 40)) + "E39\n"
    f.write_text(("// " + "struct" * 16_667 + "\n") * 150 + bomb)
    p, mb = peak_rss_mb("check", "--no-caret", str(f))
    assert p.returncode == 1 and "error X1519: macro expansion too large" in p.stderr, p.stderr
    assert mb < 500, mb
