"""SAS `Script` annotations: parsing and checking.

Takes: the text of one FX Composer / DXSAS 0.86+ `Script` string (the STANDARDSGLOBAL
parameter's, a technique's or a pass's; adjacent string literals already joined), where it
stands (`"global"`, `"technique"` or `"pass"`), a `Diagnostics` collector and a `locate`
callback that turns a character offset into the string's text into a `Location` or `Span`.
Gives: a flat list of `ScriptCommand`s in order (also after mistakes), FX2001/FX2002 warnings
for what is malformed, and `check_references`, which warns FX2003 for commands that name a
pass, technique, render target or parameter the effect does not have.

Every Script diagnostic is a **warning**: Microsoft's fxc never reads Script strings, so a file
it compiles must check clean.  A malformed command keeps the reason in `problem`; the runtime
skips such a command with a located FX4008 warning (fxc/runtime/runtime.py) instead of guessing.

Syntax handled (DESIGN.md section 3, "Script strings"):

* commands are `Name[index]=value`, separated by `;`; the last `;` may be missing; whitespace
  and newlines around names, `=` and values do not matter; empty commands (`;;`) are skipped;
* names match case-insensitively and come back in canonical spelling (`RenderColorTarget`);
* the index is trailing digits (`RenderColorTarget3`) or brackets (`RenderColorTarget[3]`);
  a bare `RenderColorTarget` is index 0; commands that take no index have `index=None`;
* an empty value is meaningful: `RenderColorTarget0=;` means "back to the default target";
* a name-valued command (`Technique`, `RenderColorTarget`, `RenderDepthStencilTarget`, `Pass`)
  may take a conditional `sel?a:b[:c...]`; `options` is the split `(sel, a, b, ...)`.  For
  `Technique=Technique?A:B` the selector `Technique` means "the first of A, B that is valid";
  any other selector names a parameter whose value picks a choice;
* `Clear=Color|Depth` stays a string in `value`; `options` holds the canonical flags:
  `Color` (every bound colour target, as D3D9's Clear), `Color0`..`Color3` (that slot only),
  `Depth` (also written `Depth0`, the one depth target) and `Stencil` (`Stencil0`);
* `ScriptExternal=` takes any value (`color`, `Scene`, empty ...): they all mean the same, as
  in FX Composer, whose executor never looks at the value.

Commands known but not executed (`RenderPort`, `Hint`, `ScriptSignature`) are returned with
`ignored=True` and produce no diagnostic here (the effect layer may note FX2004).  Unknown
commands produce FX2001 and are returned with their name as written and `ignored=True`.

Records: the 2 record classes here are fxc.records classes, their `__slots__` and
`__init__` written in place by tools/build_nodes.py (why not dataclasses: fxc/records.py).
"""

from __future__ import annotations

import re
from collections.abc import Callable, Collection, Iterable, Sequence

from ..records import FrozenRecord
from ..source import Location

__all__ = ["ScriptCommand", "CommandSpec", "COMMANDS", "WHERES", "parse_script", "check_references"]

WHERES = ("global", "technique", "pass")


class ScriptCommand(FrozenRecord):
    # name: canonical spelling, e.g. "RenderColorTarget"; as written when unknown
    # index: 0 for RenderColorTarget0 (and bare RenderColorTarget), else None
    # value: raw value text, stripped; "" for empty
    # span: what `locate` returned for the command start (Location, Span or None)
    # conditional `sel?a:b` -> ("sel", "a", "b"); Clear=Color|Depth -> ("Color", "Depth")
    # ignored: accepted but not executed (RenderPort, Hint, ...) or unknown
    # value_span: `locate` of the value start
    # why the command cannot run as written (the FX2001/FX2002 message), else None
    # record frozen: name: str, index: int | None, value: str, span: object, options: tuple[str, ...] = (),
    #   ignored: bool = False, nocmp value_span: object = None, nocmp problem: str | None = None
    # fmt: off
    __slots__ = ('name', 'index', 'value', 'span', 'options', 'ignored', 'value_span', 'problem')
    _nocmp: tuple[str, ...] = ('value_span', 'problem')

    def __init__(self, name: str, index: int | None, value: str, span: object, options: tuple[str, ...] = (),
        ignored: bool = False, value_span: object = None, problem: str | None = None) -> None:
        (self.name, self.index, self.value, self.span, self.options, self.ignored, self.value_span,
            self.problem) = (name, index, value, span, options, ignored, value_span, problem)
    # fmt: on
    # end record

    @property
    def is_conditional(self) -> bool:
        return "?" in self.value

    @property
    def selector(self) -> str | None:
        """`sel` of a conditional `sel?a:b`, else None."""
        return self.options[0] if self.is_conditional and self.options else None

    @property
    def choices(self) -> tuple[str, ...]:
        """The candidates of a conditional (`a`, `b`, ...), or `(value,)` for a plain value."""
        if self.is_conditional:
            return self.options[1:]
        return (self.value,)


class CommandSpec(FrozenRecord):
    # value kinds: "technique", "target" (name or empty), "pass", "param" (parameter name),
    # "count" (parameter name or integer literal), "empty", "enum", "flags" (enum joined
    # with |), "external" (any text: ScriptExternal), "any" (free text, ignored commands)
    # index_range: allowed indices; None: takes no index
    # values: canonical spellings for enum/flags ("" allowed if listed)
    # record frozen: name: str, where: frozenset[str], kind: str, index_range: tuple[int, int] | None = None,
    #   values: tuple[str, ...] = (), ignored: bool = False
    # fmt: off
    __slots__ = ('name', 'where', 'kind', 'index_range', 'values', 'ignored')

    def __init__(self, name: str, where: frozenset[str], kind: str, index_range: tuple[int, int] | None = None,
        values: tuple[str, ...] = (), ignored: bool = False) -> None:
        (self.name, self.where, self.kind, self.index_range, self.values, self.ignored) = (name, where, kind,
            index_range, values, ignored)
    # fmt: on
    # end record

    @property
    def conditional_ok(self) -> bool:
        return self.kind in ("technique", "target", "pass")


_TP = frozenset({"technique", "pass"})
_FLAG_ALIASES = {"depth0": "Depth", "stencil0": "Stencil"}  # one depth-stencil target: index 0 only
_ALL = frozenset(WHERES)

COMMANDS: dict[str, CommandSpec] = {
    s.name.lower(): s
    for s in (
        CommandSpec("Technique", frozenset({"global"}), "technique"),
        CommandSpec("RenderColorTarget", _TP, "target", index_range=(0, 3)),
        CommandSpec("RenderDepthStencilTarget", _TP, "target"),
        CommandSpec("ClearSetColor", _TP, "param"),
        CommandSpec("ClearSetDepth", _TP, "param"),
        CommandSpec("ClearSetStencil", _TP, "param"),
        CommandSpec(
            "Clear", _TP, "flags", values=("Color", "Color0", "Color1", "Color2", "Color3", "Depth", "Stencil")
        ),
        CommandSpec("ScriptExternal", _TP, "external"),
        CommandSpec("Pass", frozenset({"technique"}), "pass"),
        CommandSpec("Draw", frozenset({"pass"}), "enum", values=("Buffer", "Geometry", "Scene")),
        CommandSpec("LoopByCount", _TP, "count"),
        CommandSpec("LoopEnd", _TP, "empty"),
        CommandSpec("LoopGetIndex", _TP, "param"),
        CommandSpec("LoopGetCount", _TP, "param"),
        CommandSpec("RenderPort", _TP, "any", ignored=True),
        CommandSpec("Hint", _ALL, "any", ignored=True),
        CommandSpec("ScriptSignature", _ALL, "any", ignored=True),
    )
}

_IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")
_INT = re.compile(r"[0-9]+\Z")
_NAME_DIGITS = re.compile(r"([A-Za-z_]+?)([0-9]*)\Z")
_NAME_BRACKET = re.compile(r"([A-Za-z_]+)\s*\[([^\]]*)\]\Z")


def _where_text(where: Iterable[str]) -> str:
    return ", ".join(w for w in WHERES if w in where)


class _Parser:
    def __init__(self, text: str, where: str, diagnostics, locate: Callable):
        self.text = text
        self.where = where
        self.diag = diagnostics
        self.locate = locate
        self.problem: str | None = None  # of the command being parsed

    def at(self, offset: int):
        return self.locate(offset)

    def error(self, code: str, message: str, place, length: int = 1) -> None:
        """A malformed command: a warning (fxc.exe never reads Scripts), and the first reason
        is kept as the command's `problem`."""
        if self.problem is None:
            self.problem = message
        if self.diag is None:
            return
        ln = length if isinstance(place, Location) else None
        self.diag.warning(code, message, place, length=ln)

    # -- one command ------------------------------------------------------------------------
    def command(self, start: int, end: int) -> ScriptCommand | None:
        raw = self.text[start:end]
        lead = len(raw) - len(raw.lstrip())
        body = raw.strip()
        if not body:
            return None
        self.problem = None
        cstart = start + lead
        span = self.at(cstart)
        eq = body.find("=")
        name_text = (body.split()[0] if eq < 0 else body[:eq]).strip()
        if eq < 0:
            value, vstart = "", cstart + len(body)
        else:
            after = body[eq + 1 :]
            value = after.strip()
            vstart = cstart + eq + 1 + (len(after) - len(after.lstrip()))
        value_span = self.at(vstart) if eq >= 0 else span

        spec, index, index_error = self._resolve_name(name_text)
        if spec is None:
            shown = name_text or body
            self.error("FX2001", f"unknown SAS Script command '{shown}'", span, len(shown))
            return ScriptCommand(shown, None, value, span, (), True, value_span, self.problem)
        if eq < 0:
            self.error("FX2002", f"expected '=' in Script command '{spec.name}'", span, len(name_text))
            return ScriptCommand(spec.name, index, "", span, (), spec.ignored, value_span, self.problem)
        if index_error:
            self.error("FX2002", index_error, span, len(name_text))
        if self.where not in spec.where:
            self.error(
                "FX2002",
                f"Script command '{spec.name}' is not allowed in a {self.where} Script "
                f"(allowed in: {_where_text(spec.where)})",
                span,
                len(name_text),
            )
        options = self._check_value(spec, value, value_span)
        return ScriptCommand(spec.name, index, value, span, options, spec.ignored, value_span, self.problem)

    def _resolve_name(self, name: str):
        """-> (spec or None, index, error message or None)."""
        m = _NAME_BRACKET.match(name)
        if m:
            base, idx_text = m.group(1), m.group(2).strip()
        else:
            m = _NAME_DIGITS.match(name)
            if not m:
                return None, None, None
            base, idx_text = m.group(1), m.group(2)
            if not idx_text and name.lower() not in COMMANDS:
                return None, None, None
        spec = COMMANDS.get(base.lower())
        if spec is None:
            return None, None, None
        if spec.index_range is None:
            if idx_text or "[" in name:
                return spec, None, f"Script command '{spec.name}' takes no index"
            return spec, None, None
        lo, hi = spec.index_range
        if not idx_text and "[" not in name:
            return spec, lo, None
        if not _INT.match(idx_text):
            return spec, lo, f"bad index '{idx_text}' in Script command '{spec.name}'"
        index = int(idx_text)
        if not lo <= index <= hi:
            return spec, index, (f"index {index} of Script command '{spec.name}' is out of range {lo}..{hi}")
        return spec, index, None

    def _check_value(self, spec: CommandSpec, value: str, vspan) -> tuple[str, ...]:
        kind = spec.kind
        name = spec.name
        if kind in ("any", "external"):
            return ()
        if "?" in value:
            if not spec.conditional_ok:
                self.error("FX2002", f"Script command '{name}' takes no conditional value '{value}'", vspan, len(value))
                return ()
            return self._conditional(spec, value, vspan)
        if kind == "empty":
            if value:
                self.error("FX2002", f"Script command '{name}' takes an empty value, not '{value}'", vspan, len(value))
            return ()
        if kind in ("technique", "pass"):
            if not value:
                self.error("FX2002", f"Script command '{name}' needs a {kind} name", vspan)
            elif not _IDENT.match(value):
                self.error("FX2002", f"bad {kind} name '{value}' in Script command '{name}'", vspan, len(value))
            return ()
        if kind == "target":
            if value and not _IDENT.match(value):
                self.error("FX2002", f"bad texture name '{value}' in Script command '{name}'", vspan, len(value))
            return ()
        if kind in ("param", "count"):
            if not value:
                what = "a parameter name" + (" or a count" if kind == "count" else "")
                self.error("FX2002", f"Script command '{name}' needs {what}", vspan)
            elif not (_IDENT.match(value) or (kind == "count" and _INT.match(value))):
                what = "parameter name" + (" or count" if kind == "count" else "")
                self.error("FX2002", f"bad {what} '{value}' in Script command '{name}'", vspan, len(value))
            return ()
        if kind == "enum":
            canon = {v.lower(): v for v in spec.values}
            if value.lower() not in canon:
                self._bad_enum(spec, value, vspan)
            return ()
        if kind == "flags":
            parts = [p.strip() for p in value.split("|")]
            canon = {v.lower(): v for v in spec.values}
            canon.update(_FLAG_ALIASES)
            out = []
            for p in parts:
                if p.lower() in canon:
                    if canon[p.lower()] not in out:
                        out.append(canon[p.lower()])
                else:
                    self._bad_enum(spec, p if len(parts) > 1 else value, vspan)
                    return tuple(out)
            return tuple(out)
        raise AssertionError(kind)  # pragma: no cover

    def _bad_enum(self, spec: CommandSpec, value: str, vspan) -> None:
        allowed = ", ".join(repr(v) if v else "empty" for v in spec.values)
        shown = f"'{value}'" if value else "an empty value"
        self.error(
            "FX2002",
            f"bad value {shown} for Script command '{spec.name}' (allowed: {allowed})",
            vspan,
            max(1, len(value)),
        )

    def _conditional(self, spec: CommandSpec, value: str, vspan) -> tuple[str, ...]:
        sel, _, rest = value.partition("?")
        parts = (sel.strip(),) + tuple(p.strip() for p in rest.split(":"))
        choices = parts[1:]
        bad = None
        if not _IDENT.match(parts[0]):
            bad = "the selector must be a name"
        elif "?" in rest:
            bad = "only one '?' is allowed"
        elif not any(choices):
            bad = "it has no choices"
        else:
            for c in choices:
                if c == "" and spec.kind != "target":
                    bad = "a choice is empty"
                    break
                if c and not _IDENT.match(c):
                    bad = f"choice '{c}' is not a name"
                    break
        if bad:
            self.error(
                "FX2002", f"bad conditional value '{value}' in Script command '{spec.name}': {bad}", vspan, len(value)
            )
        return parts

    # -- the whole string -------------------------------------------------------------------
    def run(self) -> list[ScriptCommand]:
        commands: list[ScriptCommand] = []
        pos = 0
        n = len(self.text)
        while pos <= n:
            semi = self.text.find(";", pos)
            end = n if semi < 0 else semi
            cmd = self.command(pos, end)
            if cmd is not None:
                commands.append(cmd)
            if semi < 0:
                break
            pos = semi + 1
        self._check_loops(commands)
        return commands

    def _check_loops(self, commands: list[ScriptCommand]) -> None:
        """Unbalanced loop commands are warnings; each keeps its reason as `problem` (the
        runtime then skips it: a LoopByCount without its LoopEnd runs what follows once)."""

        def bad(k: int, message: str) -> None:
            c = commands[k]
            self.problem = None
            self.error("FX2002", message, c.span, len(c.name))
            commands[k] = _with_problem(c, c.problem or self.problem or message)

        open_loops: list[int] = []
        for k, c in enumerate(commands):
            if c.ignored:
                continue
            if c.name == "LoopByCount":
                open_loops.append(k)
            elif c.name == "LoopEnd":
                if open_loops:
                    open_loops.pop()
                else:
                    bad(k, "'LoopEnd' without a matching 'LoopByCount'")
            elif c.name in ("LoopGetIndex", "LoopGetCount") and not open_loops:
                bad(k, f"'{c.name}' outside a 'LoopByCount' loop")
        for k in open_loops:
            bad(k, "'LoopByCount' without a matching 'LoopEnd'")


def _with_problem(c: ScriptCommand, problem: str) -> ScriptCommand:
    return ScriptCommand(c.name, c.index, c.value, c.span, c.options, c.ignored, c.value_span, problem)


def parse_script(
    text: str, where: str, diagnostics, locate: Callable[[int], object] = lambda offset_in_text: None
) -> list[ScriptCommand]:
    """Split one Script string into commands, validating each for `where` ("global",
    "technique" or "pass").  Warnings go to `diagnostics` (may be None: then nothing is
    reported) at `locate(offset)`; every command is returned, also after mistakes (with
    `problem` set)."""
    if where not in WHERES:
        raise ValueError(f"where must be one of {WHERES}, not {where!r}")
    return _Parser(text, where, diagnostics, locate).run()


def check_references(
    commands: Iterable[ScriptCommand],
    diagnostics,
    *,
    parameters: Collection[str] = frozenset(),
    textures: Collection[str] = frozenset(),
    render_targets: Collection[str] = frozenset(),
    depth_targets: Collection[str] = frozenset(),
    passes: Sequence[str] = (),
    techniques: Sequence[str] = (),
    all_choices: bool = False,
) -> None:
    """Warn FX2003 for commands naming something the effect lacks.  Names are HLSL
    identifiers and match case-sensitively.  `textures` is every texture (used to say "is a
    texture but not a render target"); `render_targets` the RENDERCOLORTARGET ones,
    `depth_targets` the RENDERDEPTHSTENCILTARGET ones; `passes` the passes of the technique
    whose Script this is.

    Conditionals: every choice of a parameter-selected `sel?a:b` must exist.  The global
    `Technique=Technique?A:B` means "the first of A, B that exists and validates", and
    FX Composer style effects keep e.g. a technique10 behind `#if DIRECT3D_VERSION >= 0xa00`,
    so by default only "none of the choices exists" is reported; `all_choices=True` demands
    every choice.  Warnings, not errors: fxc.exe compiles such a file (it never reads Scripts),
    and the runtime skips what cannot run with a located warning of its own."""

    def err(cmd: ScriptCommand, message: str) -> None:
        place = cmd.value_span if cmd.value_span is not None else cmd.span
        ln = len(cmd.value) if isinstance(place, Location) and cmd.value else None
        diagnostics.warning("FX2003", message, place, length=ln)

    def need_param(cmd: ScriptCommand, name: str, role: str = "parameter") -> None:
        if name not in parameters:
            err(cmd, f"Script command '{cmd.name}' names no {role} '{name}'")

    for cmd in commands:
        if cmd.ignored or cmd.problem:
            continue
        choices = cmd.choices
        if cmd.is_conditional:
            sel = cmd.selector
            if sel is None:
                continue
            if not (cmd.name == "Technique" and sel.lower() == "technique"):
                need_param(cmd, sel, "selector parameter")
        if cmd.name == "Technique":
            missing = [t for t in choices if t and t not in techniques]
            first_valid = cmd.is_conditional and (cmd.selector or "").lower() == "technique"
            if first_valid and not all_choices:
                if missing and len(missing) == len([t for t in choices if t]):
                    listed = ", ".join(f"'{t}'" for t in missing)
                    err(cmd, f"Script command 'Technique' names no existing technique (none of {listed})")
                continue
            for t in missing:
                err(cmd, f"Script command 'Technique' names no technique '{t}'")
        elif cmd.name == "Pass":
            for p in choices:
                if p and p not in passes:
                    err(cmd, f"Script command 'Pass' names no pass '{p}' of this technique")
        elif cmd.name in ("RenderColorTarget", "RenderDepthStencilTarget"):
            color = cmd.name == "RenderColorTarget"
            wanted = render_targets if color else depth_targets
            semantic = "RENDERCOLORTARGET" if color else "RENDERDEPTHSTENCILTARGET"
            for t in choices:
                if not t or t in wanted:
                    continue
                if t in textures or t in render_targets or t in depth_targets:
                    err(cmd, f"texture '{t}' in Script command '{cmd.name}' is not a {semantic} texture")
                else:
                    err(cmd, f"Script command '{cmd.name}' names no texture '{t}'")
        elif cmd.name in ("ClearSetColor", "ClearSetDepth", "ClearSetStencil", "LoopGetIndex", "LoopGetCount"):
            if cmd.value and _IDENT.match(cmd.value):
                need_param(cmd, cmd.value)
        elif cmd.name == "LoopByCount":
            if cmd.value and _IDENT.match(cmd.value):
                need_param(cmd, cmd.value)
