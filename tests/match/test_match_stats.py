"""The statistics measured by the physics: contact episodes and impulses from pymunk's
collision callbacks, own goals from the ball's touches, time in the own goal area, the
planners' not-clear paths and the referee's calls, in scenes built for each."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from mirosot_sim import World
from mirosot_sim.config import GRAVITY
from mirosot_sim.match import Match, StatsKeeper, WheelCommand
from mirosot_sim.match.stats import EPISODE_HOLD_S
from mirosot_sim.referee import Event

SIDES = {"blue": -1, "yellow": 1}


def keeper_for(world: World) -> StatsKeeper:
    spec = world.robot
    return StatsKeeper(
        world.pitch, world.team_sizes, spec.size, spec.radius, world.ball_radius, world.control_dt
    )


def play(world: World, stats: StatsKeeper, frames: int, plans=None) -> list:
    """Step ``frames`` frames counting each; returns the states after each."""
    out = []
    for _ in range(frames):
        before = world.state()
        world.step(1)
        stats.update(before, world.state(), SIDES, world.contacts, plans)
        out.append(world.state())
    return out


def test_a_robot_pushing_a_braked_team_mate_is_one_own_contact_carrying_its_friction():
    """Blue 0 at 1 m/s runs into blue 1 (motors stopped) and pushes it along: one own-team
    episode, and the contact's impulse per frame is what it takes to slide the braked robot:
    the tyres' grip μ·m·g and the rolling resistance c·m·g, less its own deceleration."""
    world = World.from_config("middle", blue=2, yellow=1)
    spec = world.robot
    world.place_ball(0.6, 0.6)
    world.place_robot("yellow", 0, 0.6, -0.6, 0.0)
    world.place_robot("blue", 0, -0.3, 0.0, 0.0, speed=1.0)  # its motors hold 1 m/s
    world.place_robot("blue", 1, 0.0, 0.0, 0.0)
    stats = keeper_for(world)
    states = play(world, stats, 15)  # the hit
    before = stats.teams["blue"].own_contact_impulse
    frames = 30
    states += play(world, stats, frames)  # pushing it along
    blue, yellow = stats.teams["blue"], stats.teams["yellow"]
    assert (blue.own_contacts, blue.opponent_contacts, blue.collisions) == (1, 0, 1)
    assert (yellow.own_contacts, yellow.opponent_contacts, yellow.collisions) == (0, 0, 0)
    v = [s.robots["blue"][1, 3] for s in states[-frames - 1 :]]
    assert min(v) > 0.3  # sliding all along
    decel = (v[0] - v[-1]) / (frames * world.control_dt)
    force = (spec.wheel_friction + spec.rolling_resistance) * spec.mass * GRAVITY
    expect = (force - spec.mass * decel) * frames * world.control_dt
    assert blue.own_contact_impulse - before == pytest.approx(expect, rel=0.03)
    assert yellow.own_contact_impulse == yellow.opponent_contact_impulse == 0.0


@pytest.mark.parametrize("rammer", ["blue", "yellow"])
def test_an_opponent_contact_is_counted_once_for_the_robot_that_drove_into_the_other(rammer):
    world = World.from_config("middle", blue=1, yellow=1)
    world.place_ball(0.6, 0.6)
    other = "yellow" if rammer == "blue" else "blue"
    world.place_robot(rammer, 0, -0.3, 0.0, 0.0, speed=1.5)
    world.place_robot(other, 0, 0.0, 0.0, math.pi / 2)  # still, side on
    stats = keeper_for(world)
    play(world, stats, 40)
    r, o = stats.teams[rammer], stats.teams[other]
    assert (r.opponent_contacts, o.opponent_contacts) == (1, 0)
    assert r.opponent_contact_impulse > 0.0 and o.opponent_contact_impulse == 0.0
    assert r.own_contacts == o.own_contacts == 0
    assert r.collisions == o.collisions == 1  # both were in it


def test_a_contact_that_begins_again_within_the_hold_is_the_same_episode():
    world = World.from_config("middle", blue=2, yellow=0)
    world.place_ball(0.6, 0.6)
    size, dt = world.robot.size, world.control_dt
    stats = keeper_for(world)

    def touch(gap: float) -> None:  # face to face, ``gap`` m apart (< 0: overlapping)
        world.place_robot("blue", 0, -size / 2 - gap / 2, 0.0, 0.0)
        world.place_robot("blue", 1, size / 2 + gap / 2, 0.0, 0.0)

    def episodes() -> int:
        return stats.teams["blue"].own_contacts

    touch(-0.0005)
    play(world, stats, 2)
    assert episodes() == 1
    touch(0.05)
    play(world, stats, 2)
    assert not world.contacts.begins
    short = int((EPISODE_HOLD_S - 0.1) / dt)
    play(world, stats, short)
    touch(-0.0005)  # again within the hold: the same episode
    play(world, stats, 2)
    assert episodes() == 1 and world.contacts.touching == frozenset({(0, 1)})
    touch(0.05)
    play(world, stats, int((EPISODE_HOLD_S + 0.1) / dt))
    touch(-0.0005)  # again after the hold: a new one
    play(world, stats, 2)
    assert episodes() == 2


def test_field_robots_in_their_own_goal_area_are_timed_and_the_keeper_is_not():
    world = World.from_config("middle", blue=3, yellow=2)
    p = world.pitch
    world.place_ball(0.6, 0.6)
    x = -(p.half_length - p.goal_area_depth / 2)
    world.place_robot("blue", 0, x, 0.0, 0.0)  # the keeper (robot 0 by the roles' layout)
    world.place_robot("blue", 1, x, 0.15, 0.0)  # a field robot
    world.place_robot("blue", 2, 0.0, -0.5, 0.0)
    world.place_robot("yellow", 1, x, -0.15, 0.0)  # an attacker there: not its own area
    world.place_robot("yellow", 0, 0.5, 0.0, 0.0)
    stats = keeper_for(world)
    play(world, stats, 60)
    assert stats.teams["blue"].own_goal_area_s == pytest.approx(60 * world.control_dt, rel=1e-12)
    assert stats.teams["yellow"].own_goal_area_s == 0.0
    # with a plan that names robot 1 the keeper, robot 0 is the field robot: the same time
    roles = SimpleNamespace(roles=[1, 0, 2], batches=[])
    play(world, stats, 30, {"blue": roles, "yellow": None})
    assert stats.teams["blue"].own_goal_area_s == pytest.approx(90 * world.control_dt, rel=1e-12)


def test_not_clear_paths_are_counted_from_the_plans_batches():
    world = World.from_config("middle", blue=3, yellow=2)
    stats = keeper_for(world)
    batch = SimpleNamespace(points=np.zeros((3, 2, 2)), clear=np.array([True, False, True]))
    part = [SimpleNamespace(clear=False), SimpleNamespace(clear=False)]  # a list of Paths
    plans = {
        "blue": SimpleNamespace(roles=[0, 1, 2], batches=[(batch, None)]),
        "yellow": SimpleNamespace(roles=[0, 1], batches=[(part, np.array([0, 1]))]),
    }
    play(world, stats, 4, plans)
    out = stats.finish({"blue": 0, "yellow": 0}, {"blue": (0.0, 0), "yellow": (0.0, 0)})
    assert (out["blue"]["paths"], out["blue"]["paths_not_clear"]) == (12, 4)
    assert out["blue"]["not_clear_share"] == pytest.approx(1 / 3)
    assert (out["yellow"]["paths"], out["yellow"]["not_clear_share"]) == (8, 1.0)


def test_the_referees_calls_are_charged_to_the_teams():
    world = World.from_config("middle")
    stats = keeper_for(world)
    p = world.pitch
    calls = [
        Event(1.0, "penalty_kick", "yellow", *p.penalty_spot(-1)),
        Event(2.0, "goal_kick", "blue", -1.0, 0.1),
        Event(3.0, "free_ball", None, -p.free_ball_x, p.free_ball_y),  # blue's half
        Event(4.0, "free_ball", None, p.free_ball_x, p.free_ball_y),  # yellow's half
        Event(5.0, "free_ball", None, p.free_ball_x, -p.free_ball_y),
        Event(6.0, "separation", "yellow", 0.0, 0.0, "robot 2 to (0.1, 0.0)"),
    ]
    stats.called(calls, SIDES)
    b, y = stats.teams["blue"], stats.teams["yellow"]
    assert (b.penalties_conceded, y.penalties_conceded) == (1, 0)
    assert (b.goal_kicks_awarded, b.goal_kicks_conceded) == (1, 0)
    assert (y.goal_kicks_awarded, y.goal_kicks_conceded) == (0, 1)
    assert (b.free_balls, y.free_balls) == (1, 2)
    assert (b.separations, y.separations) == (0, 1)
    stats.called([Event(7.0, "free_ball", None, p.free_ball_x, 0.3)], {"blue": 1, "yellow": -1})
    assert (b.free_balls, y.free_balls) == (2, 2)  # after half time: +x is blue's half


@pytest.mark.parametrize("pusher,robot", [("blue", 0), ("blue", 1), ("yellow", 1)])
def test_a_goal_off_the_conceding_teams_robot_is_its_own_goal(pusher, robot):
    """A robot drives the ball into blue's goal (-x): blue's own goal when it is blue's, and
    its keeper's (robot 0 by the roles' layout) when it is the keeper."""
    match = Match.from_config("middle", blue_size=2, yellow_size=2, seed=0)
    w = match.world
    hl = w.pitch.half_length
    for k, (team, i) in enumerate((t, i) for t in ("blue", "yellow") for i in range(2)):
        w.place_robot(team, i, 0.2 + 0.2 * k, 0.6, 0.0)  # out of the way
    w.place_ball(-hl + 0.25, 0.0)
    w.place_robot(pusher, robot, -hl + 0.25 + w.robot.size / 2 + w.ball_radius + 0.01, 0.0, 0.0)
    drive = {(t, i): WheelCommand(0.0, 0.0) for t in ("blue", "yellow") for i in range(2)}
    drive[(pusher, robot)] = WheelCommand(-40.0, -40.0)  # backwards, towards -x
    goal = []
    for _ in range(120):
        goal = [e for e in match.step(drive) if e.kind == "goal"]
        if goal:
            break
    assert goal and goal[0].team == "yellow"
    stats = match.result().stats
    own = pusher == "blue"
    assert stats["blue"]["own_goals"] == int(own)
    assert stats["blue"]["own_goals_keeper"] == int(own and robot == 0)
    assert stats["yellow"]["own_goals"] == stats["yellow"]["own_goals_keeper"] == 0
    assert stats["blue"]["goals"] == 0 and stats["yellow"]["goals"] == 1
