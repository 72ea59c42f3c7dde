"""Batch throughput: trials per second of `mirosot compare` with 1 and 2 workers.

Runs the same trials (the strike suite, every planner by default) on the local backend
with each worker count into a fresh results file, and prints trials/s, the ratio against
one worker and whether both runs gave the same numbers (they must: only wall-clock columns
may differ). One worker runs in this process; more run in a forked process pool.

    python scripts/bench_batch.py [--trials 40] [--suite strike] [--workers 1,2]
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import os
import sys
import tempfile
import time
from pathlib import Path

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)  # run from a checkout without installing

from mirosot_sim.batch import jobs as batch_jobs  # noqa: E402
from mirosot_sim.batch.backends import warm_up  # noqa: E402
from mirosot_sim.batch.engine import run_batch  # noqa: E402
from mirosot_sim.batch.records import TIMING_FIELDS, ResultStore, TrialRecord  # noqa: E402
from mirosot_sim.batch.spec import parse_planners  # noqa: E402
from mirosot_sim.cli.compare import DEFAULT_PLANNERS, parse_suites  # noqa: E402


def numbers(records) -> list[tuple]:
    skip = set(TIMING_FIELDS)
    return [
        tuple(
            "nan" if isinstance(v, float) and math.isnan(v) else v
            for k, v in dataclasses.asdict(r).items()
            if k not in skip
        )
        for r in records
    ]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--planners", default=DEFAULT_PLANNERS)
    ap.add_argument("--suite", default="strike")
    ap.add_argument("--trials", type=int, default=40, help="scenes per suite and planner")
    ap.add_argument("--workers", default="1,2", help="worker counts to time (default 1,2)")
    args = ap.parse_args()
    specs = parse_planners(args.planners)
    suites = parse_suites(args.suite)
    counts = [int(w) for w in args.workers.split(",")]
    jobs = batch_jobs.trial_jobs(suites, specs, range(args.trials))
    keys = [j.key for j in jobs]
    warm_up()  # compiling is not throughput
    print(f"{len(jobs)} trials ({args.suite}; {len(specs)} planner configurations)")
    base, first = None, None
    with tempfile.TemporaryDirectory() as tmp:
        for w in counts:
            batch_jobs._RUNNERS.clear()  # every run builds its own worlds and planners
            store = ResultStore(Path(tmp) / f"w{w}.csv", TrialRecord)
            t0 = time.perf_counter()
            run_batch(jobs, store, workers=w)
            wall = time.perf_counter() - t0
            rate = len(jobs) / wall
            base = base or rate
            got = numbers(store.ordered(keys))
            first = first or got
            same = "identical" if got == first else "DIFFERENT"
            print(
                f"{w} worker(s): {wall:6.1f} s  {rate:6.1f} trials/s  "
                f"x{rate / base:4.2f} vs 1 worker  numbers {same}"
            )
    print(f"cores: {os.cpu_count()}; the machine may be shared (figures vary)")


if __name__ == "__main__":
    main()
