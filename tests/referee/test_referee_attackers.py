"""Attackers in the goal area: more than ``goal_area_max_attackers`` robots of a team with
their centres in the other team's goal area for ``attacker_crowding_seconds`` give the
defending team a goal kick."""

from __future__ import annotations

import math

import numpy as np
from referee_helpers import assert_clear, park_all, run
from test_referee_penalty import crowd


def test_two_attackers_in_the_goal_area_give_the_defenders_a_goal_kick(match):
    world, ref = match(attacker_crowding_seconds=0.6)
    p = world.pitch
    park_all(world)
    world.place_ball(p.half_length - 0.30, -0.12)  # near the area, -y side
    crowd(world, "blue", 1, n=2)  # blue attack +x: yellow's goal area
    dt = world.control_dt
    assert run(world, ref, 0.6 - dt) == []  # a frame short of the time: nothing
    (e,) = run(world, ref, 2 * dt)
    assert (e.kind, e.team) == ("goal_kick", "yellow")
    assert "2 blue robots in yellow's goal area" in e.detail
    s = world.state()
    ball = s.ball[:2]
    # the goal kick spot: yellow's goal area front line, on the side the ball was
    assert p.in_goal_area(ball, 1) and ball[1] < 0 and (s.ball[2:] == 0).all()
    assert (e.x, e.y) == tuple(ball)
    assert not p.in_penalty_area(s.robots["blue"][:, :2], 1).any()  # the attackers left
    assert ref.kicking_team == "yellow"
    assert_clear(world)


def test_one_attacker_in_the_goal_area_is_allowed(match):
    world, ref = match()
    park_all(world)
    crowd(world, "yellow", -1, n=1)  # yellow attack -x
    assert run(world, ref, world.league.rules.attacker_crowding_seconds + 1.0) == []


def test_with_none_allowed_one_attacker_gives_a_goal_kick(match):
    world, ref = match(goal_area_max_attackers=0)
    park_all(world)
    crowd(world, "yellow", -1, n=1)
    events = run(world, ref, world.league.rules.attacker_crowding_seconds + 0.1)
    assert [(e.kind, e.team) for e in events] == [("goal_kick", "blue")]


def test_an_attacker_and_the_keeper_in_the_goal_area_are_neither_law(match):
    world, ref = match()
    park_all(world)
    p = world.pitch
    world.place_robot("blue", 0, -p.half_length + 0.04, 0.0, 0.0)  # blue's keeper at home
    world.place_robot("yellow", 1, -p.half_length + 0.10, 0.15, math.pi)  # one attacker
    assert run(world, ref, 2.0) == []


def test_attackers_leaving_in_time_restart_the_clock(match):
    world, ref = match(attacker_crowding_seconds=1.0)
    park_all(world)
    for _ in range(3):
        crowd(world, "blue", 1, n=2)
        assert run(world, ref, 0.8) == []
        world.place_robot("blue", 1, 0.3, 0.0, 0.0)
        assert run(world, ref, 0.3) == []


def test_attackers_after_half_time_are_judged_at_the_goal_they_now_attack(match):
    world, ref = match(half_seconds=2.0, attacker_crowding_seconds=0.5)
    while ref.half == 1:
        world.step(1)
        ref.update()
    park_all(world)
    crowd(world, "blue", -1, n=2)  # blue attack -x now
    events = run(world, ref, 1.0)
    assert [(e.kind, e.team) for e in events] == [("goal_kick", "yellow")]
    assert world.pitch.in_goal_area(world.state().ball[:2], -1)
    blue = world.state().robots["blue"][:, :2]
    assert not world.pitch.in_penalty_area(blue, -1).any()


def test_defenders_crowding_and_attackers_together_give_the_penalty(match):
    """Both laws broken at once at one goal: Law 8 is judged first."""
    world, ref = match()
    park_all(world)
    p = world.pitch
    x = p.half_length - p.goal_area_depth / 2
    for i, y in enumerate((-0.2, -0.07)):
        world.place_robot("yellow", i, x, y, math.pi)  # two defenders
    for i, y in enumerate((0.07, 0.2)):
        world.place_robot("blue", i, x, y, 0.0)  # two attackers
    xy = world.state().all_robots()[:, :2]
    assert np.count_nonzero(p.in_goal_area(xy, 1)) == 4
    events = run(world, ref, 1.2)
    assert [(e.kind, e.team) for e in events] == [("penalty_kick", "blue")]
