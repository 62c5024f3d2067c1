"""What a cold `fxc compile` loads and how it leaves: the compile path stays off the runtime's
packages (numpy, moderngl, Pillow, imagecodecs, OpenEXR) and off Lark (a development extra: the
parser's tables are prebuilt); `fxc` / `python -m fxc` write everything, keep their exit codes
and let profilers see the end.  (How long start-up takes is a benchmark row, not a test:
tools/bench_startup.py.)"""
from __future__ import annotations

import os
import subprocess
import sys

from conftest import ROOT

NOT_ON_THE_COMPILE_PATH = ("numpy", "moderngl", "glcontext", "PIL", "imagecodecs", "OpenEXR", "lark")


def _env(tmp_path):
    env = {k: v for k, v in os.environ.items() if k not in ("FXC_DEBUG",)}
    env["PYTHONPATH"] = str(ROOT)
    env["FXC_CACHE_DIR"] = str(tmp_path / "cache")
    env["FXC_NO_CACHE"] = "1"
    return env


def test_compile_path_imports(tmp_path):
    code = ("import sys\n"
            f"sys.argv = ['fxc', 'compile', {str(ROOT / 'effects' / 'phong.fx')!r}, '-o', {str(tmp_path / 'o')!r}]\n"
            "from fxc.app.cli import main\n"
            "assert main() == 0\n"
            f"bad = [m for m in {NOT_ON_THE_COMPILE_PATH!r} if m in sys.modules]\n"
            "assert not bad, bad\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=_env(tmp_path))
    assert r.returncode == 0, r.stderr[-3000:]
    assert (tmp_path / "o" / "manifest.json").is_file()


def test_the_command_keeps_outputs_and_codes(tmp_path):
    env = _env(tmp_path)
    out = tmp_path / "out"
    r = subprocess.run([sys.executable, "-m", "fxc", "compile", str(ROOT / "effects" / "phong.fx"), "-o", str(out),
                        "--report"], capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stderr
    assert "left out" in r.stdout  # stdout is flushed before the exit
    assert (out / "manifest.json").read_text().endswith("}\n")
    bad = tmp_path / "bad.fx"
    bad.write_text("float x = ;\n")
    r = subprocess.run([sys.executable, "-m", "fxc", "compile", str(bad), "-o", str(tmp_path / "o2")],
                       capture_output=True, text=True, env=env)
    assert r.returncode == 1 and "X3000" in r.stderr
    r = subprocess.run([sys.executable, "-m", "fxc", "compile"], capture_output=True, text=True, env=env)
    assert r.returncode == 2 and "usage" in r.stderr


def test_atexit_handlers_and_profilers_still_run(tmp_path):
    """The compile's frozen heap at exit changes nothing a user of the interpreter relies on."""
    code = ("import atexit, sys\n"
            "atexit.register(lambda: print('atexit ran'))\n"
            f"sys.argv = ['fxc', 'compile', {str(ROOT / 'effects' / 'phong.fx')!r}, '-o', {str(tmp_path / 'o')!r}]\n"
            "from fxc.app.cli import run\n"
            "run()\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=_env(tmp_path))
    assert r.returncode == 0 and r.stdout.strip() == "atexit ran", r.stderr[-3000:]
    r = subprocess.run([sys.executable, "-m", "cProfile", "-s", "tottime", "-m", "fxc", "compile",
                        str(ROOT / "effects" / "phong.fx"), "-o", str(tmp_path / "o")],
                       capture_output=True, text=True, env=_env(tmp_path))
    assert r.returncode == 0, r.stderr
    assert "function calls" in r.stdout
