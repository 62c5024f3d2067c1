"""Without -j, `run_pool` starts no more workers than the batch can use (min_per_worker)."""

from __future__ import annotations

import os

from fxc.app import pool


def _pid(_item):
    return os.getpid()


def test_small_batches_run_here_without_j():
    pids = {r for _, r in pool.run_pool(_pid, range(10), None, min_per_worker=8)}
    assert pids == {os.getpid()}  # 10 items, 8 per worker: one worker, this process


def test_an_explicit_j_is_taken_as_given():
    pids = {r for _, r in pool.run_pool(_pid, range(4), 2, min_per_worker=100)}
    assert os.getpid() not in pids and 1 <= len(pids) <= 2
