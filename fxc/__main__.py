"""`python -m fxc ...` and the `fxc` console script: `fxc.cli.main`, then a quick exit."""
import sys


def exit_quickly(rc) -> None:
    """`sys.exit(rc)`, minus the interpreter's teardown when nothing would run during it.

    Tearing down frees every object the command made, module by module: ~6 ms of a ~50 ms
    `fxc compile`.  So when there are no atexit callbacks, no other threads, no tracer or
    profiler (coverage, cProfile, pdb see an ordinary exit) and stdout/stderr flush cleanly,
    leave with `os._exit`.  Everything fxc writes is closed before `main` returns."""
    code = 0 if rc is None else rc
    if not isinstance(code, int):
        sys.exit(rc)
    import atexit
    ncallbacks = getattr(atexit, "_ncallbacks", None)
    threading = sys.modules.get("threading")
    if (ncallbacks is None or ncallbacks() or sys.gettrace() is not None or sys.getprofile() is not None
            or (threading is not None and threading.active_count() > 1)):
        sys.exit(code)
    try:
        for stream in (sys.stdout, sys.stderr):
            if stream is not None:
                stream.flush()
    except Exception:  # noqa: BLE001 - e.g. a closed pipe: let the interpreter report it as usual
        sys.exit(code)
    import os
    os._exit(code)


def run() -> None:
    import gc
    # A one-shot `fxc compile` makes no garbage cycles worth collecting: the ~15 collections its
    # imports and compile would trigger cost ~3 ms.  Other commands (render, gallery) collect.
    compiling = sys.argv[1:2] == ["compile"]
    if compiling:
        gc.disable()
    from .cli import main
    exit_quickly(main())


if __name__ == "__main__":
    run()
