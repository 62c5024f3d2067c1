"""Backends: printers and interpreters of the lowered IR (`fxc.ir`).

Takes: an `Effect`, a technique and a pass (lowered by `ir.lower.lower_pass`).  Gives: `glsl`
(GLSL 330 / 450 / ES 300 / 450vk text plus reflection: `glsl_stage` prints the IR's functions,
statements and expressions, `glsl` writes the pass), `spirv` (that GLSL through glslang,
validated by spirv-val), `reference` + `reference_intrinsics` (a float64 numpy interpreter of the
same IR, with its own value semantics, for measuring every GL render).  No backend imports another
backend's code generator, and nothing here imports the runtime or the app.
"""
