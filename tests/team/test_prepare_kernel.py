"""The compiled team preparation (``prepare_kernel``) is ``Team.prepare``'s Python.

Two teams, one on each code path, are fed the same frames (recorded from a match, then
random scenes held still long enough to stall, at every restart and with an agent's
orders) and must agree on everything they hand the planners and on what they remember.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from mirosot_sim.match import Match
from mirosot_sim.physics import World
from mirosot_sim.state import GameState
from mirosot_sim.team import Role, Team
from mirosot_sim.team.striking import strike_config
from planners import accel

needs_kernels = pytest.mark.skipif(
    not accel.available(), reason="compiled kernels are off (MIROSOT_NUMPY=1 or no numba)"
)


def _pair(league: str, n: int, roles=None) -> tuple[Team, Team, World]:
    world = World.from_config(league, blue=n, yellow=n)
    lg = world.league
    teams = []
    for on in (False, True):
        with accel.forced(on):
            team = Team(
                "blue", n, world.pitch, world.robot, world.ball_radius,
                lg.ball.rolling_resistance, "bezier_like", strike=strike_config(lg),
                roles=roles, free_ball_distance=0.25,
            )  # fmt: skip
        teams.append(team)
    return teams[0], teams[1], world


def _restarts(pitch) -> list[GameState | None]:
    hl = pitch.half_length
    return [
        None,
        GameState("play"),
        GameState("kickoff", "blue", (0.0, 0.0)),
        GameState("kickoff", "yellow", (0.0, 0.0)),
        GameState("free_ball", None, (0.55, -0.6)),
        GameState("free_ball", None, (-0.55, 0.6)),
        GameState("penalty_kick", "blue", (0.75, 0.0)),
        GameState("penalty_kick", "yellow", (-0.75, 0.0)),
        GameState("goal_kick", "blue", (-hl + 0.2, 0.1)),
        GameState("goal_kick", "yellow", (-hl + 0.2, -0.1)),
    ]


def _agree(ref: Team, fast: Team, frame) -> None:
    own, others, ball, side, game, targets = frame
    with accel.forced(False):
        p = ref.prepare(own, others, ball, side, targets, game=game)
    with accel.forced(True):
        c = fast.prepare(own, others, ball, side, targets, game=game)
    assert c.roles == p.roles
    for key in ("goals", "arrive", "run_in", "starts", "omega"):
        np.testing.assert_allclose(getattr(c, key), getattr(p, key), rtol=0, atol=1e-12)
    rp, rc = p.requests[0][2], c.requests[0][2]
    np.testing.assert_allclose(rc.obstacles, rp.obstacles, rtol=0, atol=0)
    for key in ("touch", "keep_out", "faces", "run_in"):
        np.testing.assert_array_equal(getattr(rc, key), getattr(rp, key))
    np.testing.assert_array_equal(fast._state, ref._state)
    np.testing.assert_allclose(fast._back_to, ref._back_to, rtol=0, atol=1e-12)
    assert fast.roles.striker == ref.roles.striker


def _scenes(world: World, n: int, frames: int, seed: int):
    """Random scenes, each held for 60 frames (robots still: they stall and back off),
    under every restart in turn, some with an agent's orders for the last robot."""
    p, rng = world.pitch, np.random.default_rng(seed)
    hl, hw = p.half_length, p.half_width
    games = _restarts(p)
    for k in range(frames // 60):
        own, others = np.zeros((n, 6)), np.zeros((n, 6))
        for rows in (own, others):
            rows[:, 0] = rng.uniform(-hl + 0.05, hl - 0.05, n)
            rows[:, 1] = rng.uniform(-hw + 0.05, hw - 0.05, n)
            rows[:, 2] = rng.uniform(-math.pi, math.pi, n)
        if k % 3 == 0:  # the keeper on its line, and a ball near it
            own[0, :3] = (-hl + 0.04, rng.uniform(-0.2, 0.2), math.pi / 2)
            ball = np.array([-hl + rng.uniform(0.03, 0.3), rng.uniform(-0.35, 0.35), 0, 0])
        elif k % 3 == 1:  # by a wall or in a corner
            ball = np.array([math.copysign(hl - 0.05, rng.uniform(-1, 1)), hw - 0.06, 0, 0])
            ball[0] *= rng.uniform(0.5, 1.0)
        else:  # anywhere, rolling
            ball = np.array([rng.uniform(-hl, hl) * 0.9, rng.uniform(-hw, hw) * 0.9, 0, 0])
            ball[2:] = rng.normal(0.0, 0.8, 2)
        if k % 5 == 0:  # an opponent at the ball, contesting it
            others[0, :2] = ball[:2] + rng.normal(0.0, 0.04, 2)
        game = games[k % len(games)]
        targets = None
        if k % 4 == 3:
            targets = (np.array([n - 1]), np.array([[0.3, -0.2, 0.5, rng.uniform(0, 1)]]))
        side = -1 if k % 2 == 0 else 1
        for j in range(60):
            moving = own.copy()
            if j < 8:  # moving at first: the stall count restarts
                moving[:, 3:5] = rng.normal(0.0, 0.3, (n, 2))
            yield moving, others, ball, side, game, targets


@needs_kernels
def test_compiled_preparation_is_the_python_over_a_recorded_match():
    with accel.forced(True):
        match = Match.from_config("middle", blue="bezier_like", yellow="bezier", seed=3)
    frames = []
    match.teams["blue"]._fused = None  # step by step, through prepare (frame_kernel fuses it)
    spy = match.teams["blue"].prepare

    def record(own, others, ball, side, targets=None, *, game=None):
        frames.append((own.copy(), others.copy(), ball.copy(), side, game, targets))
        return spy(own, others, ball, side, targets, game=game)

    match.teams["blue"].prepare = record
    with accel.forced(True):
        match.run(seconds=30.0)
    assert len(frames) > 1500
    ref, fast, _ = _pair("middle", 5)
    for frame in frames:
        _agree(ref, fast, frame)


@needs_kernels
@pytest.mark.parametrize("league, n", [("middle", 5), ("small", 3), ("middle", 2)])
def test_compiled_preparation_is_the_python_on_random_scenes(league, n):
    ref, fast, world = _pair(league, n)
    backed = 0
    for frame in _scenes(world, n, 3000, seed=n):
        _agree(ref, fast, frame)
        backed += int(np.any(ref._state[2] > 0))
    assert backed > 100  # stalled robots backed off, on both paths alike


@needs_kernels
def test_compiled_preparation_keeps_fixed_roles_and_a_lone_robot():
    for n, roles in ((1, None), (2, [Role.GOALKEEPER, Role.DEFENDER]), (1, [Role.GOALKEEPER])):
        ref, fast, world = _pair("middle", n, roles)
        for frame in _scenes(world, n, 600, seed=7):
            _agree(ref, fast, frame)
        assert ref.roles.roles == (roles or [Role.STRIKER])
