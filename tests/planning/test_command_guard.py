"""The command guard: a robot turning or driving beside another robot does not sweep its
corners into it, in the physics; commands with nothing in the way pass unchanged; the
compiled guard is the reference's arithmetic."""

from __future__ import annotations

import math

import numpy as np
import pytest

from mirosot_sim.config import load_league
from mirosot_sim.physics import World
from mirosot_sim.physics.contacts import BALL, EpisodeCounter
from planners import accel
from planners.guard import GuardConfig, gap, guard_wheels

LEAGUE = load_league("middle")
SPIN = 40.0  # rad/s at the wheels, opposite ways: a turn on the spot at ~12 rad/s


def _turn_beside(others, seconds=1.5, guarded=True, wheels=(-SPIN, SPIN)):
    """The blue robot at (0, 0) facing +x, at rest, commanded ``wheels`` every frame among
    still yellow robots (x, y, θ): (contact episodes of the blue robot, its heading turned
    through in rad, its final position)."""
    world = World(LEAGUE, blue=1, yellow=len(others))
    cfg = GuardConfig.for_robot(world.robot)
    world.reset()
    world.place_ball(-0.9, 0.7)  # out of the way
    world.place_robot("blue", 0, 0.0, 0.0, 0.0)
    for i, pose in enumerate(others):
        world.place_robot("yellow", i, *pose)
    episodes, contacts, turned, last = EpisodeCounter(), 0, 0.0, 0.0
    for _ in range(int(seconds / world.control_dt)):
        s = world.state()
        me = s.robots["blue"][0]
        cmd = guard_wheels(cfg, wheels, me, s.robots["yellow"]) if guarded else wheels
        world.set_wheel_speeds("blue", 0, *cmd)
        world.step(1)
        c = world.contacts
        contacts += sum(1 for a, b in episodes.update(c) if a == 0 and b != BALL)
        th = world.state().robots["blue"][0][2]
        turned += abs(math.remainder(th - last, 2 * math.pi))
        last = th
    return contacts, turned, world.state().robots["blue"][0][:2]


@pytest.mark.parametrize(
    "other",
    [(0.0, 0.085, 0.0), (0.0, -0.09, 0.3), (0.083, 0.0, 0.0), (-0.1, 0.01, 0.7)],
)
def test_a_turn_on_the_spot_beside_a_robot_does_not_touch_it(other):
    """Beside, ahead of or behind a robot with 5–15 mm between their faces: unguarded, the
    turn sweeps a corner (5.3 cm from the centre) into it; guarded, the robot first backs
    off along its axis, then turns, and never touches."""
    bare, _, _ = _turn_beside([other], guarded=False)
    assert bare >= 1
    assert gap(0, 0, 0, *other, 0.0375) > 0.004  # apart at the start
    touched, turned, _ = _turn_beside([other])
    assert touched == 0
    assert turned > math.pi  # it still turns, half a turn and more in 1.5 s


def test_between_two_robots_it_backs_out_and_touches_neither():
    """Wedged side on between a robot ahead and one beside it, the turn waits until the
    robot has backed out."""
    others = [(0.085, 0.0, 0.0), (0.0, 0.085, 0.0)]
    assert _turn_beside(others, guarded=False)[0] >= 1
    touched, turned, end = _turn_beside(others, seconds=2.0)
    assert touched == 0 and turned > math.pi
    assert end[0] < -0.01  # it backed away from the robot ahead


def test_commands_with_nothing_near_pass_unchanged():
    cfg = GuardConfig()
    me = [0.0, 0.0, 0.3, 0.5, 0.2, 1.0]
    far = [[0.5, 0.0, 0.0, 0.0, 0.0, 0.0], [0.0, -0.45, 1.0, 0.0, 0.0, 0.0]]
    for wheels in ((30.0, 35.0), (-40.0, 40.0), (0.0, 0.0), (80.0, 80.0)):
        assert guard_wheels(cfg, wheels, me, far) == wheels
        assert guard_wheels(cfg, wheels, me, []) == wheels
    # a robot 20 cm away: a turn on the spot cannot reach it
    near = [[0.2, 0.0, 0.0, 0.0, 0.0, 0.0]]
    assert guard_wheels(cfg, (-40.0, 40.0), [0, 0, 0, 0, 0, 0], near) == (-40.0, 40.0)
    off = GuardConfig(horizon=0.0)
    beside = [[0.0, 0.085, 0.0, 0.0, 0.0, 0.0]]
    assert guard_wheels(off, (-40.0, 40.0), [0, 0, 0, 0, 0, 0], beside) == (-40.0, 40.0)


def test_a_robot_driving_in_is_not_met_head_on():
    """Driving at 1 m/s at a robot 12 cm ahead: the guard brakes it short (the path's
    own braking is not in this test: the set-points alone say drive on)."""
    contacts, _, end = _turn_beside([(0.2, 0.0, 0.0)], seconds=1.0, wheels=(40.0, 40.0))
    assert contacts == 0 and end[0] < 0.2 - 0.075
    assert _turn_beside([(0.2, 0.0, 0.0)], seconds=1.0, guarded=False, wheels=(40.0, 40.0))[0]


def test_the_gap_of_two_squares():
    half = 0.0375
    assert gap(0, 0, 0, 0.085, 0, 0, half) == pytest.approx(0.01)
    assert gap(0, 0, 0, 0.085, 0, math.pi / 2, half) == pytest.approx(0.01)
    # corner to face: the corner 5.3 cm out reaches 0.085 - 0.0375 - 0.053
    assert gap(0, 0, math.pi / 4, 0.1, 0, 0, half) == pytest.approx(0.1 - 0.0375 - half * 2**0.5)
    assert gap(0, 0, 0, 0.05, 0.0, 0.0, half) < 0  # overlapping


@pytest.mark.parametrize("bad", [{"horizon": -0.1}, {"gap": math.nan}, {"steps": 0}])
def test_bad_guard_values_are_named(bad):
    (key,) = bad
    with pytest.raises(ValueError, match=key):
        GuardConfig(**bad)
    with pytest.raises(ValueError, match="unknown guard parameter"):
        GuardConfig.for_robot(World(LEAGUE, blue=1, yellow=0).robot, nope=1.0)


@pytest.mark.skipif(not accel.available(), reason="numba is not installed")
def test_the_compiled_guard_is_the_reference():
    from planners.guard_kernel import guard_row

    cfg = GuardConfig()
    vec = cfg.vector()
    rng = np.random.default_rng(5)
    changed = 0
    for _ in range(400):
        k = int(rng.integers(1, 5))
        me = np.r_[rng.uniform(-0.05, 0.05, 2), rng.uniform(-np.pi, np.pi), rng.normal(0, 0.5, 2),
                   rng.normal(0, 5)]  # fmt: skip
        bodies = np.c_[rng.uniform(-0.15, 0.15, (k, 2)), rng.uniform(-np.pi, np.pi, k),
                       rng.normal(0, 0.3, (k, 2)), np.zeros(k)]  # fmt: skip
        bodies = bodies[np.hypot(*(bodies[:, :2] - me[:2]).T) > 0.08]
        wheels = rng.uniform(-80, 80, 2)
        # a keep-out box a few centimetres ahead or behind, or none
        box = (float(rng.choice([-1.0, 0.0, 1.0])), float(rng.uniform(-0.08, 0.08)), 0.3)
        want = guard_wheels(cfg, wheels, me.tolist(), bodies.tolist(), box)
        got = wheels.copy()
        guard_row(vec, got, me, bodies, np.zeros(len(bodies), dtype=bool), np.array(box))
        assert got == pytest.approx(want, abs=1e-9)
        changed += want != tuple(wheels)
    assert changed > 50  # the scenes exercise the guard, not only the pass-through


@pytest.mark.skipif(not accel.available(), reason="numba is not installed")
def test_a_teams_compiled_guard_is_its_reference_over_a_recorded_match():
    """``Team.guard`` compiled (``guard_kernel.guard_team``) and in Python, on the frames
    of a match (random set-points, so that the guard has work): the same set-points."""
    from mirosot_sim.match import Match

    match = Match.from_config("middle", blue="bezier_like", yellow="bezier", seed=3)
    team = match.teams["yellow"]
    frames = []
    spy = team.frame

    def record(own, others, ball, side, targets=None, *, game=None, dt):
        plan, wheels = spy(own, others, ball, side, targets, game=game, dt=dt)
        frames.append((own.copy(), others.copy(), ball.copy(), side, plan.run_in, plan.keep))
        return plan, wheels

    team.frame = record
    match.run(seconds=12.0)
    rng = np.random.default_rng(0)
    changed = 0
    for own, others, ball, side, run_in, keep in frames[::3]:
        wheels = rng.uniform(-60, 60, (len(own), 2))
        with accel.forced(True):
            fast = team.guard(wheels.copy(), own, others, ball, side, run_in, keep)
        with accel.forced(False):
            slow = team.guard(wheels.copy(), own, others, ball, side, run_in, keep)
        np.testing.assert_allclose(fast, slow, rtol=0, atol=1e-9)
        changed += int((fast != wheels).any())
    assert changed > 20


def test_what_the_guard_commands_instead_keeps_out_of_the_keep_out_box():
    """A robot turning on the spot with a robot right behind it would back off forwards;
    with its goal area's keep-out box 2 cm ahead it brakes instead (a second robot in the
    goal area is a penalty kick), and inside the box already it is not held to it."""
    cfg = GuardConfig()
    me, behind = [0.85, 0.0, 0.0, 0.0, 0.0, 0.0], [[0.765, 0.0, 0.0, 0.0, 0.0, 0.0]]
    turn = (-SPIN, SPIN)
    r = cfg.wheel_radius
    forward = (cfg.back_speed / r, cfg.back_speed / r)
    assert guard_wheels(cfg, turn, me, behind) == pytest.approx(forward)
    box = (1.0, 0.87, 0.4)  # side, front line, half width (m)
    assert guard_wheels(cfg, turn, me, behind, box) == (0.0, 0.0)
    inside = (1.0, 0.80, 0.4)
    assert guard_wheels(cfg, turn, me, behind, inside) == pytest.approx(forward)
    # the command itself is the controller's: driving on into the box passes
    assert guard_wheels(cfg, forward, me, behind, box) == forward
