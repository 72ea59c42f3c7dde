"""The command guard never holds a robot where staying is a penalty kick: a field robot in
its own goal area, or in its own penalty area with more of its team in it than the laws
allow, drives out as planned, pushing through the robot in its way; elsewhere the same
command is guarded. Judged in the physics against the league's crowding time."""

from __future__ import annotations

import math

import numpy as np
import pytest

from mirosot_sim.physics import World
from mirosot_sim.referee.laws import in_penalty_area_grown
from mirosot_sim.team import Team
from mirosot_sim.team.striking import strike_config
from planners import accel

OUT = 30.0  # rad/s on both wheels: 0.75 m/s forwards
AHEAD = (0.08, 0.05)  # m: where the opponent stands, ahead and to the left


def _team(world: World, n: int, compiled: bool) -> Team:
    lg = world.league
    with accel.forced(compiled):
        return Team(
            "blue", n, world.pitch, world.robot, world.ball_radius, lg.ball.rolling_resistance,
            "bezier_like", strike=strike_config(lg),
            penalty_area_max=lg.rules.penalty_area_max_defenders,
        )  # fmt: skip


def _drive_out(blue, keep, mover, seconds, compiled, aside=AHEAD[1]):
    """Blue robots at poses ``blue`` (x, y, θ), a still yellow robot 8 cm ahead of robot
    ``mover`` (5 mm between their faces) and ``aside`` m to its left (its corner in the
    way); ``mover`` commanded straight ahead each frame
    through the team's guard (side +1: blue defends +x), the others held still. The
    mover's x after each frame (m)."""
    world = World.from_config("middle", blue=len(blue), yellow=1)
    team = _team(world, len(blue), compiled)
    world.reset()
    world.place_ball(-0.9, 0.7)
    for i, pose in enumerate(blue):
        world.place_robot("blue", i, *pose)
    x, y, th = blue[mover]
    c, s_ = math.cos(th), math.sin(th)
    ahead = AHEAD[0]
    world.place_robot("yellow", 0, x + ahead * c - aside * s_, y + ahead * s_ + aside * c, th)
    xs = []
    with accel.forced(compiled):
        for _ in range(int(seconds / world.control_dt)):
            s = world.state()
            wheels = np.zeros((len(blue), 2))
            wheels[mover] = OUT
            own, others = s.robots["blue"].copy(), s.robots["yellow"].copy()
            team.guard(wheels, own, others, s.ball.copy(), 1, None, np.asarray(keep, np.intp))
            world.set_all_wheel_speeds(np.vstack([wheels, np.zeros((1, 2))]))
            world.step(1)
            xs.append(float(world.state().robots["blue"][mover][0]))
    return np.array(xs), world


@pytest.fixture(params=[False, True], ids=["python", "compiled"])
def compiled(request) -> bool:
    """Both of the team guard's code paths."""
    if request.param and not accel.available():
        pytest.skip("numba is not installed")
    return request.param


def test_a_robot_in_its_own_goal_area_pushes_its_way_out(compiled):
    world = World.from_config("middle", blue=2, yellow=1)
    p, rules = world.pitch, world.league.rules
    hl = p.half_length
    keeper = (hl - 0.05, 0.25, math.pi / 2)
    inside = (hl - 0.5 * p.goal_area_depth, 0.0, math.pi)  # facing out of the area
    xs, _ = _drive_out([keeper, inside], [0, 1], 1, rules.crowding_seconds, compiled)
    line = hl - p.goal_area_depth
    out = np.flatnonzero(xs < line)
    assert out.size, f"still in its goal area after {rules.crowding_seconds} s: x {xs[-1]:.3f}"
    # the same robot and opponent outside the area: the guard holds it off the opponent
    outside = (0.2, 0.0, math.pi)
    xs, _ = _drive_out([keeper, outside], [0, 1], 1, 0.5, compiled)
    assert xs[-1] > 0.2 - 0.08 + 0.075  # it never reached the opponent's place


def test_a_fourth_robot_in_the_penalty_area_is_not_held_in_it(compiled):
    world = World.from_config("middle", blue=4, yellow=1)
    p, rules = world.pitch, world.league.rules
    hl, front = p.half_length, p.half_length - p.penalty_area_depth
    keeper = (hl - 0.05, 0.0, math.pi / 2)
    backs = [(front + 0.05, 0.3, 0.0), (front + 0.05, -0.3, 0.0)]
    mover = (front + 0.06, 0.1, math.pi)
    assert rules.penalty_area_max_defenders == 3
    xs, _ = _drive_out([keeper, *backs, mover], [0, 1, 1, 1], 3, 1.0, compiled)
    assert xs.min() < front - p.penalty_arc_depth  # out within the crowding time
    assert rules.penalty_area_crowding_seconds >= 1.0
    # three in the area is allowed: the third is guarded as anywhere
    xs, _ = _drive_out([keeper, backs[0], mover], [0, 1, 1], 2, 0.5, compiled)
    assert xs.min() > front + 0.06 - 0.08 + 0.075


@pytest.mark.skipif(not accel.available(), reason="numba is not installed")
def test_the_teams_penalty_area_is_the_referees():
    from mirosot_sim.team.prepare_kernel import _in_penalty_area

    world = World.from_config("middle", blue=1, yellow=0)
    p = world.pitch
    tp = _team(world, 1, True)._kernel[1]
    rng = np.random.default_rng(5)
    xy = rng.uniform([0.5, -0.6], [1.2, 0.6], (4000, 2))
    for side in (1, -1):
        pts = xy * [side, 1]
        ref = in_penalty_area_grown(p, pts, side, 0.0)
        ours = [_in_penalty_area(side * x, y, tp, 0.0) for x, y in pts]
        assert ref.sum() > 400 and (~ref).sum() > 400
        assert list(ref) == ours


@pytest.mark.skipif(not accel.available(), reason="numba is not installed")
def test_the_compiled_release_is_the_reference():
    from mirosot_sim.team.tactics import must_leave

    world = World.from_config("middle", blue=5, yellow=0)
    team = _team(world, 5, True)
    kernel, tp, _ = team._kernel
    front, half = team._keep_out
    rng = np.random.default_rng(9)
    hits = 0
    for _ in range(3000):
        side = int(rng.choice([-1, 1]))
        own = np.zeros((5, 6))
        own[:, 0] = side * rng.uniform(0.55, 1.1, 5)
        own[:, 1] = rng.uniform(-0.5, 0.5, 5)
        keep = np.array([0, side, side, side, side], dtype=np.intp)
        got = np.zeros(5, dtype=np.bool_)
        kernel.free_robots(own, keep, float(side), tp, front, half, got)
        want = must_leave(own.tolist(), keep.tolist(), side, world.pitch, 3, front, half)
        assert list(got) == want
        hits += int(got.any())
    assert hits > 300
