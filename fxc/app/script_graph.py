"""`fxc info --graph`: the chain of passes and render targets a technique's Script runs.

Takes: an `Effect` and optionally a technique name.  Gives: `technique_graph`, the steps a
technique executes in order -- clears, `ScriptExternal` (the scene drawn into the bound
targets), pass draws with the textures each reads and the targets it writes, loops with their
count -- and the render targets and textures those steps touch; `format_graph`, that as
indented text; `graph_svg` / `graph_png`, the same as a picture (lanes: one horizontal line per
target, one column per step, ● written, ○ read, × cleared; loops framed with their count).

The walk is static, over the parsed Script commands (no GL, no parameter values beyond the
defaults): bindings follow the runtime's rules (fxc/runtime/script.py, execute.py): a pass's
Script changes the bindings for what follows; `RenderColorTarget0=` (empty) is the default
target, an empty slot 1-3 unbinds it; `Clear=Color` clears every bound colour target,
`ColorN` slot N, `Depth`/`Stencil` the depth target; a pass without a Script draws with the
current bindings (a full-screen quad for post-process effects, else the geometry); a technique
without a Script runs its passes in order.  A conditional value `sel?A:B` takes the choice the
selector parameter's default picks.  A pass reads the textures its shaders sample (through
samplers, or texture objects), i.e. the textures the effect model lists as used by it that its
own Script does not bind.  Commands that cannot run (FX2001-FX2003) and those not executed
(`RenderPort`, `Hint`) are left out, as are passes the Script never runs and targets no step
touches.

The picture is drawn from one list of primitives, written as SVG text by hand (no dependency)
or drawn with Pillow for PNG (already a dependency; SVG-to-PNG converters such as cairosvg need
the system's cairo library), so both show the same layout.
"""

from __future__ import annotations

import html
import os
from dataclasses import dataclass, field

BACK = "(back buffer)"  # the default colour target


@dataclass
class Step:
    kind: str  # "clear" | "external" | "draw" | "loop" | "note"
    name: str = ""  # draw: the pass; loop: the count parameter (or number); note: the text
    what: str = ""  # draw: Buffer | Geometry
    reads: list = field(default_factory=list)
    writes: list = field(default_factory=list)  # colour targets, then the depth target
    clears: str = ""  # clear: "Color = ClearColor, Depth = ClearDepth"
    count: str = ""  # loop: the default count ("4"), "" when unknown
    extra: str = ""  # loop: its LoopGetIndex / LoopGetCount parameters
    body: list = field(default_factory=list)  # loop


@dataclass
class TechniqueGraph:
    technique: str
    scripted: bool  # the technique has a Script (else its passes run in order)
    default: bool  # STANDARDSGLOBAL's Script selects it
    steps: list
    resources: dict  # name -> description, in the order steps first touch them


def _choose(eff, c) -> str:
    """The value of a name-valued command; `sel?A:B` by the selector parameter's default."""
    if not c.is_conditional:
        return c.value
    choices = list(c.choices)
    p = eff.parameter(c.selector or "")
    k = 0
    if p is not None and p.default is not None:
        try:
            v = p.default[0] if isinstance(p.default, (list, tuple)) else p.default
            k = int(float(v))
        except (TypeError, ValueError, IndexError):
            k = 0
    return choices[max(0, min(k, len(choices) - 1))] if choices else ""


def _script_names(cmds) -> set:
    return {c.value for c in cmds if c.name in ("RenderColorTarget", "RenderDepthStencilTarget")} | {
        ch for c in cmds if c.is_conditional for ch in c.choices
    }


class _Walk:
    def __init__(self, eff, tech):
        self.eff, self.tech = eff, tech
        self.passes = {p.name: p for p in tech.passes}
        self.colors: list = [BACK, None, None, None]
        self.depth: str | None = None  # None: the default depth buffer
        self.clear_set: dict = {}
        from .gallery import is_post_process

        self.post = is_post_process(eff)

    def bound(self) -> list:
        return [c for c in self.colors if c is not None] + ([self.depth] if self.depth else [])

    def reads(self, p) -> list:
        where = f"{self.tech.name}/{p.name}"
        own = _script_names(p.script)
        sampled = [s.texture for s in self.eff.samplers if where in s.used_by and s.texture]
        direct = [t.name for t in self.eff.textures if where in t.used_by and t.name not in own]
        out: list = []
        for n in sampled + direct:
            if n not in out and self.eff.parameter(n) is not None:
                out.append(n)
        return out

    def draw(self, p, what) -> Step:
        return Step("draw", p.name, what, self.reads(p), self.bound())

    def run_pass(self, p, out: list) -> None:
        if p.script:
            before = len(out)
            self.script(p.script, out, p)
            if not any(s.kind in ("draw", "external") for s in out[before:]):
                out.append(Step("note", f"pass {p.name}: no Draw"))
        else:
            out.append(self.draw(p, "Buffer" if self.post else "Geometry"))

    def script(self, cmds, out: list, ps=None) -> list:
        stack: list = []
        prev = ""  # the command before: consecutive Clear commands are one step
        for c in cmds:
            if c.problem or c.ignored:
                continue
            n, after_clear, prev = c.name, prev == "Clear", c.name
            if n == "RenderColorTarget":
                v, i = _choose(self.eff, c), c.index or 0
                self.colors[i] = v if v else (BACK if i == 0 else None)
            elif n == "RenderDepthStencilTarget":
                self.depth = _choose(self.eff, c) or None
            elif n in ("ClearSetColor", "ClearSetDepth", "ClearSetStencil"):
                self.clear_set[n[8:]] = c.value
            elif n == "Clear":
                flags = [f.lower() for f in c.options]
                hit: list = []
                for f in flags:
                    if f == "color":
                        hit += [t for t in self.colors if t is not None]
                    elif f.startswith("color") and f[5:].isdigit() and self.colors[int(f[5:])] is not None:
                        hit.append(self.colors[int(f[5:])])
                if {"depth", "stencil"} & set(flags):
                    hit.append(self.depth or "(depth buffer)")
                what = ", ".join(
                    f
                    + (f" = {self.clear_set[key]}" if (key := f.rstrip("0123").capitalize()) in self.clear_set else "")
                    for f in c.options
                )
                if after_clear and out and out[-1].kind == "clear":  # Clear=Color; Clear=Depth: one step
                    last = out[-1]
                    last.writes += [t for t in hit if t not in last.writes]
                    last.clears += ", " + what
                else:
                    out.append(Step("clear", writes=list(dict.fromkeys(hit)), clears=what))
            elif n == "ScriptExternal" or (n == "Draw" and c.value.lower() == "scene"):
                out.append(Step("external", c.value or "color", writes=self.bound()))
            elif n == "Draw" and ps is not None:
                out.append(self.draw(ps, "Geometry" if c.value.lower() == "geometry" else "Buffer"))
            elif n == "Pass":
                p = self.passes.get(_choose(self.eff, c))
                if p is not None:
                    self.run_pass(p, out)
            elif n == "LoopByCount":
                param = self.eff.parameter(c.value)
                count = ""
                if param is not None and param.default is not None:
                    d = param.default[0] if isinstance(param.default, (list, tuple)) else param.default
                    count = _number(d)
                loop = Step("loop", c.value, count=count)
                out.append(loop)
                stack.append(out)
                out = loop.body
            elif n == "LoopEnd" and stack:
                out = stack.pop()
            elif n in ("LoopGetIndex", "LoopGetCount") and stack:
                stack[-1][-1].extra += f" {n}={c.value}"
        return out


def _number(v) -> str:
    try:
        f = float(v)
    except (TypeError, ValueError):
        return str(v)
    return str(int(f)) if f.is_integer() else f"{f:g}"


def _describe(eff, name: str) -> str:
    if name == BACK:
        return "the render's output"
    if name == "(depth buffer)":
        return "the output's depth-stencil buffer"
    t = next((t for t in eff.textures if t.name == name), None)
    if t is None:
        return "texture"
    if t.render_target:
        size = ""
        if t.dimensions is not None:
            size = "x".join(_number(v) for v in t.dimensions)
        elif t.viewport_ratio is not None:
            r = t.viewport_ratio
            size = f"viewport x{_number(r[0])}" + ("" if len(r) < 2 or r[1] == r[0] else f",{_number(r[1])}")
        return ", ".join(x for x in (f"{t.render_target} target", t.format or "", size) if x)
    if t.texture_shader is not None:
        return f"texture shader {t.texture_shader.function}"
    return f"file {t.resource_name}" if t.resource_name else "texture (no file)"


def technique_graph(eff, tech) -> TechniqueGraph:
    w = _Walk(eff, tech)
    steps: list = []
    if tech.script:
        w.script(tech.script, steps)
    else:
        for p in tech.passes:
            w.run_pass(p, steps)
    order: list = []

    def visit(ss):
        for s in ss:
            for n in s.reads + s.writes:
                if n not in order:
                    order.append(n)
            visit(s.body)

    visit(steps)
    sg = eff.standards_global
    picked = next((c for c in (sg.script if sg else []) if c.name == "Technique" and not c.problem), None)
    default = picked is not None and tech.name in (picked.choices if picked.is_conditional else (picked.value,))
    return TechniqueGraph(tech.name, bool(tech.script), default, steps, {n: _describe(eff, n) for n in order})


def graphs(eff, technique: str | None = None) -> list[TechniqueGraph]:
    """The graphs of every technique, or of the one named (`KeyError` when there is none)."""
    techs = eff.techniques
    if technique is not None:
        t = eff.technique(technique)
        if t is None:
            raise KeyError(technique)
        techs = [t]
    return [technique_graph(eff, t) for t in techs]


# ----------------------------------------------------------------------------- text
def _step_lines(steps, indent: str) -> list[str]:
    out = []
    for s in steps:
        if s.kind == "clear":
            out.append(f"{indent}clear {', '.join(s.writes) or '(nothing bound)'} ({s.clears})")
        elif s.kind == "external":
            out.append(f"{indent}ScriptExternal={s.name} (the scene) -> {', '.join(s.writes)}")
        elif s.kind == "draw":
            out.append(f"{indent}pass {s.name} [Draw={s.what}]: {', '.join(s.reads) or '-'} -> {', '.join(s.writes)}")
        elif s.kind == "loop":
            extra = f" ({s.extra.strip()})" if s.extra else ""
            count = f" (default {s.count})" if s.count and s.count != s.name else ""
            out.append(f"{indent}loop LoopByCount={s.name}{count}{extra}:")
            out += _step_lines(s.body, indent + "  ")
        else:
            out.append(f"{indent}note: {s.name}")
    return out


def format_graph(eff, technique: str | None = None) -> str:
    """Indented text: per technique, its steps, then the targets and textures they touch."""
    lines = []
    for g in graphs(eff, technique):
        how = "Script" if g.scripted else "passes in order (no Script)"
        lines.append(f"technique {g.technique}: {how}" + (" [STANDARDSGLOBAL default]" if g.default else ""))
        lines += _step_lines(g.steps, "  ") or ["  (draws nothing)"]
        if g.resources:
            lines.append("  targets and textures:")
            width = max(len(n) for n in g.resources)
            lines += [f"    {n:<{width}}  {d}" for n, d in g.resources.items()]
    return "\n".join(lines)


# ----------------------------------------------------------------------------- the picture
# primitives: ("rect", x, y, w, h, fill, stroke, dashed), ("line", x1, y1, x2, y2, colour),
# ("circle", cx, cy, r, fill, stroke), ("text", x, y, text, size, colour, anchor "start"|"middle")
FONT = 12
CHAR = 0.62  # average glyph width / font size (DejaVu Sans), for the layout
LANE = 30
COLUMN_MIN = 120
BOX_H = 36
LOOP_BAND = 18
WRITE, READ, CLEAR, INK, GREY = "#d35400", "#1f618d", "#555555", "#222222", "#999999"


def _text_w(s: str, size: int = FONT) -> float:
    return len(s) * size * CHAR


def _columns(steps, level=0, cols=None, loops=None):
    """Leaf steps in order, and loops as (first column, last column, nesting level, label)."""
    cols = [] if cols is None else cols
    loops = [] if loops is None else loops
    for s in steps:
        if s.kind == "loop":
            first = len(cols)
            _columns(s.body, level + 1, cols, loops)
            if len(cols) > first:
                count = f" (default {s.count})" if s.count and s.count != s.name else ""
                loops.append((first, len(cols) - 1, level, f"loop {s.name} times{count}"))
        elif s.kind != "note":
            cols.append(s)
    return cols, loops


def _box_text(s) -> tuple[str, str]:
    if s.kind == "draw":
        return f"pass {s.name}", f"Draw={s.what}"
    if s.kind == "external":
        return "ScriptExternal", "the scene"
    return "clear", ", ".join(part.split(" = ")[0] for part in s.clears.split(", "))  # the flags


def layout(gs: list[TechniqueGraph]) -> tuple[list, int, int]:
    """The primitives of the picture of `gs`, and its width and height."""
    prims: list = []
    y = 16
    width = 300
    for g in gs:
        cols, loops = _columns(g.steps)
        lanes = list(g.resources)
        label_w = max([_text_w(n) for n in lanes] + [_text_w(d, 10) for d in g.resources.values()] + [80]) + 24
        col_w = max([COLUMN_MIN] + [max(_text_w(a), _text_w(b, 10)) + 20 for a, b in map(_box_text, cols)])
        depth = max([lv + 1 for *_, lv, _ in loops] + [0])
        title = f"technique {g.technique}" + (" (STANDARDSGLOBAL default)" if g.default else "")
        prims.append(("text", 10, y + 14, title, 14, INK, "start"))
        y += 26
        box_y = y + depth * LOOP_BAND
        lane0 = box_y + BOX_H + 24
        x0 = 10 + label_w
        for a, b, lv, label in loops:
            lx, ly = x0 + a * col_w + 3 + lv * 3, y + lv * LOOP_BAND
            prims.append(
                ("rect", lx, ly, (b - a + 1) * col_w - 6 - 2 * lv * 3, box_y + BOX_H + 6 - ly, "none", GREY, True)
            )
            prims.append(("text", lx + 6, ly + 13, label, 11, INK, "start"))
        for j, n in enumerate(lanes):
            ly = lane0 + j * LANE
            prims.append(("line", 10, ly, x0 + max(1, len(cols)) * col_w, ly, "#cccccc"))
            prims.append(("text", 10, ly - 4, n, FONT, INK, "start"))
            prims.append(("text", 10, ly + 11, g.resources[n], 10, GREY, "start"))
        for i, s in enumerate(cols):
            bx, cx = x0 + i * col_w + 8, x0 + i * col_w + col_w / 2
            a, b = _box_text(s)
            fill = {"draw": "#eaf2f8", "external": "#fef5e7"}.get(s.kind, "#f2f3f4")
            prims.append(("rect", bx, box_y, col_w - 16, BOX_H, fill, INK, False))
            prims.append(("text", cx, box_y + 15, a, FONT, INK, "middle"))
            prims.append(("text", cx, box_y + 29, b, 10, GREY, "middle"))
            touched = [lanes.index(n) for n in s.reads + s.writes]
            if touched:
                prims.append(("line", cx, box_y + BOX_H, cx, lane0 + max(touched) * LANE, INK))
            for n in s.reads:
                prims.append(("circle", cx, lane0 + lanes.index(n) * LANE, 5, "#ffffff", READ))
            for n in s.writes:
                ly = lane0 + lanes.index(n) * LANE
                if s.kind == "clear":
                    prims += [
                        ("line", cx - 5, ly - 5, cx + 5, ly + 5, CLEAR),
                        ("line", cx - 5, ly + 5, cx + 5, ly - 5, CLEAR),
                    ]
                else:
                    prims.append(("circle", cx, ly, 5, WRITE, WRITE))
        width = max(width, int(x0 + max(1, len(cols)) * col_w + 10))
        y = lane0 + max(0, len(lanes) - 1) * LANE + 30
        if not cols:
            prims.append(("text", 10, y - 10, "(draws nothing)", FONT, GREY, "start"))
    legend_y = y + 6
    x = 10
    for mark, text in (("w", "written"), ("r", "read"), ("c", "cleared")):
        if mark == "w":
            prims.append(("circle", x + 5, legend_y - 4, 5, WRITE, WRITE))
        elif mark == "r":
            prims.append(("circle", x + 5, legend_y - 4, 5, "#ffffff", READ))
        else:
            prims += [
                ("line", x, legend_y - 9, x + 10, legend_y + 1, CLEAR),
                ("line", x, legend_y + 1, x + 10, legend_y - 9, CLEAR),
            ]
        prims.append(("text", x + 16, legend_y, text, 11, INK, "start"))
        x += 16 + int(_text_w(text, 11)) + 20
    return prims, width, legend_y + 12


def _r(v) -> str:
    return f"{v:.1f}".rstrip("0").rstrip(".")


def graph_svg(eff, technique: str | None = None) -> str:
    prims, w, h = layout(graphs(eff, technique))
    out = [
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" '
        'font-family="DejaVu Sans, Verdana, sans-serif">',
        f"<title>{html.escape(os.path.basename(eff.path))}: passes and render targets</title>",
        f'<rect x="0" y="0" width="{w}" height="{h}" fill="#ffffff"/>',
    ]
    for p in prims:
        k = p[0]
        if k == "rect":
            _, x, y, rw, rh, fill, stroke, dashed = p
            dash = ' stroke-dasharray="5,3"' if dashed else ""
            out.append(
                f'<rect x="{_r(x)}" y="{_r(y)}" width="{_r(rw)}" height="{_r(rh)}" rx="4" fill="{fill}" '
                f'stroke="{stroke}"{dash}/>'
            )
        elif k == "line":
            _, x1, y1, x2, y2, c = p
            out.append(f'<line x1="{_r(x1)}" y1="{_r(y1)}" x2="{_r(x2)}" y2="{_r(y2)}" stroke="{c}"/>')
        elif k == "circle":
            _, cx, cy, r, fill, stroke = p
            out.append(
                f'<circle cx="{_r(cx)}" cy="{_r(cy)}" r="{_r(r)}" fill="{fill}" stroke="{stroke}" stroke-width="2"/>'
            )
        else:
            _, x, y, s, size, c, anchor = p
            out.append(
                f'<text x="{_r(x)}" y="{_r(y)}" font-size="{size}" fill="{c}" text-anchor="{anchor}">'
                f"{html.escape(s)}</text>"
            )
    out.append("</svg>")
    return "\n".join(out) + "\n"


def graph_png(eff, path: str, technique: str | None = None) -> None:
    """Draw the picture with Pillow into `path` (PNG, RGB)."""
    from PIL import Image, ImageDraw, ImageFont

    prims, w, h = layout(graphs(eff, technique))
    im = Image.new("RGB", (w, h), "#ffffff")
    d = ImageDraw.Draw(im)
    fonts: dict = {}
    for p in prims:
        k = p[0]
        if k == "rect":
            _, x, y, rw, rh, fill, stroke, dashed = p
            box = (round(x), round(y), round(x + rw), round(y + rh))
            if dashed:
                for x1, y1, x2, y2 in (
                    (box[0], box[1], box[2], box[1]),
                    (box[2], box[1], box[2], box[3]),
                    (box[0], box[3], box[2], box[3]),
                    (box[0], box[1], box[0], box[3]),
                ):
                    n = max(1, int(max(abs(x2 - x1), abs(y2 - y1)) // 8))
                    for t in range(n):
                        a, b = t / n, min(1.0, (t + 0.6) / n)
                        d.line((x1 + (x2 - x1) * a, y1 + (y2 - y1) * a, x1 + (x2 - x1) * b, y1 + (y2 - y1) * b), stroke)
            else:
                d.rounded_rectangle(box, 4, fill=None if fill == "none" else fill, outline=stroke)
        elif k == "line":
            _, x1, y1, x2, y2, c = p
            d.line((x1, y1, x2, y2), fill=c, width=1)
        elif k == "circle":
            _, cx, cy, r, fill, stroke = p
            d.ellipse((cx - r, cy - r, cx + r, cy + r), fill=fill, outline=stroke, width=2)
        else:
            _, x, y, s, size, c, anchor = p
            font = fonts.get(size)
            if font is None:
                font = fonts[size] = ImageFont.load_default(size=size)
            d.text((x, y), s, fill=c, font=font, anchor="ls" if anchor == "start" else "ms")
    im.save(path, format="PNG")
