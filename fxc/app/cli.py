"""The `fxc` command line.

Takes: argv.  Gives: exit codes (0 clean, 1 diagnostics with errors, 2 usage) and text on
stdout/stderr; never a Python traceback for bad input.

    fxc check FILE... [-D NAME[=V]] [-I DIR] [--root DIR]     (--root and -D/-I: every command)
    fxc info FILE [--json] [-D ..] [-I ..]
    fxc compile FILE [-t glsl330|glsl450|essl300|glsl450vk|spirv|spirv-vk] [--technique T] [-o DIR]
                [--report] [--safe-math] [--no-cache] [-D ..] [-I ..]
    fxc render FILE [--technique T] [--size WxH] [--mesh NAME|PATH.obj] [--input IMAGE]
               [--scene OTHER.fx] [--set NAME=V[,V...]]... [--texture NAME=PATH]...
               [--format rgba8|rgba16f|rgba32f] [-o OUT.png] [--raw OUT.npy] [--frames N] [--reference] [--safe-math]
               [--strict]
    fxc gallery [-o DIR] [--size WxH] [--only EFFECT[:TECHNIQUE]]... [--frames N] [--effects DIR] [--strict]
"""

from __future__ import annotations

import argparse
import os
import sys

TYPE_CHECKING = False  # typing stays off the run-time path (~4.7 ms to import); mypy reads the block
if TYPE_CHECKING:
    from typing import Any


def _terminal_columns() -> int:
    """The terminal's width as `shutil.get_terminal_size()` finds it (COLUMNS, else the
    terminal of stdout, else 80), without importing shutil: argparse's HelpFormatter imports it
    (and with it fnmatch, zlib, bz2, lzma: ~3.0 ms of every cold `fxc compile`, median of 15 fresh
    processes that import it after re, argparse and json) only when it is
    given no width, and every `add_argument` builds a formatter."""
    try:
        columns = int(os.environ["COLUMNS"])
    except (KeyError, ValueError):
        columns = 0
    if columns <= 0:
        try:
            columns = os.get_terminal_size(sys.__stdout__.fileno()).columns  # type: ignore[union-attr]
        except (AttributeError, ValueError, OSError):
            columns = 0
    return columns or 80


class _HelpFormatter(argparse.HelpFormatter):
    """argparse's formatter, given the width it would compute itself (columns - 2)."""

    def __init__(
        self, prog: str, indent_increment: int = 2, max_help_position: int = 24, width: int | None = None
    ) -> None:
        super().__init__(prog, indent_increment, max_help_position, _terminal_columns() - 2 if width is None else width)


class _ArgumentParser(argparse.ArgumentParser):
    """An ArgumentParser with `_HelpFormatter`; `add_subparsers` makes its subparsers of the
    same class, so every parser of the command line gets it."""

    def __init__(self, **kw: Any) -> None:
        kw.setdefault("formatter_class", _HelpFormatter)
        super().__init__(**kw)


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "-D", dest="defines", action="append", default=[], metavar="NAME[=VALUE]", help="define a preprocessor macro"
    )
    p.add_argument(
        "-I",
        dest="include_dirs",
        action="append",
        default=[],
        metavar="DIR",
        help="add a folder to the #include search path",
    )
    p.add_argument("--no-caret", action="store_true", help="print diagnostics without the source line and caret")
    p.add_argument(
        "--max-source-bytes",
        type=int,
        default=16 << 20,
        metavar="N",
        help="refuse more source than N bytes, main file and includes together (default 16 MiB)",
    )
    _root_option(p)


def _root_option(p) -> None:
    p.add_argument(
        "--root",
        default=None,
        metavar="DIR",
        help="confine the effect: #include and texture files only from DIR and the -I folders "
        "(FX1507), for effects you do not trust",
    )


def _normalise_fxc_spellings(argv: list[str]) -> list[str]:
    """Accept fxc.exe spellings: `/D X=1`, `/I dir`, `/DX=1`, `/T fx_2_0`, `/Fo out`."""
    out = []
    for a in argv:
        if a in ("/T", "/Fo"):
            out.append({"/T": "-t", "/Fo": "-o"}[a])
        elif a.startswith("/Fo") and len(a) > 3:
            out += ["-o", a[3:]]
        elif len(a) >= 2 and a[0] == "/" and a[1] in "DI" and not a.startswith("/tmp"):
            out.append("-" + a[1:])
        else:
            out.append(a)
    return out


def build_parser(command: str | None = None) -> argparse.ArgumentParser:
    """The parser of every subcommand; with `command`, only that subcommand's options are added
    (the others still show in `fxc --help`): building all of them is ~9 ms of a short run."""
    ap = _ArgumentParser(prog="fxc", description="HLSL effect (.fx) compiler: check, inspect, compile.")
    sub = ap.add_subparsers(dest="command", metavar="COMMAND")
    c = sub.add_parser("check", help="preprocess, parse and type-check effect files")
    if command in (None, "check"):
        c.add_argument("files", nargs="+", metavar="FILE")
        _common(c)
    i = sub.add_parser("info", help="print the effect model (techniques, passes, parameters, scripts)")
    if command in (None, "info"):
        i.add_argument("file", metavar="FILE")
        i.add_argument("--json", action="store_true", help="machine-readable JSON")
        _common(i)
    k = sub.add_parser(
        "compile",
        help="compile every pass to GLSL (DIR/<technique>/<pass>.vert|.frag, manifest.json) "
        "or SPIR-V (<pass>.vert.spv|.frag.spv + .spvasm)",
    )
    if command in (None, "compile"):
        k.add_argument("file", metavar="FILE")
        k.add_argument(
            "-t",
            "--target",
            default="glsl330",
            metavar="TARGET",
            help="glsl330 (default), glsl450, essl300, glsl450vk, spirv (OpenGL SPIR-V via glslang, "
            "validated with spirv-val) or spirv-vk (Vulkan SPIR-V); fxc profiles like fx_2_0 mean "
            "the default",
        )
        k.add_argument("--technique", default=None, help="only this technique")
        k.add_argument(
            "-o",
            "--out",
            default=None,
            metavar="DIR",
            help="output folder (default: FILE's name + .glsl, or + .spirv / .spirv-vk)",
        )
        k.add_argument("--report", action="store_true", help="print what dead-code elimination left out")
        k.add_argument(
            "--safe-math",
            action="store_true",
            help="guard what HLSL leaves undefined: normalize of a zero vector gives 0, pow(0, 0) gives 1; "
            "frac stays below 1, fmod of a quotient past 2^23 gives 0 (defined results unchanged)",
        )
        k.add_argument(
            "--no-cache",
            action="store_true",
            help="neither read nor write the compile cache ($FXC_CACHE_DIR, else "
            "$XDG_CACHE_HOME/fxc, else ~/.cache/fxc; FXC_NO_CACHE=1 also turns it off)",
        )
        _common(k)
    r = sub.add_parser("render", help="render a technique on ModernGL (headless EGL) into an image")
    if command in (None, "render"):
        r.add_argument("file", metavar="FILE")
        r.add_argument("--technique", default=None, help="technique (default: what STANDARDSGLOBAL selects)")
        r.add_argument("--size", default="512x512", metavar="WxH", help="output size (default 512x512)")
        r.add_argument(
            "--mesh",
            default="sphere",
            metavar="NAME|PATH.obj",
            help="sphere (default), torus, plane, cube, quad, teapot, or an .obj file",
        )
        r.add_argument("--input", default=None, metavar="IMAGE", help="image drawn at ScriptExternal=color")
        r.add_argument(
            "--scene",
            default=None,
            metavar="OTHER.fx",
            help="effect rendered at ScriptExternal=color (on --mesh); OTHER.fx:TECHNIQUE picks one",
        )
        r.add_argument(
            "--set",
            dest="sets",
            action="append",
            default=[],
            metavar="NAME=V[,V...]",
            help="set a parameter (repeatable)",
        )
        r.add_argument(
            "--texture",
            dest="textures",
            action="append",
            default=[],
            metavar="NAME=PATH",
            help="use an image file for a texture parameter (repeatable)",
        )
        r.add_argument(
            "--format",
            default="rgba8",
            choices=["rgba8", "rgba16f", "rgba32f"],
            help="format of the default target (default rgba8)",
        )
        r.add_argument("--rotate", default=None, metavar="YAW[,PITCH]", help="turn the object (degrees)")
        r.add_argument(
            "--backend",
            default="glsl",
            choices=["glsl", "spirv"],
            help="glsl (default) or spirv (SPIR-V through GL_ARB_gl_spirv; needs glslang-tools)",
        )
        r.add_argument("--time", type=float, default=0.0, help="the Time semantic, seconds (default 0)")
        r.add_argument("-o", "--out", default=None, metavar="OUT.png", help="write the image (PNG, RGBA8)")
        r.add_argument("--raw", default=None, metavar="OUT.npy", help="write the float32 (h, w, 4) array")
        r.add_argument("--frames", type=int, default=1, metavar="N", help="render N frames, print the median time")
        r.add_argument(
            "--max-passes",
            type=int,
            default=100_000,
            metavar="N",
            help="refuse a frame of more than N passes, counted from the Script's loops before it runs "
            "(FX4012; default 100000)",
        )
        r.add_argument(
            "--timeout",
            type=float,
            default=None,
            metavar="SECONDS",
            help="stop the render at the first pass boundary after SECONDS and exit 1 (FX4013)",
        )
        r.add_argument(
            "--safe-math",
            action="store_true",
            help="guard what HLSL leaves undefined: normalize of a zero vector gives 0, pow(0, 0) gives 1; "
            "frac stays below 1, fmod of a quotient past 2^23 gives 0 (defined results unchanged)",
        )
        r.add_argument(
            "--strict",
            action="store_true",
            help="a texture that reads the checker placeholder (missing or unreadable file) is an error",
        )
        r.add_argument(
            "--reference",
            action="store_true",
            help="also run the frame on the float64 reference backend and print, per target, max abs "
            "error, RMS error and PSNR of the GL render, and the time of each",
        )
        _common(r)
    g = sub.add_parser(
        "gallery",
        help="render every technique of every shipped effect into a folder (PNGs, contact_sheet.png, index.html)",
    )
    if command in (None, "gallery"):
        g.add_argument("-o", "--out", default="gallery", metavar="DIR", help="output folder (default gallery/)")
        g.add_argument("--size", default="256x256", metavar="WxH", help="image size (default 256x256)")
        g.add_argument(
            "--only",
            action="append",
            default=[],
            metavar="EFFECT[:TECHNIQUE]",
            help="only this effect (file name, .fx optional) or technique (repeatable)",
        )
        g.add_argument(
            "--frames",
            type=int,
            default=3,
            metavar="N",
            help="frames per render; the median frame time is shown (default 3)",
        )
        g.add_argument(
            "--effects", default=None, metavar="DIR", help="folder of .fx files (default: the shipped effects/)"
        )
        g.add_argument("--no-caret", action="store_true", help="print diagnostics without the source line and caret")
        _root_option(g)
        g.add_argument(
            "--strict",
            action="store_true",
            help="a render whose texture reads the checker placeholder fails (else it is labelled)",
        )
    q = sub.add_parser(
        "report",
        help="numerical error against run time of every shipped technique and quality "
        "knob (accuracy.md, accuracy.csv, error_vs_time.png)",
    )
    if command in (None, "report"):
        q.add_argument("-o", "--out", default="accuracy", metavar="DIR", help="output folder (default accuracy/)")
        q.add_argument(
            "--sizes",
            default="256x256,512x512,1920x1080",
            metavar="WxH[,WxH...]",
            help="sizes of the per-technique rows (default 256x256,512x512,1920x1080)",
        )
        q.add_argument("--knob-size", default="512x512", metavar="WxH", help="size of the knob rows (default 512x512)")
        q.add_argument(
            "--only",
            action="append",
            default=[],
            metavar="EFFECT[:TECHNIQUE]",
            help="only this effect or technique (repeatable)",
        )
        q.add_argument("--no-knobs", action="store_true", help="only the per-technique rows")
        q.add_argument("--frames", type=int, default=5, metavar="N", help="timed GL frames per row (default 5)")
        q.add_argument(
            "--effects", default=None, metavar="DIR", help="folder of .fx files (default: the shipped effects/)"
        )
        _root_option(q)
    return ap


def _emit(diags, caret: bool) -> None:
    text = diags.render(caret=caret)
    if text:
        print(text, file=sys.stderr)


def cmd_check(args) -> int:
    from ..effect.load import run_frontend

    status = 0
    for f in args.files:
        r = run_frontend(
            f,
            defines=args.defines,
            include_dirs=args.include_dirs,
            root=args.root,
            max_source_bytes=args.max_source_bytes,
        )
        _emit(r.diagnostics, not args.no_caret)
        if r.diagnostics.has_errors:
            status = 1
    return status


def cmd_info(args) -> int:
    from ..effect.load import run_frontend
    from .info import format_effect

    r = run_frontend(
        args.file,
        defines=args.defines,
        include_dirs=args.include_dirs,
        root=args.root,
        max_source_bytes=args.max_source_bytes,
    )
    _emit(r.diagnostics, not args.no_caret)
    if r.effect is None:
        return 1
    if args.json:
        import json

        print(json.dumps(r.effect.to_json(), indent=2, sort_keys=False))
    else:
        print(format_effect(r.effect))
    return 1 if r.diagnostics.has_errors else 0


_GLSL_TARGETS = ("glsl330", "glsl450", "essl300", "glsl450vk")  # = fxc.back.glsl.TARGETS
_SPIRV_TARGETS = ("spirv", "spirv-vk")


def _tools_fingerprint() -> tuple:
    """What the SPIR-V outputs also depend on: the glslang / spirv-val / spirv-dis found."""
    import os
    import shutil

    out = []
    for name in ("glslangValidator", "glslang", "spirv-val", "spirv-dis"):
        p = shutil.which(name)
        try:
            st = os.stat(p) if p else None
        except OSError:
            st = None
        out.append((name, p, st and st.st_size, st and st.st_mtime_ns))
    return tuple(out)


def _compile_cache_key(args, target: str) -> str:
    from . import cache

    opts: tuple = (
        target,
        args.technique,
        tuple(args.defines),
        tuple(args.include_dirs),
        bool(args.report),
        bool(args.no_caret),
        _tools_fingerprint() if target in _SPIRV_TARGETS else None,
    )
    if getattr(args, "safe_math", False):  # appended only when on: the default keys stay as they were
        opts += ("safe_math",)
    if args.max_source_bytes != 16 << 20:  # a larger cap may admit what the default refused
        opts += (("max_source_bytes", args.max_source_bytes),)
    if args.root is not None:  # what may be included depends on it (realpath: a moved symlink)
        import os

        opts += (("root", os.path.realpath(args.root)),)
    return cache.key(args.file, opts)


def _compile_target(args) -> str:
    target = args.target.lower()
    return "glsl330" if target.startswith("fx_") else target


def _compile_out(args, target: str) -> str:
    import os

    return args.out or os.path.splitext(args.file)[0] + ("." + target if target in _SPIRV_TARGETS else ".glsl")


def _compile_from_cache(args):
    """0 after replaying a cached identical compile (outputs written, messages printed), or
    None when there is no usable entry (cache off, unwritable, miss, changed sources)."""
    target = _compile_target(args)
    if args.no_cache or (target not in _GLSL_TARGETS and target not in _SPIRV_TARGETS):
        return None
    from . import cache

    cdir = cache.cache_dir()
    if cdir is None:
        return None
    hit = cache.lookup(cdir, _compile_cache_key(args, target), _compile_out(args, target))
    if hit is None:
        return None
    if not cache.write_files(_compile_out(args, target), hit["outputs"]):
        return None
    if hit["stderr"]:
        print(hit["stderr"], file=sys.stderr)
    if hit["stdout"] is not None:
        print(hit["stdout"])
    return 0


def cmd_compile(args) -> int:

    target = _compile_target(args)
    spirv = target in _SPIRV_TARGETS
    out = _compile_out(args, target)
    cdir = ckey = None
    if not args.no_cache and (target in _GLSL_TARGETS or spirv):
        rc = _compile_from_cache(args)
        if rc is not None:
            return rc
        from . import cache

        cdir = cache.cache_dir()
        ckey = _compile_cache_key(args, target) if cdir is not None else None
    from ..effect.load import run_frontend
    from .compile import (
        SPIRV_TARGETS,
        TARGETS,
        compile_effect,
        format_report,
        render_outputs,
        render_spirv_outputs,
        write_files,
    )

    if target not in TARGETS and target not in SPIRV_TARGETS:
        print(
            f"fxc compile: unknown target '{args.target}' (use {', '.join((*TARGETS, *SPIRV_TARGETS))})",
            file=sys.stderr,
        )
        return 2
    if spirv:  # before the front end: no glslang is the one thing to say
        from ..back.spirv import MISSING_GLSLANG, glslang_path

        if glslang_path() is None:
            print(f"fxc: error FX3006: {MISSING_GLSLANG}", file=sys.stderr)
            return 1
    r = run_frontend(
        args.file,
        defines=args.defines,
        include_dirs=args.include_dirs,
        root=args.root,
        max_source_bytes=args.max_source_bytes,
    )
    if r.effect is None or r.diagnostics.has_errors:
        _emit(r.diagnostics, not args.no_caret)
        return 1
    try:
        if spirv:
            from ..back.spirv import compile_effect_spirv

            progs = compile_effect_spirv(
                r.effect, SPIRV_TARGETS[target], args.technique, diagnostics=r.diagnostics, safe_math=args.safe_math
            )
        else:
            progs = compile_effect(
                r.effect, target, args.technique, diagnostics=r.diagnostics, safe_math=args.safe_math
            )
    except Exception as exc:  # noqa: BLE001 - never a traceback
        r.diagnostics.internal_error(exc)
        progs = {}
    files = None
    if not r.diagnostics.has_errors:
        if spirv:
            from ..back.spirv import SpirvError

            try:
                files = render_spirv_outputs(r.effect, progs, target)
            except SpirvError as exc:  # spirv-dis missing or refusing a module: nothing written
                r.diagnostics.error(exc.code, exc.message, None)
        else:
            files = render_outputs(r.effect, progs, target)
    err_text = r.diagnostics.render(caret=not args.no_caret)
    if err_text:
        print(err_text, file=sys.stderr)
    if r.diagnostics.has_errors:
        return 1
    assert files is not None  # written unless there were errors
    write_files(out, files)
    out_text = format_report({k: getattr(p, "glsl", p) for k, p in progs.items()}) if args.report else None
    if out_text is not None:
        print(out_text)
    if ckey is not None:
        from . import cache

        cache.store(cdir, ckey, cache.dependencies(r.unit), files, out_text, err_text)
    return 0


def _parse_size(text: str) -> tuple[int, int] | None:
    parts = text.lower().replace("*", "x").split("x")
    if len(parts) != 2 or not all(p.strip().isdigit() for p in parts):
        return None
    return int(parts[0]), int(parts[1])


def cmd_render(args) -> int:
    import os

    from ..diagnostics import FxError

    size = _parse_size(args.size)
    if size is None:
        print(f"fxc render: bad --size '{args.size}' (expected WxH, e.g. 640x480)", file=sys.stderr)
        return 2
    params, textures = {}, {}
    for item in args.sets:
        name, eq, value = item.partition("=")
        if not eq or not name.strip():
            print(f"fxc render: bad --set '{item}' (expected NAME=V[,V...])", file=sys.stderr)
            return 2
        try:
            params[name.strip()] = [float(v) for v in value.split(",")] if value.strip() else []
        except ValueError:
            print(f"fxc render: --set {name}: '{value}' is not a number list", file=sys.stderr)
            return 2
    for item in args.textures:
        name, eq, path = item.partition("=")
        if not eq:
            print(f"fxc render: bad --texture '{item}' (expected NAME=PATH)", file=sys.stderr)
            return 2
        textures[name.strip()] = path
    from ..effect.load import run_frontend

    r = run_frontend(
        args.file,
        defines=args.defines,
        include_dirs=args.include_dirs,
        root=args.root,
        max_source_bytes=args.max_source_bytes,
    )
    if r.effect is None or r.diagnostics.has_errors:
        _emit(r.diagnostics, not args.no_caret)
        return 1
    _emit(r.diagnostics, not args.no_caret)
    try:
        import math

        from ..runtime.runtime import Runtime
        from ..runtime.scene import Scene

        scene = Scene()
        if args.rotate:
            try:
                ang = [math.radians(float(v)) for v in args.rotate.split(",")]
            except ValueError:
                print(f"fxc render: bad --rotate '{args.rotate}'", file=sys.stderr)
                return 2
            scene.rotate(*ang[:3])
        scene.time = args.time
        inp = args.input
        with Runtime(
            size=size,
            format=args.format,
            backend=args.backend,
            safe_math=args.safe_math,
            max_passes_per_frame=args.max_passes,
        ) as rt:
            if args.scene:
                spath, _, stech = args.scene.partition(":") if not os.path.exists(args.scene) else (args.scene, "", "")
                sr = run_frontend(
                    spath,
                    defines=args.defines,
                    include_dirs=args.include_dirs,
                    root=args.root,
                    max_source_bytes=args.max_source_bytes,
                )
                _emit(sr.diagnostics, not args.no_caret)
                if sr.effect is None or sr.diagnostics.has_errors:
                    return 1
                inp = (sr.effect, stech or None)
            frame = rt.render(
                r.effect,
                args.technique,
                params=params,
                textures=textures,
                scene=scene,
                mesh=args.mesh,
                input=inp,
                frames=args.frames,
                reference=args.reference,
                strict=args.strict,
                timeout=args.timeout,
            )
            for d in frame.diagnostics:
                print(d.render(caret=not args.no_caret), file=sys.stderr)
            for path in (args.out, args.raw):  # the folder of an output path the user gave
                if path and os.path.dirname(path):
                    os.makedirs(os.path.dirname(path), exist_ok=True)
            if args.out:
                from ..runtime.images import ImageError

                try:
                    frame.save(args.out)
                except ImageError as exc:
                    print(f"fxc: error FX4010: cannot write {args.out}: {exc}", file=sys.stderr)
                    return 1
            if args.raw:
                import numpy as np

                np.save(args.raw, np.asarray(frame, np.float32))
            if frame.reference is not None:
                print(frame.reference.table())
            written = ", ".join(x for x in (args.out, args.raw) if x) or "nothing written (give -o / --raw)"
            print(
                f"{os.path.basename(args.file)}: technique {frame.technique}, {size[0]}x{size[1]} {args.format}, "
                f"{args.backend}, "
                f"median frame {frame.median_time * 1000:.2f} ms over {len(frame.times)} frame(s); {written}"
            )
    except FxError as exc:
        for d in exc.diagnostics:
            print(d.render(caret=not args.no_caret), file=sys.stderr)
        return 1
    except Exception as exc:  # noqa: BLE001 - never a traceback
        if os.environ.get("FXC_DEBUG"):
            raise
        print(
            f"fxc: error FX9999: internal error in the runtime: {type(exc).__name__}: {exc} "
            "(FXC_DEBUG=1 shows the traceback)",
            file=sys.stderr,
        )
        return 1
    return 0


def cmd_gallery(args) -> int:
    size = _parse_size(args.size)
    if size is None or min(size) < 1:
        print(f"fxc gallery: bad --size '{args.size}' (expected WxH, e.g. 256x256)", file=sys.stderr)
        return 2
    if args.frames < 1:
        print(f"fxc gallery: --frames must be at least 1 (got {args.frames})", file=sys.stderr)
        return 2
    from .gallery import run_gallery

    return run_gallery(
        args.out,
        size,
        args.only,
        args.frames,
        args.effects,
        caret=not args.no_caret,
        root=args.root,
        strict=args.strict,
    )


def cmd_report(args) -> int:
    sizes = [_parse_size(x) for x in args.sizes.split(",") if x.strip()]
    ks = _parse_size(args.knob_size)
    if not sizes or any(x is None or min(x) < 1 for x in sizes) or ks is None or min(ks) < 1:
        print(
            f"fxc report: bad --sizes '{args.sizes}' / --knob-size '{args.knob_size}' (expected WxH)", file=sys.stderr
        )
        return 2
    if args.frames < 1:
        print(f"fxc report: --frames must be at least 1 (got {args.frames})", file=sys.stderr)
        return 2
    from .report import main as report_main

    cmd = "fxc report" + (f" -o {args.out}" if args.out != "accuracy" else "")
    return report_main(
        args.out, args.effects, sizes, ks, args.only, not args.no_knobs, args.frames, command=cmd, root=args.root
    )


def main(argv: list[str] | None = None) -> int:
    argv = _normalise_fxc_spellings(list(sys.argv[1:] if argv is None else argv))
    ap = build_parser(argv[0] if argv and not argv[0].startswith("-") else None)
    args = ap.parse_args(argv)
    if args.command is None:
        ap.print_help()
        return 2
    try:
        return {
            "check": cmd_check,
            "info": cmd_info,
            "compile": cmd_compile,
            "render": cmd_render,
            "gallery": cmd_gallery,
            "report": cmd_report,
        }[args.command](args)
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:
        return 0


def run() -> None:
    """The `fxc` command (the console script and `python -m fxc`): `main()`, then exit with its code.

    A one-shot `fxc compile` makes no garbage cycles worth collecting: it runs with the cyclic
    GC off (the ~15 collections its imports and compile would trigger cost ~7 ms) and freezes
    the heap before the exit, so the interpreter's teardown does not traverse it again (~15 ms;
    refcounts still free everything and atexit handlers, profilers and tracers run as usual).
    Other commands (render, gallery, report) keep the GC."""
    import gc

    compiling = sys.argv[1:2] == ["compile"]
    if compiling:
        gc.disable()
    rc = main()
    if compiling:
        gc.freeze()
    sys.exit(rc)


if __name__ == "__main__":
    run()
