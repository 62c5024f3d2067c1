"""`fxc report` on the process pool (fxc/app/report.py, issue 18): every row carries the time it
took, `-j 1` and `-j 2` give the same rows (all but the times) in the same order, and a run is
deterministic; the jobs (`plan_jobs`) measure a render two rows share once.  No timing
assertions: the times are only checked to be there."""
from __future__ import annotations

import csv
import io
import os

import pytest

from conftest import gl_runtime
from fxc.app import report as R

ONLY = ["color.fx:BrightnessContrast", "blur.fx:Box3x3", "procedural.fx", "phong.fx:Phong"]
TIMES = {"gl_ms", "reference_s", "row_s", "row_cpu_s"}  # what may differ between two runs


@pytest.fixture(scope="module")
def gl():
    gl_runtime(size=(8, 8)).release()


def _run(out, jobs):
    log = io.StringIO()
    rc = R.main(str(out), None, [(16, 16), (24, 18)], (24, 18), ONLY, knobs=True, frames=2, log=log, jobs=jobs)
    assert rc == 0, log.getvalue()
    with open(out / "accuracy.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    return rows, (out / "accuracy.md").read_text(), log.getvalue()


def _without_times(rows):
    return [{k: v for k, v in r.items() if k not in TIMES} for r in rows]


@pytest.fixture(scope="module")
def runs(tmp_path_factory, gl):
    base = tmp_path_factory.mktemp("report")
    return {name: _run(base / name, jobs) for name, jobs in (("j1", 1), ("j2", 2), ("j2again", 2))}


def test_every_row_says_how_long_it_took(runs):
    rows, md, log = runs["j2"]
    assert rows and all(r["row_s"] != "-" and float(r["row_s"]) > 0 for r in rows)
    assert all(float(r["row_cpu_s"]) >= 0 for r in rows)
    assert "| GL ms | reference s | row s | worst target (max abs) |" in md
    assert "| GL ms | row s |" in md  # the procedural rows' table
    shared = [r for r in rows if r["shared_with"]]
    # blur taps Box3x3 and output format rgba8 BrightnessContrast at 24x18 are the techniques rows
    assert sorted((r["group"], r["technique"]) for r in shared) == [
        ("blur taps", "Box3x3"), ("output format", "BrightnessContrast")]
    assert all(r["shared_with"] == "techniques" for r in shared)
    assert md.count("| shared |") == 2
    assert "row 0." in log or "row 1." in log  # the per-row lines say it too
    assert "worker processes" in md.splitlines()[2]


def test_one_and_two_workers_give_the_same_rows(runs):
    one, md1, _ = runs["j1"]
    two, md2, _ = runs["j2"]
    assert _without_times(one) == _without_times(two)
    assert [r["technique"] for r in one] == [r["technique"] for r in two]
    assert md1.splitlines()[3:8] == md2.splitlines()[3:8]  # the legend (the first line has the times)
    assert "on one process" in md1.splitlines()[2] and "on 2 worker processes" in md2.splitlines()[2]


def test_a_run_is_deterministic(runs):
    assert _without_times(runs["j2"][0]) == _without_times(runs["j2again"][0])


def test_shared_rows_copy_the_measurement(runs):
    rows = runs["j1"][0]
    by = {(r["group"], r["technique"], r["knob"], r["width"]): r for r in rows}
    twin, row = by[("techniques", "Box3x3", "", "24")], by[("blur taps", "Box3x3", "Box3x3", "24")]
    assert {k: v for k, v in twin.items() if k not in ("group", "knob", "shared_with")} == {
        k: v for k, v in row.items() if k not in ("group", "knob", "shared_with")}


def test_plan_jobs_groups_one_render_and_the_procedural_freqs():
    cases = R.plan(os.path.join(os.path.dirname(os.path.dirname(__file__)), "effects"), [(16, 16), (32, 32)],
                   (32, 32), ONLY)
    jobs = R.plan_jobs(cases)
    assert sorted(i for job in jobs for i in job) == list(range(len(cases)))  # each case once
    assert [job[0] for job in jobs] == sorted(job[0] for job in jobs)  # in the plan's order
    for job in jobs:
        if len(job) > 1:
            first = cases[job[0]]
            assert all(R.same_render(cases[i]) == R.same_render(first) or (
                cases[i].group == first.group == "procedural filtering" and cases[i].params == first.params)
                for i in job)
    proc = [job for job in jobs if cases[job[0]].group == "procedural filtering"]
    assert sorted(sorted(cases[i].knob for i in job) for job in proc) == [
        ["SquareWave freq=15", "SquareWaveFiltered freq=15"], ["SquareWave freq=30", "SquareWaveFiltered freq=30"]]
    # the 32x32 techniques row of Box3x3 is measured with the blur taps Box3x3 row
    box = [job for job in jobs if any(cases[i].group == "blur taps" for i in job)]
    assert [[(cases[i].group, cases[i].size) for i in job] for job in box] == [
        [("techniques", (32, 32)), ("blur taps", (32, 32))]]
