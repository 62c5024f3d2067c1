"""The Script compiler: FX Composer SAS Script commands -> one operation per command.

Takes: a Script's command list (`fxc.effect.sas.ScriptCommand`s of a technique, a pass or
STANDARDSGLOBAL, as the effect model parsed and checked them).  Gives: `compile_command`, one
operation per command, called by the executor (fxc/runtime/execute.py) as
`op(run, ps, loops, i)`; `command_text`, the command as a warning quotes it; `pick`, the choice
of a conditional command.  The operations call only the execution's methods (targets, clears,
passes, draws, loop values, `skip` for the FX4008 warning): this module knows no GL.
"""

from __future__ import annotations

import numpy as np

from .errors import runtime_error

MAX_LOOP_ITERATIONS = 4096  # per LoopByCount; larger counts from parameters are refused (FX4008)


# A Script is compiled once per effect into one operation per command, called as
# `op(run, ps, loops, i)` (the execution, the pass whose Script it is, the loop stack, the
# command's index); it returns the index of the next command, or None for the one after.
#
# A command that cannot execute -- malformed (its `problem`, warned at check time), or naming a
# parameter, target or pass the effect lacks -- is skipped with a located FX4008 warning at the
# command, once per render (`Execution.skip`), never guessed at: Microsoft's fxc compiles such
# files (it never reads Scripts), so they must run, and never to a silently wrong image.
def compile_command(commands, k):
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
                raise runtime_error(
                    "FX4008", f"LoopByCount={value} asks for {count} iterations (at most {MAX_LOOP_ITERATIONS})"
                )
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


def command_text(c) -> str:
    """A command as the warning quotes it: `Clear=Color1`, `RenderColorTarget0=Blur`."""
    return f"{c.name}{'' if c.index is None else c.index}={c.value}"


def pick(c, sel, warn) -> str:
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
