"""A team's fused frame (``frame_kernel``: one compiled call) is its frame step by step.

Two teams, one fused and one going through ``prepare``, ``plan_teams`` and ``drive``, are
fed the same frames and must agree exactly: the plan, every path array, the wheel
set-points and what the team remembers.
"""

from __future__ import annotations

import numpy as np
import pytest
from test_prepare_kernel import _scenes  # noqa: I001 (a sibling test module)

from mirosot_sim.match import Match
from mirosot_sim.team import Team
from mirosot_sim.team.striking import strike_config
from planners import accel

needs_kernels = pytest.mark.skipif(
    not accel.available(), reason="compiled kernels are off (MIROSOT_NUMPY=1 or no numba)"
)

ARRAYS = ("points", "s", "curvature", "heading", "goal", "clear", "repaired", "min_clearance")
ARRAYS += ("tight_s", "blocked_s", "run_in_s", "face", "count", "order", "control_points")


def _pair(world, n: int, planner: str) -> tuple[Team, Team]:
    lg = world.league
    teams = [
        Team(
            "yellow",
            n,
            world.pitch,
            world.robot,
            world.ball_radius,
            lg.ball.rolling_resistance,
            planner,
            strike=strike_config(lg),
            free_ball_distance=0.25,
        )  # fmt: skip
        for _ in range(2)
    ]
    teams[0]._fused = None
    assert teams[1].fused and not teams[0].fused
    return teams[0], teams[1]


def _agree(step: Team, fused: Team, frame) -> None:
    own, others, ball, side, game, targets = frame
    p, wp = step.frame(own, others, ball, side, targets, game=game, dt=1 / 60)
    f, wf = fused.frame(own, others, ball, side, targets, game=game, dt=1 / 60)
    np.testing.assert_array_equal(wf, wp)
    assert f.roles == p.roles
    for key in ("goals", "arrive", "run_in", "starts", "omega"):
        np.testing.assert_array_equal(getattr(f, key), getattr(p, key))
    (bf, idx_f), (bp, idx_p) = f.batches[0], p.batches[0]
    assert len(f.batches) == len(p.batches) == 1 and idx_f is idx_p is None
    for key in ARRAYS:
        np.testing.assert_array_equal(getattr(bf, key), getattr(bp, key), err_msg=key)
    assert (bf.planner, bf.lam, bf.clearance) == (bp.planner, bp.lam, bp.clearance)
    np.testing.assert_array_equal(fused._faces, step._faces)
    np.testing.assert_array_equal(fused._state, step._state)
    np.testing.assert_array_equal(fused._back_to, step._back_to)
    assert fused.roles.striker == step.roles.striker
    assert fused.last is f and fused.clock.replans == step.clock.replans


@needs_kernels
def test_fused_frame_is_the_stepwise_frame_over_a_recorded_match():
    match = Match.from_config("middle", blue="bezier_like", yellow="bezier", seed=5)
    frames = []
    spy = match.teams["yellow"].frame

    def record(own, others, ball, side, targets=None, *, game=None, dt):
        frames.append((own.copy(), others.copy(), ball.copy(), side, game, targets))
        return spy(own, others, ball, side, targets, game=game, dt=dt)

    match.teams["yellow"].frame = record
    match.run(seconds=20.0)
    assert len(frames) > 1000
    step, fused = _pair(match.world, 5, "bezier")
    for frame in frames:
        _agree(step, fused, frame)


@needs_kernels
@pytest.mark.parametrize(
    "league, n, planner",
    [("middle", 5, "bezier_like"), ("small", 3, "bezier"), ("middle", 1, "bezier_like")],
)
def test_fused_frame_is_the_stepwise_frame_on_random_scenes(league, n, planner):
    from mirosot_sim.physics import World

    world = World.from_config(league, blue=n, yellow=n)
    step, fused = _pair(world, n, planner)
    for frame in _scenes(world, n, 1200, seed=10 + n):  # restarts, stalls, agent orders
        _agree(step, fused, frame)


@needs_kernels
def test_a_team_of_mixed_or_baseline_planners_is_not_fused():
    from mirosot_sim.physics import World

    world = World.from_config("middle")
    lg = world.league
    for planners in ("straight", "bezier_like,bezier,bezier_like,bezier,bezier", "univector"):
        team = Team(
            "blue", 5, world.pitch, world.robot, world.ball_radius, lg.ball.rolling_resistance,
            planners, strike=strike_config(lg),
        )  # fmt: skip
        assert not team.fused
