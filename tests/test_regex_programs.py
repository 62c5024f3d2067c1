"""fxc/_regex_programs.py (tools/build_regex_programs.py): fxc's regexes precompiled for the
regex engine, so the compile path needs neither `import re` nor `re`'s compiler.  The stored
programs must make patterns equal to `re.compile`'s, cover every pattern fxc declares, and be
ignored (falling back to `re.compile`) when they are not this engine's."""
from __future__ import annotations

import re
import subprocess
import sys

import _sre
import pytest

from conftest import ROOT
from fxc import _lazy as L
from fxc import _regex_programs as T

THIS_ENGINE = T.ENGINE == (tuple(sys.version_info[:2]), _sre.MAGIC, _sre.CODESIZE)


def _tool(*args):
    return subprocess.run([sys.executable, str(ROOT / "tools" / "build_regex_programs.py"), *args],
                          capture_output=True, text=True, cwd=ROOT)


@pytest.mark.skipif(not THIS_ENGINE, reason="the table was built for another Python; it is ignored here")
def test_table_is_current():
    r = _tool("--check")
    assert r.returncode == 0, r.stderr + r.stdout


@pytest.mark.skipif(not THIS_ENGINE, reason="the table was built for another Python; it is ignored here")
def test_every_program_makes_what_re_compile_makes():
    assert len(T.PROGRAMS) >= 20
    for (pattern, flags), (out_flags, code, groups, groupindex, indexgroup) in T.PROGRAMS.items():
        made = _sre.compile(pattern, out_flags, list(code), groups, dict(groupindex), indexgroup)
        want = re.compile(pattern, flags)
        assert made == want, pattern  # Pattern equality: pattern, flags and the engine's code
        assert (made.groups, made.groupindex, made.flags) == (want.groups, want.groupindex, want.flags)


def test_compile_regex_uses_the_table_and_falls_back(monkeypatch):
    key = next(iter(T.PROGRAMS))
    monkeypatch.setattr(L, "COMPILED", {})
    if THIS_ENGINE:
        import re._compiler as C
        calls = []
        real = C.compile
        monkeypatch.setattr(C, "compile", lambda *a, **k: calls.append(a) or real(*a, **k))
        rx = L.compile_regex(*key)
        assert rx == re.compile(*key) and not calls  # from the table: re's compiler never ran
    # a pattern the table lacks, and a foreign engine's table: plain re.compile
    assert L.compile_regex("(?P<q>x+)y", L.IGNORECASE).match("XXY").group("q") == "XX"
    monkeypatch.setattr(L, "COMPILED", {})
    monkeypatch.setattr(L, "_PROGRAMS", None)
    monkeypatch.setattr(T, "ENGINE", ((2, 7), 0, 0))
    assert L._programs() == {}
    assert L.compile_regex(*key) == re.compile(*key)
    monkeypatch.setattr(L, "_PROGRAMS", None)  # undo the cached decision after the test


def test_flag_constants_and_escape_are_re_s():
    assert (L.IGNORECASE, L.MULTILINE, L.DOTALL, L.VERBOSE) == (re.I, re.M, re.S, re.X)
    text = "".join(chr(i) for i in range(0x300)) + "\u2028\U0001F600"
    assert L.escape(text) == re.escape(text)


def test_lazy_patterns_forward_and_bind():
    ns = {}
    lp = L.lazy_compile(r"a(b)", bind=(ns, "RX"))
    ns["RX"] = lp
    assert lp.match("ab").group(1) == "b"
    assert type(ns["RX"]) is re.Pattern and ns["RX"] == re.compile(r"a(b)")  # bound on first use
    assert ("a(b)", 0) in L.DECLARED
