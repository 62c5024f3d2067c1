"""The `fxc` command line.

Takes: argv.  Gives: exit codes (0 clean, 1 diagnostics with errors, 2 usage) and text on
stdout/stderr; never a Python traceback for bad input.

    fxc check FILE... [-D NAME[=V]] [-I DIR]
    fxc info FILE [--json] [-D ..] [-I ..]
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
    """Accept fxc.exe spellings: `/D X=1`, `/I dir`, `/DX=1`."""
    out = []
    for a in argv:
        if len(a) >= 2 and a[0] == "/" and a[1] in "DI" and not a.startswith("/tmp"):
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


def main(argv: list[str] | None = None) -> int:
    argv = _normalise_fxc_spellings(list(sys.argv[1:] if argv is None else argv))
    ap = build_parser()
    args = ap.parse_args(argv)
    if args.command is None:
        ap.print_help()
        return 2
    try:
        return {"check": cmd_check, "info": cmd_info}[args.command](args)
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:
        return 0


if __name__ == "__main__":
    sys.exit(main())
