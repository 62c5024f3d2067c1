"""What the command line does on a terminal and off it: coloured diagnostics (`--color`,
NO_COLOR, FORCE_COLOR, TERM=dumb; plain for library use and pipes) and the progress line of
batch work (check / compile of several files, gallery, report), tested through a pseudo
terminal (`pty`) and through pipes."""
from __future__ import annotations

import io
import os
import pty
import subprocess
import sys

import pytest

from conftest import ROOT, gl_runtime
from fxc.effect.load import run_frontend

BAD = "float4 PS() : COLOR\n{\n    return colour;\n    float2 t = float4(1, 2, 3, 4);\n}\n"
RED_ERROR = "\x1b[1;31merror X3004:\x1b[0m"
CLEAR = "\r\x1b[K"


def _env(extra=None, drop=("NO_COLOR", "FORCE_COLOR", "FXC_DEBUG")):
    env = {k: v for k, v in os.environ.items() if k not in drop}
    env.update({"PYTHONPATH": str(ROOT), "FXC_NO_CACHE": "1", "COLUMNS": "100", "TERM": "xterm"})
    env.update(extra or {})
    return env


def in_pty(*args, env=None, cwd=ROOT) -> tuple[int, str]:
    """Run `python -m fxc ARGS` with stdin, stdout and stderr on a pseudo terminal: (exit code,
    everything it wrote)."""
    main, child = pty.openpty()
    p = subprocess.Popen([sys.executable, "-m", "fxc", *map(str, args)], stdin=child, stdout=child, stderr=child,
                         env=_env(env), cwd=cwd, close_fds=True)
    os.close(child)
    chunks = []
    while True:
        try:
            data = os.read(main, 65536)
        except OSError:  # EIO: the child closed the terminal
            break
        if not data:
            break
        chunks.append(data)
    os.close(main)
    return p.wait(), b"".join(chunks).decode("utf-8", "replace")


def piped(*args, env=None, cwd=ROOT):
    return subprocess.run([sys.executable, "-m", "fxc", *map(str, args)], capture_output=True, text=True,
                          env=_env(env), cwd=cwd)


@pytest.fixture
def bad(tmp_path):
    f = tmp_path / "bad.fx"
    f.write_text(BAD)
    return f


# ----------------------------------------------------------------------------- colour
class _Stream(io.StringIO):
    def __init__(self, tty):
        super().__init__()
        self.tty = tty

    def isatty(self):
        return self.tty


@pytest.mark.parametrize("mode,tty,env,want", [
    ("auto", True, {}, True),
    ("auto", False, {}, False),
    ("auto", True, {"NO_COLOR": "1"}, False),
    ("auto", True, {"NO_COLOR": ""}, True),  # no-color.org: only a non-empty value counts
    ("auto", False, {"FORCE_COLOR": "1"}, True),
    ("auto", True, {"NO_COLOR": "1", "FORCE_COLOR": "1"}, False),
    ("auto", True, {"TERM": "dumb"}, False),
    ("always", False, {"NO_COLOR": "1"}, True),
    ("never", True, {"FORCE_COLOR": "1"}, False),
])
def test_use_color(mode, tty, env, want):
    from fxc.diagnostics import use_color

    assert use_color(mode, _Stream(tty), {"TERM": "xterm", **env}) is want


def test_coloured_diagnostic_text(bad):
    r = run_frontend(str(bad))
    plain, colour = r.diagnostics.render(), r.diagnostics.render(color=True)
    assert "\x1b[" not in plain  # library use: plain unless asked
    assert colour.startswith(f"\x1b[1m{bad}(3,12): \x1b[0m{RED_ERROR}\x1b[1m undeclared identifier 'colour'\x1b[0m")
    lines = colour.splitlines()
    plain_lines = plain.splitlines()
    assert lines[1] == plain_lines[1] == "        return colour;"  # the source line stays plain
    assert lines[2] == plain_lines[2].replace("^~~~~~", "\x1b[1;32m^~~~~~\x1b[0m")  # a green caret
    assert f"\x1b[1m{bad}(4,16): \x1b[0m\x1b[1;35mwarning X3206:\x1b[0m" in colour  # magenta warning
    import re
    assert re.sub(r"\x1b\[[0-9;]*m", "", colour) == plain  # the same text, only styled


def test_colour_on_a_terminal_and_not_in_a_pipe(bad):
    rc, out = in_pty("check", bad)
    assert rc == 1 and RED_ERROR in out, out
    for extra, env in (([], {"NO_COLOR": "1"}), (["--color=never"], {}), (["--color", "never"], {"FORCE_COLOR": "1"})):
        rc, out = in_pty("check", bad, *extra, env=env)
        assert rc == 1 and "error X3004" in out and "\x1b[" not in out, (extra, env, out)
    p = piped("check", bad)
    assert p.returncode == 1 and "error X3004" in p.stderr and "\x1b[" not in p.stderr
    for extra, env in ((["--color=always"], {}), ([], {"FORCE_COLOR": "1"})):
        p = piped("check", bad, *extra, env=env)
        assert p.returncode == 1 and RED_ERROR in p.stderr, (extra, env, p.stderr)


def test_colour_in_compile_and_info(bad):
    for cmd in ("compile", "info"):
        p = piped(cmd, bad, "--color=always")
        assert p.returncode == 1 and RED_ERROR in p.stderr, (cmd, p.stderr)


# ----------------------------------------------------------------------------- progress
def test_progress_line_unit():
    from fxc.app.progress import Progress, progress_for

    s = _Stream(True)
    bar = progress_for(3, s, "check")
    assert bar is not None and progress_for(3, _Stream(False)) is None and progress_for(1, _Stream(True)) is None
    bar.update(1, 3, "a.fx")
    print("a.fx(1,1): error X3000: syntax error", file=bar)  # appears above the line
    bar.update(2, 3, "b" * 500)
    bar.close()
    text = s.getvalue()
    assert text.startswith(CLEAR + "check [--------------------] 1/3 a.fx  0.0 s")
    assert CLEAR + "a.fx(1,1): error X3000: syntax error\n" + CLEAR + "check [" in text
    last = text.split(CLEAR)[-2]  # the line drawn for the long name: cut to the terminal
    assert "2/3 bbb" in last and last.rstrip().count("b") < 100 and len(last) < 100, last
    assert text.endswith(CLEAR)  # cleared at the end
    bar = Progress(0, s)
    bar.write("before any item\n")  # no line drawn before the first item
    assert s.getvalue().endswith("before any item\n")


def test_check_of_several_files_shows_progress_on_a_terminal_only(bad):
    files = [ROOT / "effects" / "phong.fx", ROOT / "effects" / "toon.fx", bad]
    rc, out = in_pty("check", *files)
    assert rc == 1 and "3/3" in out and "check [" in out and out.endswith(CLEAR), out[-300:]
    assert "error X3004" in out
    p = piped("check", *files)
    assert p.returncode == 1 and "\r" not in p.stderr and "check [" not in p.stderr


def test_compile_of_several_files_shows_progress_on_a_terminal(tmp_path):
    files = [ROOT / "effects" / "phong.fx", ROOT / "effects" / "toon.fx"]
    rc, out = in_pty("compile", *files, "-o", "o", cwd=tmp_path)
    assert rc == 0 and "compile [" in out and "2/2" in out, out
    assert "compile: 2 files into o/" in out
    p = piped("compile", *files, "-o", "o2", cwd=tmp_path)
    assert p.returncode == 0 and "\r" not in p.stderr
    assert p.stderr.splitlines() == [f"{files[0]}: wrote o2/phong.glsl/ (manifest.json)",
                                     f"{files[1]}: wrote o2/toon.glsl/ (manifest.json)"]


@pytest.fixture(scope="module")
def gl():
    gl_runtime(size=(8, 8)).release()


def test_gallery_progress_on_a_terminal_and_lines_in_a_pipe(tmp_path, gl):
    args = ("gallery", "--only", "phong", "--size", "16x16", "--frames", "1")
    rc, out = in_pty(*args, "-o", tmp_path / "a")
    assert rc == 0, out
    assert "gallery [" in out and "4/4 phong.fx BlinnPhong torus" in out and "[1/4]" not in out, out
    assert "gallery: 4 of 4 rendered" in out and out.endswith(CLEAR)
    p = piped(*args, "-o", tmp_path / "b")
    assert p.returncode == 0 and "[1/4] phong.fx Phong sphere ... " in p.stderr and "\r" not in p.stderr


def test_report_calls_its_progress_hook(tmp_path, gl):
    from fxc.app.report import main as report_main
    seen = []
    log = io.StringIO()
    rc = report_main(str(tmp_path / "r"), None, [(8, 8)], (8, 8), ["phong:Phong"], False, 1, log=log,
                     progress=lambda k, n, what: seen.append((k, n, what)))
    assert rc == 0, log.getvalue()
    assert seen == [(1, 1, "phong.fx Phong")], seen
    assert "[1/1]" not in log.getvalue()  # the hook replaces the per-row lines
    plot = [] if "matplotlib is not installed" in log.getvalue() else ["error_vs_time.png"]  # an extra
    assert sorted(os.listdir(tmp_path / "r")) == ["accuracy.csv", "accuracy.md", *plot]  # and no temporaries


def test_cached_compile_keeps_plain_text_and_colours_on_request(tmp_path):
    """The compile cache holds plain diagnostics: a coloured run compiles again (its warnings
    coloured), a plain one replays them as they were."""
    f = tmp_path / "warn.fx"
    f.write_text("float4 VS(float4 p : POSITION) : POSITION { return p; }\n"
                 "float4 PS() : COLOR0 { float2 t = float4(1, 2, 3, 4); return t.xyxy; }\n"
                 "technique T { pass P { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); } }\n")
    env = {"FXC_CACHE_DIR": str(tmp_path / "cache")}
    os_env = _env(env, drop=("NO_COLOR", "FORCE_COLOR", "FXC_DEBUG", "FXC_NO_CACHE"))
    os_env.pop("FXC_NO_CACHE", None)

    def run(*extra):
        return subprocess.run([sys.executable, "-m", "fxc", "compile", str(f), "-o", str(tmp_path / "o"), *extra],
                              capture_output=True, text=True, env=os_env)
    first = run()
    assert first.returncode == 0 and "warning X3206" in first.stderr and "\x1b[" not in first.stderr
    assert os.listdir(tmp_path / "cache")  # stored
    coloured = run("--color=always")
    assert coloured.returncode == 0 and "\x1b[1;35mwarning X3206:" in coloured.stderr, coloured.stderr
    again = run()
    assert again.stderr == first.stderr  # the entry still holds the plain text
