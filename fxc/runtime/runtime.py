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
  the CPU at each draw, in D3DX's float32 arithmetic (`Execution.preshader`); a shader-array
  pass draws the element its index selects now, compiled the first time it is selected.
- Texture shader textures (`texture T < string function = "f"; ... >`) are filled on the CPU
  (fxc/runtime/texture_fill.py) when first sampled and again only when a parameter the
  function reads has a new value; an API / command-line texture override replaces them.
"""

from __future__ import annotations

import time

import numpy as np

from ..diagnostics import Diagnostic, Diagnostics, FxError
from . import formats as F
from . import gl as G
from .caches import Caches
from .errors import runtime_error
from .execute import Execution, test_pattern
from .globjects import read_texture
from .observer import create as create_observer
from .script import MAX_PASSES_PER_FRAME

__all__ = ["Frame", "Runtime", "test_pattern"]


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


# ----------------------------------------------------------------------------- the runtime
def _current(method):
    """Run a Runtime method with its context current (several contexts may live in one
    process: another Runtime, a window); the previous one is current again afterwards."""
    import functools

    @functools.wraps(method)
    def wrapper(self, *args, **kw):
        if self.ctx is None:
            raise runtime_error("FX4001", "this Runtime has been released")
        if self._entered:  # already current (a nested call): leaving must not un-current it
            return method(self, *args, **kw)
        with self.ctx:
            self._entered = True
            try:
                return method(self, *args, **kw)
            finally:
                self._entered = False

    return wrapper


class Runtime(Caches):
    """Owns (or wraps) a ModernGL context and every GL object made for the effects it runs.

    `Runtime(size=(w, h))` creates a headless EGL context (Mesa llvmpipe where there is no
    GPU); `Runtime(ctx=window_ctx)` wraps an existing one.  `format` is the back buffer's:
    "rgba8" (D3D's A8R8G8B8 default), "rgba16f" or "rgba32f".  Call `release()` (or use it as
    a context manager) to free everything.  `safe_math=True` compiles every pass with the GLSL
    backend's guards for what HLSL leaves undefined (normalize of a zero vector -> 0,
    pow(0, 0) -> 1; frac below 1, fmod of a huge quotient 0; `fxc.back.glsl.compile_pass`).
    `max_passes_per_frame`: a frame that would run more passes is refused before it runs
    (FX4012, counted from the Script's loops; default 100,000)."""

    def __init__(
        self,
        size=(512, 512),
        ctx=None,
        format: str = "rgba8",
        state_scope: str = "technique",
        background=(0.0, 0.0, 0.0, 1.0),
        backend: str = "glsl",
        safe_math: bool = False,
        max_passes_per_frame: int = MAX_PASSES_PER_FRAME,
    ):
        import moderngl

        self._own = ctx is None
        self._entered = False
        if ctx is None:
            try:
                # (moderngl's stub types each **settings value as a dict)
                ctx = moderngl.create_standalone_context(backend="egl")  # type: ignore[arg-type]
            except Exception as exc:  # noqa: BLE001 - becomes a diagnostic
                raise runtime_error(
                    "FX4001",
                    f"cannot create a headless OpenGL context through EGL: {exc} "
                    "(Debian: apt install libegl1 libgl1-mesa-dri libegl-mesa0)",
                ) from None
        self.ctx = ctx
        self.gl = G.GL.get()
        with ctx:
            if self.gl.glClipControl is not None:
                # D3D's clip-space depth range [0, w]: the same depth values, no remapping
                self.gl.glClipControl(G.LOWER_LEFT, G.ZERO_TO_ONE)
            self.max_texture_size = int(ctx.info.get("GL_MAX_TEXTURE_SIZE", 8192))
            self.max_anisotropy = float(getattr(ctx, "max_anisotropy", 16.0) or 1.0)
        if format not in F.OUTPUT_FORMATS:
            raise runtime_error("FX4006", f"unknown output format '{format}' (expected rgba8, rgba16f or rgba32f)")
        if backend not in ("glsl", "spirv"):
            raise runtime_error("FX4006", f"unknown backend '{backend}' (expected glsl or spirv)")
        self.backend = backend
        # compile every pass with the GLSL backend's safe_math guards (normalize(0) -> 0,
        # pow(0, 0) -> 1, ...); part of the program cache key, so it may be switched between renders
        self.safe_math = bool(safe_math)
        if backend == "spirv":
            from .spirv_program import supported

            with ctx:
                ok = supported(ctx)
            if not ok:
                raise runtime_error(
                    "FX4001",
                    "the spirv backend needs OpenGL 4.6 or GL_ARB_gl_spirv, which this "
                    f"context ({ctx.info.get('GL_RENDERER', '?')}) lacks; use backend='glsl'",
                )
        if state_scope not in ("technique", "pass"):
            raise ValueError("state_scope must be 'technique' or 'pass'")
        if not max_passes_per_frame >= 1:
            raise runtime_error("FX4006", f"max_passes_per_frame must be at least 1 (got {max_passes_per_frame})")
        self.max_passes_per_frame = int(max_passes_per_frame)  # FX4012 past it (fxc.runtime.script)
        self.format = format
        self.state_scope = state_scope
        self.background = tuple(float(x) for x in background)
        self._size = self._check_size(size)
        super().__init__()

    # -- sizes ---------------------------------------------------------------------------
    def _check_size(self, size) -> tuple[int, int]:
        try:
            w, h = (int(size[0]), int(size[1]))
        except (TypeError, ValueError, IndexError):
            raise runtime_error("FX4006", f"bad output size {size!r} (expected (width, height))") from None
        if w < 1 or h < 1:
            raise runtime_error("FX4005", f"output size {w}x{h} must be at least 1x1")
        if w > self.max_texture_size or h > self.max_texture_size:
            raise runtime_error(
                "FX4005", f"output size {w}x{h} is over this GL's GL_MAX_TEXTURE_SIZE ({self.max_texture_size})"
            )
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
    def render(
        self,
        effect,
        technique: str | None = None,
        *,
        params: dict | None = None,
        scene=None,
        mesh="sphere",
        input=None,
        textures: dict | None = None,
        frames: int = 1,
        keep_targets: bool = False,
        size=None,
        reference: bool = False,
        strict: bool = False,
        timeout: float | None = None,
    ) -> Frame:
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
        thread's CPU time over the same span (`time.thread_time`) into `frame.cpu_times`.
        `timeout`: seconds; the render stops at the first pass boundary after them (FX4013)."""
        from .scene import Scene

        if size is not None:
            self.size = size
        es = self._state(effect)
        before = len(es.diags.items)
        scene = scene if scene is not None else Scene()
        run = Execution(self, es, params or {}, scene, mesh, input, textures or {})
        run.set_timeout(timeout)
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
        if reference and run.observer is not None:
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
            raise runtime_error("FX4007", f"no allocated colour render target '{name}'")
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
