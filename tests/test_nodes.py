"""The generated node and record classes (tools/build_nodes.py): checked in as the specs give
them, and behaving as the dataclasses they replace did."""
from __future__ import annotations

import copy
import pickle
import subprocess
import sys
from pathlib import Path

import pytest

from fxc import types as T
from fxc.front.syntax import ast as A
from fxc.source import Span

ROOT = Path(__file__).resolve().parents[1]


def test_generated_files_match_their_specs():
    res = subprocess.run([sys.executable, str(ROOT / "tools" / "build_nodes.py"), "--check"],
                         capture_output=True, text=True)
    assert res.returncode == 0, res.stderr


def test_ast_nodes_compare_without_spans_and_annotations():
    a = A.Name("x", span=Span(0, 1))
    b = A.Name("x", span=Span(5, 6), type=T.FLOAT_T)
    b.symbol = object()
    assert a == b and a != A.Name("y")
    assert A.IntLiteral(1, "", "1") == A.IntLiteral(1, text="0x1")  # text is meta, positional
    assert repr(A.Binary("+", a, A.IntLiteral(2))) == (
        "Binary(op='+', left=Name(name='x'), right=IntLiteral(value=2, suffix=''))")
    assert A.Declarator("d").array_dims == [] and A.Declarator("d").array_dims is not A.Declarator("e").array_dims
    with pytest.raises(TypeError):
        hash(a)
    assert not hasattr(a, "__dict__")
    assert A.Call._fields == ("span", "type", "callee", "args", "callee_span", "target")
    assert A._child_fields(A.Call) == ("callee", "args")


def test_value_types_are_frozen_hashable_and_copyable():
    v = T.Vector(T.FLOAT, 3)
    assert v == T.Vector(T.FLOAT, 3) and hash(v) == hash(T.Vector(T.FLOAT, 3)) and v != T.Matrix(T.FLOAT, 1, 3)
    assert repr(v) == "Vector(k='float', n=3)"
    with pytest.raises(AttributeError):
        v.n = 4  # type: ignore[misc]
    assert copy.deepcopy(v) == v and pickle.loads(pickle.dumps(v)) == v
    assert copy.deepcopy(A.Name("x", span=Span(1, 2))).span == Span(1, 2)
