"""fxc._json.dumps writes exactly what json.dumps(..., indent=2, default=str) writes."""
from __future__ import annotations

import json
import math
import random

import pytest

from fxc._json import dumps


class Odd:
    def __str__(self):
        return "odd \u00e9 \"q\""


CASES = [
    {}, [], (), "", "x", 0, -1, 10 ** 30, 1.5, -0.0, 1e300, 1e-300, 0.1, math.inf, -math.inf, math.nan,
    True, False, None, "\u00e9\u4e2d\U0001f600\n\t\"\\\x00\x1f\x7f",
    {"a": [], "b": {}, "c": [1, [2, [3, {}]]], "d": {"e": {"f": None}}},
    {1: "int key", 2.5: "float key", True: "t", None: "n", "s": Odd()},
    [Odd(), (1, 2), [()], {"k": ()}],
    {"nested": [{"x": 1, "y": [1.0, 2.0, {"z": "w"}]}, []]},
]


@pytest.mark.parametrize("obj", CASES, ids=range(len(CASES)))
@pytest.mark.parametrize("indent", [2, 4])
def test_same_text_as_json(obj, indent):
    assert dumps(obj, indent=indent) == json.dumps(obj, indent=indent, sort_keys=False, default=str)


def test_random_structures():
    rnd = random.Random(7)

    def make(depth):
        r = rnd.random()
        if depth > 4 or r < 0.3:
            return rnd.choice([rnd.randint(-10 ** 6, 10 ** 6), rnd.uniform(-1e6, 1e6), "s" * rnd.randint(0, 3),
                               None, True, False, chr(rnd.randint(0, 0x2FFF))])
        if r < 0.65:
            return [make(depth + 1) for _ in range(rnd.randint(0, 4))]
        return {f"k{rnd.randint(0, 99)}": make(depth + 1) for _ in range(rnd.randint(0, 4))}
    for _ in range(300):
        o = make(0)
        assert dumps(o) == json.dumps(o, indent=2, sort_keys=False, default=str)


def test_errors_like_json():
    a: list = []
    a.append(a)
    with pytest.raises(ValueError):
        dumps(a)
    with pytest.raises(TypeError):
        dumps({(1, 2): 3})


def test_manifests_of_the_shipped_effects(tmp_path):
    from conftest import ROOT
    from fxc.compile import compile_effect, manifest
    from fxc.frontend import run_frontend
    for f in sorted((ROOT / "effects").glob("*.fx")):
        r = run_frontend(str(f))
        assert r.effect is not None, f
        m = manifest(r.effect, compile_effect(r.effect, "glsl330"), "glsl330")
        assert dumps(m) == json.dumps(m, indent=2, sort_keys=False, default=str), f
