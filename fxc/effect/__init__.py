"""The effect model: a checked program -> plain records the rest of fxc reads.

Takes: a `sema.check.Program`.  Gives: `model.Effect` (parameters with semantics, annotations and
defaults; techniques and passes with their shaders, bound arguments, states, shader arrays and
preshaders; textures, samplers, Scripts parsed by `sas`; texture shaders by `texture_shaders`;
D3D sampler descriptions by `sampler_desc`).  `load` is the one-call front end (text -> Effect,
with every diagnostic).  The runtime reads these records and never re-parses shader text.
"""
