"""The runtime's modules import each other without a circle (issue 15 item 4): the float64
shadow (reference_run) is an observer the executor creates through fxc/runtime/observer.py,
the GL objects both use live in fxc/runtime/globjects.py, the file readers (images, dds) share
ImageError from fxc/runtime/errors.py, and runtime.py (the API) sits on execute.py (a frame),
caches.py and script.py (the Script compiler).  Every import statement counts, including those
inside functions (a lazy import is still a dependency)."""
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


def test_no_import_circle_among_the_runtime_modules():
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
    assert cycles == []


def test_the_executor_knows_no_observer_kind():
    graph = _graph()
    assert "reference_run" not in graph["runtime"]
    assert "runtime" not in graph["reference_run"]
    assert graph["observer"] == set()


def test_the_runtime_layers():
    """runtime (the API) > execute (a frame) > caches (what is kept between renders) > script
    (the Script compiler, no GL); none imports a layer above it."""
    graph = _graph()
    assert {"execute", "caches"} <= graph["runtime"]
    assert "runtime" not in graph["execute"] and not {"runtime", "execute"} & graph["caches"]
    assert not {"runtime", "execute", "caches", "gl", "globjects"} & graph["script"]
    assert graph["errors"] == set()


def test_the_backends_import_nothing_of_the_runtime():
    """Layering (issue 15 item 4): back < runtime.  The reference backend's default sampler
    description comes from fxc/effect/sampler_desc.py (D3D sampler states as numbers), below both."""
    backends = RUNTIME.parent / "backends"
    for path in sorted(backends.glob("*.py")):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom):
                mod = ("." * node.level) + (node.module or "")
                assert not mod.startswith("..runtime") and not mod.startswith("fxc.runtime"), (path.name, mod)
