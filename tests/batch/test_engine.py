"""Running a batch: resume, faults, Ctrl-C, and the same numbers on every backend and
worker count."""

from __future__ import annotations

import dataclasses
import math

import pytest

from mirosot_sim.batch.engine import Interrupted, run_batch
from mirosot_sim.batch.jobs import trial_jobs
from mirosot_sim.batch.records import TIMING_FIELDS, ResultStore, TrialRecord
from mirosot_sim.batch.spec import parse_planners
from mirosot_sim.scenarios.suites import SuiteRunner


def _jobs(seeds=range(4), planners="bezier_like,straight", suite="strike"):
    return trial_jobs([suite], parse_planners(planners), seeds)


def _store(tmp_path, name="results.csv"):
    return ResultStore(tmp_path / name, TrialRecord)


def _numbers(records, skip=TIMING_FIELDS):
    """Every column but the wall-clock ones, NaN made comparable."""
    out = []
    for r in records:
        d = {k: v for k, v in dataclasses.asdict(r).items() if k not in skip}
        out.append(
            {k: "nan" if isinstance(v, float) and math.isnan(v) else v for k, v in d.items()}
        )
    return out


def test_a_rerun_skips_the_trials_already_done(tmp_path):
    first = run_batch(_jobs(range(3)), _store(tmp_path))
    assert (first.ran, first.skipped) == (6, 0)
    seen = []
    again = run_batch(_jobs(range(5)), _store(tmp_path), on_record=seen.append)
    assert (again.ran, again.skipped, again.total) == (4, 6, 10)
    assert sorted(r.seed for r in seen) == [3, 3, 4, 4]
    assert len(_store(tmp_path).rows) == 10


@pytest.mark.parametrize("workers", [1, 2])
def test_a_trial_that_raises_is_recorded_with_its_traceback_and_the_batch_goes_on(
    tmp_path, monkeypatch, workers
):
    real = SuiteRunner.run

    def flaky(self, seed):
        if seed == 1:
            raise RuntimeError("the planner fell over")
        return real(self, seed)

    monkeypatch.setattr(SuiteRunner, "run", flaky)  # forked workers inherit it
    report = run_batch(_jobs(range(3)), _store(tmp_path), workers=workers)
    assert (report.ran, report.failed) == (6, 2)
    rows = _store(tmp_path).rows.values()
    bad = [r for r in rows if r.status == "error"]
    assert {r.seed for r in bad} == {1} and len(bad) == 2
    assert all("Traceback" in r.error and "the planner fell over" in r.error for r in bad)
    assert all(r.status == "ok" and r.outcome for r in rows if r.seed != 1)
    monkeypatch.setattr(SuiteRunner, "run", real)
    retry = run_batch(_jobs(range(3)), _store(tmp_path))  # failed trials are run again
    assert (retry.ran, retry.failed) == (2, 0)


@pytest.mark.parametrize("workers", [1, 2])
def test_ctrl_c_keeps_the_trials_that_finished(tmp_path, workers):
    seen = []

    def stop_after_three(rec):
        seen.append(rec.key)
        if len(seen) == 3:
            raise KeyboardInterrupt

    with pytest.raises(Interrupted) as info:
        run_batch(_jobs(range(4)), _store(tmp_path), workers=workers, on_record=stop_after_three)
    assert info.value.report.ran == 3
    kept = _store(tmp_path).rows
    assert set(kept) == set(seen)
    rest = run_batch(_jobs(range(4)), _store(tmp_path))
    assert (rest.skipped, rest.ran) == (3, 5)


def test_the_same_seeds_give_the_same_numbers_with_one_or_two_workers(tmp_path):
    jobs = _jobs(range(4), "bezier_like,apf", "pose")
    jobs = jobs[::-1]  # another order of work, too
    run_batch(_jobs(range(4), "bezier_like,apf", "pose"), _store(tmp_path, "one.csv"))
    run_batch(jobs, _store(tmp_path, "two.csv"), workers=2)
    keys = [j.key for j in jobs]
    one = _store(tmp_path, "one.csv").ordered(keys)
    two = _store(tmp_path, "two.csv").ordered(keys)
    assert _numbers(one) == _numbers(two)
    assert {r.workers for r in two} == {2}


def test_local_and_ray_give_the_same_numbers(tmp_path):
    jobs = _jobs(range(2), "bezier_like,straight", "fig4")
    run_batch(jobs, _store(tmp_path, "local.csv"), workers=2)
    run_batch(jobs, _store(tmp_path, "ray.csv"), backend="ray", workers=2)
    keys = [j.key for j in jobs]
    local = _store(tmp_path, "local.csv").ordered(keys)
    ray = _store(tmp_path, "ray.csv").ordered(keys)
    assert _numbers(local) == _numbers(ray)
    assert {r.backend for r in ray} == {"ray"}


def test_the_results_file_reads_back_bit_for_bit(tmp_path):
    store = _store(tmp_path)
    run_batch(_jobs(range(2)), store)
    again = _store(tmp_path)
    assert _numbers(store.ordered(), skip=()) == _numbers(again.ordered(), skip=())
    assert not list(tmp_path.glob(".results-*"))  # no temporary file left behind
