"""Match-level behaviour over seeded full 5-a-side matches, bounded from measurements.

Three full matches (2 x 5 min, middle league, bezier_like against bezier). The bounds are
set from five other seeded matches measured with ``scripts/bench_match.py --seeds
1,2,3,4,5`` (README, Benchmarks), with room for the spread between seeds; each is per
10 minutes of play, so the tests read the same as the benchmark's table. The same bounds
hold under the ``real`` preset. Measured with the command guard (planners.guard), seeds
1-5, per 10 minutes: ideal 0 penalty kicks, 0.6 separations, 9.4 own-team and 111
opponent contacts; real 0, 0, 15.0 and 138 (without the guard: 0.2 / 0 penalty kicks,
1.2 / 0.4 separations, 149 / 132 own-team and 313 / 318 opponent contacts; seeds 6-25
under real: 0.25 penalty kicks a match, 0.2 without the guard). On these three seeds:
ideal 0, 0.67, 9.3 and 97; real 0.67, 0.33, 13.0 and 139.
"""

from __future__ import annotations

import multiprocessing as mp
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass

import numpy as np
import pytest

from mirosot_sim.match import Match, MatchResult
from mirosot_sim.team.roles import Role

SEEDS = (0, 6, 7)
TEAMS = ("blue", "yellow")


@dataclass
class Full:
    result: MatchResult
    inside: np.ndarray  # (F, N) bool: a field robot's centre in its own goal area
    dt: float


PRESETS = ("ideal", "real")


def _play(job: tuple[str, int]) -> Full:
    """One full match, with each step's field robots inside their own goal area."""
    preset, seed = job
    m = Match.from_config("middle", blue="bezier_like", yellow="bezier", seed=seed, preset=preset)
    w, ref = m.world, m.referee
    p = w.pitch
    nb = w.team_sizes["blue"]
    inside = []
    while not ref.finished:
        m.step()
        xy = w.state().all_robots()[:, :2]
        own = np.r_[np.full(nb, ref.sides["blue"]), np.full(len(xy) - nb, ref.sides["yellow"])]
        keeper = np.zeros(len(xy), dtype=bool)
        for k, t in enumerate(TEAMS):
            roles = m.teams[t].last.roles
            base = 0 if k == 0 else nb
            for i, r in enumerate(roles):
                keeper[base + i] = r == Role.GOALKEEPER
        deep = own * xy[:, 0] > p.half_length - p.goal_area_depth
        wide = np.abs(xy[:, 1]) < p.goal_area_half_width
        inside.append(deep & wide & (own * xy[:, 0] < p.half_length) & ~keeper)
    return Full(m.result(), np.array(inside), w.control_dt)


@pytest.fixture(scope="module")
def played() -> dict[str, list[Full]]:
    """The three matches under each preset, two at a time (each depends on its preset and
    seed alone, so the workers' order changes nothing)."""
    jobs = [(preset, seed) for preset in PRESETS for seed in SEEDS]
    with ProcessPoolExecutor(max_workers=2, mp_context=mp.get_context("fork")) as pool:
        done = list(pool.map(_play, jobs))
    return {preset: done[k * len(SEEDS) : (k + 1) * len(SEEDS)] for k, preset in enumerate(PRESETS)}


@pytest.fixture(params=PRESETS)
def full_matches(request, played) -> list[Full]:
    """The three matches under one preset: under ``real`` every team sees through its
    camera and estimator, drives over the radio's delay, calibrates its robots and plays
    robots that differ, and the same bounds hold."""
    return played[request.param]


def per_10(full: list[Full], key: str) -> float:
    total = sum(f.result.stats[t][key] for f in full for t in TEAMS)
    return total * 600.0 / sum(f.result.sim_seconds for f in full)


def test_the_matches_are_full_time(full_matches):
    for f in full_matches:
        assert f.result.sim_seconds == pytest.approx(600.0)


def test_penalty_kicks_are_rare(full_matches):
    # measured: 0 a match over seeds 1-5, 0.25 over 6-25 (real); a real team concedes some
    rate = per_10(full_matches, "penalties_conceded")
    print("penalty kicks per 10 min:", rate)
    assert rate <= 1.0


def test_separations_are_few(full_matches):
    # measured: 0-1.0 a match (the old team: 34 in one match)
    rate = per_10(full_matches, "separations")
    print("separations per 10 min:", rate)
    assert rate <= 3.0


def test_robot_contacts_stay_few(full_matches):
    """Robots keep off each other: the command guard (planners.guard) turns, slows or backs
    off a robot whose next 0.12 s would sweep its square into another's. Measured 9.3-15.0
    own-team and 97-139 opponent episodes per 10 minutes (above); at most 40 and 220,
    where the team before the guard had 124-151 and 304-337 (and the team before the
    team-play work, a293fcf, 374 own-team and 684 in all, counted as the statistic
    counts them)."""
    own = per_10(full_matches, "own_contacts")
    opp = per_10(full_matches, "opponent_contacts")
    print("contacts per 10 min: own-team", own, "opponent", opp)
    assert own <= 40
    assert opp <= 220


def test_field_robots_stay_out_of_their_own_goal_area(full_matches):
    """Physically, not only their targets: over a whole match a field robot's centre spends
    little time in its own goal area, and one that finds itself inside (pushed, or run in by
    the ball's play) is out again within a second."""
    for f in full_matches:
        seconds = f.inside.sum() * f.dt
        print("field robots in own goal area (robot-s):", seconds, "longest (s):",
              max(longest_run(c) for c in f.inside.T) * f.dt)  # fmt: skip
        assert seconds <= 5.0, seconds  # robot-seconds a match, all 8 field robots
        for j in range(f.inside.shape[1]):
            run = longest_run(f.inside[:, j]) * f.dt
            assert run <= 1.0, (j, run)


def longest_run(flags: np.ndarray) -> int:
    best = cur = 0
    for v in flags:
        cur = cur + 1 if v else 0
        best = max(best, cur)
    return best
