"""Law 8: a penalty kick when a team crowds its own goal area."""

from __future__ import annotations

import math

import numpy as np
from referee_helpers import assert_clear, park_all, run

from mirosot_sim.referee import laws


def crowd(world, team: str, side: int, n: int = 2) -> None:
    """Put robots 0..n-1 of ``team`` in the goal area of the goal on ``side``."""
    p = world.pitch
    x = side * (p.half_length - p.goal_area_depth / 2)
    ys = np.linspace(-p.goal_area_half_width + 0.06, p.goal_area_half_width - 0.06, n)
    for i, y in enumerate(ys):
        world.place_robot(team, i, x, float(y), 0.0)
    assert p.in_goal_area(world.state().robots[team][:n, :2], side).all()


def assert_penalty_placement(world, ref, attacker: str, defender: str, side: int) -> None:
    p = world.pitch
    s = world.state()
    spot = p.penalty_spot(side)
    np.testing.assert_array_equal(s.ball, [*spot, 0.0, 0.0])
    att = s.robots[attacker]
    k = int(np.argmin(np.hypot(*(att[:, :2] - spot).T)))
    taker = att[k]
    # just behind the ball (further from the goal, on the line to it), facing the goal
    assert (taker[0] - spot[0]) * side < 0 and abs(taker[1]) < 1e-9
    assert np.hypot(*(taker[:2] - spot)) < 2 * world.robot.size
    assert math.isclose(math.cos(taker[2]), side)
    keeper = s.robots[defender][0]
    np.testing.assert_allclose(keeper[:2], [side * p.half_length, 0.0], atol=1e-12)
    assert math.isclose(math.cos(keeper[2]), -side)
    # everyone else in the half away from that goal
    others = np.concatenate([np.delete(att, k, axis=0), s.robots[defender][1:]])
    assert (others[:, 0] * side < 0).all()
    assert_clear(world)


def test_two_defenders_in_their_goal_area_give_a_penalty_after_the_crowding_time(match):
    world, ref = match()
    rules = world.league.rules
    park_all(world)
    crowd(world, "blue", -1)
    placed_at = world.t
    events = []
    while not events:
        world.step(1)
        events = ref.update()
        assert world.t - placed_at <= rules.crowding_seconds + 1.0
    assert [(e.kind, e.team) for e in events] == [("penalty_kick", "yellow")]
    e = events[0]
    dt = world.control_dt
    assert rules.crowding_seconds <= e.t - placed_at + 1e-9
    assert e.t - placed_at <= rules.crowding_seconds + 2 * dt + 1e-9
    assert (e.x, e.y) == tuple(world.pitch.penalty_spot(-1))
    assert ref.kicking_team == "yellow"
    assert_penalty_placement(world, ref, "yellow", "blue", -1)


def test_one_robot_in_the_goal_area_is_allowed(match):
    world, ref = match()
    park_all(world)
    crowd(world, "yellow", 1, n=1)
    assert run(world, ref, world.league.rules.crowding_seconds + 1.0) == []


def test_attackers_in_the_opponents_goal_area_are_no_penalty(match):
    world, ref = match()
    park_all(world)
    crowd(world, "blue", 1, n=2)  # blue robots in yellow's goal area: a goal kick, if any
    events = run(world, ref, world.league.rules.crowding_seconds + 1.0)
    assert "penalty_kick" not in [e.kind for e in events]


def test_the_crowding_time_is_the_configured_one_to_the_frame(match):
    world, ref = match(crowding_seconds=0.75)
    park_all(world)
    crowd(world, "blue", -1)
    dt = world.control_dt
    # the first frame with both inside starts the clock: a frame short of the time, nothing
    assert run(world, ref, 0.75 - dt) == []
    (e,) = run(world, ref, 2 * dt)
    assert (e.kind, e.team) == ("penalty_kick", "yellow")
    assert "2 blue robots in their goal area" in e.detail


def test_the_number_allowed_in_the_goal_area_is_configured(match):
    world, ref = match(goal_area_max_defenders=2)
    park_all(world)
    crowd(world, "yellow", 1, n=2)
    assert run(world, ref, world.league.rules.crowding_seconds + 0.5) == []
    crowd(world, "yellow", 1, n=3)
    events = run(world, ref, world.league.rules.crowding_seconds + 0.5)
    assert [(e.kind, e.team) for e in events] == [("penalty_kick", "blue")]


def test_leaving_the_goal_area_in_time_restarts_the_crowding_clock(match):
    world, ref = match(crowding_seconds=1.0)
    park_all(world)
    for _ in range(3):
        crowd(world, "yellow", 1)
        assert run(world, ref, 0.8) == []
        world.place_robot("yellow", 1, 0.3, 0.0, 0.0)
        assert run(world, ref, 0.2) == []


def test_crowding_after_half_time_is_judged_at_the_swapped_goal(match):
    world, ref = match(half_seconds=2.0, crowding_seconds=0.5)
    while ref.half == 1:
        world.step(1)
        ref.update()
    park_all(world)
    crowd(world, "blue", 1, n=3)  # +x is blue's goal now
    events = run(world, ref, 1.0)
    assert [(e.kind, e.team) for e in events] == [("penalty_kick", "yellow")]
    assert_penalty_placement(world, ref, "yellow", "blue", 1)


def test_a_robot_inside_the_goal_itself_counts_as_in_the_goal_area(match):
    world, ref = match(crowding_seconds=0.5)
    park_all(world)
    p = world.pitch
    world.place_robot("yellow", 0, p.half_length + p.goal_depth / 2, 0.0, math.pi)  # in goal
    world.place_robot("yellow", 1, p.half_length - 0.05, 0.15, math.pi)
    xy = world.state().robots["yellow"][:2, :2]
    assert laws.in_own_goal_area(p, xy, np.array([1, 1])).all()
    events = run(world, ref, 1.0)
    assert [(e.kind, e.team) for e in events] == [("penalty_kick", "blue")]
    assert_penalty_placement(world, ref, "blue", "yellow", 1)
