"""Run a batch of jobs into a results file: skip what is done, keep what finishes.

``run_batch(jobs, store, ...)`` runs every job whose key the store does not yet hold as
finished, adds each record as it arrives and saves the file every few seconds and at the
end; on Ctrl-C (KeyboardInterrupt) it saves what finished and raises :class:`Interrupted`.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from mirosot_sim.batch import backends
from mirosot_sim.batch.records import ResultStore

SAVE_EVERY = 5.0  # s between saves of the results file while running


@dataclass(frozen=True)
class BatchReport:
    """What a run did: jobs already done before it, run now, failed among those, and the
    wall time (s)."""

    total: int
    skipped: int
    ran: int
    failed: int
    seconds: float


class Interrupted(Exception):
    """The run was stopped (Ctrl-C); ``report`` says what finished and was kept."""

    def __init__(self, report: BatchReport) -> None:
        super().__init__(f"interrupted after {report.ran} of {report.total - report.skipped} jobs")
        self.report = report


ProgressFn = Callable[[int, int, float], None]  # (done, to do, wall seconds)


def run_batch(
    jobs: Sequence,
    store: ResultStore,
    backend: str = "local",
    workers: int = 1,
    address: str | None = None,
    progress: ProgressFn | None = None,
    on_record: Callable[[object], None] | None = None,
) -> BatchReport:
    """Run the jobs not yet done in ``store``; see the module doc."""
    keys = [j.key for j in jobs]
    if len(set(keys)) != len(keys):
        raise ValueError("the batch lists a job twice (a planner or suite given twice?)")
    done = store.done()
    todo = [j for j in jobs if j.key not in done]
    t0 = time.perf_counter()
    ran = failed = 0
    last_save = t0

    def report() -> BatchReport:
        return BatchReport(len(jobs), len(jobs) - len(todo), ran, failed, time.perf_counter() - t0)

    if progress is not None:
        progress(0, len(todo), 0.0)
    # a generator either way: closing it ends the backend's workers
    records = backends.run(todo, backend, workers, address) if todo else (r for r in ())
    try:
        for rec in records:
            store.add(rec)
            ran += 1
            failed += rec.status != "ok"
            now = time.perf_counter()
            if now - last_save > SAVE_EVERY:
                store.save(keys)
                last_save = now
            if progress is not None:
                progress(ran, len(todo), now - t0)
            if on_record is not None:
                on_record(rec)
    except KeyboardInterrupt:
        records.close()  # stop the workers first, then keep what finished
        store.save(keys)
        raise Interrupted(report()) from None
    finally:
        records.close()
    store.save(keys)
    return report()
