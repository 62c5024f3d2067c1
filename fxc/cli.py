"""The `fxc` command line.

Takes: argv.  Gives: exit codes (0 clean, 1 diagnostics with errors, 2 usage) and text on
stdout/stderr; never a Python traceback for bad input.

    fxc check FILE... [-D NAME[=V]] [-I DIR]
    fxc info FILE [--json] [-D ..] [-I ..]
    fxc compile FILE [-t glsl330|glsl450] [--technique T] [-o DIR] [--report] [-D ..] [-I ..]
"""
from __future__ import annotations

import argparse
import json
import sys


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument("-D", dest="defines", action="append", default=[], metavar="NAME[=VALUE]",
                   help="define a preprocessor macro")
    p.add_argument("-I", dest="include_dirs", action="append", default=[], metavar="DIR",
                   help="add a folder to the #include search path")
    p.add_argument("--no-caret", action="store_true", help="print diagnostics without the source line and caret")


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


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="fxc", description="HLSL effect (.fx) compiler: check, inspect, compile.")
    sub = ap.add_subparsers(dest="command", metavar="COMMAND")
    c = sub.add_parser("check", help="preprocess, parse and type-check effect files")
    c.add_argument("files", nargs="+", metavar="FILE")
    _common(c)
    i = sub.add_parser("info", help="print the effect model (techniques, passes, parameters, scripts)")
    i.add_argument("file", metavar="FILE")
    i.add_argument("--json", action="store_true", help="machine-readable JSON")
    _common(i)
    k = sub.add_parser("compile", help="compile every pass to GLSL (DIR/<technique>/<pass>.vert|.frag, manifest.json)")
    k.add_argument("file", metavar="FILE")
    k.add_argument("-t", "--target", default="glsl330", metavar="TARGET",
                   help="glsl330 (default) or glsl450; fxc profiles like fx_2_0 mean the default")
    k.add_argument("--technique", default=None, help="only this technique")
    k.add_argument("-o", "--out", default=None, metavar="DIR", help="output folder (default: FILE's name + .glsl)")
    k.add_argument("--report", action="store_true", help="print what dead-code elimination left out")
    _common(k)
    return ap


def _emit(diags, caret: bool) -> None:
    text = diags.render(caret=caret)
    if text:
        print(text, file=sys.stderr)


def cmd_check(args) -> int:
    from .frontend import run_frontend
    status = 0
    for f in args.files:
        r = run_frontend(f, defines=args.defines, include_dirs=args.include_dirs)
        _emit(r.diagnostics, not args.no_caret)
        if r.diagnostics.has_errors:
            status = 1
    return status


def cmd_info(args) -> int:
    from .frontend import run_frontend
    from .info import format_effect
    r = run_frontend(args.file, defines=args.defines, include_dirs=args.include_dirs)
    _emit(r.diagnostics, not args.no_caret)
    if r.effect is None:
        return 1
    if args.json:
        print(json.dumps(r.effect.to_json(), indent=2, sort_keys=False))
    else:
        print(format_effect(r.effect))
    return 1 if r.diagnostics.has_errors else 0


def cmd_compile(args) -> int:
    import os
    from .compile import DEFAULT_TARGET, TARGETS, compile_effect, format_report, write_outputs
    from .frontend import run_frontend
    target = args.target.lower()
    if target.startswith("fx_"):
        target = DEFAULT_TARGET
    if target not in TARGETS:
        print(f"fxc compile: unknown target '{args.target}' (use {', '.join(TARGETS)})", file=sys.stderr)
        return 2
    r = run_frontend(args.file, defines=args.defines, include_dirs=args.include_dirs)
    if r.effect is None or r.diagnostics.has_errors:
        _emit(r.diagnostics, not args.no_caret)
        return 1
    try:
        progs = compile_effect(r.effect, target, args.technique, diagnostics=r.diagnostics)
    except Exception as exc:  # noqa: BLE001 - never a traceback
        if os.environ.get("FXC_DEBUG"):
            raise
        r.diagnostics.error("FX9999", f"internal compiler error: {type(exc).__name__}: {exc}", None)
        progs = {}
    _emit(r.diagnostics, not args.no_caret)
    if r.diagnostics.has_errors:
        return 1
    out = args.out or os.path.splitext(args.file)[0] + ".glsl"
    write_outputs(r.effect, progs, target, out)
    if args.report:
        print(format_report(progs))
    return 0


def main(argv: list[str] | None = None) -> int:
    argv = _normalise_fxc_spellings(list(sys.argv[1:] if argv is None else argv))
    ap = build_parser()
    args = ap.parse_args(argv)
    if args.command is None:
        ap.print_help()
        return 2
    try:
        return {"check": cmd_check, "info": cmd_info, "compile": cmd_compile}[args.command](args)
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:
        return 0


if __name__ == "__main__":
    sys.exit(main())
