"""Numbers on the command line are HLSL literals, read by the front end's own rule
(`fxc.front.syntax.builder.number_literal`: the grammar's FLOAT and INT tokens): `--set`,
`--rotate`, `--time`, `--frames`; `--size` is decimal.  Not Python's syntax (`1_0`, `inf`,
`nan`, `0x1.8p3`): a usage error (exit 2).  Camera and time values must be finite as a float
(usage error); a `--set` value past float's range gets the runtime's FX4006 warning, never
numpy's overflow RuntimeWarning."""
from __future__ import annotations

import os
import subprocess
import sys
import warnings

import pytest

from conftest import ROOT, gl_runtime

PHONG = str(ROOT / "effects" / "phong.fx")

ACCEPTED = {
    "10": 10, "0x1F": 31, "0X1f": 31, "017": 15, "08": 8, "3u": 3, "2L": 2, "3ul": 3,
    "1.5": 1.5, "1.": 1.0, ".5": 0.5, "1e3": 1000.0, "1E-3": 0.001, "2.5f": 2.5, "1.0h": 1.0, "1.0lf": 1.0,
    "2e3F": 2000.0,
}
REJECTED = ["1_0", "0x1.8p3", "inf", "nan", "Infinity", "+1", " 1", "1 ", "1e", ".", "0x", "1f", "1.5.2", "٣",
            "1" * 101, "", "0b101", "1,0"]


def fxc_cli(*args):
    env = {k: v for k, v in os.environ.items() if k != "FXC_DEBUG"}
    env.update({"PYTHONPATH": str(ROOT), "FXC_NO_CACHE": "1"})
    return subprocess.run([sys.executable, "-m", "fxc", *map(str, args)], capture_output=True, text=True,
                          cwd=ROOT, env=env, timeout=120)


def test_number_literal_is_the_grammars():
    from fxc.front.syntax.builder import number_literal

    for text, value in ACCEPTED.items():
        v = number_literal(text)
        assert v == value and type(v) is type(value), (text, v)
    for text in REJECTED:
        assert number_literal(text) is None, text


def test_the_parser_reads_the_same_numbers():
    """One rule: what number_literal accepts is one literal token of an effect file, with the
    value the parser gives it; what it rejects is not."""
    from fxc.front.syntax import ast as A
    from fxc.front.syntax.builder import number_literal
    from fxc.front.syntax.parser import parse_text

    def literals(text):
        unit, diags = parse_text(f"static const float k = {text};\n")
        if diags.has_errors:
            return None
        return [n for n in A.walk(unit) if isinstance(n, (A.IntLiteral, A.FloatLiteral))]

    for text, value in ACCEPTED.items():
        lits = literals(text)
        assert lits is not None and len(lits) == 1 and lits[0].value == value == number_literal(text), text
    for text in ("1_0", "0x1.8p3", "1f", "1.5.2", "0b101"):
        lits = literals(text)
        assert lits is None or len(lits) != 1, text


def test_cli_values_follow_the_literal_rule():
    from fxc.app import cli

    assert cli._named_numbers("k=0x10, .5,-1.5f, +2") == ("k", [16, 0.5, -1.5, 2])  # blanks around a value
    assert cli._named_numbers("k=") == ("k", [])
    assert cli._angles("30,-35") == [30.0, -35.0] and cli._angles("0x1E") == [30.0]
    assert cli._positive_int("0x10") == 16 and cli._positive_int(" 3 ") == 3
    assert cli._size(" 64 x 32 ") == (64, 32)
    for bad in ("k=1_0", "k=nan", "k=1,inf", "k=0x1.8p3", "k=1 0", "=1", "k"):
        with pytest.raises(cli.argparse.ArgumentTypeError):
            cli._named_numbers(bad)
    for bad in ("1e39", "-1e39", "1e400", "nan", "inf", "1_0"):  # past float's range: not finite
        with pytest.raises(cli.argparse.ArgumentTypeError):
            cli._finite(bad)
    assert cli._finite("3.4e38") == 3.4e38
    for bad in ("1_0", "1.5", "1e3", "0", "-2"):
        with pytest.raises(cli.argparse.ArgumentTypeError):
            cli._positive_int(bad)
    for bad in ("６４x64", "0x10x16", "64x1_6", "1e2x4"):
        with pytest.raises(cli.argparse.ArgumentTypeError):
            cli._size(bad)


@pytest.mark.parametrize("opts,what", [
    (["--set", "materialKs=1_0"], "argument --set: materialKs: '1_0' is not a number as HLSL writes one"),
    (["--set", "materialKs=0x1.8p3"], "'0x1.8p3' is not a number"),
    (["--rotate", "nan,inf"], "argument --rotate: 'nan' is not a number"),
    (["--rotate", "30,1e39"], "argument --rotate: '1e39' is not a finite number"),
    (["--time", "1e39"], "argument --time: '1e39' is not a finite number"),
    (["--time", "inf"], "argument --time: 'inf' is not a number"),
    (["--frames", "1_0"], "argument --frames: '1_0' is not a number"),
])
def test_numbers_hlsl_does_not_write_are_usage_errors(opts, what):
    p = fxc_cli("render", PHONG, "--size", "8x8", *opts)
    assert p.returncode == 2 and p.stderr.startswith("usage: "), p.stderr
    assert what in p.stderr.strip().splitlines()[-1], p.stderr
    assert "Traceback" not in p.stderr and "FX9999" not in p.stderr


def test_a_value_past_floats_range_gets_fxcs_warning(tmp_path):
    gl_runtime(size=(8, 8)).release()
    p = fxc_cli("render", PHONG, "--size", "8x8", "--set", "materialKs=1e39", "--raw", tmp_path / "r.npy")
    assert p.returncode == 0, p.stderr
    assert "warning FX4006: parameter 'materialKs' is given a non-finite value [inf] ([1e+39] is past float's " \
           "range)" in p.stderr, p.stderr
    assert "RuntimeWarning" not in p.stderr and "overflow" not in p.stderr, p.stderr


def test_the_api_warns_the_same_without_numpy_warnings():
    import fxc
    from fxc.runtime.runtime import Runtime

    effect = fxc.load(PHONG)
    with Runtime(size=(8, 8)) as rt, warnings.catch_warnings():
        warnings.simplefilter("error")  # numpy's RuntimeWarning would raise
        frame = rt.render(effect, "Phong", params={"materialKs": -1e39, "materialShininess": 3.0e38})
    msgs = [d.message for d in frame.diagnostics if d.code == "FX4006"]
    assert msgs == ["parameter 'materialKs' is given a non-finite value [-inf] ([-1e+39] is past float's range)"]
