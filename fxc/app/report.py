"""`fxc report`: numerical error against run time, for every shipped technique and quality knob.

Takes: the shipped effects folder (or another), an output folder, the sizes to render at, an
optional selection.  Gives: `accuracy.md` (a Markdown table per group: the GL render's max abs
error, RMS error and PSNR against the float64 reference backend, with the GL frame time and the
reference time), `accuracy.csv` (the same rows), and `error_vs_time.png` (RMS error against
frame time, log-log, every point labelled with its technique and knob, a technique's sizes joined
by a line and labelled at the largest; exact rows -- RMS 0, which a log axis cannot show -- are
hollow markers on a dotted floor line a decade below the smallest non-zero error, as
accuracy.md says; needs matplotlib, the optional extra `pip install 'fxc[plot]'` -- without it
the plot is skipped with a note).  Nothing is written outside the output folder.

Groups:
* techniques -- every technique of every effect at each size (default 256x256, 512x512,
  1920x1080), RGBA8 output.  Object effects draw the sphere turned like the gallery's; post
  effects filter the runtime's test pattern (colour ramps, a disc, a checker band) given as
  the ScriptExternal image, so the scene itself is exact.
* output format -- the default target RGBA8 / RGBA16F / RGBA32F.
* target format -- blur.fx `Repeated` (8 repeats) and bloom.fx `Bloom` with their intermediate
  targets in A8R8G8B8 / A16B16G16R16F / A32B32G32R32F (the effects' `*_TARGET_FORMAT` macros),
  RGBA32F output so the last store does not hide the difference.
* blur taps -- blur.fx Box3x3, Gaussian3x3, Gaussian5x5 (9, 9, 25 taps), Separable (5 + 5).
* blur repetitions -- blur.fx Repeated with BlurRepeats 1, 4, 16.
* bloom downsample -- bloom.fx with BLOOM_DOWNSAMPLE 2, 4, 8 (targets 1/2, 1/4, 1/8 of the size).
* bloom repeats -- bloom.fx BloomRepeats 1, 4, 16.
* procedural filtering -- procedural.fx SquareWave vs SquareWaveFiltered at freq 15 and 30.
  Against the reference of the same shader the unfiltered wave is exact (its aliasing is not a
  numerical error), so these rows also give the error against the *ideal* image: the exact
  unfiltered wave supersampled 4x4 per pixel (the box filter the filtered technique
  approximates), columns `vs ideal`.
Knob rows render at 512x512 (`--knob-size`).

Frame times are the median of `frames` GL frames after a warm-up; the reference time is one
frame of the float64 backend (numpy, one thread, its pixel grid in bands of whole quad rows).
Every row also says how long it took (`seconds`: loading, every render and the reference;
`cpu_seconds`: the measuring process's CPU time meanwhile).  The rows are measured on the
process pool (fxc.app.pool, `jobs` workers, each with Runtimes of its own; `-j 1` in this
process), as jobs (`plan_jobs`) in the plan's order: a knob row that is the same render as a
row before it (`same_render`) shares that row's job and its measurement (`shared`), and the
procedural rows of one freq share a job and their ideal image.  The files list the rows in the
plan's order whatever the number of workers; only the times differ.
"""

from __future__ import annotations

import csv
import os
import platform
import sys
import time
from dataclasses import dataclass, field, replace

SIZES = ((256, 256), (512, 512), (1920, 1080))
KNOB_SIZE = (512, 512)
FORMATS = ("rgba8", "rgba16f", "rgba32f")
TARGET_FORMATS = ("A8R8G8B8", "A16B16G16R16F", "A32B32G32R32F")


@dataclass
class Case:
    group: str
    effect_file: str
    technique: str
    size: tuple
    format: str = "rgba8"
    defines: dict = field(default_factory=dict)
    params: dict = field(default_factory=dict)
    knob: str = ""  # what the knob is set to, e.g. "BlurRepeats=4"


@dataclass
class Row:
    case: Case
    gl_ms: float = float("nan")
    ref_s: float = float("nan")
    max_abs: float = float("nan")
    rms: float = float("nan")
    psnr: float = float("nan")
    worst: str = ""  # the intermediate target with the largest max abs error
    worst_max: float = float("nan")
    ideal_max: float = float("nan")  # procedural filtering: against the supersampled ideal
    ideal_rms: float = float("nan")
    notes: str = ""
    error: str = ""
    seconds: float = float("nan")  # wall time of the row: loading, its renders and the reference
    cpu_seconds: float = float("nan")  # the CPU time of the process measuring it (GL's threads included)
    shared: str = ""  # the group of the row whose measurement this one is (`same_render`), if any


def plan(effects_dir: str, sizes=SIZES, knob_size=KNOB_SIZE, only=(), knobs: bool = True, root=None) -> list[Case]:
    from ..effect.load import run_frontend

    cases: list[Case] = []
    files = sorted(f for f in os.listdir(effects_dir) if f.lower().endswith(".fx"))
    sel: dict = {}
    for spec in only:
        e, _, t = spec.partition(":")
        e = e if e.endswith(".fx") else e + ".fx"
        sel.setdefault(e, set())
        if t:
            sel[e].add(t)
    for f in files:
        if sel and f not in sel:
            continue
        r = run_frontend(os.path.join(effects_dir, f), root=root)
        if r.effect is None or r.diagnostics.has_errors:
            continue
        for t in r.effect.techniques:
            if sel.get(f) and t.name not in sel[f]:
                continue
            for size in sizes:
                cases.append(Case("techniques", f, t.name, tuple(size)))
    if not knobs:
        return cases

    def want(f, t):
        return not sel or (f in sel and (not sel[f] or t in sel[f]))

    ks = tuple(knob_size)
    for fmt in FORMATS:
        for f, t in (("color.fx", "BrightnessContrast"), ("blur.fx", "Gaussian5x5")):
            if want(f, t):
                cases.append(Case("output format", f, t, ks, fmt, knob=fmt))
    for tf in TARGET_FORMATS:
        if want("blur.fx", "Repeated"):
            cases.append(
                Case(
                    "target format",
                    "blur.fx",
                    "Repeated",
                    ks,
                    "rgba32f",
                    {"BLUR_TARGET_FORMAT": tf},
                    {"BlurRepeats": 8},
                    knob=tf,
                )
            )
        if want("bloom.fx", "Bloom"):
            cases.append(
                Case("target format", "bloom.fx", "Bloom", ks, "rgba32f", {"BLOOM_TARGET_FORMAT": tf}, knob=tf)
            )
    for t in ("Box3x3", "Gaussian3x3", "Gaussian5x5", "Separable"):
        if want("blur.fx", t):
            cases.append(Case("blur taps", "blur.fx", t, ks, knob=t))
    for n in (1, 4, 16):
        if want("blur.fx", "Repeated"):
            cases.append(
                Case("blur repetitions", "blur.fx", "Repeated", ks, params={"BlurRepeats": n}, knob=f"BlurRepeats={n}")
            )
    for dn in (2, 4, 8):
        if want("bloom.fx", "Bloom"):
            cases.append(
                Case("bloom downsample", "bloom.fx", "Bloom", ks, defines={"BLOOM_DOWNSAMPLE": str(dn)}, knob=f"1/{dn}")
            )
    for n in (1, 4, 16):
        if want("bloom.fx", "Bloom"):
            cases.append(
                Case("bloom repeats", "bloom.fx", "Bloom", ks, params={"BloomRepeats": n}, knob=f"BloomRepeats={n}")
            )
    for t in ("SquareWave", "SquareWaveFiltered"):
        for fq in (15, 30):
            if want("procedural.fx", t):
                cases.append(
                    Case("procedural filtering", "procedural.fx", t, ks, params={"freq": fq}, knob=f"{t} freq={fq}")
                )
    return cases


def run_case(
    rt_cache: dict, effects_dir: str, case: Case, frames: int = 5, root=None, max_texture_bytes=None, ideals=None
) -> Row:
    """Render one case with `reference=True` on a Runtime of its size and format (kept in
    `rt_cache` across cases); the row's `seconds` is how long that took (wall), `cpu_seconds`
    the CPU time of this process meanwhile.  `ideals`: a dict keeping the procedural rows'
    ideal images across cases (the same for SquareWave and SquareWaveFiltered at one freq)."""
    t0, c0 = time.perf_counter(), time.process_time()
    row = _run_case(rt_cache, effects_dir, case, frames, root, max_texture_bytes, ideals)
    row.seconds, row.cpu_seconds = time.perf_counter() - t0, time.process_time() - c0
    return row


def _run_case(rt_cache: dict, effects_dir: str, case: Case, frames, root, max_texture_bytes, ideals) -> Row:
    import math

    from ..diagnostics import FxError
    from ..effect.load import run_frontend
    from ..runtime.runtime import Runtime, test_pattern
    from ..runtime.scene import Scene
    from .gallery import ROTATION, budget_kwargs, is_post_process

    row = Row(case)
    path = os.path.join(effects_dir, case.effect_file)
    r = run_frontend(path, defines=case.defines, root=root)
    if r.effect is None or r.diagnostics.has_errors:
        row.error = r.diagnostics.render(caret=False)
        return row
    key = case.format
    from . import interrupts

    rt = rt_cache.get(key)
    if rt is None:
        rt = rt_cache[key] = Runtime(size=case.size, format=case.format, **budget_kwargs(max_texture_bytes))
        rt.stop_check = interrupts.check  # SIGINT / SIGTERM stop a render at a pass boundary
    rt.size = case.size
    scene = Scene()
    scene.rotate(math.radians(ROTATION[0]), math.radians(ROTATION[1]))
    post = is_post_process(r.effect)
    inp = test_pattern(*case.size) if post else None
    try:
        with interrupts.deferred():
            rt.render(r.effect, case.technique, params=case.params, scene=scene, input=inp)  # warm-up
            fr = rt.render(
                r.effect,
                case.technique,
                params=case.params,
                scene=scene,
                input=inp,
                frames=max(2, frames),
                reference=True,
            )
    except FxError as exc:
        row.error = "; ".join(d.render(caret=False) for d in exc.diagnostics)
        return row
    rep = fr.reference
    final = rep.errors[0]
    row.gl_ms = rep.gl_time * 1e3
    row.ref_s = rep.ref_time
    row.max_abs, row.rms, row.psnr = final.max_abs, final.rms, final.psnr
    inter = [e for e in rep.errors[1:]]
    if inter:
        w = max(inter, key=lambda e: e.max_abs)
        row.worst, row.worst_max = w.name, w.max_abs
    row.notes = "; ".join(rep.notes)
    rt.release_effect(r.effect)
    if case.group == "procedural filtering":
        import numpy as np

        ss = 4
        w, h = case.size
        ikey = (path, _items(case.defines), _items(case.params), case.size, root)
        ideal = None if ideals is None else ideals.get(ikey)
        if ideal is None:
            rt.size = (w * ss, h * ss)
            with interrupts.deferred():
                big = rt.render(r.effect, "SquareWave", params=case.params, scene=scene, reference=True)
            rt.release_effect(r.effect)
            rt.size = case.size
            ideal = big.reference.image.reshape(h, ss, w, ss, 4).mean(axis=(1, 3))
            if ideals is not None:
                ideals[ikey] = ideal
        d = np.abs(np.asarray(fr, np.float64) - ideal)
        row.ideal_max, row.ideal_rms = float(d.max()), float(np.sqrt(np.mean(d**2)))
    return row


def _fmt(v, spec=".3g"):
    if isinstance(v, float):
        if v != v:
            return "-"
        if v == float("inf"):
            return "inf"
        return format(v, spec)
    return str(v)


def _row_s(r: Row) -> str:
    return "shared" if r.shared else _fmt(r.seconds, ".1f")


def _fmt_max(v) -> str:
    return "0 (exact)" if v == 0 else _fmt(v)


def machine_line(ctx=None) -> str:
    """CPU, Python and the GL renderer of `ctx` (a moderngl context the report rendered with, or
    its GL_RENDERER string)."""
    renderer = ctx if isinstance(ctx, str) else ctx.info.get("GL_RENDERER", "?") if ctx is not None else "?"
    return f"{platform.machine()}, {os.cpu_count()} CPUs, Python {platform.python_version()}, GL renderer {renderer}"


def write_markdown(rows: list[Row], path: str, machine: str, command: str, took: str = "") -> None:
    """accuracy.md; `took`: how long the run took, said after the machine."""
    lines = [
        "# Numerical error against run time",
        "",
        f"Generated by `{command}` on {machine}" + (f", {took}." if took else "."),
        "",
        "Error of the GL render (default target, read back as float32) against the float64 "
        "reference backend evaluating the same checked IR (`fxc render --reference`). PSNR "
        "with peak 1.0. GL ms: median frame time; reference s: one frame of the numpy backend; "
        "row s: how long the whole row took (loading, the warm-up and timed GL frames, the reference, "
        "and for the procedural rows the ideal image, made once per freq), `shared` for a knob row "
        "that is the same render as a row before it (one measurement, shown in both). "
        "`worst target`: the intermediate render target with the largest max abs error.",
        "",
        exact_note(rows),
        "",
    ]
    groups: dict[str, list[Row]] = {}
    for r in rows:
        groups.setdefault(r.case.group, []).append(r)
    for g, rs in groups.items():
        if g == "procedural filtering":
            lines += [
                f"## {g}",
                "",
                "| technique | knob | size | max abs | RMS | vs ideal: max abs | vs ideal: RMS | GL ms | row s |",
                "|---|---|---|---:|---:|---:|---:|---:|---:|",
            ]
            for r in rs:
                c = r.case
                lines.append(
                    f"| {c.technique} | {c.knob} | {c.size[0]}x{c.size[1]} | {_fmt_max(r.max_abs)} "
                    f"| {_fmt(r.rms)} | {_fmt(r.ideal_max)} | {_fmt(r.ideal_rms)} | {_fmt(r.gl_ms, '.2f')} "
                    f"| {_row_s(r)} |"
                )
            lines += ["", "`vs ideal`: against the exact unfiltered wave supersampled 4x4 per pixel.", ""]
            continue
        lines += [
            f"## {g}",
            "",
            "| effect | technique | knob | size | format | max abs | RMS | PSNR dB | GL ms | reference s "
            "| row s | worst target (max abs) |",
            "|---|---|---|---|---|---:|---:|---:|---:|---:|---:|---|",
        ]
        for r in rs:
            c = r.case
            if r.error:
                lines.append(
                    f"| {c.effect_file} | {c.technique} | {c.knob} | {c.size[0]}x{c.size[1]} | {c.format} "
                    f"| error: {r.error[:120]} | | | | | {_row_s(r)} | |"
                )
                continue
            worst = f"{r.worst} ({_fmt(r.worst_max)})" if r.worst else ""
            lines.append(
                f"| {c.effect_file} | {c.technique} | {c.knob} | {c.size[0]}x{c.size[1]} | {c.format} "
                f"| {_fmt_max(r.max_abs)} | {_fmt(r.rms)} | {_fmt(r.psnr, '.1f')} | {_fmt(r.gl_ms, '.2f')} "
                f"| {_fmt(r.ref_s, '.2f')} | {_row_s(r)} | {worst} |"
            )
        lines.append("")
    notes = sorted({n for r in rows for n in r.notes.split("; ") if n})
    if notes:
        lines += ["## Notes", ""] + [f"- {n}" for n in notes] + [""]
    from .outputs import write_output

    write_output(path, "\n".join(lines))


def write_csv(rows: list[Row], path: str) -> None:
    import io

    from .outputs import write_output

    with io.StringIO(newline="") as f:
        w = csv.writer(f)
        w.writerow(
            [
                "group",
                "effect",
                "technique",
                "knob",
                "width",
                "height",
                "format",
                "max_abs",
                "rms",
                "psnr",
                "gl_ms",
                "reference_s",
                "row_s",
                "row_cpu_s",
                "shared_with",
                "worst_target",
                "worst_max_abs",
                "ideal_max_abs",
                "ideal_rms",
                "error",
            ]
        )
        for r in rows:
            c = r.case
            w.writerow(
                [
                    c.group,
                    c.effect_file,
                    c.technique,
                    c.knob,
                    c.size[0],
                    c.size[1],
                    c.format,
                    _fmt(r.max_abs, ".6g"),
                    _fmt(r.rms, ".6g"),
                    _fmt(r.psnr, ".3f"),
                    _fmt(r.gl_ms, ".4f"),
                    _fmt(r.ref_s, ".4f"),
                    _fmt(r.seconds, ".3f"),
                    _fmt(r.cpu_seconds, ".3f"),
                    r.shared,
                    r.worst,
                    _fmt(r.worst_max, ".6g"),
                    _fmt(r.ideal_max, ".6g"),
                    _fmt(r.ideal_rms, ".6g"),
                    r.error[:200],
                ]
            )
        write_output(path, f.getvalue())


def exact_floor(rows: list[Row]) -> float:
    """Where the plot's log axis shows exact rows (RMS 0): the decade below the smallest
    non-zero RMS error (1e-6 when there is none)."""
    import math

    nonzero = [r.rms for r in rows if not r.error and r.rms == r.rms and r.rms > 0]
    if not nonzero:
        return 1e-6
    return 10.0 ** (math.floor(math.log10(min(nonzero))) - 1)


def exact_note(rows: list[Row]) -> str:
    """The sentence accuracy.md and the plot give about exact rows."""
    return (
        "Exact rows (RMS 0: the GL render equals the float64 reference in every pixel, e.g. an RGBA8 "
        "image whose values are all k/255, as the unfiltered square wave and the point-sampled "
        "checker) have max abs `0 (exact)` and PSNR inf; a log axis has no 0, so "
        f"`error_vs_time.png` draws them with hollow markers on the dotted line at {exact_floor(rows):g}."
    )


def point_label(row: Row) -> str:
    """The plot's label of a row: the technique and its knob (`Repeated BlurRepeats=4`, `Bloom
    1/4`); a technique row is labelled once, at its largest size, by `plot_points`."""
    c = row.case
    if not c.knob:
        return c.technique
    return c.knob if c.technique in c.knob else f"{c.technique} {c.knob}"


def plot_points(rows: list[Row]) -> list[dict]:
    """What the plot draws, one dict per row that has a time and an error: x (GL ms), y (RMS,
    `exact_floor` for exact rows), group, exact, label ('' for the smaller sizes of a technique
    row, which are joined to the labelled largest size by a line), series (the technique rows'
    (effect, technique), else None)."""
    floor = exact_floor(rows)
    ok = [r for r in rows if not r.error and r.rms == r.rms and r.gl_ms == r.gl_ms]
    largest: dict = {}
    for r in ok:
        if r.case.group == "techniques":
            key = (r.case.effect_file, r.case.technique)
            if (
                key not in largest
                or r.case.size[0] * r.case.size[1] > largest[key].case.size[0] * largest[key].case.size[1]
            ):
                largest[key] = r
    out = []
    for r in ok:
        tech = r.case.group == "techniques"
        series = (r.case.effect_file, r.case.technique) if tech else None
        out.append(
            {
                "x": r.gl_ms,
                "y": r.rms if r.rms > 0 else floor,
                "group": r.case.group,
                "exact": r.rms == 0,
                "label": point_label(r) if (series is None or largest[series] is r) else "",
                "series": series,
            }
        )
    return out


def _place_labels(ax, fig, points: list[dict], fontsize: float) -> None:
    """Put each label next to its point where it overlaps no label or marker placed before
    (greedy over eight positions around the point; the first one when none is free)."""
    px = fig.dpi / 72.0
    frame = ax.bbox  # labels stay inside the axes
    boxes = []
    for p in points:
        x, y = ax.transData.transform((p["x"], p["y"]))
        boxes.append((x - 4 * px, y - 4 * px, x + 4 * px, y + 4 * px))
    spots = [
        (5, 2, "left"),
        (5, -9, "left"),
        (-5, 2, "right"),
        (-5, -9, "right"),
        (0, 7, "center"),
        (0, -15, "center"),
        (9, -3, "left"),
        (-9, -3, "right"),
    ]
    for p in points:
        if not p["label"]:
            continue
        x, y = ax.transData.transform((p["x"], p["y"]))
        w, h = len(p["label"]) * fontsize * 0.55 * px, fontsize * px
        chosen = None
        for dx, dy, ha in spots:
            x0 = x + dx * px - (w if ha == "right" else w / 2 if ha == "center" else 0)
            y0 = y + dy * px
            box = (x0, y0, x0 + w, y0 + h)
            inside = frame.x0 <= box[0] and box[2] <= frame.x1 and frame.y0 <= box[1] and box[3] <= frame.y1
            if inside and not any(box[0] < b[2] and b[0] < box[2] and box[1] < b[3] and b[1] < box[3] for b in boxes):
                chosen = (dx, dy, ha, box)
                break
        if chosen is None:
            dx, dy, ha = spots[0]
            chosen = (dx, dy, ha, (x, y, x + w, y + h))
        dx, dy, ha, box = chosen
        boxes.append(box)
        ax.annotate(
            p["label"],
            (p["x"], p["y"]),
            xytext=(dx, dy),
            textcoords="offset points",
            ha=ha,
            va="bottom",
            fontsize=fontsize,
            color="#333333",
        )


def write_plot(rows: list[Row], path: str) -> str | None:
    """RMS error vs GL frame time, log-log, one marker per group, every point labelled with its
    technique and knob (a technique row's sizes joined by a line, labelled at the largest),
    exact rows hollow on a dotted floor line; None, or a note when matplotlib is missing."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return "matplotlib is not installed (pip install 'fxc[plot]'): no plot"
    points = plot_points(rows)
    floor = exact_floor(rows)
    fig, ax = plt.subplots(figsize=(13, 8.5), dpi=100)
    groups: dict[str, list[dict]] = {}
    for p in points:
        groups.setdefault(p["group"], []).append(p)
    markers = "os^vD<>phx*"
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for i, (g, ps) in enumerate(groups.items()):
        colour, marker = colours[i % len(colours)], markers[i % len(markers)]
        series: dict = {}
        for p in ps:
            if p["series"] is not None:
                series.setdefault(p["series"], []).append(p)
        for line in series.values():
            if len(line) > 1:
                line.sort(key=lambda p: p["x"])
                ax.plot([p["x"] for p in line], [p["y"] for p in line], color=colour, lw=0.6, alpha=0.5)
        solid = [p for p in ps if not p["exact"]]
        hollow = [p for p in ps if p["exact"]]
        ax.scatter([p["x"] for p in solid], [p["y"] for p in solid], label=g, marker=marker, color=colour, alpha=0.8)
        if hollow:
            ax.scatter(
                [p["x"] for p in hollow],
                [p["y"] for p in hollow],
                marker=marker,
                facecolors="none",
                edgecolors=colour,
                linewidths=1.2,
                label=g if not solid else None,
            )
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("GL frame time (ms, llvmpipe)")
    ax.set_ylabel("RMS error vs float64 reference")
    ax.set_title(
        "fxc report: error against frame time (labels: technique and knob; a technique's sizes joined)", fontsize=10
    )
    ax.axhline(1 / 255, color="grey", lw=0.8, ls="--")
    ax.axhline(floor, color="grey", lw=0.8, ls=":")
    lo, hi = ax.get_ylim()
    ax.set_ylim(min(lo, floor / 3), hi)
    x0 = ax.get_xlim()[0]
    ax.text(x0, 1 / 255, " 1/255", va="bottom", color="grey", fontsize=8)
    ax.text(
        ax.get_xlim()[1],
        floor,
        f"exact (RMS 0), drawn hollow at {floor:g} ",
        va="bottom",
        ha="right",
        color="grey",
        fontsize=8,
    )
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0)
    fig.tight_layout()
    _place_labels(ax, fig, points, 6.5)
    from .outputs import write_output

    try:
        write_output(path, lambda tmp: fig.savefig(tmp, format="png", metadata={"Software": None}))
    finally:
        plt.close(fig)
    return None


def main(
    out_dir: str,
    effects_dir: str | None = None,
    sizes=SIZES,
    knob_size=KNOB_SIZE,
    only=(),
    knobs: bool = True,
    frames: int = 5,
    log=None,
    command: str = "fxc report",
    root=None,
    progress=None,
    max_texture_bytes=None,
    jobs: int | None = None,
) -> int:
    """`progress(k, n, what)` as row k of n is done: it replaces the per-row lines (a row with an
    error is still printed).  `max_texture_bytes`: the Runtime's texture memory
    budget (None: its default).  `jobs`: worker processes measuring rows at a time
    (fxc.app.pool; None: the CPU count, 1: one row after the other in this process); the rows,
    the files and their order are the same either way."""
    from .gallery import default_effects_dir

    log = log or sys.stderr
    effects_dir = effects_dir or default_effects_dir()
    cases = plan(effects_dir, sizes, knob_size, only, knobs, root)
    if not cases:
        print("fxc report: nothing to measure", file=log)
        return 2
    from .outputs import OutputError, make_dir, remove_folders

    made: list[str] = []
    try:
        make_dir(out_dir, made)
    except OutputError as exc:
        print(f"fxc: error: {exc}", file=log)
        return 1
    try:
        return _measure(out_dir, effects_dir, cases, frames, log, command, root, progress, max_texture_bytes, jobs)
    finally:
        remove_folders(made)  # only while still empty: interrupted, or nothing could be written


# -- the rows, in a worker process (fxc.app.pool) or in this one ------------------------------
_runtimes: dict = {}  # this process's Runtimes, by output format (run_case's `rt_cache`)


def release_runtimes() -> None:
    while _runtimes:
        _runtimes.popitem()[1].release()


def _items(d: dict) -> tuple:
    return tuple(sorted((str(k), str(v)) for k, v in d.items()))


def same_render(case: Case) -> tuple:
    """What a row's numbers depend on: two cases with the same key (a knob row at its default,
    e.g. blur taps Box3x3 and the 512x512 techniques row of Box3x3) are one measurement."""
    c = case
    return (
        c.effect_file,
        c.technique,
        tuple(c.size),
        c.format,
        _items(c.defines),
        _items(c.params),
        c.group == "procedural filtering",
    )


def plan_jobs(cases: list[Case]) -> list[list[int]]:
    """The cases as pool jobs (lists of case indices, in the plan's order of their first case):
    cases that are one measurement (`same_render`) share a job, and so do the procedural rows
    of one freq (their ideal image is the same), so that it is computed once."""
    jobs: list[list[int]] = []
    where: dict = {}
    for i, c in enumerate(cases):
        keys = [same_render(c)]
        if c.group == "procedural filtering":
            keys.append(("ideal", c.effect_file, tuple(c.size), _items(c.defines), _items(c.params)))
        k = next((where[x] for x in keys if x in where), None)
        if k is None:
            k = len(jobs)
            jobs.append([])
        jobs[k].append(i)
        for x in keys:
            where.setdefault(x, k)
    return jobs


def measure_job(job: tuple) -> tuple[list[Row], str]:
    """One pool job (`plan_jobs`): its rows (`run_case` on this process's Runtimes; a case that
    is the same measurement as one before it copies that row) and the GL renderer that drew."""
    cases, effects_dir, frames, root, max_texture_bytes = job
    if not _runtimes:
        from multiprocessing import util

        util.Finalize(None, release_runtimes, exitpriority=10)  # (a worker ends with os._exit: no atexit)
    rows: list[Row] = []
    done: dict = {}
    ideals: dict = {}
    for case in cases:
        twin = done.get(same_render(case))
        if twin is not None:
            rows.append(replace(twin, case=case, shared=twin.case.group))
            continue
        row = run_case(_runtimes, effects_dir, case, frames, root, max_texture_bytes, ideals)
        done[same_render(case)] = row
        rows.append(row)
    rt = next(iter(_runtimes.values()), None)
    renderer = rt.ctx.info.get("GL_RENDERER", "?") if rt is not None else "?"
    return rows, renderer


def _measure(out_dir, effects_dir, cases, frames, log, command, root, progress, max_texture_bytes, jobs_) -> int:
    from .batch import failure_text
    from .outputs import OutputError
    from .pool import run_pool

    t0 = time.perf_counter()
    # in the plan's order: the pool hands jobs out in order, and its last rows (the knobs, at one
    # size) are short, so the workers end close together
    jobs = plan_jobs(cases)
    items = [([cases[i] for i in job], effects_dir, frames, root, max_texture_bytes) for job in jobs]
    rows: list = [None] * len(cases)
    renderer = "?"
    shown = 0  # rows printed: each as soon as the rows before it are in
    results = run_pool(measure_job, items, jobs_, preload=("fxc.effect.load", "fxc.runtime.runtime"))
    try:
        for job, (_, result) in zip(jobs, results):
            if isinstance(result, BaseException):  # the worker died, or an internal error
                if os.environ.get("FXC_DEBUG") and type(result).__name__ != "WorkerDied":
                    raise result
                got = [Row(cases[i], error=failure_text("report", cases[i].effect_file, result)) for i in job]
            else:
                got, drew = result
                renderer = drew if renderer == "?" else renderer
            for i, row in zip(job, got):
                rows[i] = row
            while shown < len(rows) and rows[shown] is not None:
                _show(rows[shown], shown + 1, len(rows), log, progress)
                shown += 1
    finally:
        results.close()  # (stopped early: the workers stop)
        release_runtimes()  # this process's, when it measured here
    machine = machine_line(renderer)
    wall = time.perf_counter() - t0
    cpu = sum(r.cpu_seconds for r in rows if r.cpu_seconds == r.cpu_seconds and not r.shared)
    try:
        took = f"in {wall:.0f} s on {_workers(jobs_, len(items))}"
        write_markdown(rows, os.path.join(out_dir, "accuracy.md"), machine, command, took)
        write_csv(rows, os.path.join(out_dir, "accuracy.csv"))
        note = write_plot(rows, os.path.join(out_dir, "error_vs_time.png"))
    except OutputError as exc:
        print(f"fxc: error: {exc}", file=log)
        return 1
    if note:
        print(f"fxc report: {note}", file=log)
    print(
        f"fxc report: {len(rows)} rows in {wall:.0f} s (the rows' CPU time {cpu:.0f} s) -> {out_dir}/accuracy.md",
        file=log,
    )
    return 1 if any(r.error for r in rows) else 0


def _workers(jobs, n: int) -> str:
    """'2 worker processes' / 'one process', as `run_pool` runs n rows on `jobs`."""
    from .pool import jobs_default

    k = min(jobs_default() if jobs is None else max(1, jobs), n)
    return "one process" if k <= 1 else f"{k} worker processes"


def _show(row: Row, k: int, n: int, log, progress) -> None:
    """Row k of n done: the progress hook, or its line (a row with an error always)."""
    c = row.case
    if progress is not None:
        progress(k, n, f"{c.effect_file} {c.technique} {c.knob}".rstrip())
        if not row.error:
            return
    what = (
        f"error: {row.error[:100]}"
        if row.error
        else (
            f"max {_fmt(row.max_abs)} rms {_fmt(row.rms)} GL {_fmt(row.gl_ms, '.2f')} ms "
            f"ref {_fmt(row.ref_s, '.2f')} s, "
            + (f"the {row.shared} row's measurement" if row.shared else f"row {_fmt(row.seconds, '.1f')} s")
        )
    )
    print(
        f"[{k}/{n}] {c.group}: {c.effect_file} {c.technique} {c.knob} {c.size[0]}x{c.size[1]} {c.format}: {what}",
        file=log,
        flush=True,
    )
