"""The runtime's modules import each other without a circle (issue 15 item 4): the float64
shadow (reference_run) is an observer the executor creates through fxc/runtime/observer.py,
and the GL objects both use live in fxc/runtime/globjects.py.  Every import statement counts,
including those inside functions (a lazy import is still a dependency)."""
import ast
from pathlib import Path

RUNTIME = Path(__file__).resolve().parent.parent / "fxc" / "runtime"


def _imports(path: Path) -> set:
    """The fxc.runtime modules `path` imports (by module name within the package)."""
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.level == 1:
            if node.module:
                out.add(node.module.split(".")[0])
            else:
                out.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and (node.module or "").startswith("fxc.runtime."):
            out.add(node.module.split(".")[2])
    return out


def _graph() -> dict:
    mods = {p.stem: p for p in RUNTIME.glob("*.py") if p.stem != "__init__"}
    return {m: _imports(p) & set(mods) for m, p in mods.items()}


def test_no_import_circle_through_the_executor_or_the_shadow():
    graph = _graph()
    state: dict = {}
    cycles = []

    def visit(m, path):
        state[m] = 1
        for n in sorted(graph[m]):
            if state.get(n) == 1:
                cycles.append(path[path.index(n):] + [n])
            elif n not in state:
                visit(n, path + [n])
        state[m] = 2

    for m in sorted(graph):
        if m not in state:
            visit(m, [m])
    # (dds <-> images, over images.ImageError, is a circle of its own, outside this item)
    assert [c for c in cycles if {"runtime", "reference_run", "observer", "globjects"} & set(c)] == []


def test_the_executor_knows_no_observer_kind():
    graph = _graph()
    assert "reference_run" not in graph["runtime"]
    assert "runtime" not in graph["reference_run"]
    assert graph["observer"] == set()
