"""`fxc compile`: every pass of an effect to GLSL files plus a manifest.

Takes: an `Effect`, a target ("glsl330" | "glsl450" | "essl300"), optionally one technique.  Gives:
`DIR/<technique>/<pass>.vert|.frag` and `DIR/manifest.json` (per pass: file names and the
reflection the runtime binds by, and what dead-code elimination left out; for the whole effect:
the D3D register packing of its parameters, `fxc.packing`).
"""
from __future__ import annotations

import json
import os
import re

from .backends.glsl import TARGETS, compile_effect, compile_pass  # noqa: F401 - re-exported

DEFAULT_TARGET = "glsl330"


def _safe(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]", "_", name or "unnamed") or "unnamed"


def manifest(effect, programs: dict, target: str) -> dict:
    passes = []
    for (tech, ps), pp in programs.items():
        d = f"{_safe(tech)}/{_safe(ps)}"
        passes.append({"technique": tech, "pass": ps, "vertex": d + ".vert", "fragment": d + ".frag",
                       "reflection": pp.reflection, "left_out": pp.report})
    return {"effect": effect.path, "target": target, "passes": passes,
            "d3d_registers": d3d_registers(effect)}


def d3d_registers(effect) -> dict:
    """Where each parameter lives in D3D constant registers, so host code written against
    D3D9 registers (`c4`, `s0`) or D3D10 `$Globals` offsets can find it."""
    from .packing import pack_parameters

    def rows(model):
        return [{"name": s.name, "register": s.register, "components": s.components, "rows": s.rows,
                 "offset_bytes": s.offset_bytes, "buffer": s.buffer}
                for s in pack_parameters(effect, effect.program, model=model)]
    return {"d3d9": rows("d3d9"), "cbuffer": rows("cbuffer")}


def write_outputs(effect, programs: dict, target: str, out_dir: str) -> str:
    """Write the shader files and manifest.json; returns the manifest path."""
    for (tech, ps), pp in programs.items():
        d = os.path.join(out_dir, _safe(tech))
        os.makedirs(d, exist_ok=True)
        with open(os.path.join(d, _safe(ps) + ".vert"), "w", encoding="utf-8") as f:
            f.write(pp.vertex)
        with open(os.path.join(d, _safe(ps) + ".frag"), "w", encoding="utf-8") as f:
            f.write(pp.fragment)
    os.makedirs(out_dir, exist_ok=True)
    path = os.path.join(out_dir, "manifest.json")
    with open(path, "w", encoding="utf-8") as f:
        json.dump(manifest(effect, programs, target), f, indent=2, sort_keys=False, default=str)
        f.write("\n")
    return path


def format_report(programs: dict) -> str:
    lines = []
    for (tech, ps), pp in programs.items():
        lines.append(f"{tech}/{ps}: left out")
        for k in ("functions", "uniforms", "statics", "samplers", "struct_fields", "varyings"):
            v = pp.report.get(k) or []
            lines.append(f"  {k}: {', '.join(v) if v else '-'}")
    return "\n".join(lines)
