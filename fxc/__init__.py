"""fxc: HLSL effect files (.fx) to GLSL / SPIR-V, and a ModernGL runtime.

The compile path imports only the standard library (the parser's tables are prebuilt:
fxc/front/syntax/fx_tables.py; Lark only rebuilds them); numpy and moderngl are imported lazily by
the stages that need them (`fxc.Runtime`, `fxc.Scene` ... load on first use).

    effect = fxc.load("effects/phong.fx")
    with fxc.Runtime(size=(512, 512)) as rt:
        rt.render(effect, "Phong").save("phong.png")
"""

__version__ = "0.1.0"

_RUNTIME_NAMES = {
    "Runtime": "runtime",
    "Frame": "runtime",
    "Scene": "scene",
    "Camera": "scene",
    "Light": "scene",
    "Mesh": "meshes",
}


def load(path, defines=None, include_dirs=(), text=None, root=None, max_source_bytes=16 << 20):
    """The effect model of an .fx file (parameters by name and semantic, annotations, defaults,
    techniques and passes), or `fxc.diagnostics.FxError` carrying every diagnostic.  `#include`
    searches the includer's folder, each folder up the include chain, then `include_dirs`.
    With `root` (a folder; for effects you do not trust) the effect may only read files inside
    `root` and `include_dirs`: an include elsewhere is error FX1507, a texture file elsewhere
    is refused at render time (warning FX1507, checker placeholder).  `max_source_bytes` caps
    the source read, the file and its includes together (16 MiB; None: no cap; error X1519);
    `path` must be a regular file (a directory, FIFO or device is error X1507, unread)."""
    from .effect.load import load_effect  # (16 << 20: fxc.source.DEFAULT_MAX_SOURCE_BYTES)

    return load_effect(
        path, text, defines=defines, include_dirs=include_dirs, root=root, max_source_bytes=max_source_bytes
    )


def __getattr__(name):
    mod = _RUNTIME_NAMES.get(name)
    if mod is None:
        raise AttributeError(f"module 'fxc' has no attribute {name!r}")
    import importlib

    return getattr(importlib.import_module(f"fxc.runtime.{mod}"), name)
