"""The unit of work of a batch: one scenario trial or one tournament game.

A job is a frozen, picklable description; :func:`execute` plays it wherever it lands (the
parent process, a pool worker, a Ray worker) and always returns a record: a job that
raises comes back as a row with ``status`` ``error`` and its traceback. Each process keeps
its runners (worlds, planners) between jobs: a runner's trial depends on its scene alone
(``World.reset`` re-seats the space), so results do not depend on which worker ran what.
"""

from __future__ import annotations

import math
import traceback
from dataclasses import dataclass

from mirosot_sim.batch.records import GameRecord, TrialRecord
from mirosot_sim.batch.spec import PlannerSpec


@dataclass(frozen=True)
class TrialJob:
    """Scene ``seed`` of a suite (name and parameter overrides) for one planner config."""

    suite: str
    overrides: tuple[tuple[str, object], ...]
    suite_label: str
    planner: PlannerSpec
    seed: int
    league: str = "middle"
    preset: str | None = None  # None: the league's own

    @property
    def key(self) -> str:
        key = f"{self.suite_label}|{self.planner.label}|{self.seed}|{self.league}"
        return key if self.preset is None else f"{key}|{self.preset}"


@dataclass(frozen=True)
class GameJob:
    """A game of ``seconds`` between configurations ``a`` and ``b``, ``a`` as ``a_colour``."""

    a: PlannerSpec
    b: PlannerSpec
    seed: int
    a_colour: str
    seconds: float
    league: str = "middle"
    preset: str | None = None  # None: the league's own

    @property
    def key(self) -> str:
        parts = (self.a.label, self.b.label, self.seed, self.a_colour, repr(self.seconds))
        key = "|".join(map(str, (*parts, self.league)))
        return key if self.preset is None else f"{key}|{self.preset}"


def trial_jobs(
    suites, planners, seeds, league: str = "middle", preset: str | None = None
) -> list[TrialJob]:
    """Every seed of every suite (:class:`~mirosot_sim.scenarios.suites.Suite` or name)
    for every planner configuration, under ``preset`` (None: the league's)."""
    from mirosot_sim.scenarios.suites import load_suite

    suites = [load_suite(s) if isinstance(s, str) else s for s in suites]
    return [
        TrialJob(s.name, s.overrides, s.label, p, seed, league, preset)
        for s in suites
        for p in planners
        for seed in seeds
    ]


_RUNNERS: dict[tuple, object] = {}  # per process: (suite, planner, league, preset) -> runner


def _runner(job: TrialJob):
    k = (job.suite, job.overrides, job.planner, job.league, job.preset)
    runner = _RUNNERS.get(k)
    if runner is None:
        from mirosot_sim.scenarios.suites import load_suite

        suite = load_suite(job.suite, dict(job.overrides))
        runner = _RUNNERS[k] = suite.runner(
            job.planner.name, job.planner.kwargs, job.league, job.preset
        )
    return runner


def run_trial(job: TrialJob, workers: int, backend: str) -> TrialRecord:
    runner = _runner(job)
    o = runner.run(job.seed)
    m = o.metrics
    return TrialRecord(
        key=job.key,
        suite=job.suite_label,
        planner=job.planner.label,
        seed=job.seed,
        status="ok",
        success=o.success,
        outcome=o.outcome,
        time_s=float(o.time_s),
        distance_m=m.distance_m,
        heading_err_deg=float(o.heading_err_deg),
        angle_deg=float(o.angle_deg),
        contacts=m.contacts,
        contact_impulse=m.contact_impulse,
        min_clearance_m=m.min_clearance_m,
        max_curvature=m.max_curvature,
        plan_us_mean=m.plan_us_mean,
        plan_us_p95=m.plan_us_p95,
        replans=m.replans,
        workers=workers,
        backend=backend,
        preset=runner.preset,
    )


def run_game(job: GameJob, workers: int, backend: str) -> GameRecord:
    from mirosot_sim.match import Match

    blue, yellow = (job.a, job.b) if job.a_colour == "blue" else (job.b, job.a)
    match = Match.from_config(
        job.league,
        blue=blue.name,
        yellow=yellow.name,
        seed=job.seed,
        blue_params=blue.kwargs,
        yellow_params=yellow.kwargs,
        preset=job.preset,
    )
    r = match.run(seconds=job.seconds)
    a, b = job.a_colour, "yellow" if job.a_colour == "blue" else "blue"
    st = r.stats
    return GameRecord(
        key=job.key,
        a=job.a.label,
        b=job.b.label,
        seed=job.seed,
        a_colour=job.a_colour,
        seconds=job.seconds,
        status="ok",
        a_goals=r.score[a],
        b_goals=r.score[b],
        a_shots=st[a]["shots"],
        b_shots=st[b]["shots"],
        a_possession=float(st[a]["possession"]),
        collisions=st[a]["collisions"],
        sim_seconds=r.sim_seconds,
        wall_seconds=r.wall_seconds,
        workers=workers,
        backend=backend,
        preset=r.preset,
    )


def failed(job: TrialJob | GameJob, workers: int, backend: str, error: str):
    """The row of a job that raised."""
    if isinstance(job, TrialJob):
        nan = math.nan
        return TrialRecord(
            job.key, job.suite_label, job.planner.label, job.seed, "error", None, "error",
            nan, nan, nan, nan, 0, nan, nan, nan, nan, nan, 0, workers, backend, error,
            job.preset or "",
        )  # fmt: skip
    return GameRecord(
        job.key, job.a.label, job.b.label, job.seed, job.a_colour, job.seconds, "error",
        0, 0, 0, 0, math.nan, 0, math.nan, math.nan, workers, backend, error,
        job.preset or "",
    )  # fmt: skip


def execute(job: TrialJob | GameJob, workers: int = 1, backend: str = "local"):
    """Play one job; never raises for the job's own errors (KeyboardInterrupt passes)."""
    try:
        if isinstance(job, TrialJob):
            return run_trial(job, workers, backend)
        return run_game(job, workers, backend)
    except Exception:
        return failed(job, workers, backend, traceback.format_exc())
