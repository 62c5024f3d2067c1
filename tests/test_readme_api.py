"""The README's "Python API" section runs as written: each ```python block is executed in a
fresh interpreter, in a scratch folder that sees the checkout's effects/, tests/in/ and tools/
(the blocks write phong.png and the like into the working folder)."""
from __future__ import annotations

import os
import re
import subprocess
import sys

import pytest

from conftest import ROOT, gl_runtime


def api_blocks() -> list[str]:
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    start, end = text.index("## Python API\n"), text.index("## SPIR-V\n")
    return re.findall(r"```python\n(.*?)```", text[start:end], flags=re.S)


def test_the_section_has_its_examples():
    blocks = api_blocks()
    assert len(blocks) == 3
    assert "Runtime(ctx=ctx)" in blocks[1] and "target=post_tex" in blocks[1]


@pytest.mark.parametrize("index", range(3))
def test_readme_api_block_runs(index, tmp_path):
    gl_runtime(size=(8, 8)).release()  # under CI a missing GL context fails here, not as a skip
    (tmp_path / "tests").mkdir()
    os.symlink(ROOT / "effects", tmp_path / "effects")
    os.symlink(ROOT / "tests" / "in", tmp_path / "tests" / "in")
    os.symlink(ROOT / "tools", tmp_path / "tools")
    (tmp_path / "block.py").write_text(api_blocks()[index], encoding="utf-8")
    p = subprocess.run([sys.executable, "block.py"], cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr[-3000:]
    if index == 0:
        assert (tmp_path / "phong.png").is_file()
