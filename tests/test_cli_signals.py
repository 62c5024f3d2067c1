"""SIGINT / SIGTERM on the command line (fxc/app/interrupts.py): a long render, a gallery, a
report and a compile of many files stop at the next pass boundary (or at once outside a
render), remove their partial outputs (the temporaries; a folder left empty), print the one line
`fxc: interrupted` (no traceback) and exit 130 (SIGINT) / 143 (SIGTERM).

Each child is signalled once it is under way (its first progress line, or its GL driver
loaded) and must be gone within `STOP_S` seconds: a bound set by the subprocess wait, not a
measurement (it stops within a pass; the bound leaves room for a loaded machine)."""
from __future__ import annotations

import json
import os
import queue
import shutil
import signal
import subprocess
import sys
import threading
import time

import pytest

from conftest import ROOT, gl_runtime

PHONG = str(ROOT / "effects" / "phong.fx")
STOP_S = 5.0
CODES = {signal.SIGINT: 130, signal.SIGTERM: 143}


@pytest.fixture(scope="module")
def gl():
    gl_runtime(size=(8, 8)).release()


class Child:
    """An `fxc` subprocess whose stderr lines are read as they come."""

    def __init__(self, *args, cwd=ROOT):
        env = {k: v for k, v in os.environ.items() if k != "FXC_DEBUG"}
        env.update({"PYTHONPATH": str(ROOT), "FXC_NO_CACHE": "1"})
        self.proc = subprocess.Popen([sys.executable, "-m", "fxc", *map(str, args)], cwd=cwd, env=env,
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        self.lines: queue.Queue = queue.Queue()
        self.seen: list[str] = []
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self):
        for line in self.proc.stderr:
            self.lines.put(line)
        self.lines.put(None)

    def wait_for_line(self, start: str, timeout: float = 120.0) -> str:
        end = time.monotonic() + timeout
        while True:
            line = self.lines.get(timeout=max(0.0, end - time.monotonic()))
            assert line is not None, f"ended before a line starting {start!r}: {''.join(self.seen)}"
            self.seen.append(line)
            if line.startswith(start):
                return line

    def wait_for_gl(self, timeout: float = 120.0) -> None:
        """Until the process has loaded libEGL (its Runtime is being made: main's handlers are
        in place), and a moment more, so that it is rendering."""
        end = time.monotonic() + timeout
        maps = f"/proc/{self.proc.pid}/maps"
        while "libEGL" not in open(maps).read():
            assert self.proc.poll() is None and time.monotonic() < end, "no GL context came"
            time.sleep(0.02)
        time.sleep(0.5)

    def stop(self, sig) -> tuple[int, str]:
        """Send `sig`; (exit code, the rest of stderr) once it has ended (within STOP_S)."""
        self.proc.send_signal(sig)
        rc = self.proc.wait(timeout=STOP_S)
        rest = []
        while (line := self.lines.get(timeout=10)) is not None:
            rest.append(line)
        self.proc.stdout.close()
        return rc, "".join(rest)


def _interrupted(rc, rest, sig):
    assert rc == CODES[sig], (rc, rest)
    assert rest.strip().splitlines()[-1:] == ["fxc: interrupted"], rest
    assert "Traceback" not in rest and "FX9999" not in rest, rest


def _files(folder):
    return sorted(os.path.relpath(os.path.join(d, f), folder) for d, _, fs in os.walk(folder) for f in fs)


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM], ids=["SIGINT", "SIGTERM"])
def test_a_long_render_stops_at_a_pass_boundary(tmp_path, gl, sig):
    child = Child("render", PHONG, "--size", "64x64", "--frames", "100000", "-o", tmp_path / "x.png",
                  "--raw", tmp_path / "x.npy", "--keep-targets", tmp_path / "t")
    child.wait_for_gl()
    rc, rest = child.stop(sig)
    _interrupted(rc, rest, sig)
    assert os.listdir(tmp_path) == []  # nothing half-written, no temporaries


def test_a_gallery_stops_and_lists_what_it_wrote(tmp_path, gl):
    out = tmp_path / "g"
    child = Child("gallery", "-o", out, "--only", "phong", "--only", "toon", "--only", "blur", "--size", "32x32",
                  "--frames", "200")
    child.wait_for_line("[")  # the first render is done
    rc, rest = child.stop(signal.SIGTERM)
    _interrupted(rc, rest, signal.SIGTERM)
    files = _files(out)
    assert not [f for f in files if ".fxc-tmp-" in f], files
    listed = json.loads((out / "gallery.json").read_text())["files"]
    assert sorted(listed) == [f for f in files if f != "gallery.json"] and len(listed) >= 1
    assert "index.html" not in listed  # stopped before the end


def test_a_report_stops_and_writes_nothing(tmp_path, gl):
    out = tmp_path / "r"
    child = Child("report", "-o", out, "--only", "blur", "--only", "phong", "--sizes", "32x32,48x48",
                  "--no-knobs", "--frames", "500")
    child.wait_for_line("[1/")
    rc, rest = child.stop(signal.SIGINT)
    _interrupted(rc, rest, signal.SIGINT)
    assert not out.exists()  # the folder it made, empty, removed


def test_a_compile_of_many_files_stops_between_files(tmp_path):
    src = tmp_path / "src"
    src.mkdir()
    names = [f"e{i:02d}.fx" for i in range(60)]
    for n in names:
        shutil.copy(PHONG, src / n)
    out = tmp_path / "out"
    child = Child("compile", *[src / n for n in names], "-o", out)
    child.wait_for_line(str(src / names[0]))  # "e00.fx: wrote ..."
    rc, rest = child.stop(signal.SIGTERM)
    _interrupted(rc, rest, signal.SIGTERM)
    done = sorted(os.listdir(out))
    assert 1 <= len(done) < len(names), done
    for d in done:  # every folder whole: its manifest and every file it names
        man = json.loads((out / d / "manifest.json").read_text())
        for p in man["passes"]:
            for stage in ("vertex", "fragment"):
                assert (out / d / p[stage]).is_file(), (d, p)
    assert not [f for f in _files(out) if ".fxc-tmp-" in f]


def test_outside_a_render_a_signal_stops_at_once():
    """`interrupts.handling`: outside `deferred` the handler raises at once; inside, only at
    `check` (the runtime's pass boundary) or at the end of the block; a second signal while the
    first is handled changes nothing; the previous handlers come back."""
    from fxc.app import interrupts

    before = signal.getsignal(signal.SIGTERM)
    with pytest.raises(interrupts.Interrupted) as ei:
        with interrupts.handling():
            os.kill(os.getpid(), signal.SIGTERM)
            time.sleep(1)  # (the handler runs here)
    assert ei.value.exit_code == 143 and signal.getsignal(signal.SIGTERM) is before
    reached = []
    with pytest.raises(interrupts.Interrupted) as ei:
        with interrupts.handling():
            with interrupts.deferred():
                os.kill(os.getpid(), signal.SIGINT)
                time.sleep(0.05)
                reached.append("deferred: not raised before check")
                interrupts.check()
                reached.append("not reached")
    assert reached == ["deferred: not raised before check"] and ei.value.exit_code == 130
    with pytest.raises(interrupts.Interrupted):
        with interrupts.handling():
            with interrupts.deferred():
                os.kill(os.getpid(), signal.SIGINT)
                time.sleep(0.05)
                os.kill(os.getpid(), signal.SIGTERM)  # ignored: the first one is being handled
                time.sleep(0.05)
            reached.append("not reached: raised as the block ends")
    assert reached == ["deferred: not raised before check"]


def test_the_runtime_stops_where_stop_check_raises(gl):
    """`Runtime.stop_check` runs at every pass boundary: what it raises ends the render there."""
    import fxc
    from fxc.runtime.runtime import Runtime

    effect = fxc.load(PHONG)
    calls = []

    class Stop(Exception):
        pass

    def stop():
        calls.append(1)
        if len(calls) == 7:
            raise Stop
    with Runtime(size=(8, 8)) as rt:
        rt.stop_check = stop
        with pytest.raises(Stop):
            rt.render(effect, "Phong", frames=100)
        assert len(calls) == 7  # one pass a frame: stopped in frame 7
        rt.stop_check = None
        assert rt.render(effect, "Phong").technique == "Phong"  # usable afterwards
