"""The package layout is the pipeline: a module imports only from its own layer or the layers
before it (README "How it is built"), lazily or not.

    (base: diagnostics, source, types, _lazy) < front < sema < effect < ir < back < runtime < app

`fxc/__init__.py` and `fxc/__main__.py` are the public entry points and sit with app.  The test
reads every `import` / `from ... import` in fxc/ (function-level ones too) with `ast`, so a new
upward import fails here with the file and line.
"""
from __future__ import annotations

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PKG = ROOT / "fxc"
LAYERS = ["base", "front", "sema", "effect", "ir", "back", "runtime", "app"]


def _layer(module: str) -> str:
    parts = module.split(".")
    if len(parts) == 1 or parts[1] in ("__init__", "__main__"):
        return "app"
    return parts[1] if parts[1] in LAYERS else "base"


def _module_of(path: Path) -> tuple[str, bool]:
    rel = path.relative_to(ROOT).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        return ".".join(parts[:-1]), True
    return ".".join(parts), False


def _imports(path: Path):
    mod, is_pkg = _module_of(path)
    package = mod if is_pkg else mod.rpartition(".")[0]
    tree = ast.parse(path.read_text(encoding="utf-8"))
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for a in node.names:
                if a.name.split(".")[0] == "fxc":
                    yield node.lineno, a.name
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - (node.level - 1)]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            if target.split(".")[0] != "fxc":
                continue
            for a in node.names:  # `from fxc import app` names a package of its own layer
                full = f"{target}.{a.name}"
                yield node.lineno, full if (PKG.parent / full.replace(".", "/")).exists() or \
                    (PKG.parent / (full.replace(".", "/") + ".py")).exists() else target


def test_every_import_goes_down_the_pipeline():
    wrong = []
    for path in sorted(PKG.rglob("*.py")):
        mod, is_pkg = _module_of(path)
        here = LAYERS.index(_layer(mod if not is_pkg else mod + ".__init__" if mod == "fxc" else mod))
        for line, target in _imports(path):
            there = LAYERS.index(_layer(target))
            if there > here:
                wrong.append(f"{path.relative_to(ROOT)}:{line}: {mod} ({LAYERS[here]}) imports {target} ({LAYERS[there]})")
    assert not wrong, "imports against the pipeline order:\n" + "\n".join(wrong)


def test_the_layers_are_the_packages():
    present = {p.name for p in PKG.iterdir() if p.is_dir() and (p / "__init__.py").exists()}
    assert present == set(LAYERS[1:]), present
