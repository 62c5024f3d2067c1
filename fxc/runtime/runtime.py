"""`Runtime`: executes an effect's techniques and FX Composer SAS Scripts on ModernGL.

Takes: an `Effect` (fxc.load), a technique name (or the one STANDARDSGLOBAL's Script picks),
parameter values, a scene (camera, lights, object transform), a mesh, textures, and for
post-process effects an input (an image, a `Frame`, or another effect rendered at
`ScriptExternal=color`).  Gives: a `Frame`, a float32 (h, w, 4) RGBA array, row 0 at the top
(D3D orientation), with the frame times, the runtime's diagnostics and (on request) every
intermediate render target.

Execution model (D3D9 effect semantics, README "Runtime"):
- A render starts with the default target (the runtime's back buffer: colour in the chosen
  format + D24S8) cleared to `background`, depth 1, stencil 0; render states at D3D9's
  defaults.  State a pass sets persists into the next pass of the same technique execution, as
  on a D3D device (`state_scope="pass"` resets to the defaults before each pass instead).
- A technique with a Script runs its commands; one without runs its passes in order.  A pass
  with a Script runs it (drawing only on `Draw=`); one without draws the geometry (object
  effects) or a full-screen quad (ScriptClass scene / ScriptOrder postprocess).  A Script
  command that cannot execute is skipped with a located FX4008 warning, once per render.
- Render targets are allocated when first touched (bound by a Script or sampled by a pass),
  sized from Dimensions / Width+Height / ViewportRatio (floor, at least 1) of the output
  size, re-sized when it changes, and kept until `release()`.
- Programs (one per pass and alpha-test variant), samplers, framebuffers, meshes (one buffer
  per attribute actually read) and textures are cached across renders.
- Preshaders: state values that are expressions of parameters (`AlphaRef = (int)(Threshold *
  255);`) and shader-array indices (`VertexShader = (vsArray[CurNumBones]);`) are evaluated on
  the CPU at each draw, in D3DX's float32 arithmetic (`_Execution.preshader`); a shader-array
  pass draws the element its index selects now, compiled the first time it is selected.
- Texture shader textures (`texture T < string function = "f"; ... >`) are filled on the CPU
  (fxc/runtime/texture_fill.py) when first sampled and again only when a parameter the
  function reads has a new value; an API / command-line texture override replaces them.
"""
from __future__ import annotations

import math
import os
import time

import numpy as np

from ..diagnostics import Diagnostic, Diagnostics, FxError
from ..source import Location
from ..syntax.printer import print_expr
from . import formats as F
from . import gl as G
from . import renderstate as RS
from . import samplerstate as SS
from .globjects import Program, Texture, read_texture
from .observer import FrameObserver, create as create_observer

TARGET = "glsl330"  # what the runtime compiles to (core 3.3 runs on every desktop GL context)
MAX_LOOP_ITERATIONS = 4096  # per LoopByCount; larger counts from parameters are refused (FX4008)
MAX_TARGET_BYTES = 4 << 30  # refuse render-target sets beyond this (FX4005)
D3D10_SAMPLER_TYPES = {"SamplerState", "SamplerComparisonState"}
TRIANGLES = 0x0004
_NO_SAMPLER = "no sampler object"  # what Runtime._unit_samp holds for a unit cleared of samplers


# ----------------------------------------------------------------------------- the result
class Frame(np.ndarray):
    """A rendered image: float32 (h, w, 4) RGBA, row 0 at the top.

    `technique`, `times` (wall-clock seconds per frame, `time.perf_counter`, up to and
    including `ctx.finish()`), `cpu_times` (the CPU seconds the rendering thread spent over the
    same span, `time.thread_time`: the Python and driver-submission cost of each frame; work a
    driver does on threads of its own, such as llvmpipe's rasteriser, is not in it), `targets`
    (name -> array, when asked for), `diagnostics` (what the runtime reported while rendering
    it), `reference` (a `fxc.runtime.reference_run.ReferenceReport` when rendered with
    `reference=True`), `placeholders` (texture name -> the warning's message, for every
    texture that read the checker placeholder: missing or unreadable file, no ResourceName,
    a file of the wrong kind; those of an effect drawn at ScriptExternal included)."""

    def __new__(cls, arr, technique=None, times=(), targets=None, diagnostics=(), cpu_times=()):
        obj = np.ascontiguousarray(arr, dtype=np.float32).view(cls)
        obj.technique = technique
        obj.times = list(times)
        obj.cpu_times = list(cpu_times)
        obj.targets = dict(targets or {})
        obj.diagnostics = list(diagnostics)
        obj.reference = None
        obj.placeholders = {}
        return obj

    def __array_finalize__(self, obj):
        if obj is None:
            return
        self.technique = getattr(obj, "technique", None)
        self.times = getattr(obj, "times", [])
        self.cpu_times = getattr(obj, "cpu_times", [])
        self.targets = getattr(obj, "targets", {})
        self.diagnostics = getattr(obj, "diagnostics", [])
        self.reference = getattr(obj, "reference", None)
        self.placeholders = getattr(obj, "placeholders", {})

    @property
    def median_time(self) -> float:
        return float(np.median(self.times)) if self.times else 0.0

    def save(self, path: str) -> None:
        """PNG (RGBA8, D3D UNORM rounding), .npy (the float32 array), or any Pillow format."""
        from .images import save_image
        save_image(path, np.asarray(self))


# ----------------------------------------------------------------------------- records
class _Fbo:
    """A framebuffer the runtime made.  ModernGL keeps write masks and a viewport per
    framebuffer and sets them on `use()`: `masks` mirrors what this one's use() sets, so a
    switch leaves GL with the masks the next draw needs and no extra calls."""

    def __init__(self, fb, raw, n, size):
        self.fb, self.raw, self.n, self.size = fb, raw, n, size
        self.masks = ((15,) * n, True)  # ModernGL's defaults: everything written
        fb.viewport = (0, 0, size[0], size[1])

    def set_masks(self, masks) -> None:
        colors, z = masks
        bits = [(bool(m & 1), bool(m & 2), bool(m & 4), bool(m & 8)) for m in colors]
        self.fb.color_mask = bits[0] if self.n == 1 else tuple(bits)
        self.fb.depth_mask = z
        self.masks = masks


class _PassPlan:
    """What the runtime works out once per pass: whether its states read parameters, its
    Script compiled (None: it has none), and the states it leads to from each state before it
    (`after`: id(before) -> (before, after); kept only when no parameter is read)."""

    def __init__(self, p, es):
        self.p = p
        self.dynamic = _param_dependent(p, es.effect)
        self.after: dict = {}
        self.ops = es.script_ops(p.script) if p.script else None


class _EffectState:
    """What the runtime keeps per effect: diagnostics, programs, targets, textures, values."""

    def __init__(self, effect):
        self.effect = effect
        self.diags = Diagnostics(getattr(effect, "unit", None))
        self.programs: dict = {}
        self.failed: dict = {}  # (tech, pass) -> reason, for techniques that cannot run
        self.textures: dict[str, Texture] = {}
        self.defaults: dict[str, np.ndarray] = {}
        self.noted: set = set()
        self.plans: dict = {}  # id(pass) -> _PassPlan
        # Render states are never changed in place, so each value has one object (`states`)
        # and a pass's effect on a state is cached by identity (_PassPlan.after): draws
        # compare states with `is`.
        self.default_state = RS.RenderState()
        self.states: dict = {_state_key(self.default_state): self.default_state}
        self.scripts: dict = {}  # id(Script command list) -> (the list, its compiled operations)
        self.pass_maps: dict = {}  # id(technique) -> (technique, {pass name: pass})
        self.preshaders: dict = {}  # (id(expr), input values...) -> (expr, value)
        self.inputs: dict = {}  # id(expr) -> (expr, parameter names the expression reads)
        self.variants: dict = {}  # (id(pass), selection) -> (pass, its variant PassModel)
        self.dir = os.path.dirname(os.path.abspath(effect.path)) if getattr(effect, "path", None) else os.getcwd()
        # parameters whose host semantic (MikuMikuEffect's) fxc does not provide: name -> spec
        from .scene import unbound_host_semantic
        self.host_unbound = {p.name: spec for p in effect.parameters
                             if (spec := unbound_host_semantic(p)) is not None}
        # loaded with a root (fxc.load(root=...), --root): texture files only from there and the
        # include folders, as the preprocessor confined the includes
        root = getattr(effect, "root", None)
        self.allowed = None
        if root is not None:
            from ..source import real_folder
            self.allowed = [real_folder(root)] + [real_folder(d) for d in getattr(effect, "include_dirs", ())]
        self.shader_refs: dict = {}  # texture name -> its compiled TextureShaderReference (None: failed)
        for p in effect.parameters:
            v = _numeric_default(p)
            if v is not None:
                self.defaults[p.name] = v

    def span(self, name):
        prog = getattr(self.effect, "program", None)
        sym = prog.globals.get(name) if prog is not None and name else None
        return getattr(sym, "span", None)

    def warn(self, code, message, name=None):
        self.diags.warning(code, message, self.span(name))

    def note_once(self, key, code, message, name=None):
        """Warn once per effect (`key`), at parameter / texture `name`'s declaration."""
        self.warn_once(key, code, message, self.span(name))

    def warn_once(self, key, code, message, span):
        """Warn once per effect (`key`), at `span`."""
        if key not in self.noted:
            self.noted.add(key)
            self.diags.warning(code, message, span)

    def note_host(self, name, semantic, what):
        """FX4011 once per parameter: a host semantic fxc does not (fully) provide."""
        self.note_once(("host", name), "FX4011", f"'{name}' has the MikuMikuEffect semantic {semantic}: {what}",
                       name)

    def canonical(self, rs):
        """The one state object with `rs`'s value."""
        key = _state_key(rs)
        have = self.states.get(key)
        if have is None:
            if len(self.states) > 4096:  # parameter-driven states come and go
                self.states = {_state_key(self.default_state): self.default_state}
                for plan in self.plans.values():
                    plan.after.clear()
            have = self.states[key] = rs
        return have

    def pass_plan(self, p) -> "_PassPlan":
        plan = self.plans.get(id(p))
        if plan is None or plan.p is not p:
            plan = self.plans[id(p)] = _PassPlan(p, self)
        return plan

    def state_after(self, plan, base, run):
        """The state after a pass's states are applied to `base` (see _PassPlan.after)."""
        new = self.canonical(RS.apply_pass_states(base.copy(), plan.p.states, self.effect.state_objects,
                                                  run.value_of))
        if not plan.dynamic:  # the same every frame: cached
            if len(plan.after) > 4096:
                plan.after.clear()
            plan.after[id(base)] = (base, new)  # holds `base`: its id stays its own
        return new

    def script_ops(self, commands) -> list:
        hit = self.scripts.get(id(commands))
        if hit is None or hit[0] is not commands:
            hit = self.scripts[id(commands)] = (commands, [_compile_command(commands, k) for k in range(len(commands))])
        return hit[1]

    def variant(self, p, choice: tuple):
        """The one variant PassModel per (pass, shader-array selection): draws compare by identity."""
        key = (id(p), choice)
        hit = self.variants.get(key)
        if hit is None or hit[0] is not p:
            hit = self.variants[key] = (p, p.variant(choice))
        return hit[1]

    def preshader_inputs(self, expr) -> list:
        """The parameters an expression reads: directly, through the statics it reads and
        through the functions it calls."""
        hit = self.inputs.get(id(expr))
        if hit is not None and hit[0] is expr:
            return hit[1]
        from ..check import FunctionSymbol, VarSymbol
        from ..syntax import ast as A
        names, seen, todo = set(), set(), [expr]
        while todo:
            node = todo.pop()
            for n in A.walk(node):
                sym = n.symbol if isinstance(n, A.Name) else None
                if isinstance(n, A.Call) and isinstance(n.target, FunctionSymbol):
                    syms = n.target.reachable()[1]
                elif isinstance(sym, VarSymbol):
                    syms = {sym}
                else:
                    continue
                for g in syms:
                    if g in seen:
                        continue
                    seen.add(g)
                    if g.is_uniform:
                        names.add(g.name)
                    elif g.storage == "static" and getattr(g.declarator, "init", None) is not None:
                        todo.append(g.declarator.init)
        out = sorted(names)
        self.inputs[id(expr)] = (expr, out)
        return out

    def passes_of(self, tech) -> dict:
        hit = self.pass_maps.get(id(tech))
        if hit is None or hit[0] is not tech:
            hit = self.pass_maps[id(tech)] = (tech, {p.name: p for p in tech.passes})
        return hit[1]


def _numeric_default(p) -> np.ndarray | None:
    """A numeric parameter's default as a flat float64 array (zeros where none is given), or
    None for textures, samplers, strings and structs."""
    from .. import types as T
    t = p.type_obj
    base = t.elem if isinstance(t, T.Array) else t
    if base is None or not base.is_numeric or (isinstance(t, T.Array) and not t.length):
        return None
    count = t.size
    vals = []
    _flatten(p.default, vals)
    arr = np.zeros(count, np.float64)
    n = min(count, len(vals))
    if n:
        arr[:n] = [float(v) if not isinstance(v, str) else _float_str(v) for v in vals[:n]]
    return arr


def _float_str(s: str) -> float:
    try:
        return float(s)
    except ValueError:
        return 0.0


def _flatten(v, out):
    if v is None:
        return
    if isinstance(v, (list, tuple)):
        for x in v:
            _flatten(x, out)
    elif isinstance(v, dict):
        return
    elif isinstance(v, bool):
        out.append(1.0 if v else 0.0)
    else:
        out.append(v)


# ----------------------------------------------------------------------------- the runtime
def _current(method):
    """Run a Runtime method with its context current (several contexts may live in one
    process: another Runtime, a window); the previous one is current again afterwards."""
    import functools

    @functools.wraps(method)
    def wrapper(self, *args, **kw):
        if self.ctx is None:
            raise _error("FX4001", "this Runtime has been released")
        if self._entered:  # already current (a nested call): leaving must not un-current it
            return method(self, *args, **kw)
        with self.ctx:
            self._entered = True
            try:
                return method(self, *args, **kw)
            finally:
                self._entered = False
    return wrapper


class Runtime:
    """Owns (or wraps) a ModernGL context and every GL object made for the effects it runs.

    `Runtime(size=(w, h))` creates a headless EGL context (Mesa llvmpipe where there is no
    GPU); `Runtime(ctx=window_ctx)` wraps an existing one.  `format` is the back buffer's:
    "rgba8" (D3D's A8R8G8B8 default), "rgba16f" or "rgba32f".  Call `release()` (or use it as
    a context manager) to free everything.  `safe_math=True` compiles every pass with the GLSL
    backend's guards for what HLSL leaves undefined (normalize of a zero vector -> 0,
    pow(0, 0) -> 1; frac below 1, fmod of a huge quotient 0; `fxc.backends.glsl.compile_pass`)."""

    def __init__(self, size=(512, 512), ctx=None, format: str = "rgba8", state_scope: str = "technique",
                 background=(0.0, 0.0, 0.0, 1.0), backend: str = "glsl", safe_math: bool = False):
        import moderngl
        self._own = ctx is None
        self._entered = False
        if ctx is None:
            try:
                ctx = moderngl.create_standalone_context(backend="egl")
            except Exception as exc:  # noqa: BLE001 - becomes a diagnostic
                raise _error("FX4001", f"cannot create a headless OpenGL context through EGL: {exc} "
                                       "(Debian: apt install libegl1 libgl1-mesa-dri libegl-mesa0)") from None
        self.ctx = ctx
        self.gl = G.GL.get()
        with ctx:
            if self.gl.glClipControl is not None:
                # D3D's clip-space depth range [0, w]: the same depth values, no remapping
                self.gl.glClipControl(G.LOWER_LEFT, G.ZERO_TO_ONE)
            self.max_texture_size = int(ctx.info.get("GL_MAX_TEXTURE_SIZE", 8192))
            self.max_anisotropy = float(getattr(ctx, "max_anisotropy", 16.0) or 1.0)
        if format not in F.OUTPUT_FORMATS:
            raise _error("FX4006", f"unknown output format '{format}' (expected rgba8, rgba16f or rgba32f)")
        if backend not in ("glsl", "spirv"):
            raise _error("FX4006", f"unknown backend '{backend}' (expected glsl or spirv)")
        self.backend = backend
        # compile every pass with the GLSL backend's safe_math guards (normalize(0) -> 0,
        # pow(0, 0) -> 1, ...); part of the program cache key, so it may be switched between renders
        self.safe_math = bool(safe_math)
        if backend == "spirv":
            from .spirv_program import supported
            with ctx:
                ok = supported(ctx)
            if not ok:
                raise _error("FX4001", "the spirv backend needs OpenGL 4.6 or GL_ARB_gl_spirv, which this "
                                       f"context ({ctx.info.get('GL_RENDERER', '?')}) lacks; use backend='glsl'")
        if state_scope not in ("technique", "pass"):
            raise ValueError("state_scope must be 'technique' or 'pass'")
        self.format = format
        self.state_scope = state_scope
        self.background = tuple(float(x) for x in background)
        self._size = self._check_size(size)
        self._effects: dict[int, _EffectState] = {}
        self._meshes: dict = {}      # key -> [Mesh, {semantic: Buffer}, index Buffer]
        self._samplers: dict = {}    # (SamplerDesc, has_mips) -> moderngl Sampler
        self._fbos: dict = {}        # (color glos, depth glo) -> _Fbo
        self._fb_gen = 0             # bumped when framebuffers are dropped (cached look-ups go stale)
        self._back: list[Texture] | None = None
        self._bound = None    # the moderngl framebuffer last bound by use()
        self._applied = None  # the render state last applied to GL by apply_gl (None: unknown)
        self._applied_n = 0   # ... for that many colour targets
        self._gl_masks = None  # the write masks GL has now: (colour masks, depth write); None: unknown
        # what the runtime bound to each texture unit; forgotten whenever something else may
        # have bound textures (ModernGL binds one to create, write or configure a texture)
        self._unit_tex: dict = {}
        self._unit_samp: dict = {}
        self._blit = None
        self._inputs: dict = {}      # id(array) -> Texture (inputs blitted at ScriptExternal)
        self._placeholders: dict = {}
        self._scratch: dict = {}     # size -> the target that fills an empty MRT slot

    # -- sizes ---------------------------------------------------------------------------
    def _check_size(self, size) -> tuple[int, int]:
        try:
            w, h = (int(size[0]), int(size[1]))
        except (TypeError, ValueError, IndexError):
            raise _error("FX4006", f"bad output size {size!r} (expected (width, height))") from None
        if w < 1 or h < 1:
            raise _error("FX4005", f"output size {w}x{h} must be at least 1x1")
        if w > self.max_texture_size or h > self.max_texture_size:
            raise _error("FX4005", f"output size {w}x{h} is over this GL's GL_MAX_TEXTURE_SIZE "
                                   f"({self.max_texture_size})")
        return w, h

    @property
    def size(self) -> tuple[int, int]:
        return self._size

    @size.setter
    @_current
    def size(self, size) -> None:
        size = self._check_size(size)
        if size != self._size:
            self._size = size
            self._release_back()
            for es in self._effects.values():  # ratio-sized targets follow the output size
                for name in [n for n, t in es.textures.items() if t.kind in ("color", "depth")]:
                    self._drop_fbos(es.textures[name].glo)
                    es.textures.pop(name).release(self.gl)

    # -- public API ------------------------------------------------------------------------
    @_current
    def render(self, effect, technique: str | None = None, *, params: dict | None = None, scene=None,
               mesh="sphere", input=None, textures: dict | None = None, frames: int = 1,
               keep_targets: bool = False, size=None, reference: bool = False, strict: bool = False) -> Frame:
        """Render `technique` (default: what STANDARDSGLOBAL's Script selects, else the first
        valid technique) and return the default target as a `Frame`.

        `params`: parameter name -> value (numbers, sequences, numpy arrays; a texture
        parameter takes an image array or a file path).  `scene`: a `fxc.runtime.scene.Scene`
        (camera, lights, world matrix, time).  `mesh`: a built-in mesh name, an .obj path or a
        `Mesh`.  `input`: for post-process effects, what `ScriptExternal=color` draws: an image
        (array (h, w, 3|4), a path, a Frame), or another Effect (or `(effect, technique)`)
        rendered with the same scene and mesh.  `textures`: name -> image / path overrides.
        `keep_targets`: also read every colour render target into `frame.targets`.
        `reference`: also run the last frame on the float64 reference backend and put the
        errors of every target into `frame.reference` (fxc/runtime/reference_run.py).
        `strict`: a texture that reads the checker placeholder (missing file, ...) is an error
        (FX4002, FxError) instead of a warning (`fxc render --strict`).

        `frames`: how many times to render it; each frame is timed from its start to the end of
        `ctx.finish()`, its wall time (`time.perf_counter`) into `frame.times` and the calling
        thread's CPU time over the same span (`time.thread_time`) into `frame.cpu_times`."""
        from .scene import Scene
        if size is not None:
            self.size = size
        es = self._state(effect)
        before = len(es.diags.items)
        scene = scene if scene is not None else Scene()
        run = _Execution(self, es, params or {}, scene, mesh, input, textures or {})
        tech = run.pick_technique(technique)
        frames = max(1, int(frames))
        times, cpu_times = [], []
        clock, cpu_clock = time.perf_counter, time.thread_time
        for i in range(frames):
            if reference and i == frames - 1:
                run.observer = create_observer("reference", run)
            t0, c0 = clock(), cpu_clock()
            run.frame(tech)
            self.ctx.finish()
            c1, t1 = cpu_clock(), clock()
            times.append(t1 - t0)
            cpu_times.append(c1 - c0)
        self._raise_errors(es, before)
        if strict and run.placeholders:
            errors = []
            for name, message in run.placeholders.items():
                owner = run.placeholder_states[name]
                d = Diagnostics(getattr(owner.effect, "unit", None))
                d.error("FX4002", f"{message} (--strict: a placeholder texture is an error)", owner.span(name))
                errors += d.items
            raise FxError(errors)
        back = self._backbuffer()[0]
        img = read_texture(back, self.size)
        report = None
        if reference:
            gl_time = float(np.median(times[:-1] if len(times) > 1 else times))
            report = run.observer.report(tech, back, img, gl_time, es)
        targets = {}
        if keep_targets:
            for name, t in es.textures.items():
                if t.kind == "color":
                    targets[name] = read_texture(t, t.size)
        frame = Frame(img, tech.name, times, targets, es.diags.items[before:], cpu_times)
        frame.reference = report
        frame.placeholders = dict(run.placeholders)
        return frame

    def diagnostics(self, effect) -> list[Diagnostic]:
        """Everything the runtime reported for `effect` so far."""
        return list(self._state(effect).diags.items)

    def allocated_targets(self, effect) -> dict[str, tuple[int, int]]:
        """Render targets of `effect` that exist now, with their sizes."""
        es = self._state(effect)
        return {n: t.size for n, t in es.textures.items() if t.kind in ("color", "depth")}

    def uploaded_attributes(self, mesh="sphere") -> list[str]:
        """The vertex attributes of `mesh` that have a GL buffer (only those a program read)."""
        for key, entry in self._meshes.items():
            if (key[0] == "spec" and key[1] == str(mesh)) or (key[0] == "obj" and entry[0] is mesh):
                return sorted(k for k, v in entry[1].items() if v is not None)
        return []

    @_current
    def read_target(self, effect, name: str) -> np.ndarray:
        es = self._state(effect)
        t = es.textures.get(name)
        if t is None or t.kind != "color":
            raise _error("FX4007", f"no allocated colour render target '{name}'")
        return read_texture(t, t.size)

    @_current
    def release_effect(self, effect) -> None:
        es = self._effects.pop(id(effect), None)
        if es is None:
            return
        for p in es.programs.values():
            if p is not None:
                p.release()
        for t in es.textures.values():
            self._drop_fbos(t.glo)
            t.release(self.gl)

    def release(self) -> None:
        """Free every GL object this Runtime made (and the context, when it made that too)."""
        if self.ctx is None:
            return
        with self.ctx:
            self._release_all()
        if self._own:
            self.ctx.release()
        self.ctx = None

    def _release_all(self) -> None:
        for es in list(self._effects.values()):
            self.release_effect(es.effect)
        for f in self._fbos.values():
            f.fb.release()
            self.gl.delete_framebuffer(f.raw)
        self._fbos.clear()
        self._fb_gen += 1
        self._bound = None
        for s in self._samplers.values():
            s.release()
        self._samplers.clear()
        for m in self._meshes.values():
            for b in m[1].values():
                if b is not None:
                    b[0].release()
            m[2].release()
        self._meshes.clear()
        for t in list(self._inputs.values()) + list(self._placeholders.values()) + list(self._scratch.values()):
            self._drop_fbos(t.glo)
            t.release(self.gl)
        self._inputs.clear()
        self._placeholders.clear()
        self._scratch.clear()
        self._release_back()
        if self._blit is not None:
            self._blit[0].release()
            self._blit[1].release()
            self._blit = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.release()

    # -- internals -------------------------------------------------------------------------
    def _state(self, effect) -> _EffectState:
        es = self._effects.get(id(effect))
        if es is None or es.effect is not effect:
            es = self._effects[id(effect)] = _EffectState(effect)
        return es

    def _raise_errors(self, es, before):
        errs = [d for d in es.diags.items[before:] if d.severity == "error"]
        if errs:
            raise FxError(errs)

    def _backbuffer(self) -> list[Texture]:
        if self._back is None:
            fmt = F.OUTPUT_FORMATS[self.format]
            color = self._make_color(self.size, fmt, "(default)")
            depth = self._make_depth(self.size, F.FORMATS["D24S8"], "(default depth)")
            self._back = [color, depth]
        return self._back

    def _release_back(self):
        if self._back is not None:
            for t in self._back:
                self._drop_fbos(t.glo)
                t.release(self.gl)
        self._back = None

    def _make_color(self, size, fmt, name, mips=False, fill=None) -> Texture:
        """A colour target, zero-filled, or filled with RGBA `fill` as glClear would write it
        (the format's first channels, UNORM formats rounded)."""
        self._forget_units()
        w, h = size
        dtype = {"f1": np.uint8, "nu2": np.uint16, "f2": np.float16, "f4": np.float32}[fmt.dtype]
        data = np.zeros((h, w, fmt.components), dtype)
        if fill is not None:
            c = np.asarray(fill, np.float64)[:fmt.components]
            if fmt.dtype in ("f1", "nu2"):
                top = 255 if fmt.dtype == "f1" else 65535
                c = np.round(np.clip(np.nan_to_num(c), 0, 1) * top)
            data[...] = c.astype(dtype)
        tex = self.ctx.texture((w, h), fmt.components, data.tobytes(), dtype=fmt.dtype)
        if fmt.swizzle != "RGBA":
            tex.swizzle = fmt.swizzle
        tex.filter = (self.ctx.NEAREST, self.ctx.NEAREST)
        t = Texture(name, tex, size, fmt, "color", mips)
        t.level_count = max(w, h).bit_length() if mips else 1
        if fill is not None:
            t.dirty = True  # its mips, if any, are built from the fill before first use
        return t

    def _scratch_target(self, size) -> Texture:
        """An RGBA8 target of `size` that fills an empty MRT slot (see _Execution.bound); one
        per size, released with the runtime."""
        t = self._scratch.get(tuple(size))
        if t is None:
            t = self._scratch[tuple(size)] = self._make_color(size, F.FORMATS["A8R8G8B8"], "<empty slot>")
            t.kind = "scratch"
        return t

    def _make_depth(self, size, fmt, name) -> Texture:
        self._forget_units()
        glo = self.gl.depth_stencil_texture(size[0], size[1], fmt.float_depth)
        tex = self.ctx.external_texture(glo, size, 1, 0, "f4")
        return Texture(name, tex, size, fmt, "depth", False, depth_glo=glo)

    def _framebuffer(self, colors: list[Texture], depth: Texture | None) -> _Fbo:
        key = (tuple(c.glo for c in colors), depth.glo if depth else 0)
        hit = self._fbos.get(key)
        if hit is None:
            raw, status = self.gl.framebuffer([c.tex.glo for c in colors], depth.depth_glo if depth else None)
            if status != G.FRAMEBUFFER_COMPLETE:
                self.gl.delete_framebuffer(raw)
                raise _error("FX4005", f"render targets {[c.name for c in colors]} + "
                                       f"{depth.name if depth else 'no depth'} do not make a complete "
                                       f"framebuffer (GL status 0x{status:x})")
            first = colors[0] if colors else depth  # D3D: the viewport is the whole first target
            hit = self._fbos[key] = _Fbo(self.ctx.detect_framebuffer(raw), raw, len(colors), first.size)
        return hit

    def _drop_fbos(self, glo: int) -> None:
        for key in [k for k in self._fbos if glo in k[0] or k[1] == glo]:
            f = self._fbos.pop(key)
            if f.fb is self._bound:
                self._bound = None
            f.fb.release()
            self.gl.delete_framebuffer(f.raw)
            self._fb_gen += 1

    def _switch(self, fbo: _Fbo, masks) -> None:
        """Bind `fbo` (its viewport too) and leave GL with write masks `masks`."""
        if fbo.n == 0:  # no colour attachment: ModernGL's use() sets no colour mask
            fbo.fb.use()
            _apply_masks(self.gl, masks)
        else:
            if fbo.masks != masks:
                fbo.set_masks(masks)  # stored only (not bound yet); use() sets them
            fbo.fb.use()
        self._bound = fbo.fb
        self._gl_masks = masks

    def _set_masks(self, masks) -> None:
        if self._gl_masks != masks:
            _apply_masks(self.gl, masks)
            self._gl_masks = masks

    def _forget_units(self) -> None:
        self._unit_tex.clear()
        self._unit_samp.clear()

    def _bind_unit(self, unit: int, sampler, tex) -> None:
        if self._unit_samp.get(unit) is not sampler:
            sampler.use(unit)
            self._unit_samp[unit] = sampler
        if self._unit_tex.get(unit) is not tex:
            tex.use(unit)
            self._unit_tex[unit] = tex

    def _sampler(self, desc: SS.SamplerDesc, has_mips: bool):
        key = (desc, has_mips)
        s = self._samplers.get(key)
        if s is None:
            s = self._samplers[key] = self.ctx.sampler()
            SS.configure(self.gl, getattr(s, "glo", None) or s._glo, desc, has_mips, self.max_anisotropy)
        return s

    def _mesh(self, spec, base_dir):
        from .meshes import Mesh, MeshError, get_mesh
        if isinstance(spec, Mesh):
            key = ("obj", id(spec))
            mesh = spec
        else:
            key = ("spec", str(spec), base_dir if str(spec).lower().endswith(".obj") else None)
            mesh = None
        entry = self._meshes.get(key)
        if entry is None:
            if mesh is None:
                try:
                    mesh = get_mesh(str(spec), base_dir)
                except MeshError as exc:
                    raise _error("FX4010", str(exc)) from None
            ibo = self.ctx.buffer(np.ascontiguousarray(mesh.indices, np.uint32).tobytes())
            entry = self._meshes[key] = [mesh, {}, ibo]
        return key, entry

    def _attribute_buffer(self, entry, semantic):
        """The buffer of one vertex attribute, uploaded the first time a program reads it."""
        buf = entry[1].get(semantic)
        if buf is None and semantic not in entry[1]:
            data = entry[0].attribute(semantic)
            if data is None:
                entry[1][semantic] = None
                return None
            data = np.ascontiguousarray(data, np.float32)
            buf = entry[1][semantic] = (self.ctx.buffer(data.tobytes()), data.shape[1] if data.ndim > 1 else 1)
        return buf

    def _blitter(self):
        if self._blit is None:
            prog = self.ctx.program(vertex_shader=_BLIT_VS, fragment_shader=_BLIT_FS)
            prog["src"].value = 0
            vao = self.ctx.vertex_array(prog, [])
            self._blit = (prog, vao)
        return self._blit

    def blit(self, src: Texture, linear: bool) -> None:
        """Draw `src` over the bound framebuffer's viewport (no depth, no blend)."""
        prog, vao = self._blitter()
        if self._applied is None or RS.enable_flags(self._applied):  # else depth, cull and blend are off
            self.ctx.enable_only(0)
            self._applied = None
        if src.linear is not linear:  # ModernGL binds the texture to set its filter
            src.tex.filter = (self.ctx.LINEAR, self.ctx.LINEAR) if linear else (self.ctx.NEAREST, self.ctx.NEAREST)
            src.linear = linear
            self._forget_units()
        if self._unit_samp.get(0) is not _NO_SAMPLER:  # the texture's own filter, no sampler object
            self.ctx.clear_samplers(0, 1)
            self._unit_samp[0] = _NO_SAMPLER
        if self._unit_tex.get(0) is not src.tex:
            src.tex.use(0)
            self._unit_tex[0] = src.tex
        vao.render(mode=self.ctx.TRIANGLE_STRIP, vertices=4)

    def _unmask_for_clear(self, color_count) -> None:
        """D3D's Clear ignores the write masks; GL's glClearBuffer honours them: all on (no
        calls where they are; the stencil write mask is 0xFF under any applied state without
        stencil)."""
        masks = _all_on(color_count)
        if self._gl_masks != masks or self._applied is None or self._applied.stencil:
            RS.unmask_for_clear(self.gl, color_count)
            self._gl_masks = masks
            if self._applied is not None and self._applied.stencil:
                self._applied = None  # its stencil write mask is gone

    def input_texture(self, img: np.ndarray) -> Texture:
        """The ScriptExternal input, written into a texture kept per shape (no re-allocation
        from frame to frame, no stale contents: the data is written on every render)."""
        img = _rgba(np.asarray(img, np.float32))
        h, w = img.shape[:2]
        t = self._inputs.get((w, h))
        if t is None:
            tex = self.ctx.texture((w, h), 4, dtype="f4")
            t = self._inputs[(w, h)] = Texture("(input)", tex, (w, h), F.FORMATS["A32B32G32R32F"], "input")
            if len(self._inputs) > 8:  # sizes come and go: keep the last few
                old = next(iter(self._inputs))
                self._inputs.pop(old).release(self.gl)
        self._forget_units()
        t.tex.write(np.ascontiguousarray(img, np.float32).tobytes())
        return t

    def placeholder(self, kind: str) -> Texture:
        """The checker placeholder of a sampler kind ("sampler2D", "samplerCube", "sampler3D"),
        made once: 64x64 (six equal faces; one slice), magenta and black, with a full mip chain
        as D3DX gives a loaded texture: mip-filtered and anisotropic reads then pick a small
        level (llvmpipe's anisotropic filter over level 0 of a minified texture costs seconds
        per frame)."""
        t = self._placeholders.get(kind)
        if t is None:
            from .images import checker
            from .texdata import TextureData
            img = np.round(checker(64, 64, 8) * 255) / np.float32(255)
            tk = _TEX_KIND.get(kind, "2d")
            level = np.stack([img] * 6) if tk == "cube" else img[None] if tk == "3d" else img
            t = self.upload_texture(TextureData(tk, [np.ascontiguousarray(level, np.float32)], False, "A8R8G8B8"),
                                    "(placeholder)", True)
            t.kind = "placeholder"
            self._placeholders[kind] = t
        return t

    def upload_texture(self, data, name: str, mips: bool) -> Texture:
        """A GL texture from a `TextureData` (fxc/runtime/texdata.py): 2D, cube (faces in D3D
        order, which is GL's) or 3D, row 0 first (the "rendered upside down" convention).
        Stored mips are uploaded as they are (an incomplete chain completed first, as D3DX
        does); without stored mips and with `mips`, GL builds the chain (glGenerateMipmap).
        Textures whose stored values are all k / 255 stay 8-bit (RGBA8, as D3D stores them);
        anything else is RGBA32F (floats keep their range).  The record of what GL holds goes
        into `.data` (the reference backend samples it)."""
        from .texdata import TextureData, complete_chain
        try:
            data.check()
        except ValueError as exc:
            raise _error("FX4010", f"texture '{name}': {exc}") from None
        size = data.size
        if max(size) > self.max_texture_size:
            raise _error("FX4005", f"texture '{name}' is {'x'.join(map(str, size))}, over GL_MAX_TEXTURE_SIZE "
                                   f"{self.max_texture_size}")
        self._forget_units()
        stored = mips and data.stored_mips and len(data.levels) > 1
        levels = list(complete_chain(data).levels) if stored else data.levels[:1]
        eight = all(_is_8bit(a) for a in levels[:len(data.levels)])
        if eight:  # an 8-bit file stays 8-bit, generated tail levels too (D3DX fills its own format)
            raw = [np.ascontiguousarray(np.clip(np.rint(a.astype(np.float64) * 255.0), 0, 255).astype(np.uint8))
                   for a in levels]
            held = [np.ascontiguousarray(r.astype(np.float32) / np.float32(255)) for r in raw]
        else:
            raw = held = [np.ascontiguousarray(a, np.float32) for a in levels]
        dtype = "f1" if eight else "f4"
        kind = data.kind
        if kind == "cube":
            tex = self.ctx.texture_cube(size, 4, raw[0].tobytes(), dtype=dtype)
            target = G.TEXTURE_CUBE_MAP
        elif kind == "3d":
            tex = self.ctx.texture3d(size, 4, raw[0].tobytes(), dtype=dtype)
            target = G.TEXTURE_3D
        else:
            tex = self.ctx.texture(size, 4, raw[0].tobytes(), dtype=dtype)
            target = G.TEXTURE_2D
        if len(raw) > 1:
            self.gl.texture_levels(target, tex.glo, raw, eight)
            self._forget_units()
        elif mips:
            tex.build_mipmaps()
        t = Texture(name, tex, size[:2], F.FORMATS["A8R8G8B8" if eight else "A32B32G32R32F"], "file", mips)
        t.tex_kind = kind
        t.level_count = data.full_levels if mips else 1
        t.data = TextureData(kind, held, len(held) > 1, data.source_format)
        return t


_TEX_KIND = {"samplerCube": "cube", "sampler3D": "3d"}  # GLSL sampler type -> texdata kind (else 2d)


def _is_8bit(a: np.ndarray) -> bool:
    """Whether every value is k / 255 (to float32 precision): such images upload as RGBA8."""
    f = np.asarray(a, np.float32)
    if not np.all(np.isfinite(f)):
        return False
    as8 = np.rint(f.astype(np.float64) * 255.0)
    return bool(np.all((as8 >= 0) & (as8 <= 255)) and np.all(np.abs(as8 / 255.0 - f) <= 1e-6))


def _rgba(img) -> np.ndarray:
    """(h, w), (h, w, 1..4) -> (h, w, 4): grey (+alpha) as D3D's L8 / A8L8 read, alpha 1."""
    img = np.asarray(img)
    if img.ndim == 2:
        img = img[:, :, None]
    if img.ndim != 3 or img.shape[2] not in (1, 2, 3, 4) or img.shape[0] < 1 or img.shape[1] < 1:
        raise _error("FX4010", f"an image must be (h, w), or (h, w, 1..4); got shape {img.shape}")
    h, w, c = img.shape
    if c in (1, 2):
        rgb = np.repeat(img[:, :, :1], 3, axis=2)
        a = img[:, :, 1:2] if c == 2 else np.ones((h, w, 1), img.dtype)
        img = np.concatenate([rgb, a], axis=2)
    elif c == 3:
        img = np.concatenate([img, np.ones((h, w, 1), img.dtype)], axis=2)
    return img


def _state_key(rs) -> tuple:
    """A render state's value, hashable (the names of states not executed included)."""
    return tuple(v for k, v in rs.__dict__.items() if k != "ignored") + (frozenset(rs.ignored),)


def _param_dependent(p, effect) -> bool:
    """Whether a pass's states read a parameter (directly, through a preshader expression or
    through a D3D10 state object)."""
    def refs(v):
        if isinstance(v, dict):
            return "param" in v or "expression" in v or ("texture" in v and effect.parameter(v["texture"]) is not None
                                    and not any(t.name == v["texture"] for t in effect.textures)) or \
                any(refs(x) for x in v.values() if isinstance(x, (dict, list)))
        if isinstance(v, list):
            return any(refs(x) for x in v)
        return False
    for st in p.states:
        if refs(st.value):
            return True
        for so in _state_objects_of(st.value):
            if any(refs(sv.value) for sv in effect.state_objects.get(so, [])):
                return True
    return False


def _state_objects_of(v):
    if isinstance(v, dict) and "state_object" in v:
        yield v["state_object"]
    elif isinstance(v, list):
        for x in v:
            yield from _state_objects_of(x)


def _real(colors) -> list:
    """The bound colour targets without the scratch textures of empty MRT slots."""
    return [c for c in colors if c.kind != "scratch"]


def _masks(rs, color_count) -> tuple:
    """The write masks a draw with state `rs` into `color_count` colour targets needs (what
    apply_gl sets): (colour masks of the first max(1, color_count) targets, depth write)."""
    return rs.color_write[:color_count or 1], rs.z_write


def _all_on(color_count) -> tuple:
    return (15,) * (color_count or 1), True


def _apply_masks(gl, masks):
    colors, z = masks
    for i, m in enumerate(colors):
        gl.glColorMaski(i, m & 1, m >> 1 & 1, m >> 2 & 1, m >> 3 & 1)
    gl.glDepthMask(1 if z else 0)


def _driver_errors(effect, tech, ps, alpha, log: str, where: str) -> list:
    """FX4009 diagnostics from a GL compile/link log, each at the HLSL statement that produced
    the GLSL line the driver names (found through the backend's statement markers), with the
    driver's message and the GLSL line as notes; unmapped lines stay unlocated."""
    import re
    from ..backends.glsl import compile_pass
    from ..diagnostics import Note
    marked = compile_pass(effect, tech.name, ps.name, TARGET, Diagnostics(getattr(effect, "unit", None)),
                          alpha_test=alpha, mark_statements=True, select=dict(ps.selection) or None)
    unit = getattr(effect, "unit", None)
    out, stage = [], None
    for raw in log.splitlines():
        line = raw.strip()
        if line in ("vertex_shader", "fragment_shader"):
            stage = line
            continue
        m = re.match(r"^\d+:(\d+)\((\d+)\):\s*(?:error|warning)?:?\s*(.*)$", line)
        if not m:
            continue
        n, text = int(m.group(1)), m.group(3)
        loc, glsl_line = None, ""
        if marked is not None and stage is not None and unit is not None:
            src = (marked.vertex if stage == "vertex_shader" else marked.fragment).split("\n")
            glsl_line = src[n - 1].strip() if 0 < n <= len(src) else ""
            for k in range(min(n, len(src)) - 1, -1, -1):  # the nearest statement at or above it
                mm = re.search(r"/\*@fxc:(\d+)\*/", src[k])
                if mm:
                    loc = unit.locate(marked.statement_spans[int(mm.group(1))][0])
                    break
        notes = [Note(f"{stage or 'GLSL'} line {n}: {re.sub(r' */[*]@fxc:[0-9]+[*]/', '', glsl_line)}")] \
            if glsl_line else []
        out.append(Diagnostic("error", "FX4009", f"the GL driver rejects the GLSL generated for {where}: {text}",
                              loc, 1, notes))
    if not out:
        out.append(Diagnostic("error", "FX4009", f"generated GLSL for {where} does not compile or link on this "
                                                 f"GL: {log.strip()[:2000]}", None))
    return out


def _error(code, message) -> FxError:
    return FxError([Diagnostic("error", code, message, None)])


_BLIT_VS = """#version 330 core
out vec2 uv;
void main() {
    // D3D full-screen triangle strip; uv (0,0) at the top-left; rendered upside down like every pass
    vec2 p = vec2(gl_VertexID % 2 == 0 ? -1.0 : 1.0, gl_VertexID < 2 ? 1.0 : -1.0);
    uv = vec2(p.x * 0.5 + 0.5, 0.5 - p.y * 0.5);
    gl_Position = vec4(p.x, -p.y, 0.0, 1.0);
}
"""
_BLIT_FS = """#version 330 core
uniform sampler2D src;
in vec2 uv;
layout(location = 0) out vec4 color;
void main() { color = texture(src, uv); }
"""


# ----------------------------------------------------------------------------- Script commands
# A Script is compiled once per effect into one operation per command, called as
# `op(run, ps, loops, i)` (the execution, the pass whose Script it is, the loop stack, the
# command's index); it returns the index of the next command, or None for the one after.
#
# A command that cannot execute -- malformed (its `problem`, warned at check time), or naming a
# parameter, target or pass the effect lacks -- is skipped with a located FX4008 warning at the
# command, once per render (`_Execution.skip`), never guessed at: Microsoft's fxc compiles such
# files (it never reads Scripts), so they must run, and never to a silently wrong image.
def _compile_command(commands, k):
    c = commands[k]
    name = c.name
    if name == "LoopByCount" and c.problem:  # skipped: what follows runs once (its LoopEnd pops it)
        def loop_once(run, ps, loops, i):
            run.skip(c, c.problem, "its body runs once")
            loops.append([i + 1, 1, 0, None])
        return loop_once
    if c.problem:
        def malformed(run, ps, loops, i):
            run.skip(c, c.problem)
        return malformed
    if c.ignored:
        def ignored(run, ps, loops, i):
            run.es.note_once(("ignored", name), "FX4004", f"Script command '{name}' is accepted and not executed")
        return ignored
    value, fixed = c.value, not c.is_conditional  # a fixed name needs no choosing
    if name == "RenderColorTarget":
        index = c.index or 0

        def color_target(run, ps, loops, i):
            run.set_color_target(index, value if fixed else run.choose(c), c)
        return color_target
    if name == "RenderDepthStencilTarget":
        def depth_target(run, ps, loops, i):
            run.set_depth_target(value if fixed else run.choose(c), c)
        return depth_target
    if name == "Pass":
        def run_pass(run, ps, loops, i):
            chosen = value if fixed else run.choose(c)
            p = run.passes.get(chosen)
            if p is None:
                run.skip(c, f"technique '{run.tech.name}' has no pass '{chosen}'")
                return
            run.run_pass(p)
        return run_pass
    if name == "Draw":
        what = value.lower()

        def draw(run, ps, loops, i):
            run.draw(ps, what)
        return draw
    if name in ("ClearSetColor", "ClearSetDepth", "ClearSetStencil"):
        def clear_set(run, ps, loops, i):
            v = run.values.get(value)
            if v is None:
                run.skip(c, f"no numeric parameter '{value}'")
            elif name == "ClearSetColor":
                run.clear_color = tuple((list(v) + [0.0, 0.0, 0.0, 1.0])[:4]) if v.size < 4 else tuple(v[:4])
            elif name == "ClearSetDepth":
                run.clear_depth = float(v[0])
            else:
                run.clear_stencil = int(v[0])
        return clear_set
    if name == "Clear":
        flags = c.options

        def clear(run, ps, loops, i):
            run.clear(flags, c)
        return clear
    if name == "ScriptExternal":  # any value (color, Scene, empty ...): FX Composer never reads it
        def external(run, ps, loops, i):
            run.external()
        return external
    if name == "LoopByCount":
        skip = _after_loop_end(commands, k)

        def loop_by_count(run, ps, loops, i):
            count = run.loop_count(value, c)
            if count is None:  # skipped: the body runs once
                loops.append([i + 1, 1, 0, None])
                return None
            if not np.isfinite(count) or count > MAX_LOOP_ITERATIONS:
                raise _error("FX4008", f"LoopByCount={value} asks for {count} iterations "
                                       f"(at most {MAX_LOOP_ITERATIONS})")
            count = max(0, int(count))
            if count == 0:
                return skip
            loops.append([i + 1, count, 0, None])
        return loop_by_count
    if name in ("LoopGetIndex", "LoopGetCount"):
        def loop_get(run, ps, loops, i):
            if value not in run.values:
                run.skip(c, f"no numeric parameter '{value}'")
                return
            if loops:
                if name == "LoopGetIndex":
                    loops[-1][3] = value
                    run.set_loop_value(value, loops[-1][2])
                else:
                    run.set_loop_value(value, loops[-1][1])
        return loop_get
    if name == "LoopEnd":
        def loop_end(run, ps, loops, i):
            if loops:
                lp = loops[-1]
                lp[2] += 1
                if lp[2] < lp[1]:
                    if lp[3] is not None:
                        run.set_loop_value(lp[3], lp[2])
                    return lp[0]
                loops.pop()
        return loop_end

    def unknown(run, ps, loops, i):  # pragma: no cover - every known command is handled above
        run.skip(c, "not executed by this runtime")
    return unknown


def _command_text(c) -> str:
    """A command as the warning quotes it: `Clear=Color1`, `RenderColorTarget0=Blur`."""
    return f"{c.name}{'' if c.index is None else c.index}={c.value}"


def _pick(c, sel, warn) -> str:
    """The choice of a conditional command `sel?a:b:...` for selector value `sel` (an array, or
    None when the selector is no numeric parameter: then the first choice, and `warn`)."""
    choices = list(c.choices)
    if sel is None:
        warn(f"no numeric parameter '{c.selector}' selects")
        k = 0
    else:
        k = int(sel[0])
    return choices[max(0, min(k, len(choices) - 1))]


def _after_loop_end(commands, k) -> int:
    """The index after the LoopEnd matching the LoopByCount at `k` (the end if none)."""
    depth, i, n = 1, k, len(commands)
    while depth and i + 1 < n:
        i += 1
        depth += {"LoopByCount": 1, "LoopEnd": -1}.get(commands[i].name, 0)
    return i + 1


# ----------------------------------------------------------------------------- execution
class _Execution:
    """One `render()` call: parameter values, the scene, and the Script interpreter."""

    def __init__(self, rt: Runtime, es: _EffectState, params, scene, mesh, input_, textures, parent=None):
        self.rt, self.es, self.effect = rt, es, es.effect
        self.scene, self.mesh_spec, self.input = scene, mesh, input_
        from ..effect import Effect
        src = input_  # an effect (or (effect, technique)) is rendered at ScriptExternal
        self.input_effect = (src[0], src[1] if len(src) > 1 else None) \
            if isinstance(src, tuple) and src and isinstance(src[0], Effect) \
            else (src, None) if isinstance(src, Effect) else None
        self.input_tex = None
        self.input_img = None
        self._quad = self._geometry = None  # (key, mesh entry) of the full-screen quad / the mesh
        self._targets = None  # _bound_targets() of the bound targets (None: they changed)
        self._fb_cache: dict = {}  # (colours..., depth) -> _bound_targets() entry
        self._fb_gen = rt._fb_gen
        self.generation = 0  # bumped whenever a value changes during the render (loop indices)
        self._back = None  # (back buffer textures, _Fbo)
        self._draws: dict = {}  # id(pass) -> [state, what, program, vertex array (None: not made yet), pass]
        self._first_frame = True
        self.fresh: set = set()  # texture overrides uploaded during this render
        self.parent = parent
        self.values: dict[str, np.ndarray] = dict(es.defaults)
        self.observer: FrameObserver | None = None  # the float64 shadow while a reference frame runs
        self.overrides = {}
        self.user = set()
        self.skipped: set = set()  # Script commands warned about in this render (see skip)
        self.placeholders: dict[str, str] = {}  # texture name -> why it reads the checker placeholder
        self.placeholder_states: dict = {}  # texture name -> the _EffectState declaring it
        for name, v in textures.items():
            self._texture_override(name, v)
        for name, v in params.items():
            self.set_param(name, v)
        self.bind_scene()
        sg = self.effect.standards_global
        cls = (sg.script_class or "").lower() if sg else ""
        order = (sg.script_order or "").lower() if sg else ""
        self.postprocess = cls == "scene" or order == "postprocess"

    # -- parameters ------------------------------------------------------------------------
    def _texture_override(self, name, v):
        if not any(t.name == name for t in self.effect.textures):
            raise _error("FX4007", f"effect has no texture parameter '{name}' "
                                   f"(textures: {', '.join(t.name for t in self.effect.textures) or 'none'})")
        self.overrides[name] = v

    def set_param(self, name, v):
        p = self.effect.parameter(name)
        if p is None:
            raise _error("FX4007", f"effect has no parameter '{name}'")
        if any(t.name == name for t in self.effect.textures):
            self._texture_override(name, v)
            return
        if name not in self.es.defaults:
            raise _error("FX4006", f"parameter '{name}' ({p.type}) cannot be set from a value")
        want = self.es.defaults[name].size
        try:
            arr = np.asarray(v, np.float64).ravel()
        except (TypeError, ValueError):
            raise _error("FX4006", f"parameter '{name}' ({p.type}) takes numbers, not {v!r}") from None
        if arr.size == 1 and want > 1:
            arr = np.full(want, arr[0])  # a scalar splats, as in HLSL
        if arr.size != want:
            raise _error("FX4006", f"parameter '{name}' is {p.type} ({want} values); got {arr.size}")
        if not np.all(np.isfinite(arr)):
            self.es.warn("FX4006", f"parameter '{name}' is given a non-finite value {arr.tolist()}", name)
        self.values[name] = arr
        self.user.add(name)

    def bind_scene(self):
        from .scene import Bindings, bind_parameter, is_scene_bound
        b = Bindings(self.scene, self.rt.size, lambda code, msg: self.es.warn(code, msg))
        for p in self.effect.parameters:
            if p.name in self.user or p.name not in self.es.defaults or not is_scene_bound(p):
                continue
            v = bind_parameter(p, b)
            if v is not None:
                self.values[p.name] = np.asarray(v, np.float64).ravel()

    def value_of(self, v, expr=None):
        """A state value with `{"param": name}` resolved to the parameter's current value, and
        a preshader (`{"expression": ...}`, `expr` its AST) evaluated at the current values."""
        if isinstance(v, dict) and "param" in v:
            arr = self.values.get(v["param"])
            if arr is None:
                return 0
            return float(arr[0]) if arr.size == 1 else arr.tolist()
        if isinstance(v, dict) and "expression" in v and expr is not None:
            r = self.preshader(expr)
            return None if r is None else r.item() if r.ndim == 0 else r.ravel().tolist()
        if isinstance(v, list):
            return [self.value_of(x) for x in v]
        return v

    def skip(self, c, reason, consequence="skipped"):
        """Warn (FX4008, at the Script command) that `c` cannot execute as written; once per
        render and command, however many frames or loop iterations run it."""
        root = self
        while root.parent is not None:
            root = root.parent
        key = (id(self.effect), id(c), reason)
        if key in root.skipped:
            return
        root.skipped.add(key)
        loc = c.span if isinstance(c.span, Location) else None
        self.es.diags.items.append(Diagnostic(
            "warning", "FX4008", f"Script command '{_command_text(c)}' {consequence}: {reason}", loc,
            max(1, len(c.name) + (0 if c.index is None else len(str(c.index))))))

    def loop_count(self, value, c) -> float | None:
        """LoopByCount's count: a numeric parameter or an integer literal; None (skipped, with
        a warning) when `value` is neither."""
        arr = self.values.get(value)
        if arr is not None:
            return float(arr[0])
        try:
            return float(int(value))
        except ValueError:
            self.skip(c, f"no numeric parameter '{value}'", "skipped, its body runs once")
            return None

    def preshader(self, expr):
        """The value of an expression over parameters (a state value, a shader-array index) at
        the parameters' current values, as D3DX's preshaders compute it once per draw: on the
        CPU in float32 arithmetic (`reference.evaluate_preshader`); cached per input values.  None (with a located warning) when it cannot be evaluated."""
        es = self.es
        inputs = es.preshader_inputs(expr)
        key = (id(expr),) + tuple(self.values[n].tobytes() if n in self.values else None for n in inputs)
        hit = es.preshaders.get(key)
        if hit is not None and hit[0] is expr:
            return hit[1]
        from ..backends.reference import PreshaderError, evaluate_preshader
        uniforms = {n: self.values[n] for n in inputs if n in self.values}
        try:
            r = evaluate_preshader(self.effect, expr, uniforms, es.diags)
        except PreshaderError as exc:
            es.warn_once(("preshader", id(expr)), "FX4006", f"cannot evaluate '{print_expr(expr)}' on the CPU: "
                         f"{exc.what} is not supported; the state keeps its value", exc.span or expr.span)
            r = None
        if len(es.preshaders) > 4096:
            es.preshaders.clear()
        es.preshaders[key] = (expr, r)
        return r

    # -- shader arrays -------------------------------------------------------------------------
    def selection(self, p):
        """The pass a draw runs: `p` itself, or for a pass that selects its shaders from shader
        arrays the variant its index expressions select now (None: an index out of range,
        which D3DX's BeginPass refuses: the draw is skipped, with a located warning)."""
        if not p.selectors:
            return p
        choice = []
        for stage, sel in sorted(p.selectors.items()):
            r = self.preshader(sel.expr)
            n = len(sel.elements)
            v = None if r is None else float(r)  # HLSL float -> int truncates toward zero
            i = int(v) if v is not None and math.isfinite(v) else None
            if i == -1:
                i = 0  # D3DX: an index of -1 selects the first element, without an error
            if i is None or not 0 <= i < n:
                self.es.warn_once(
                    ("shader-index", id(sel), i), "FX4006",
                    f"pass '{p.name}': {stage} shader index '{print_expr(sel.expr)}' is "
                    f"{r.item() if r is not None else 'not evaluable'}, outside '{sel.array}' "
                    f"({n} element{'s' if n != 1 else ''}): the pass is not drawn (D3DX's BeginPass "
                    "fails and leaves the shader unset)", sel.span)
                return None
            choice.append((stage, i))
        return self.es.variant(p, tuple(choice))

    def param_scalar(self, name, what) -> float:
        arr = self.values.get(name)
        if arr is None:
            try:
                return float(int(name))
            except ValueError:
                raise _error("FX4008", f"{what}: no numeric parameter '{name}'") from None
        return float(arr[0])

    # -- technique choice ------------------------------------------------------------------
    def pick_technique(self, name):
        eff = self.effect
        if name is not None:
            t = eff.technique(name)
            if t is None:
                raise _error("FX4007", f"no technique '{name}' (techniques: "
                                       f"{', '.join(x.name for x in eff.techniques) or 'none'})")
            self.check_runnable(t, raise_=True)
            return t
        sg = eff.standards_global
        cmd = next((c for c in (sg.script if sg else []) if c.name == "Technique"), None)
        candidates = []
        if cmd is not None and cmd.problem:
            self.skip(cmd, cmd.problem, "skipped (the first technique that runs is used)")
        elif cmd is not None:
            if cmd.is_conditional and cmd.selector and cmd.selector.lower() != "technique":
                candidates = [self.choose(cmd)]
            else:
                candidates = list(cmd.choices)
            if not any(eff.technique(t) is not None for t in candidates):
                named = " or ".join(f"'{t}'" for t in candidates)
                self.skip(cmd, f"the effect has no technique {named}",
                          "skipped (the first technique that runs is used)")
        candidates += [t.name for t in eff.techniques]
        first_error = None
        for c in candidates:
            t = eff.technique(c)
            if t is None:
                continue
            try:
                self.check_runnable(t, raise_=True)
                return t
            except FxError as exc:
                first_error = first_error or exc
        if first_error is not None:
            raise first_error
        raise _error("FX4007", "the effect has no technique to render")

    def check_runnable(self, tech, raise_=False) -> bool:
        for p in tech.passes:
            pv = self.selection(p)  # of a shader-array pass, only what the parameters select now
            if pv is not None:
                self.rt_program(tech, pv, None)
        return True

    # -- programs ----------------------------------------------------------------------------
    def rt_program(self, tech, ps, alpha) -> Program:
        """The program of pass `ps` (a shader-array variant: `selection`), compiled on first use."""
        key = (tech.name, ps.name, alpha, self.rt.safe_math, ps.selection)
        select = dict(ps.selection) or None
        es = self.es
        prog = es.programs.get(key)
        if prog is not None:
            return prog
        if key in es.programs:  # None: it failed
            raise FxError(es.failed[key])
        d = Diagnostics(getattr(self.effect, "unit", None))
        where = f"'{tech.name}/{ps.name}' of {os.path.basename(self.effect.path or '<input>')}"
        if self.rt.backend == "spirv":
            from ..backends.spirv import compile_pass_spirv
            from .spirv_program import LinkError, SpirvProgram
            sp = compile_pass_spirv(self.effect, tech.name, ps.name, "opengl", d, alpha_test=alpha,
                                    safe_math=self.rt.safe_math, select=select)
            if sp is None:
                es.programs[key] = None
                es.failed[key] = d.errors or [Diagnostic("error", "FX4009", f"cannot compile pass {where} to SPIR-V",
                                                         None)]
                raise FxError(es.failed[key])
            try:
                prog = SpirvProgram(sp)
            except LinkError as exc:
                es.programs[key] = None
                es.failed[key] = [Diagnostic("error", "FX4009", f"SPIR-V for {where} does not load on this GL: {exc}",
                                             None)]
                raise FxError(es.failed[key]) from None
            for name in prog.skipped:
                es.note_once(("spirv-skip", name), "FX4004", f"uniform '{name}' (a struct) is not set by the spirv "
                                                            "backend; it stays 0", name)
            es.programs[key] = prog
            es.diags.items.extend(d.warnings)  # the backend's warnings (FX3009 ...), once per program
            return prog
        from ..backends.glsl import compile_pass
        pp = compile_pass(self.effect, tech.name, ps.name, TARGET, d, alpha_test=alpha, safe_math=self.rt.safe_math,
                          select=select)
        if pp is None or not pp.ok:
            es.programs[key] = None
            es.failed[key] = d.errors or [Diagnostic("error", "FX4009", f"cannot compile pass {where}", None)]
            raise FxError(es.failed[key])
        try:
            prog = self.rt.ctx.program(vertex_shader=pp.vertex, fragment_shader=pp.fragment)
        except Exception as exc:  # noqa: BLE001 - the driver's log becomes a diagnostic
            es.programs[key] = None
            es.programs[key] = None
            es.failed[key] = _driver_errors(self.effect, tech, ps, alpha, str(exc), where)
            raise FxError(es.failed[key]) from None
        es.programs[key] = Program(prog, pp)
        es.diags.items.extend(d.warnings)  # the backend's warnings (FX3009 ...), once per program
        return es.programs[key]

    # -- a frame -----------------------------------------------------------------------------
    def frame(self, tech):
        rt = self.rt
        if self._back is None or self._fb_gen != rt._fb_gen:
            back = rt._backbuffer()
            self._back = (back, rt._framebuffer([back[0]], back[1]))
        back, fbo = self._back
        if self._first_frame:  # whatever ran on this context before (other code), start afresh
            self._first_frame = False
            rt._bound = rt._applied = rt._gl_masks = None
            rt._forget_units()
        if rt._bound is not fbo.fb:
            fbo.fb.use()
            rt._bound, rt._gl_masks = fbo.fb, None
        rt._unmask_for_clear(1)
        rt.gl.clear_color(0, rt.background)
        rt.gl.clear_depth_stencil(1.0, 0)
        if self.observer is not None:
            self.observer.start_frame(back[0], back[1], rt.background)
        self.run_technique(tech, [back[0]], back[1])

    def run_technique(self, tech, default_colors, default_depth):
        self.tech = tech
        self.passes = self.es.passes_of(tech)
        self.default_colors, self.default_depth = list(default_colors), default_depth
        self.colors: list = list(default_colors) + [None] * (4 - len(default_colors))
        self.depth = default_depth
        self._targets = None
        self.clear_color, self.clear_depth, self.clear_stencil = (0.0, 0.0, 0.0, 0.0), 1.0, 0
        self.state = self.es.default_state
        if tech.script:
            self.run_script(tech.script, "technique")
        else:
            for p in tech.passes:
                self.run_pass(p)
        self.note_ignored()

    def run_script(self, commands, where, ps=None):
        self.run_ops(self.es.script_ops(commands), ps)

    def run_ops(self, ops, ps):
        """Run a Script compiled by `_compile_command`: each operation returns the index of
        the next one (loops jump back) or None."""
        i, n = 0, len(ops)
        loops = []  # [index of the first command in the loop, count, iteration, param for index]
        while i < n:
            nxt = ops[i](self, ps, loops, i)
            i = i + 1 if nxt is None else nxt

    def choose(self, c) -> str:
        """The value of a name-valued command (a conditional `sel?a:b` picks by parameter; with
        no such parameter, the first choice, with a warning)."""
        if not c.is_conditional:
            return c.value
        return _pick(c, self.values.get(c.selector), lambda reason: self.skip(c, reason, "uses its first choice"))

    def set_loop_value(self, name, v):
        if name in self.values:
            self.values[name] = np.full(self.values[name].size, float(v))
            self.generation += 1

    # -- targets -----------------------------------------------------------------------------
    def set_color_target(self, index, name, c):
        if not name:
            t = self.default_colors[index] if index < len(self.default_colors) else None
        else:
            t = self.es.textures.get(name)
            if t is None or t.kind != "color":  # not allocated yet, or a texture that is no target
                if self._target_kind(name) != "color":
                    self.skip(c, f"no RENDERCOLORTARGET texture '{name}'")
                    return
                t = self.target(name, "color")
        if self.colors[index] is not t:
            self.colors[index] = t
            self._targets = None

    def set_depth_target(self, name, c):
        if not name:
            t = self.default_depth
        else:
            t = self.es.textures.get(name)
            if t is None or t.kind != "depth":
                if self._target_kind(name) != "depth":
                    self.skip(c, f"no RENDERDEPTHSTENCILTARGET texture '{name}'")
                    return
                t = self.target(name, "depth")
        if self.depth is not t:
            self.depth = t
            self._targets = None

    def _target_kind(self, name):
        """"color" / "depth" for a render-target texture of the effect, else None."""
        tx = next((x for x in self.effect.textures if x.name == name), None)
        return tx.render_target if tx is not None else None

    def target(self, name, kind) -> Texture:
        es, rt = self.es, self.rt
        t = es.textures.get(name)
        if t is not None:
            return t
        tx = next((x for x in self.effect.textures if x.name == name), None)
        if tx is None or not tx.render_target:
            raise _error("FX4008", f"'{name}' is not a render target (textures with semantic "
                                   "RENDERCOLORTARGET / RENDERDEPTHSTENCILTARGET are)")
        fmt = F.lookup(tx.format)
        if fmt is None:
            es.note_once(("format", name), "FX4005", f"unknown format '{tx.format}' for render target '{name}'; "
                                                     "A8R8G8B8 is used", name)
            fmt = F.FORMATS["D24S8" if tx.render_target == "depth" else "A8R8G8B8"]
        if fmt.depth != (tx.render_target == "depth"):
            es.note_once(("fmtkind", name), "FX4005", f"render target '{name}' has {tx.render_target} semantic "
                                                      f"but format {tx.format}; a default format is used", name)
            fmt = F.FORMATS["D24S8" if tx.render_target == "depth" else "A8R8G8B8"]
        size = target_size(tx, rt.size)
        if size[0] > rt.max_texture_size or size[1] > rt.max_texture_size:
            raise self._located("FX4005", name, f"render target '{name}' would be {size[0]}x{size[1]}, over "
                                   f"GL_MAX_TEXTURE_SIZE ({rt.max_texture_size})")
        have = sum(x.size[0] * x.size[1] * 16 for x in es.textures.values())
        if have + size[0] * size[1] * 16 > MAX_TARGET_BYTES:
            raise self._located("FX4005", name, f"render target '{name}' ({size[0]}x{size[1]}) would take the effect's "
                                   f"targets over {MAX_TARGET_BYTES >> 30} GiB")
        fill = None
        if (tx.semantic or "").upper() == "OFFSCREENRENDERTARGET":
            fill = _offscreen_clear_color(self.effect.parameter(name))
            es.note_host(name, "OFFSCREENRENDERTARGET",
                         "MikuMikuEffect draws the other objects of the scene into it with the effects its "
                         "DefaultEffect names; the scene of fxc has no other objects, so it holds its ClearColor "
                         f"({', '.join(f'{c:g}' for c in fill)})")
        if fmt.depth:
            t = rt._make_depth(size, fmt, name)
        else:
            mips = tx.mip_levels is not None and (tx.mip_levels == 0 or tx.mip_levels > 1)
            t = rt._make_color(size, fmt, name, mips, fill)
        es.textures[name] = t
        return t

    def _located(self, code, name, message) -> FxError:
        """An error at the declaration of effect parameter `name` (a texture, a target ...)."""
        span = self.es.span(name)
        unit = getattr(self.effect, "unit", None)
        loc = unit.locate(span[0]) if span is not None and unit is not None else None
        return FxError([Diagnostic("error", code, message, loc)])

    def bound(self):
        """(colour targets by slot, depth target).  Slot n is GL draw buffer n: a slot with
        nothing bound below the last bound one (slots 0 and 2) gets a scratch texture, so that
        COLOR2 still reaches slot 2's target and what a shader writes to the empty slot is
        dropped, as D3D drops it."""
        colors = list(self.colors)
        while colors and colors[-1] is None:
            colors.pop()
        if None in colors:
            size = next(c for c in colors if c is not None).size
            colors = [c if c is not None else self.rt._scratch_target(size) for c in colors]
        return colors, self.depth

    def _bound_targets(self):
        """(framebuffer, colours, depth, size) of the bound targets, looked up once per set of
        targets and render."""
        rt = self.rt
        if self._fb_gen != rt._fb_gen:
            self._fb_cache.clear()
            self._fb_gen = rt._fb_gen
        key = (*self.colors, self.depth)
        hit = self._fb_cache.get(key)
        if hit is None:
            colors, depth = self.bound()
            fbo = rt._framebuffer(colors, depth)
            # set again once per render: code outside a render may have changed it (ctx.viewport)
            fbo.fb.viewport = (0, 0, fbo.size[0], fbo.size[1])
            w, h = fbo.size
            if depth is not None and colors and (depth.size[0] < w or depth.size[1] < h):
                self.es.note_once(("depthsize", depth.name, colors[0].name), "FX4005",
                                  f"depth target '{depth.name}' {depth.size} is smaller than colour target "
                                  f"'{colors[0].name}' {colors[0].size}; only their overlap is drawn")
            hit = self._fb_cache[key] = (fbo, colors, depth, fbo.size)
        return hit

    def use_targets(self, state=None):
        """Bind the bound targets (D3D: setting a render target resets the viewport to all of
        it).  For a draw with `state`, GL is left with that state's write masks; otherwise
        (clears, ScriptExternal) a switch leaves the last applied state's masks, or all on."""
        entry = self._targets
        if entry is None or self._fb_gen != self.rt._fb_gen:
            entry = self._targets = self._bound_targets()
        fbo, colors, depth, size = entry
        rt = self.rt
        if rt._bound is not fbo.fb:
            src = state if state is not None else self.state if rt._applied is not None else None
            rt._switch(fbo, _masks(src, fbo.n) if src is not None else _all_on(fbo.n))
        elif state is not None:
            rt._set_masks(_masks(state, fbo.n))
        return colors, depth, size

    def clear(self, flags, cmd):
        """`Clear=`: `Color` clears every bound colour target (D3D9's Clear with
        D3DCLEAR_TARGET clears all render targets of an MRT set), `ColorN` slot N only, `Depth` /
        `Stencil` the bound depth-stencil target.  What names an unbound slot is skipped with
        a warning; the rest of the command still clears."""
        colors, depth, _ = self.use_targets()
        wanted = [f.lower() for f in flags if f]  # in the command's order (warnings come in it)
        buffers = set()  # draw buffers: slot n is draw buffer n (see bound)
        for f in wanted:
            if f == "color":
                buffers |= {i for i, c in enumerate(colors) if c.kind != "scratch"}
            elif f.startswith("color"):
                slot = int(f[5:])
                if self.colors[slot] is None:
                    self.skip(cmd, f"no colour target is bound at slot {slot}", "clears nothing there")
                else:
                    buffers.add(slot)
        zs = set(wanted) & {"depth", "stencil"}
        if zs and depth is None:
            self.skip(cmd, "no depth-stencil target is bound", "clears no depth or stencil")
            zs = set()
        gl = self.rt.gl
        self.rt._unmask_for_clear(len(colors))
        for i in sorted(buffers):
            gl.clear_color(i, self.clear_color)
            colors[i].dirty = True
        if zs:
            gl.clear_depth_stencil(self.clear_depth if "depth" in zs else None,
                                   self.clear_stencil if "stencil" in zs else None)
        if self.observer is not None:
            self.observer.clear([colors[i] for i in sorted(buffers)], depth, (zs | {"color"}) if buffers else zs,
                              self.clear_color, self.clear_depth)

    # -- ScriptExternal ----------------------------------------------------------------------
    def external(self):
        if self.input_effect is not None:
            self.nested(*self.input_effect)
            if self.observer is not None:
                self.observer.external(_real(self.bound()[0]), None, nested=True)
            return
        src = self.input
        if self.input_tex is None:  # uploaded once per render: the caller may change the array
            self.input_img = self._input_image(src)
            self.input_tex = self.rt.input_texture(self.input_img)
        t = self.input_tex
        colors, _, size = self.use_targets()
        for c in colors:
            c.dirty = True
        self.rt.blit(t, linear=tuple(t.size) != tuple(size))
        if self.observer is not None:
            self.observer.external(_real(colors), self.input_img)

    def _input_image(self, src) -> np.ndarray:
        if src is None:
            self.es.note_once("testpattern", "FX4004", "no input image or scene given: a test pattern is drawn at "
                                                      "ScriptExternal=color")
            return test_pattern(*self.rt.size)
        if isinstance(src, (str, os.PathLike)):
            from .images import ImageError, load_image
            try:
                return load_image(os.fspath(src))
            except ImageError as exc:
                raise _error("FX4010", str(exc)) from None
        return np.asarray(src, np.float32)

    def forget_gl_state(self) -> None:
        """After GL calls made outside the executor (an observer's own renders): what is bound,
        applied and masked on GL is unknown again."""
        rt = self.rt
        rt._bound = rt._applied = rt._gl_masks = None
        rt._forget_units()
        self._targets = None

    def nested(self, effect, technique):
        """Render another effect (the scene of a post-process) into the bound targets."""
        es = self.rt._state(effect)
        before = len(es.diags.items)
        run = _Execution(self.rt, es, {}, self.scene, self.mesh_spec, None, {}, parent=self)
        tech = run.pick_technique(technique)
        colors, depth = self.bound()
        run.run_technique(tech, colors or [None], depth)
        self.rt._bound = self.rt._applied = self.rt._gl_masks = None
        new = es.diags.items[before:]
        self.rt._raise_errors(es, before)
        self.es.diags.items.extend(new)  # reported with the frame that drew them

    # -- drawing -------------------------------------------------------------------------------
    def run_pass(self, p):
        # state_scope "pass": each pass starts from D3D's defaults
        base = self.es.default_state if self.rt.state_scope == "pass" else self.state
        plan = self.es.pass_plan(p)
        hit = plan.after.get(id(base))
        self.state = hit[1] if hit is not None and hit[0] is base else self.es.state_after(plan, base, self)
        if plan.ops is not None:
            self.run_ops(plan.ops, p)
        else:
            self.draw(p, "buffer" if self.postprocess else "geometry")

    def draw(self, p, what):
        if p is None:
            return
        if what == "scene":
            self.external()
            return
        rt, state = self.rt, self.state
        pv = self.selection(p)  # a shader-array pass: the variant its index selects now
        if pv is None:
            return
        hit = self._draws.get(id(p))  # the pass's program and vertex array, while its state stays
        if hit is None or hit[0] is not state or hit[1] != what or hit[4] is not pv:
            hit = self._draws[id(p)] = [state, what, self.rt_program(self.tech, pv, state.alpha_variant), None, pv]
        prog = hit[2]
        p = pv
        colors, depth, (w, h) = self.use_targets(state)
        if rt._applied is not state or rt._applied_n != len(colors):  # no redundant state changes
            RS.apply_gl(rt.ctx, rt.gl, state, len(colors))
            rt._applied, rt._applied_n = state, len(colors)
            rt._gl_masks = _masks(state, len(colors))
        self.upload(prog, w, h)
        self.bind_textures(prog, colors, depth)
        if hit[3] is None:
            hit[3] = self.vertex_array(prog, p, what)
        hit[3].render(TRIANGLES)
        for c in colors:
            c.dirty = True
        if self.observer is not None:
            self.observer.draw(p, what, [None if c.kind == "scratch" else c for c in colors], depth, (w, h), state)

    def vertex_array(self, prog, p, what):
        rt = self.rt
        if what == "buffer":
            if self._quad is None:
                self._quad = rt._mesh("quad", None)
            key, entry = self._quad
        else:
            if self._geometry is None:
                self._geometry = rt._mesh(self.mesh_spec, self.es.dir)
            key, entry = self._geometry
        vao = prog.vaos.get(key)
        if vao is None:
            content = []
            for a in prog.attributes:
                buf = rt._attribute_buffer(entry, a["semantic"])
                if buf is None:
                    self.es.note_once(("attr", key, a["semantic"]), "FX4004",
                                      f"mesh '{entry[0].name}' has no {a['semantic']}; pass '{p.name}' reads "
                                      "(0, 0, 0, 1) there")
                    continue
                content.append((buf[0], f"{buf[1]}f", a["glsl_name"]))
            vao = prog.vaos[key] = prog.vertex_array(rt.ctx, content, entry[2], int(entry[0].indices.size))
        return vao

    def upload(self, prog: Program, w, h):
        # the uniforms change only when the values do (a new render, a loop index): `generation`
        if prog.uploaded[0] is not self.values or prog.uploaded[1] != self.generation:
            self._write_uniforms(prog)
            prog.uploaded = (self.values, self.generation)
        if prog.half_pixel is not None:
            hp = (1.0 / w, 1.0 / h)
            if prog.last.get("_fxc_half_pixel") != hp:
                prog.half_pixel.value = hp
                prog.last["_fxc_half_pixel"] = hp
        if prog.alpha_ref is not None:
            ref = self.state.alpha_ref / 255.0
            if prog.last.get("_fxc_alpha_ref") != ref:
                prog.alpha_ref.value = ref
                prog.last["_fxc_alpha_ref"] = ref

    def _write_uniforms(self, prog: Program):
        if prog.upload_plan is None:
            plan = []
            for u, uni in prog.uniforms:
                spec = self.es.host_unbound.get(u["name"])
                if spec is not None and u["name"] not in self.user:
                    self.es.note_host(u["name"], spec.name, f"{spec.host_meaning}; fxc has no such value, so "
                                                            "the parameter keeps its default value")
                gt = u["glsl_type"]
                dt = np.int32 if gt[0] in "ib" else np.uint32 if gt[0] == "u" else np.float32
                plan.append((u, uni, dt, uni.dimension * max(1, uni.array_length)))
            prog.upload_plan = plan
        if prog.uploaded[0] is not self.values:  # a new render: its arrays are new objects
            prog.written_from.clear()
        written = prog.written_from
        for u, uni, dt, want in prog.upload_plan:
            v = self.values.get(u["name"])
            if v is None:
                self.es.note_once(("nouniform", u["name"]), "FX4004",
                                  f"uniform '{u['name']}' ({u['type']}) has no numeric value; it stays 0", u["name"])
                continue
            glsl = u["glsl_name"]
            if written.get(glsl) is v:  # value arrays are replaced, never changed in place
                continue
            flat = v if v.size == want else np.resize(v, want)
            data = np.nan_to_num(flat, nan=0.0, posinf=3.4e38, neginf=-3.4e38).astype(dt).tobytes() \
                if dt is not np.float32 else flat.astype(np.float32).tobytes()
            if prog.last.get(glsl) != data:
                uni.write(data)
                prog.last[glsl] = data
            written[glsl] = v

    def bind_textures(self, prog: Program, colors, depth):
        """Bind each sampler's texture and sampler object to its unit (only where the unit
        holds something else); the list is worked out once per render and values."""
        values, gen, binds = prog.bindings
        if values is not self.values or gen != self.generation:
            binds = self._sampler_bindings(prog, colors, depth)
            prog.bindings = (self.values, self.generation, binds)
        rt = self.rt
        for unit, t, sampler, mips in binds:
            if t in colors or t is depth:
                self._note_feedback(t)
            if mips and t.dirty:
                t.tex.build_mipmaps()
                t.dirty = False
                rt._forget_units()
            rt._bind_unit(unit, sampler, t.tex)

    def _note_feedback(self, t):
        self.es.note_once(("feedback", t.name), "FX4008", f"texture '{t.name}' is sampled while it is "
                                                         "bound as a render target (undefined in D3D too)", t.name)

    def _sampler_bindings(self, prog: Program, colors, depth) -> list:
        """[(unit, texture, sampler object, rebuild mips when dirty)] of a program's samplers;
        also sets the programs' sampler-unit and mip-level-count uniforms."""
        rt = self.rt
        binds = []
        for s in prog.samplers:
            unit = s["unit"]
            kind = s["glsl_type"].replace("Shadow", "")
            t = self.texture(s.get("texture"), kind)
            if t in colors or t is depth:  # noted here too: in the order the textures are looked up
                self._note_feedback(t)
            desc = self.sampler_desc(prog, s)
            has_mips = bool(t.mips and desc.uses_mips)
            binds.append((unit, t, rt._sampler(desc, has_mips), has_mips and t.kind == "color"))
            name = s["glsl_name"]
            if name in prog.prog and prog.last.get(name) != unit:
                prog.prog[name].value = unit
                prog.last[name] = unit
            lv = s.get("levels_uniform")
            if lv and lv in prog.prog:
                prog.prog[lv].value = t.level_count if t.mips else 1
        return binds

    def sampler_desc(self, prog: Program, s: dict) -> SS.SamplerDesc:
        """The `SamplerDesc` of reflection sampler `s` of `prog`, with states taken from
        parameters at their current values (the reference backend samples with the same)."""
        desc = prog.descs.get(s["unit"])
        if desc is None:  # constant sampler states are described once per program
            samp = next((x for x in self.effect.samplers if x.name == s.get("sampler")), None)
            d3d10 = samp is not None and samp.type in D3D10_SAMPLER_TYPES
            dynamic = any(isinstance(st["value"], dict) and ("param" in st["value"] or "expression" in st["value"])
                          for st in s["states"])
            exprs = {(sv.name, sv.index): sv.expr for sv in (samp.states if samp is not None else [])}
            states = [{**st, "value": self.value_of(st["value"], exprs.get((st["name"], st["index"])))}
                      for st in s["states"]] if dynamic else s["states"]
            desc = SS.describe(states, d3d10)
            if s.get("compare"):
                desc = SS.SamplerDesc(**{**desc.__dict__, "compare": s["compare"]})
            if not dynamic:  # states from parameters follow the parameter's value
                prog.descs[s["unit"]] = desc
        return desc

    def texture(self, name, kind) -> Texture:
        """The GL texture a sampler of GLSL type `kind` reads for effect texture `name`: a
        render target, an override (API / --texture), the file its ResourceName names, or the
        checker placeholder of that kind (recorded in `placeholders`, with a warning)."""
        es, rt = self.es, self.rt
        if name is None:
            return rt.placeholder(kind)
        t = es.textures.get(name)
        if t is not None and t.kind != "file":
            return t
        tx = next((x for x in self.effect.textures if x.name == name), None)
        if tx is not None and tx.render_target:
            return self.target(name, tx.render_target)
        want = _TEX_KIND.get(kind, "2d")
        over = self.overrides.get(name)
        if over is None and tx is not None and tx.texture_shader is not None:
            return self.generated(tx, kind)
        key = "override" if over is not None else "file"
        if t is not None and getattr(t, "key", None) == key and t.tex_kind == want and \
                (over is None or name in self.fresh):
            return t  # a file stays; an override is uploaded again once per render
        if t is not None:
            t.release(rt.gl)
            es.textures.pop(name)
        mips = tx is None or tx.mip_levels is None or tx.mip_levels != 1
        data, what = None, None
        host = es.host_unbound.get(name) if over is None else None
        if host is not None:  # a material's texture: nothing to load
            es.note_host(name, host.name, f"{host.host_meaning}; the scene of fxc has no materials, so "
                                          "the texture is a checker placeholder")
            return rt.placeholder(kind)
        if over is not None:
            what = "the given image" if not isinstance(over, (str, os.PathLike)) else f"'{os.fspath(over)}'"
            data = self._load(over, name, want)
        elif tx is not None and tx.resource_name:
            if (tx.semantic or "").upper() == "ANIMATEDTEXTURE":
                es.note_host(name, "ANIMATEDTEXTURE", "fxc shows the first frame of the file, not the animation")
            from .images import find_resource
            path, refused = find_resource(str(tx.resource_name), es.dir, allowed=es.allowed)
            if refused is not None:
                self._placeholder(name, f"texture '{name}': file '{tx.resource_name}' resolves to '{refused}', "
                                        f"outside the root folder '{self.effect.root}' and the include "
                                        "folders; a checker placeholder is used", "FX1507")
                return rt.placeholder(kind)
            if path is None:
                self._placeholder(name, f"texture '{name}': file '{tx.resource_name}' not found (looked in {es.dir}); "
                                        "a checker placeholder is used")
                return rt.placeholder(kind)
            what = f"'{tx.resource_name}'"
            data = self._load(path, name, want)
        elif self.effect.parameter(name) is not None and self.effect.parameter(name).annotation("function"):
            self._placeholder(name, f"texture '{name}': its texture shader cannot be used (see fxc check); a "
                                    "checker placeholder is used", "FX1010")
            return rt.placeholder(kind)
        else:
            self._placeholder(name, f"texture '{name}' has no ResourceName and no value was given; a checker "
                                    "placeholder is used")
            return rt.placeholder(kind)
        if data is not None:
            data = self._fit_kind(data, want, name, what)
        if data is None:
            return rt.placeholder(kind)
        t = rt.upload_texture(data, name, mips)
        t.key = key
        es.textures[name] = t
        if over is not None:
            self.fresh.add(name)
        return t

    def generated(self, tx, kind) -> Texture:
        """A texture shader's texture (fxc.runtime.texture_fill), made again only when a
        parameter the function reads has a new value (the cache key is those values).  Read
        through a sampler of another kind, as files are (`_fit_kind`, D3DX's loader rules): a 2D
        sampler reads a volume's first slice (the function evaluated there, every level) or a
        cube's +X face, a 3D sampler a 2D texture one slice deep; a cube sampler needs a cube."""
        es, rt = self.es, self.rt
        ts, name = tx.texture_shader, tx.name
        want = _TEX_KIND.get(kind, "2d")
        if want == "cube" and ts.kind != "cube":
            self._placeholder(name, f"texture '{name}' is a {ts.kind} texture shader read through a {kind}; a "
                                    "checker placeholder is used", "FX1010")
            return rt.placeholder(kind)
        make = "2d" if (want, ts.kind) == ("2d", "3d") else ts.kind
        if want != ts.kind:
            part = {"3d": "its first slice", "cube": "its +X face"}.get(ts.kind, "a volume one slice deep")
            es.note_once(("shaderkind", name), "FX4004", f"texture '{name}' is a {ts.kind} texture shader read "
                                                         f"through a {kind}: {part} is used", name)
        key = ("shader", want, tuple(self.values[n].tobytes() if n in self.values else b"" for n in ts.reads))
        t = es.textures.get(name)
        if t is not None and getattr(t, "key", None) == key:
            return t
        data = self._fill(tx, make)
        if data is None:
            return rt.placeholder(kind)
        data = self._fit_kind(data, want, name, f"texture shader '{ts.function}'")
        if t is not None:
            t.release(rt.gl)
            es.textures.pop(name)
        t = rt.upload_texture(data, name, len(data.levels) > 1)
        t.key = key
        es.textures[name] = t
        return t

    def _fill(self, tx, make):
        """The `TextureData` of texture shader texture `tx` (every level filled, stored as its
        format holds it), or None (recorded as a placeholder; a warning says why)."""
        from . import texture_fill
        from .texdata import TextureData
        es, name, ts = self.es, tx.name, tx.texture_shader
        failed = f"texture '{name}' is a checker placeholder"
        if name not in es.shader_refs:
            from ..backends.reference import compile_texture_shader_reference
            d = Diagnostics(getattr(self.effect, "unit", None))
            es.shader_refs[name] = compile_texture_shader_reference(self.effect, ts, d)
            for x in d.items:  # run-time problems are warnings: the texture falls back to a placeholder
                es.diags.warning(x.code, f"{x.message}; {failed}", None)
                es.diags.items[-1].loc, es.diags.items[-1].length = x.loc, x.length
        ref = es.shader_refs[name]
        if ref is None:
            self._placeholder(name, f"{failed} (its texture shader cannot run)", warn=False)
            return None
        fmt = F.lookup(tx.format)
        if fmt is None or fmt.depth:
            es.note_once(("txfmt", name), "FX4005", f"texture '{name}': format '{tx.format}' is not a colour "
                                                    "format; A8R8G8B8 is used", name)
            fmt = F.FORMATS["A8R8G8B8"]
        try:
            levels = texture_fill.fill(ref, ts, self.values, make)
        except Exception as exc:  # noqa: BLE001 - becomes a diagnostic
            if os.environ.get("FXC_DEBUG"):
                raise
            self._placeholder(name, f"internal error evaluating texture shader '{ts.function}' of texture "
                                    f"'{name}': {type(exc).__name__}: {exc}; a checker placeholder is used", "FX9999")
            return None
        stored = texture_fill.store_levels(levels, fmt)
        return TextureData(make, [np.ascontiguousarray(a, np.float32) for a in stored], True, fmt.name)

    def _placeholder(self, name, message, code="FX4002", warn=True):
        """Record that texture `name` reads the checker placeholder (Frame.placeholders, the
        gallery's label, `--strict`), with one warning per effect (FX4002; FX1507 for a file
        outside the root; FX1010 for a texture shader; none when `warn` is False: the caller
        reported it)."""
        run = self
        while run is not None:
            if name not in run.placeholders:
                run.placeholders[name] = message
                run.placeholder_states[name] = self.es  # where the texture is declared
            run = run.parent
        if warn:
            self.es.note_once(("placeholder", name), code, message, name)

    def _fit_kind(self, data, want, name, what):
        """A loaded TextureData as the sampler's kind needs it, by D3DX's rules: a cube map or a
        volume read by a 2D sampler gives its first face / slice (D3DXCreateTextureFromFile); a
        2D image (or a cube's first face) read by a 3D sampler is a volume one slice deep
        (D3DXCreateVolumeTextureFromFile); a cube sampler needs a cube map
        (D3DXCreateCubeTextureFromFile fails on anything else), except that a 2D image laid
        out as a 6:1 or 1:6 strip (+X -X +Y -Y +Z -Z) gives the six faces.  None (with the
        placeholder's warning) when the file cannot serve."""
        from .texdata import TextureData
        if data.kind == want:
            return data
        if want == "2d":  # (a volume deeper than wide has more levels than its slices' 2D chain)
            from .texdata import full_chain_length
            first = data.levels[0][0]
            n = full_chain_length(first.shape[1], first.shape[0])
            return TextureData("2d", [np.ascontiguousarray(a[0]) for a in data.levels[:n]], data.stored_mips,
                               data.source_format)
        if want == "3d":
            src = data.levels if data.kind == "2d" else [a[0] for a in data.levels]
            return TextureData("3d", [np.ascontiguousarray(a[None]) for a in src], data.stored_mips,
                               data.source_format)
        if data.kind == "2d":  # want a cube
            img = data.levels[0]
            h, w = img.shape[:2]
            if w == 6 * h or h == 6 * w:
                s_ = min(w, h)
                faces = [img[:, i * s_:(i + 1) * s_] if w > h else img[i * s_:(i + 1) * s_] for i in range(6)]
                return TextureData("cube", [np.ascontiguousarray(np.stack(faces))], False, data.source_format)
        self._placeholder(name, f"texture '{name}': {what} is a {'volume' if data.kind == '3d' else '2D'} texture, "
                                "not a cube map (or a 6:1 / 1:6 strip of its faces); a checker placeholder is used")
        return None

    def _load(self, v, name, want):
        """An override or a file -> TextureData, or None (placeholder, with a warning)."""
        from .texdata import TextureData
        if isinstance(v, TextureData):
            return v
        if isinstance(v, (str, os.PathLike)):
            from .images import ImageError, load_texture
            try:
                return load_texture(os.fspath(v))
            except ImageError as exc:
                self._placeholder(name, f"texture '{name}': {exc}; a checker placeholder is used")
                return None
        a = np.asarray(v, np.float32)
        if a.ndim == 4:  # (6, s, s, c) faces for a cube sampler, else (d, h, w, c) slices
            kind = "cube" if want == "cube" and a.shape[0] == 6 and a.shape[1] == a.shape[2] else "3d"
            return TextureData(kind, [np.ascontiguousarray(np.stack([_rgba(x) for x in a]), np.float32)])
        return TextureData("2d", [np.ascontiguousarray(_rgba(a), np.float32)])

    def note_ignored(self):
        for n in sorted(self.state.ignored):
            self.es.note_once(("state", n.lower()), "FX4004", f"render state '{n}' is accepted and not executed")


def _offscreen_clear_color(param) -> tuple[float, ...]:
    """An OFFSCREENRENDERTARGET's ClearColor annotation as RGBA (default 0, 0, 0, 0)."""
    v = param.annotation("ClearColor", None) if param is not None else None
    try:
        c = [float(x) for x in (v if isinstance(v, (list, tuple)) else [v])]
    except (TypeError, ValueError):
        c = []
    if not c or not all(np.isfinite(c)):
        return (0.0, 0.0, 0.0, 0.0)
    c = (c * 4)[:4] if len(c) == 1 else (c + [0.0, 0.0, 0.0, 1.0][len(c):])[:4]
    return tuple(c)


def target_size(tx, out_size) -> tuple[int, int]:
    """A render target's size: Dimensions / Width+Height, else ViewportRatio x the output size
    (rounded down, at least 1 pixel)."""
    if tx.dimensions:
        d = list(tx.dimensions) + [tx.dimensions[0]]
        return max(1, int(d[0])), max(1, int(d[1]))
    rx, ry = (list(tx.viewport_ratio or [1.0, 1.0]) + [1.0])[:2]
    return max(1, int(np.floor(out_size[0] * float(rx) + 1e-9))), max(1, int(np.floor(out_size[1] * float(ry) + 1e-9)))


def test_pattern(w: int, h: int) -> np.ndarray:
    """The stand-in scene for post-process effects rendered without an input: colour ramps,
    a white disc and a checker band, so blurs, tints and edges all show."""
    y, x = np.mgrid[0:h, 0:w].astype(np.float64)
    u, v = (x + 0.5) / w, (y + 0.5) / h
    img = np.zeros((h, w, 4), np.float32)
    img[..., 0] = u
    img[..., 1] = v
    img[..., 2] = 1.0 - u
    img[..., 3] = 1.0
    disc = (u - 0.5) ** 2 + ((v - 0.5) * h / w) ** 2 < 0.04
    img[disc, :3] = 1.0
    band = (v > 0.8) & (v < 0.9)
    chk = ((np.floor(u * 16) + np.floor(v * 40)) % 2).astype(bool)
    img[band & chk, :3] = 0.0
    img[band & ~chk, :3] = 1.0
    return img
