"""Independent jobs on a pool of worker processes, their results in input order.

Takes: a module-level function `fn` (workers find it by name: it must pickle), the items
(each must pickle), a worker count.  Gives: `(item, result)` pairs in the items' order, `result`
being what `fn(item)` returned or the exception it raised (a worker that died is a
`WorkerDied`): the caller turns an exception into a diagnostic, never a traceback.  With one
worker, or one item, `fn` runs in this process, as a plain loop (no pool to start: a one-file
`fxc check` costs what it did).

How workers start: from a fork server (`multiprocessing` "forkserver"), where the platform has
one, else "spawn".  Never plain "fork": a process holding a GL context (EGL/llvmpipe keeps
driver threads and a display connection) or any thread (the executor's own manager thread, a
progress line, a view session) cannot be safely forked: the child gets copies of locks some
other thread held, and a driver state bound to the parent's threads.  The fork server is a
fresh single-threaded interpreter started once (as spawn starts one), which then forks each
worker: the workers start from a clean process that has already imported `fn`'s module
(preloaded), so a worker is ready sooner than a spawned one.  On this 2-CPU machine a pool of
two workers running 4 trivial jobs took ~135 ms with forkserver against ~180 ms with spawn
(Python 3.11, median of 3; `tools/bench/batch_check.py` has the figures of a real batch).

Failures: a worker process that dies (killed, a crash in a driver) breaks the executor, and
every job not yet finished then reads as failed.  The jobs that might have been running (the
first `jobs + 1` unfinished ones: the executor hands out work in order) are run again one at a
time in a one-worker pool, so that the one that kills its worker is known and reported as
`WorkerDied`; the rest go back to a full pool.  Nothing waits on a dead process.

Signals (fxc/app/interrupts.py): each job runs inside `interrupts.handling()`, so SIGINT /
SIGTERM there raises `Interrupted` where fxc's main would (a render stops at a pass boundary,
outputs remove their temporaries); between jobs a worker only notes the signal (Ctrl-C reaches
the whole process group: an idle worker must not print a KeyboardInterrupt traceback), and a
worker once signalled starts no other job.  An `Interrupted` from a worker is raised here.  When the
caller stops iterating (its own `Interrupted`, an exception, a `break`), the pending jobs are
cancelled, the running ones are sent SIGTERM and given `STOP_S` seconds to end before they are
killed; then the pool is gone.
"""

from __future__ import annotations

import os

TYPE_CHECKING = False
if TYPE_CHECKING:
    from collections.abc import Callable, Generator, Iterable, Sequence
    from typing import Any

STOP_S = 10.0  # seconds a signalled worker has to end its job before it is killed


def jobs_default() -> int:
    """How many workers `-j` means when not given: the CPU count, at least 1."""
    return max(1, os.cpu_count() or 1)


class WorkerDied(Exception):
    """The worker process running the job ended without a result (killed, crashed)."""

    def __init__(self, how: str = ""):
        self.how = how
        super().__init__(how)

    def __str__(self) -> str:
        return "the worker process running it died" + (f" ({self.how})" if self.how else "")


def _context():
    import multiprocessing

    methods = multiprocessing.get_all_start_methods()
    return multiprocessing.get_context("forkserver" if "forkserver" in methods else "spawn")


_stopping = 0  # in a worker: the signal that stopped a job of it (later jobs refuse at once)
_busy = False  # in a worker: a job is running


def _watch_parent(pid: int) -> None:
    """A worker's thread: once the process that made the pool has ended (killed: it could not
    stop us), stop the running job as SIGTERM would (its outputs clean up), then end.  Without
    it a worker outlives a SIGKILLed fxc, blocked on the queue, holding its stdout and stderr
    (a `subprocess.run` of fxc would then wait on the pipes)."""
    import select
    import signal
    import time

    try:
        fd = os.pidfd_open(pid)  # readable once it has ended (a zombie too)
        select.select([fd], [], [])
    except ProcessLookupError:
        pass  # already gone
    except (AttributeError, OSError):  # no pidfd (not Linux 5.3+): look every half second
        while _alive(pid):
            time.sleep(0.5)
    if _busy:
        os.kill(os.getpid(), signal.SIGTERM)
        end = time.monotonic() + STOP_S
        while _busy and time.monotonic() < end:
            time.sleep(0.05)
    os._exit(1)


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except OSError:
        return True
    try:
        with open(f"/proc/{pid}/stat", "rb") as f:
            return f.read().rsplit(b")", 1)[-1].split()[0] != b"Z"
    except OSError:
        return True


def _note_signal(signum: int, frame) -> None:
    global _stopping
    _stopping = _stopping or signum


def _worker_start(parent: int, initializer, initargs) -> None:
    """A worker's first step: SIGINT / SIGTERM between jobs only noted (Ctrl-C reaches the
    whole process group: an idle worker must neither die with a traceback nor start another
    job), then the caller's initializer."""
    import signal
    import threading

    for s in (signal.SIGINT, signal.SIGTERM):
        signal.signal(s, _note_signal)
    threading.Thread(target=_watch_parent, args=(parent,), name="fxc-pool-parent", daemon=True).start()
    if initializer is not None:
        initializer(*initargs)


def _worker_call(fn, item):
    """Run one job in a worker, SIGINT / SIGTERM raising `Interrupted` inside it; once a
    signal has come, every later job of this worker ends at once with `Interrupted`."""
    global _stopping, _busy
    from .interrupts import Interrupted, handling

    if _stopping:
        raise Interrupted(_stopping)
    _busy = True
    try:
        with handling():
            return fn(item)
    except Interrupted as exc:
        _stopping = exc.signum
        raise
    finally:
        _busy = False


def _how_it_died(ex) -> str:
    """'killed by SIGKILL', 'exit status 3', ... of the executor's dead worker(s), when known."""
    import signal

    procs = list((getattr(ex, "_processes", None) or {}).values())
    hows = []
    for p in procs:
        code = getattr(p, "exitcode", None)
        if code is None or code == 0:
            continue
        if code < 0:
            try:
                hows.append(f"killed by {signal.Signals(-code).name}")
            except ValueError:
                hows.append(f"killed by signal {-code}")
        else:
            hows.append(f"exit status {code}")
    return ", ".join(dict.fromkeys(hows))


def _stop(ex, aborted: bool) -> None:
    """Shut the executor down; when `aborted`, cancel what has not started and SIGTERM (then,
    after STOP_S, SIGKILL) the workers still running a job."""
    import signal
    import time

    if not aborted:
        ex.shutdown(wait=True)
        return
    procs = list((getattr(ex, "_processes", None) or {}).values())
    ex.shutdown(wait=False, cancel_futures=True)
    for p in procs:
        if p.is_alive():
            try:
                os.kill(p.pid, signal.SIGTERM)
            except OSError:
                pass
    end = time.monotonic() + STOP_S
    for p in procs:
        p.join(max(0.0, end - time.monotonic()))
        if p.is_alive():
            p.kill()
            p.join(1.0)


def _executor(fn, workers: int, initializer, initargs, preload=()):
    from concurrent.futures import ProcessPoolExecutor

    ctx = _context()
    if ctx.get_start_method() == "forkserver":
        module = getattr(fn, "__module__", None)
        names = [m for m in (module, *preload) if m and m != "__main__"]
        ctx.set_forkserver_preload(list(dict.fromkeys(names)))  # (only before the server has started)
    return ProcessPoolExecutor(
        workers, mp_context=ctx, initializer=_worker_start, initargs=(os.getpid(), initializer, initargs)
    )


def _run_parallel(fn, items: list, todo: list[int], workers: int, initializer, initargs, preload, done: dict):
    """Run `items[i]` for i in `todo` on one pool, yielding each index once `done` holds its
    result, in order; on a broken pool return the indices left (the rest unyielded)."""
    from concurrent.futures.process import BrokenProcessPool

    ex = _executor(fn, workers, initializer, initargs, preload)
    aborted = True
    try:
        futures = [(i, ex.submit(_worker_call, fn, items[i])) for i in todo]
        for k, (i, fut) in enumerate(futures):
            try:
                done[i] = fut.result()
            except BrokenProcessPool:
                aborted = False  # (the executor is gone: nothing to stop)
                return [j for j, _ in futures[k:]]
            except Exception as exc:  # noqa: BLE001 - the job's failure is its result
                done[i] = exc
            yield i
        aborted = False
        return []
    finally:
        _stop(ex, aborted)


def _run_isolated(fn, items: list, todo: list[int], initializer, initargs, preload, done: dict):
    """Run each of `todo` alone on a one-worker pool, so that a job that kills its worker is
    known (`WorkerDied`, and a fresh worker for the next); yields each index when done."""
    from concurrent.futures.process import BrokenProcessPool

    ex = None
    try:
        for i in todo:
            if ex is None:
                ex = _executor(fn, 1, initializer, initargs, preload)
            try:
                done[i] = ex.submit(_worker_call, fn, items[i]).result()
            except BrokenProcessPool:
                done[i] = WorkerDied(_how_it_died(ex))
                _stop(ex, False)
                ex = None
            except Exception as exc:  # noqa: BLE001
                done[i] = exc
            yield i
        if ex is not None:
            _stop(ex, False)
            ex = None
    finally:
        if ex is not None:
            _stop(ex, True)


def run_pool(
    fn: Callable[[Any], Any],
    items: Iterable[Any],
    jobs: int | None = None,
    *,
    initializer: Callable[..., object] | None = None,
    initargs: tuple = (),
    preload: Sequence[str] = (),
    min_per_worker: int = 1,
) -> Generator[tuple[Any, Any], None, None]:
    """Yield `(item, fn(item))` for each item, in the items' order, the jobs running on up to
    `jobs` worker processes (default `jobs_default()`); an exception a job raised is its
    result (as an object, not raised), a job whose worker died gives `WorkerDied`.  With
    `jobs == 1` or a single item everything runs here (the initializer too, once).
    `Interrupted` and KeyboardInterrupt are never results: they are raised.  `preload`: more
    modules the fork server imports once for every worker (`fn`'s own module always is).
    Iterate it to the end or close it (`contextlib.closing`): stopping early stops the pool.
    `min_per_worker`: with `jobs` not given, no more workers than items / min_per_worker (at
    least 1): starting a worker costs ~0.2-0.3 s, which small batches of quick jobs never win
    back (`fxc check` of 120 effects: 1.09 s in one process, 1.36 s on two workers)."""
    items = list(items)
    if jobs is None:
        workers = max(1, min(jobs_default(), len(items) // max(1, min_per_worker)))
    else:
        workers = min(max(1, jobs), len(items))
    if workers <= 1:
        if items and initializer is not None:
            initializer(*initargs)
        for item in items:
            try:
                result = fn(item)
            except Exception as exc:  # noqa: BLE001
                result = exc
            yield item, result
        return
    done: dict[int, Any] = {}
    todo = list(range(len(items)))
    while todo:
        gen = _run_parallel(fn, items, todo, workers, initializer, initargs, preload, done)
        try:
            while True:
                try:
                    i = next(gen)
                except StopIteration as stop:
                    left = stop.value
                    break
                yield items[i], done.pop(i)
        finally:
            gen.close()  # (stopped early: its pool is stopped now, not when collected)
        if not left:
            break
        suspects, todo = left[: workers + 1], left[workers + 1 :]
        alone = _run_isolated(fn, items, suspects, initializer, initargs, preload, done)
        try:
            for i in alone:
                yield items[i], done.pop(i)
        finally:
            alone.close()
