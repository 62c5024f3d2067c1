"""What a cold `fxc compile` loads and how it leaves (the start-up cost is most of its time):
no Lark, dataclasses, typing, argparse, json or pathlib on the compile path; the quick exit
writes everything, keeps exit codes and steps aside for profilers."""
from __future__ import annotations

import os
import subprocess
import sys

from conftest import ROOT

HEAVY = ("lark", "dataclasses", "typing", "argparse", "json", "pathlib", "inspect", "shutil", "locale",
         "threading", "hashlib", "pickle",
         # pure-Python stdlib modules fxc reaches only through their C halves (_sre, _operator,
         # _bisect, _collections): re alone, with enum and functools, was ~5 ms of a cold compile
         "re", "enum", "functools", "collections", "operator", "types", "bisect", "keyword", "reprlib")


def _env(tmp_path):
    env = {k: v for k, v in os.environ.items() if k not in ("FXC_DEBUG",)}
    env["PYTHONPATH"] = str(ROOT)
    env["FXC_CACHE_DIR"] = str(tmp_path / "cache")
    env["FXC_NO_CACHE"] = "1"
    return env


def test_compile_path_imports(tmp_path):
    """Run without `site` (-S; fxc comes from PYTHONPATH): an editable install's finder, which
    site loads and which imports pathlib and re, would otherwise hide what fxc itself loads."""
    code = ("import sys\n"
            "before = set(sys.modules)\n"
            f"sys.argv = ['fxc', 'compile', {str(ROOT / 'effects' / 'phong.fx')!r}, '-o', {str(tmp_path / 'o')!r}]\n"
            "from fxc.cli import main\n"
            "assert main() == 0\n"
            f"heavy = [m for m in {HEAVY!r} if m in sys.modules and m not in before]\n"
            "assert not heavy, heavy\n")
    r = subprocess.run([sys.executable, "-S", "-c", code], capture_output=True, text=True, env=_env(tmp_path))
    assert r.returncode == 0, r.stderr[-3000:]


def test_the_fxc_command_imports_no_re(tmp_path):
    """The installed `fxc` is bin/fxc, not pip's entry-point wrapper (which imports re)."""
    script = ROOT / "bin" / "fxc"
    assert script.read_text().startswith("#!python\n")  # pip puts its interpreter there
    def imports(*args):
        r = subprocess.run([sys.executable, "-S", "-X", "importtime", *args], capture_output=True, text=True,
                           env=_env(tmp_path))
        assert r.returncode == 0, r.stderr[-3000:]
        return {line.rsplit("|", 1)[-1].strip() for line in r.stderr.splitlines() if line.startswith("import time:")}
    # without site (-S: an editable install's finder imports pathlib and re) and less what the
    # bare interpreter loads: what the command itself loads
    imported = imports(str(script), "compile", str(ROOT / "effects" / "phong.fx"), "-o", str(tmp_path / "o")) \
        - imports("-c", "pass")
    assert "fxc.backends.glsl" in imported and (tmp_path / "o" / "manifest.json").is_file()
    assert not imported & {*HEAVY, "runpy"}, sorted(imported)


def test_quick_exit_keeps_outputs_and_codes(tmp_path):
    env = _env(tmp_path)
    out = tmp_path / "out"
    r = subprocess.run([sys.executable, "-m", "fxc", "compile", str(ROOT / "effects" / "phong.fx"), "-o", str(out),
                        "--report"], capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stderr
    assert "left out" in r.stdout  # stdout is flushed before the quick exit
    assert (out / "manifest.json").read_text().endswith("}\n")
    bad = tmp_path / "bad.fx"
    bad.write_text("float x = ;\n")
    r = subprocess.run([sys.executable, "-m", "fxc", "compile", str(bad), "-o", str(tmp_path / "o2")],
                       capture_output=True, text=True, env=env)
    assert r.returncode == 1 and "X3000" in r.stderr
    r = subprocess.run([sys.executable, "-m", "fxc", "compile"], capture_output=True, text=True, env=env)
    assert r.returncode == 2 and "usage" in r.stderr


def test_profilers_still_see_the_end(tmp_path):
    """Under cProfile the quick exit steps aside, so the profile is still printed."""
    r = subprocess.run([sys.executable, "-m", "cProfile", "-s", "tottime", "-m", "fxc", "compile",
                        str(ROOT / "effects" / "phong.fx"), "-o", str(tmp_path / "o")],
                       capture_output=True, text=True, env=_env(tmp_path))
    assert r.returncode == 0, r.stderr
    assert "function calls" in r.stdout


# ------------------------------------------------------------------ regexes replaced by string tests
_SAMPLES = ["", "a", "_", "A9", "9a", "a b", "ab[1]", "ab [ 2 ]", "ab\t[x]", "ab[", "ab]", "ab[]", "ab[1]]", "[1]",
            "ab[1]x", "abc123", "abc", "123", "a1b2", "a_\u00e9", "\u0661\u0662", "ab\u00a0[3]", "x\n", "POSITION",
            "POSITION0", "POSITION12", "SV_POSITION", "SV_POSITION1", "SV_SV_POSITION", "POSITIONX", "position",
            "POSITION\u0661", "COLOR", "COLOR3", "SV_TARGET", "SV_TARGET7", "DEPTH", "DEPTH1", "SV_DEPTH",
            "SV_DEPTH1", "COLORS", "TEXCOORD0", "Technique", "Pass0", "RenderColorTarget3", "Clear", "1x"]


def test_sas_matchers_agree_with_their_regexes():
    import re

    from fxc import sas
    for m in (sas._IDENT, sas._INT, sas._NAME_DIGITS, sas._NAME_BRACKET):
        rx = re.compile(m.pattern)
        for s in _SAMPLES:
            a, b = rx.match(s), m.match(s)
            assert (a is None) == (b is None), (m.pattern, s)
            if a is not None and a.groups():
                assert a.groups() == (b.group(1), b.group(2)), (m.pattern, s)


def test_effect_string_tests_agree_with_their_regexes():
    import re

    from fxc import effect as E
    for s in _SAMPLES:
        assert E._is_position(s) == bool(re.fullmatch(r"(SV_)?POSITION\d*", s)), s
        assert E._is_pixel_output(s) == bool(re.fullmatch(r"COLOR\d*|SV_TARGET\d*|DEPTH\d*|SV_DEPTH", s)), s
        rxm = re.match(E.PROFILE._args[0], s, E.PROFILE._args[1])
        assert E.profile_stage(s) == (rxm.group("stage").lower() if rxm else None), s
    for p in ["vs_3_0", "PS_2_0", "ps_4_0_level_9_1", "ps_4_0_level_9_4", "gs_4_0", "cs_5_0\n", "vs_6_0", "fx_2_0",
              "ps_2_sw", "vs_3_0_level_9_3", "ps_", "_3_0", "Vs_1_1"]:
        rxm = re.match(E.PROFILE._args[0], p, E.PROFILE._args[1])
        assert E.profile_stage(p) == (rxm.group("stage").lower() if rxm else None), p


def test_numeric_type_names_and_intrinsic_specs_agree_with_their_regexes():
    import re

    from fxc import intrinsics as I
    from fxc import types as T
    rx = re.compile(T._NUMERIC_NAME._args[0])
    for k in sorted(T._NUMERIC_KINDS) + ["floa", "unsigned int", "x", ""]:
        for tail in ("", "1", "4", "5", "0", "x1", "x4", "x5", "1x1", "4x4", "2x3", "1x", "44", "x", "\n", "4x4\n"):
            m = rx.match(k + tail)
            assert T._numeric_name(k + tail) == (m.groups() if m else None), k + tail
    line_rx, tok_rx = re.compile(I._LINE._args[0]), re.compile(I._TOKEN._args[0])
    for line in I._SPECS + ["  F  f ( F , F )  ", "F f()", "bad", "F f(", "(x) f(F)", "F f(F) x"]:
        m = line_rx.match(line)
        assert I._line_groups(line) == (m.groups() if m else None), line
        if m:
            for tok in m.group(3).split(","):
                mt = tok_rx.match(tok.strip())
                assert I._token_groups(tok.strip()) == (mt.groups() if mt else None), tok
    for t in ["out", "out x", "out F x", "F x y", "vector<float>", "a<b>c", "a<b", "<b>", "x<y> n", "F\tx", "\u00e9"]:
        mt = tok_rx.match(t)
        assert I._token_groups(t) == (mt.groups() if mt else None), t


def test_safe_file_names():
    import re

    from fxc.compile import _safe
    for s in _SAMPLES + [None, "a/b", "x y.z-w", "\u00e9t\u00e9"]:
        assert _safe(s) == (re.sub(r"[^A-Za-z0-9_.-]", "_", s or "unnamed") or "unnamed"), s
