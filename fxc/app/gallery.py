"""`fxc gallery`: every technique of every shipped effect, rendered into one folder.

Takes: a folder of effect files (default: the shipped `effects/`), an output folder, a size, an
optional selection (`EFFECT[:TECHNIQUE]`) and a frame count.  Gives: one PNG per render
(`<effect>-<technique>-<mesh>[-<param>=<v>].png`), `contact_sheet.png` and a static
`index.html` (no scripts, no external resources) in the output folder, progress lines on
stderr, and an exit status (0, or 1 when any effect failed to load or render; the others are
still rendered).  Nothing is written outside the output folder.  `gallery.json` in the folder
lists every file the run wrote with its SHA-256 (rewritten as each file is complete, before
it takes its name: a run killed at any moment leaves no image of its own unlisted, and every
image under its final name whole); the next run first deletes those files (plain files
directly in the folder whose content is unchanged), so images of techniques that no longer
exist do not linger, and nothing else: a user's own files, and gallery files the user changed,
stay.  SIGINT / SIGTERM stop the run at the next pass boundary (fxc.app.interrupts).
index.html: a section per effect (its input scene first, when it has its own), a heading per
technique, each sweep as a row of its values side by side; every image with the technique's
tweakable parameters and the values used, and its median frame time.

What is rendered:
* Effects are the `.fx` files of the folder and its subfolders (effect suites keep presets
  in subfolders; `--only` takes a relative path or, when it is unique, a file name), and
  techniques are discovered from them at run time, so new effects show up by themselves.
* Object effects (the default; STANDARDSGLOBAL ScriptClass "object") on a sphere and a torus,
  turned by `ROTATION` (yaw, pitch in degrees) so that the shape reads well.
* Post-process effects (STANDARDSGLOBAL ScriptOrder "postprocess" or ScriptClass "scene") over
  a rendered scene, drawn at `ScriptExternal=color` on a torus: the first of `INPUT_SCENES`
  that loads (a colourful textured torus from multitexture.fx Terrain, else texture.fx Linear,
  else phong.fx).
* A post-process effect listed in `INPUT_SCENE_FOR` runs over a scene of its own instead,
  rendered first as an image of its own (bloom.fx: phong.fx BlinnPhong on a torus with a bright
  light, whose highlights pass the bloom threshold).
* Parameter sweeps from `SWEEPS`, where the paper shows them (figure numbers of the paper);
  rows whose effect or parameter does not exist are skipped with a note.
* Each render runs one untimed warm-up frame (program compile, texture uploads), then
  `frames` timed frames; progress lines and index.html give their median.
* One `Runtime` serves the whole run; a render that fails (load errors, FX4xxx run-time errors,
  an internal error) is reported with its diagnostics and the gallery goes on.
* A render in which a texture read the checker placeholder (missing or unreadable file, no
  ResourceName, a file of the wrong kind: `Frame.placeholders`) is labelled: its PNG carries an
  iTXt chunk ``fxc-placeholder-textures`` (name: reason per line), its contact-sheet label
  starts with ``[placeholder]`` on a dark red strip, and index.html marks its figure and names
  the textures.  With `strict` such renders fail instead (as `fxc render --strict`).
"""

from __future__ import annotations

import html
import math
import os
import re
import sys
import time
from dataclasses import dataclass, field

TYPE_CHECKING = False
if TYPE_CHECKING:
    from typing import Any

MESHES = ("sphere", "torus")  # object effects
SWEEP_MESH = "sphere"  # object-effect sweeps use one mesh
SCENE_MESH = "torus"  # the mesh of the scene under post-process effects
ROTATION = (30.0, -35.0)  # yaw, pitch (degrees) of the default Scene
INPUT_SCENES = (("multitexture.fx", "Terrain"), ("texture.fx", "Linear"), ("phong.fx", None))
COLUMNS = 6  # contact sheet columns


@dataclass(frozen=True)
class Sweep:
    effect: str  # file name in the effects folder
    technique: str | None  # None: every technique that uses the parameter
    parameter: str
    values: tuple
    figure: str  # where the paper shows it


SWEEPS = (
    Sweep("procedural.fx", None, "freq", (1, 5, 15, 30), "Fig. 13"),
    Sweep("bloom.fx", "Bloom", "BloomThreshold", (0.3, 0.5, 0.7, 0.9), "Fig. 31"),
    Sweep("toon.fx", "ToonEdges", "Tones", (1, 2, 3), "Fig. 32"),
    Sweep("blur.fx", None, "BlurRepeats", (1, 4, 16), "Fig. 30"),
    Sweep("color.fx", None, "Contrast", (0.5, 1.5, 3), "Fig. 23"),
    Sweep("color.fx", None, "Brightness", (-0.2, 0.2), "Fig. 23"),
)


@dataclass(frozen=True)
class InputScene:
    """The scene a post-process effect runs over instead of `INPUT_SCENES`' first: rendered
    once (a gallery image of its own, shown in the effect's section) and given as the input."""

    effect: str  # file name in the effects folder
    technique: str
    mesh: str
    params: tuple  # ((name, value), ...)
    why: str


# bloom needs highlights past its threshold (0.5): a lit torus with a bright light (1.6) and
# a strong, broad specular (Ks 1, shininess 24) has white highlights on a dark background,
# where the default textured scene is too dim to glow
INPUT_SCENE_FOR = {
    "bloom.fx": InputScene(
        "phong.fx",
        "BlinnPhong",
        SCENE_MESH,
        (("lightColor", (1.6, 1.6, 1.6)), ("materialKs", 1.0), ("materialShininess", 24.0)),
        "a bright light: highlights past the threshold",
    ),
}
MANIFEST = "gallery.json"  # what the gallery wrote into the folder (name -> SHA-256)


@dataclass
class Job:
    effect_file: str  # "toon.fx"
    effect: Any  # the Effect, or None when it failed to load
    technique: str | None = None
    mesh: str | None = None
    params: dict = field(default_factory=dict)
    figure: str = ""
    post: bool = False
    file: str = ""  # PNG name inside the output folder
    time: float | None = None  # median seconds per frame
    frames: int = 0
    error: str = ""  # what went wrong (diagnostics text)
    placeholders: dict = field(default_factory=dict)  # texture -> why it read the checker placeholder
    input_for: str = ""  # an input scene: the effect file it is drawn under (INPUT_SCENE_FOR)
    why: str = ""  # an input scene: why this scene
    path: str = ""  # the effect file as it is opened (a worker loads it again from there)

    @property
    def group(self) -> str:
        """The effect whose section of index.html shows it."""
        return self.input_for or self.effect_file

    def shown_params(self) -> dict:
        """The technique's tweakable parameters (fxc.effect.tweakables) that the author labelled
        (UIName or a UIWidget), with a declared default and no semantic, textures left out, with
        the values it ran with."""
        out: dict = {}
        if self.effect is None or self.technique is None:
            return out
        from ..effect.tweakables import controls

        eff: Any = self.effect  # an fxc.effect.model.Effect (the field is typed object: None when it failed to load)
        listed = {c.name: c for c in controls(eff, self.technique)}
        for p in eff.parameters:
            if p.name in self.params:
                out[p.name] = self.params[p.name]
                continue
            c = listed.get(p.name)
            if c is not None and c.labelled and c.used and c.declared and c.widget != "texture" and not c.semantic:
                out[p.name] = p.default
        return out

    @property
    def stem(self) -> str:
        return os.path.splitext(self.effect_file)[0]

    @property
    def params_text(self) -> str:
        return " ".join(f"{k}={fmt_value(v)}" for k, v in self.params.items())

    @property
    def title(self) -> str:
        """`blur.fx Separable torus BlurRepeats=4` (progress lines)."""
        text = " ".join(x for x in (self.effect_file, self.technique or "", self.mesh or "", self.params_text) if x)
        return f"{text} (input scene of {self.input_for})" if self.input_for else text

    @property
    def label(self) -> str:
        """`blur/Separable torus BlurRepeats=4` (contact sheet); `[placeholder] ...` when a
        texture read the checker placeholder."""
        head = f"{self.stem}/{self.technique}" if self.technique else self.stem
        if self.input_for:
            head = f"{os.path.splitext(self.input_for)[0]} input: {head}"
        return " ".join(
            x for x in ("[placeholder]" if self.placeholders else "", head, self.mesh or "", self.params_text) if x
        )


def fmt_value(v) -> str:
    if isinstance(v, bool):
        return str(v).lower()
    if isinstance(v, float) and v.is_integer():
        return str(int(v))
    if isinstance(v, (list, tuple)):
        return ",".join(fmt_value(x) for x in v)
    return f"{v:g}" if isinstance(v, (int, float)) else str(v)


_UNSAFE = re.compile(r"[^A-Za-z0-9._=+-]")


def file_name(job: Job) -> str:
    if job.input_for:  # bloom-scene-phong-BlinnPhong-torus.png
        stem = os.path.splitext(job.input_for)[0]
        return _UNSAFE.sub("_", "-".join([stem, "scene", job.stem, job.technique or "", job.mesh or ""])) + ".png"
    parts = [job.stem, job.technique or "load"]
    if job.mesh:
        parts.append(job.mesh)
    parts += [f"{k}={fmt_value(v)}" for k, v in job.params.items()]
    return _UNSAFE.sub("_", "-".join(parts)) + ".png"


def default_effects_dir() -> str:
    """The checkout's effects/ folder next to the package, else the copy installed inside the
    package (`fxc/effects`, from the wheel), else ./effects."""
    pkg = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))  # .../fxc
    for here in (os.path.join(os.path.dirname(pkg), "effects"), os.path.join(pkg, "effects")):
        if os.path.isfile(os.path.join(here, "phong.fx")):
            return here
    return os.path.join(os.getcwd(), "effects")


def effect_files(folder: str) -> list[str]:
    """The `.fx` files under `folder`, recursively (effect suites keep presets in subfolders),
    as '/'-separated paths relative to it, sorted case-insensitively; hidden folders skipped."""
    out = []
    for here, dirs, names in os.walk(folder):
        dirs[:] = sorted(d for d in dirs if not d.startswith("."))
        rel = os.path.relpath(here, folder)
        for n in names:
            if n.lower().endswith(".fx") and os.path.isfile(os.path.join(here, n)):
                out.append(n if rel == "." else f"{rel.replace(os.sep, '/')}/{n}")
    return sorted(out, key=str.lower)


def is_post_process(effect) -> bool:
    sg = effect.standards_global
    if sg is None:
        return False
    return (sg.script_order or "").strip().lower() == "postprocess" or (
        sg.script_class or ""
    ).strip().lower() == "scene"


def uses(effect, technique: str, parameter: str) -> bool:
    p = effect.parameter(parameter)
    return p is not None and any(u == technique or u.startswith(technique + "/") for u in p.used_by)


def _match_technique(effect, name: str) -> str | None:
    names = [t.name for t in effect.techniques]
    if name in names:
        return name
    low = [n for n in names if n.lower() == name.lower()]
    return low[0] if low else None


def _effect_key(name: str) -> str:
    name = name.strip().lower()
    return name if name.endswith(".fx") else name + ".fx"


class Gallery:
    def __init__(
        self,
        out_dir: str,
        size=(256, 256),
        only=(),
        frames: int = 3,
        effects_dir: str | None = None,
        log=None,
        caret: bool = True,
        root=None,
        strict: bool = False,
        progress=None,
        max_texture_bytes: int | None = None,
        workers: int | None = None,
    ):
        self.out_dir = out_dir
        self.max_texture_bytes = max_texture_bytes  # the Runtime's texture memory budget (None: its default)
        self.size = tuple(size)
        self.only = list(only)
        self.frames = max(1, int(frames))
        self.effects_dir = effects_dir or default_effects_dir()
        self.log = log or sys.stderr
        self.caret = caret
        self.root = root  # confines what each effect may read (fxc gallery --root)
        self.strict = strict
        self.progress = progress  # progress(k, n, title) as render k of n is done; it replaces the per-render lines
        self.workers = workers  # worker processes (fxc.app.pool; None: the CPU count, 1: this process)
        self.jobs: list[Job] = []
        self.input_desc = ""
        self.written: dict[str, str] = {}  # file name -> SHA-256 of what this run wrote

    def say(self, text: str) -> None:
        print(text, file=self.log, flush=True)

    # -- planning -----------------------------------------------------------------------
    def _load(self, path):
        """(effect or None, diagnostics text)."""
        from ..effect.load import run_frontend

        r = run_frontend(path, root=self.root)
        text = r.diagnostics.render(caret=self.caret)
        if r.effect is None or r.diagnostics.has_errors:
            return None, text or "error: the effect did not load"
        return r.effect, text

    def plan(self) -> int | None:
        """Load the effects and list the renders; a usage error returns 2."""
        if not os.path.isdir(self.effects_dir):
            self.say(f"fxc gallery: no effects folder '{self.effects_dir}'")
            return 2
        files = effect_files(self.effects_dir)
        wanted: dict[str, list[str]] = {}  # effect key -> techniques ([] = all)
        for spec in self.only:
            eff_name, _, tech = spec.partition(":")
            key = _effect_key(eff_name)
            if not any(f.lower() == key for f in files):  # a base name picks its one file
                hits = [f for f in files if f.lower().rsplit("/", 1)[-1] == key]
                key = hits[0].lower() if len(hits) == 1 else key
            if not any(f.lower() == key for f in files):
                self.say(
                    f"fxc gallery: --only {spec}: no effect '{eff_name}' in {self.effects_dir} "
                    f"(effects: {', '.join(files) or 'none'})"
                )
                return 2
            lst = wanted.setdefault(key, [])
            if tech.strip():
                lst.append(tech.strip())
            else:
                wanted[key] = lst + ["*"]
        if self.only:
            files = [f for f in files if f.lower() in wanted]
        chosen = {f.lower() for f in files}
        # notes about sweep rows that cannot run, unless the folder has none of the paper's
        # effects (another library: the sweeps are not about it)
        papers = any(f.lower() == sw.effect.lower() for sw in SWEEPS for f in files)
        for sw in SWEEPS:
            if not papers or (self.only and sw.effect.lower() not in chosen):
                continue
            if not any(f.lower() == sw.effect.lower() for f in files):
                self.say(f"note: sweep {sw.effect} {sw.parameter} ({sw.figure}) skipped: no effect {sw.effect}")
        for f in files:
            path = os.path.join(self.effects_dir, *f.split("/"))
            effect, text = self._load(path)
            if effect is None:
                self.jobs.append(Job(f, None, error=text, path=path))
                continue
            if text:
                self.say(text)
            techs = [t.name for t in effect.techniques]
            sel = wanted.get(f.lower(), ["*"])
            if "*" not in sel:
                picked = []
                for name in sel:
                    m = _match_technique(effect, name)
                    if m is None:
                        self.say(
                            f"fxc gallery: --only {os.path.splitext(f)[0]}:{name}: no technique "
                            f"'{name}' in {f} (techniques: {', '.join(techs) or 'none'})"
                        )
                        return 2
                    if m not in picked:
                        picked.append(m)
                techs = [t for t in techs if t in picked]
            # a technique with no passes and no Script draws nothing (MikuMikuEffect's
            # `MMDPass = "edge"` / "shadow" techniques that switch those draws off)
            empty = [t.name for t in effect.techniques if t.name in techs and not t.passes and not t.script]
            if empty:
                self.say(f"note: {f}: {', '.join(empty)} draw nothing (no passes), not rendered")
                techs = [t for t in techs if t not in empty]
            post = is_post_process(effect)
            scene_job = self._input_scene_job(f) if post and techs else None
            if scene_job is not None:
                self.jobs.append(scene_job)
            for t in techs:
                for mesh in (SCENE_MESH,) if post else MESHES:
                    self.jobs.append(Job(f, effect, t, mesh, post=post, path=path))
            for sw in SWEEPS:
                if sw.effect.lower() != f.lower():
                    continue
                if effect.parameter(sw.parameter) is None:
                    self.say(
                        f"note: sweep {f} {sw.parameter} ({sw.figure}) skipped: {f} has no parameter {sw.parameter}"
                    )
                    continue
                if sw.technique and effect.technique(sw.technique) is None:
                    self.say(
                        f"note: sweep {f} {sw.parameter} ({sw.figure}) skipped: {f} has no technique {sw.technique}"
                    )
                    continue
                targets = [t for t in techs if (t == sw.technique if sw.technique else uses(effect, t, sw.parameter))]
                for t in targets:
                    for v in sw.values:
                        self.jobs.append(
                            Job(
                                f,
                                effect,
                                t,
                                SCENE_MESH if post else SWEEP_MESH,
                                {sw.parameter: v},
                                sw.figure,
                                post,
                                path=path,
                            )
                        )
        seen: set[str] = set()
        for j in self.jobs:
            name = file_name(j)
            base, n = name[:-4], 2
            while name.lower() in seen:
                name, n = f"{base}-{n}.png", n + 1
            seen.add(name.lower())
            j.file = name
        return None

    def _input_scene_job(self, f: str) -> Job | None:
        """The render of `INPUT_SCENE_FOR[f]`, when its effect loads from the effects folder
        (else the shipped one) and has the technique; None otherwise (the default scene)."""
        spec = INPUT_SCENE_FOR.get(f.lower())
        if spec is None:
            return None
        for d in dict.fromkeys([self.effects_dir, default_effects_dir()]):
            path = os.path.join(d, spec.effect)
            if os.path.isfile(path):
                effect, _ = self._load(path)
                if effect is not None and effect.technique(spec.technique) is not None:
                    return Job(
                        spec.effect,
                        effect,
                        spec.technique,
                        spec.mesh,
                        dict(spec.params),
                        input_for=f,
                        why=spec.why,
                        path=path,
                    )
        self.say(f"note: {f}: its input scene {spec.effect} {spec.technique} did not load; the default scene is used")
        return None

    def _input_scene(self):
        """(path, technique) of the scene drawn under post-process effects, and its
        description (the effect is loaded where it is rendered)."""
        dirs = [self.effects_dir]
        if os.path.abspath(default_effects_dir()) != os.path.abspath(self.effects_dir):
            dirs.append(default_effects_dir())
        for d in dirs:
            for name, tech in INPUT_SCENES:
                path = os.path.join(d, name)
                if not os.path.isfile(path):
                    continue
                effect, _ = self._load(path)
                if effect is None:
                    continue
                if tech and effect.technique(tech) is None:
                    continue
                known_effects({(path, self.root): effect})
                return (path, tech), f"{name} {tech or ''}".strip() + f" on a {SCENE_MESH}"
        return None, "the runtime's test pattern"

    def run(self) -> int:
        status = self.plan()
        if status is not None:
            return status
        from .outputs import OutputError, make_dir, remove_folders

        made: list[str] = []
        try:
            make_dir(self.out_dir, made)
            self.remove_previous()
            return self._render_all()
        except OutputError as exc:
            self.say(f"fxc: error: {exc}")
            return 1
        finally:
            remove_folders(made)  # only while still empty: nothing could be written

    # -- what the gallery wrote: gallery.json ---------------------------------------------------
    def _write(self, name: str, content) -> None:
        """Write `name` into the output folder (`content` as for `write_output`) and record it
        in the manifest with its SHA-256, so that the next run removes only what this one made.
        The manifest is rewritten as each file is complete, before the file is renamed into
        place: a run killed at any moment leaves no file of its own unlisted (a listed file may
        be missing, or older: its digest differs, and the next run leaves it)."""
        import hashlib

        from .outputs import write_output

        def ready(tmp: str) -> None:
            with open(tmp, "rb") as f:
                self.written[name] = hashlib.sha256(f.read()).hexdigest()
            self.write_manifest()

        write_output(os.path.join(self.out_dir, name), content, ready)

    def write_manifest(self) -> None:
        import json

        from .outputs import write_output

        doc = {"generator": "fxc gallery", "files": dict(sorted(self.written.items()))}
        write_output(os.path.join(self.out_dir, MANIFEST), json.dumps(doc, indent=1) + "\n")

    def remove_previous(self) -> None:
        """Delete the files the previous run wrote into the folder (its gallery.json lists them
        with their SHA-256): only plain files directly in the folder whose content is still what
        the gallery wrote, so a user's own files (and gallery files the user changed) stay."""
        import hashlib
        import json

        path = os.path.join(self.out_dir, MANIFEST)
        try:
            with open(path, encoding="utf-8") as f:
                files = json.load(f).get("files", {})
            if not isinstance(files, dict):
                raise ValueError("no file list")
        except FileNotFoundError:
            return
        except (OSError, ValueError, AttributeError) as exc:
            self.say(f"note: {path} is unreadable ({exc}): files of a previous run are not removed")
            return
        removed = 0
        for name, digest in sorted(files.items()):
            if not isinstance(name, str) or name in ("", ".", "..") or os.path.basename(name) != name or "/" in name:
                continue
            p = os.path.join(self.out_dir, name)
            if os.path.islink(p) or not os.path.isfile(p):
                continue
            try:
                with open(p, "rb") as f:
                    if hashlib.sha256(f.read()).hexdigest() != digest:
                        continue  # changed since the gallery wrote it: the user's now
                os.unlink(p)
                removed += 1
            except OSError:
                continue
        if removed:
            self.say(f"gallery: removed {removed} file(s) of the previous run from {self.out_dir}")

    # -- rendering ----------------------------------------------------------------------
    def _units(self, inp) -> list[dict]:
        """The work of the run as pool jobs: one per section of index.html (an effect file and
        the input scene of its own, which its renders read), in the run's order, each naming
        its effect files by path (a worker loads them: effects do not travel between
        processes)."""
        units: list[dict] = []
        for k, job in enumerate(self.jobs):
            if not units or units[-1]["group"] != job.group:
                units.append({**self._settings(inp), "group": job.group, "jobs": []})
            units[-1]["jobs"].append(
                (k, job.path if job.effect is not None else None, job.technique, job.mesh, job.params, job.post)
            )
            if job.input_for:
                units[-1]["scene_of"] = k  # its frame is the input of the section's other renders
        return units

    def _settings(self, inp) -> dict:
        return {
            "size": self.size,
            "frames": self.frames,
            "strict": self.strict,
            "root": self.root,
            "caret": self.caret,
            "max_texture_bytes": self.max_texture_bytes,
            "input": inp,
        }

    def _render_all(self) -> int:
        t_start = time.perf_counter()
        n = len(self.jobs)
        width = len(str(n))
        from ..runtime.images import contact_sheet, save_png
        from . import interrupts
        from .pool import run_pool

        if any(j.post and not j.input_for for j in self.jobs):
            inp, self.input_desc = self._input_scene()
        else:
            inp = None
        known_effects({(j.path, self.root): j.effect for j in self.jobs if j.effect is not None})  # (-j 1)
        images: list = []
        labels: list[str] = []
        marks: list[bool] = []
        results = run_pool(render_unit, self._units(inp), self.workers, preload=("fxc.effect.load",))
        try:
            for unit, result in results:
                if isinstance(result, BaseException):  # the worker died, or an internal error
                    from .batch import failure_text

                    if os.environ.get("FXC_DEBUG") and not type(result).__name__ == "WorkerDied":
                        raise result
                    text = failure_text("gallery", unit["group"], result)
                    result = [(k, {"error": text}) for k, *_ in unit["jobs"]]
                elif isinstance(result, str):  # no Runtime: nothing renders
                    self.say(result)
                    return 1
                for k, r in result:
                    with interrupts.deferred():  # a signal waits for the image and its listing
                        self._show(k, r, n, width, images, labels, marks)

        finally:
            results.close()  # (stopped early: the workers stop)
            release_runtime()  # this process's, when it rendered here
        cell = max(128, min(256, max(self.size)))
        sheet = contact_sheet(images, labels, columns=COLUMNS, cell=cell, marked=marks)
        self._write("contact_sheet.png", lambda tmp: save_png(tmp, sheet))
        self._write("index.html", self.html())
        failed = [j for j in self.jobs if j.error]
        held = sum(1 for j in self.jobs if j.placeholders and not j.error)
        self.say(
            f"gallery: {n - len(failed)} of {n} rendered, {len(failed)} failed, "
            + (f"{held} with placeholder textures, " if held else "")
            + "into "
            f"{self.out_dir} (contact_sheet.png, index.html) in {time.perf_counter() - t_start:.1f} s"
        )
        return 1 if failed else 0

    def _show(self, k: int, r: dict, n: int, width: int, images: list, labels: list, marks: list) -> None:
        """Render k's result: its image written (and listed in gallery.json), its lines printed."""
        from ..runtime.images import save_png

        job = self.jobs[k]
        head = f"[{k + 1:>{width}}/{n}] {job.title} ..."
        if self.progress is not None:
            self.progress(k + 1, n, job.title)
        if job.effect is None:
            self.say(f"{head} FAILED (did not load)")
            self.say(job.error)
            return
        if "image" not in r:
            job.error = r["error"]
            self.say(f"{head} FAILED")
            self.say(job.error)
            return
        job.placeholders = r["placeholders"]
        text = (
            {"fxc-placeholder-textures": "\n".join(f"{k}: {v}" for k, v in job.placeholders.items())}
            if job.placeholders
            else None
        )
        self._write(job.file, lambda tmp, im=r["image"], tx=text: save_png(tmp, im, text=tx))
        job.time, job.frames = r["time"], r["frames"]
        if self.progress is None:
            self.say(f"{head} {job.time * 1000:.2f} ms")
        for line in r["diagnostics"]:
            self.say(line)
        images.append(r["image"])
        labels.append(job.label)
        marks.append(bool(job.placeholders))

    # -- index.html ---------------------------------------------------------------------
    def _figure(self, j: Job) -> list[str]:
        e = html.escape
        w, h = self.size
        swept = set(j.params) if not j.input_for else set()
        shown = j.shown_params()
        params = (
            ", ".join(
                (f"<b>{e(k)}={e(fmt_value(v))}</b>" if k in swept else f"{e(k)}={e(fmt_value(v))}")
                for k, v in shown.items()
            )
            or "(none)"
        )
        ph = "".join(
            f'<br><span class="ph">placeholder texture {e(k)}: {e(v)}</span>' for k, v in j.placeholders.items()
        )
        head = (
            f"input scene: <b>{e(j.effect_file)}</b> &middot; {e(j.technique or '')}"
            if j.input_for
            else f"<b>{e(j.technique or '')}</b>" + (f" &middot; {e(j.figure)}" if j.figure else "")
        )
        return [
            '<figure class="placeholder">' if j.placeholders else "<figure>",
            f'<img src="{e(j.file, quote=True)}" width="{w}" height="{h}" alt="{e(j.label, quote=True)}">',
            f"<figcaption>{head}<br>"
            f"mesh: {e(j.mesh or '-')}{' (input scene)' if j.post else ''}<br>"
            f'<span class="params">parameters: {params}</span><br>'
            f"{(j.time or 0.0) * 1000:.2f} ms (median of {j.frames}){ph}</figcaption>",
            "</figure>",
        ]

    def html(self) -> str:
        """The page: a section per effect (its input scene first, when it has its own), in it a
        heading per technique with its renders, then a row per parameter sweep (the knob's
        values side by side); every image with the parameters it ran with and its frame time."""
        e = html.escape
        w, h = self.size
        ok = [j for j in self.jobs if not j.error]
        bad = [j for j in self.jobs if j.error]
        groups: dict[str, list[Job]] = {}
        for j in ok:
            groups.setdefault(j.group, []).append(j)
        out = [
            "<!DOCTYPE html>",
            '<html lang="en">',
            "<head>",
            '<meta charset="utf-8">',
            "<title>fxc gallery</title>",
            "<style>",
            "body{font-family:sans-serif;background:#1e1e1e;color:#ddd;margin:1em}",
            ".grid{display:flex;flex-wrap:wrap;gap:12px}",
            f"figure{{margin:0;background:#2a2a2a;padding:6px;width:{max(w, 160)}px}}",
            "figure img{display:block;image-rendering:pixelated}",
            "figcaption{font-size:12px;line-height:1.4}",
            "h2{border-top:1px solid #444;padding-top:.5em}",
            "h3,h4{margin:.8em 0 .4em}",
            ".failed{background:#4a1f1f}",
            ".placeholder{outline:3px solid #8c1414}",
            ".placeholder figcaption .ph{color:#f99}",
            ".params{color:#aaa}",
            "pre{white-space:pre-wrap;font-size:11px}",
            "a{color:#9cf}",
            "</style>",
            "</head>",
            "<body>",
            "<h1>fxc gallery</h1>",
            f"<p>{len(ok)} of {len(self.jobs)} renders, {w}x{h} RGBA8, median frame time over "
            f"{self.frames} frame(s) after one warm-up frame. Object effects are turned by "
            f"yaw {fmt_value(ROTATION[0])}&deg;, "
            f"pitch {fmt_value(ROTATION[1])}&deg;; post-process effects run over "
            f"{e(self.input_desc or 'a rendered scene')} unless their section shows their own input scene. "
            "Parameters: the technique's tweakable parameters with the values used (a sweep's in bold). "
            f'<a href="contact_sheet.png">Contact sheet</a>.</p>',
        ]
        if groups:
            out.append(
                "<p>Effects: "
                + " &middot; ".join(f'<a href="#{e(_anchor(g), quote=True)}">{e(g)}</a>' for g in groups)
                + "</p>"
            )
        if bad:
            out.append(f"<h2>Failures ({len(bad)})</h2>")
            out.append('<div class="grid">')
        for j in bad:
            out += [
                '<figure class="failed">',
                f"<figcaption><b>{e(j.effect_file)}</b> {e(j.technique or '(did not load)')}"
                + (f"<br>mesh: {e(j.mesh)}" if j.mesh else "")
                + (f"<br>{e(j.params_text)}" if j.params else "")
                + "</figcaption>",
                f"<pre>{e(j.error)}</pre>",
                "</figure>",
            ]
        if bad:
            out.append("</div>")
        for g, jobs in groups.items():
            out.append(f'<section id="{e(_anchor(g), quote=True)}">')
            out.append(f"<h2>{e(g)}</h2>")
            scenes = [j for j in jobs if j.input_for]
            if scenes:
                out.append(f"<p>Drawn over its own input scene ({e(scenes[0].why)}):</p>")
                out.append('<div class="grid">')
                for j in scenes:
                    out += self._figure(j)
                out.append("</div>")
            techs: dict[str, list[Job]] = {}
            for j in jobs:
                if not j.input_for:
                    techs.setdefault(j.technique or "", []).append(j)
            for t, tjobs in techs.items():
                out.append(f"<h3>{e(t)}</h3>")
                plain = [j for j in tjobs if not j.params]
                if plain:
                    out.append('<div class="grid">')
                    for j in plain:
                        out += self._figure(j)
                    out.append("</div>")
                rows: dict[tuple, list[Job]] = {}
                for j in tjobs:
                    if j.params:
                        rows.setdefault((tuple(j.params), j.figure), []).append(j)
                for (names, fig), rjobs in rows.items():
                    values = " / ".join(fmt_value(j.params[names[0]]) for j in rjobs)
                    out.append(f"<h4>{e(', '.join(names))}: {e(values)}{f' ({e(fig)})' if fig else ''}</h4>")
                    out.append('<div class="grid knobs">')
                    for j in rjobs:
                        out += self._figure(j)
                    out.append("</div>")
            out.append("</section>")
        out += ["</body>", "</html>", ""]
        return "\n".join(out)


def _anchor(name: str) -> str:
    return "e-" + _UNSAFE.sub("-", name.replace("/", "-"))


# -- the renders, in a worker process (fxc.app.pool) or in this one ---------------------------
_runtime: Any = None  # this process's Runtime, made by the first unit it renders
_runtime_key: tuple = ()
_effects: dict = {}  # (path, root) -> the Effect (None: it did not load), for this process's Runtime


def release_runtime() -> None:
    global _runtime
    _effects.clear()
    if _runtime is not None:
        rt, _runtime = _runtime, None
        rt.release()


def known_effects(effects: dict) -> None:
    """Effects already loaded here ((path, root) -> Effect): a unit rendered in this process
    uses them instead of loading them again (the Runtime keeps their programs, as before)."""
    _effects.update(effects)


def _unit_runtime(size, max_texture_bytes):
    """This process's Runtime for `size` (one serves every unit a worker renders, as one served
    the whole run before the pool)."""
    global _runtime, _runtime_key
    if _runtime is not None and _runtime_key == (size, max_texture_bytes):
        return _runtime
    release_runtime()
    from multiprocessing import util

    from ..runtime.runtime import Runtime
    from . import interrupts

    rt = Runtime(size=size, **budget_kwargs(max_texture_bytes))
    rt.stop_check = interrupts.check  # SIGINT / SIGTERM stop a render at a pass boundary
    _runtime, _runtime_key = rt, (size, max_texture_bytes)
    util.Finalize(rt, release_runtime, exitpriority=10)  # (a worker ends with os._exit: no atexit)
    return rt


def render_unit(unit: dict):
    """Render one section's jobs (`Gallery._units`): [(job index, result)], a result being
    {"image": float32 (h, w, 4), "time", "frames", "placeholders", "diagnostics": [text]} or
    {"error": text}; a str when no Runtime can be made (its diagnostics)."""
    import numpy as np

    from ..diagnostics import FxError
    from ..effect.load import run_frontend
    from ..runtime.scene import Scene
    from . import interrupts

    caret = unit["caret"]
    try:
        rt = _unit_runtime(tuple(unit["size"]), unit["max_texture_bytes"])
    except FxError as exc:
        return "\n".join(d.render(caret=caret) for d in exc.diagnostics)

    def load(path):
        key = (path, unit["root"])
        if key not in _effects:
            r = run_frontend(path, root=unit["root"])
            _effects[key] = None if r.effect is None or r.diagnostics.has_errors else r.effect
        return _effects[key]

    inp = None
    if unit["input"] is not None:
        scene_effect = load(unit["input"][0])
        inp = None if scene_effect is None else (scene_effect, unit["input"][1])
    own_input = None  # the frame of the section's own input scene (INPUT_SCENE_FOR)
    out: list = []
    for k, path, technique, mesh, params, post in unit["jobs"]:
        if path is None:  # did not load (the caller has its diagnostics)
            out.append((k, {"error": ""}))
            continue
        effect = load(path)
        if effect is None:
            out.append((k, {"error": "error: the effect did not load"}))
            continue
        scene = Scene()
        scene.rotate(math.radians(ROTATION[0]), math.radians(ROTATION[1]))
        job_input = (own_input if own_input is not None else inp) if post else None
        kw: dict = dict(params=dict(params), scene=scene, mesh=mesh, input=job_input)
        try:
            # one untimed warm-up frame (GLSL compile and link, texture uploads), then
            # the timed frames
            with interrupts.deferred():
                warm = rt.render(effect, technique, strict=unit["strict"], **kw)
                frame = rt.render(effect, technique, frames=unit["frames"], **kw)
        except FxError as exc:
            error = "\n".join(d.render(caret=caret) for d in exc.diagnostics)
        except Exception as exc:  # noqa: BLE001 - reported, the gallery goes on
            if os.environ.get("FXC_DEBUG"):
                raise
            error = f"fxc: error FX9999: internal error in the runtime: {type(exc).__name__}: {exc}"
        else:
            if k == unit.get("scene_of"):
                own_input = frame
            shown: list[str] = []
            for d in list(warm.diagnostics) + list(frame.diagnostics):
                text = d.render(caret=caret)
                if text not in shown:
                    shown.append(text)
            result = {
                "image": np.array(frame, np.float32),
                "time": frame.median_time,
                "frames": len(frame.times),
                "placeholders": {**warm.placeholders, **frame.placeholders},
                "diagnostics": shown,
            }
            out.append((k, result))
            continue
        out.append((k, {"error": error}))
        try:  # a failed effect's GL objects go, the runtime stays usable
            rt.release_effect(effect)
        except Exception:  # noqa: BLE001
            pass
    return out


def run_gallery(
    out_dir="gallery",
    size=(256, 256),
    only=(),
    frames=3,
    effects_dir=None,
    log=None,
    caret=True,
    root=None,
    strict=False,
    progress=None,
    max_texture_bytes=None,
    workers=None,
) -> int:
    return Gallery(
        out_dir, size, only, frames, effects_dir, log, caret, root, strict, progress, max_texture_bytes, workers
    ).run()


def budget_kwargs(max_texture_bytes) -> dict:
    """Runtime(**budget_kwargs(n)): the texture memory budget given (`--max-texture-bytes`), else
    the Runtime's default."""
    return {} if max_texture_bytes is None else {"max_texture_bytes": max_texture_bytes}
