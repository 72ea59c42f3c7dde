"""Law 10 (goals), Law 6 (kick-off placement) and Law 5 (halves, ends swapped)."""

from __future__ import annotations

import math

import numpy as np
from referee_helpers import assert_clear, park_all

from mirosot_sim.formation import formation_poses
from mirosot_sim.state import TEAMS


def shoot_into(world, ref, side: int, speed: float = 1.5, max_frames: int = 240):
    """Roll the ball from 30 cm in front of the goal on ``side`` into it; step until the
    referee calls something. Returns (events, frame of the first state with the whole ball
    in that goal)."""
    hl = world.pitch.half_length
    world.place_ball(side * (hl - 0.30), 0.05, side * speed, 0.0)
    first_in = None
    for _ in range(max_frames):
        world.step(1)
        s = world.state()
        if first_in is None and world.pitch.in_goal(s.ball[:2], side, world.ball_radius):
            first_in = s.frame
        events = ref.update()
        if events:
            return events, first_in
    raise AssertionError("no call while the ball rolled into the goal")


def assert_kickoff_placement(world, ref, kicker: str) -> None:
    s = world.state()
    assert s.ball.tolist() == [0.0, 0.0, 0.0, 0.0]  # centre spot, at rest
    f = world.league.formations
    for team in TEAMS:
        slots = f.kickoff_attack if team == kicker else f.kickoff_defend
        want = formation_poses(world.pitch, slots, world.team_sizes[team], ref.sides[team])
        got = s.robots[team][:, :3]
        np.testing.assert_allclose(got, want, atol=1e-9)
        # each robot stands in the half of the goal it defends, facing the other goal
        assert (got[:, 0] * ref.sides[team] > 0).all()
        assert np.allclose(np.cos(got[:, 2]), -ref.sides[team])
    assert_clear(world)


def test_start_is_a_blue_kickoff_with_blue_defending_minus_x(match):
    world, ref = match()
    assert ref.sides == {"blue": -1, "yellow": 1}
    assert ref.score == {"blue": 0, "yellow": 0}
    assert ref.half == 1 and not ref.finished
    assert [(e.kind, e.team, e.t) for e in ref.events] == [("kickoff", "blue", 0.0)]
    assert ref.kicking_team == "blue"
    assert_kickoff_placement(world, ref, "blue")
    assert world.t == 0.0  # start() leaves the clock alone


def test_a_goal_counts_for_the_attacker_then_the_conceding_team_kicks_off(match):
    world, ref = match()
    park_all(world)
    events, first_in = shoot_into(world, ref, side=1)  # yellow's goal: blue scores
    assert [(e.kind, e.team) for e in events] == [("goal", "blue"), ("kickoff", "yellow")]
    goal = events[0]
    assert goal.t == first_in * world.control_dt  # the first frame the whole ball is in
    assert world.pitch.in_goal(np.array([goal.x, goal.y]), 1, world.ball_radius)
    assert ref.score == {"blue": 1, "yellow": 0}
    assert ref.kicking_team == "yellow"
    assert_kickoff_placement(world, ref, "yellow")
    assert ref.events[-2:] == events


def test_an_own_goal_counts_for_the_other_team(match):
    world, ref = match()
    park_all(world)
    events, _ = shoot_into(world, ref, side=-1)  # blue's own goal
    assert [(e.kind, e.team) for e in events] == [("goal", "yellow"), ("kickoff", "blue")]
    assert ref.score == {"blue": 0, "yellow": 1}
    assert_kickoff_placement(world, ref, "blue")


def test_a_ball_on_the_line_is_no_goal(match):
    world, ref = match(stalemate_seconds=60.0)
    park_all(world)
    hl = world.pitch.half_length
    world.place_ball(hl + world.ball_radius * 0.9, 0.0)  # not wholly over the line
    for _ in range(60):
        world.step(1)
        assert ref.update() == []
    assert ref.score == {"blue": 0, "yellow": 0}


def test_halves_swap_ends_and_the_other_team_kicks_off(match):
    half = 2.0
    world, ref = match(half_seconds=half, halves=2)
    calls = []
    for _ in range(int(round(3 * half / world.control_dt))):
        world.step(1)
        calls += ref.update()
        if ref.finished:
            break
    kinds = [(e.kind, e.team) for e in calls]
    assert kinds == [("half_time", None), ("kickoff", "yellow"), ("full_time", None)]
    assert math.isclose(calls[0].t, half) and math.isclose(calls[2].t, 2 * half)
    assert ref.finished and ref.half == 2
    assert ref.sides == {"blue": 1, "yellow": -1}
    # nothing after full time
    world.step(1)
    assert ref.update() == []
    assert len(ref.events) == 4  # the opening kick-off too


def test_second_half_kickoff_placement_is_mirrored_for_the_swapped_ends(match):
    world, ref = match(half_seconds=1.0, halves=2)
    while ref.half == 1:
        world.step(1)
        ref.update()
    assert ref.sides == {"blue": 1, "yellow": -1}
    assert ref.kicking_team == "yellow"
    assert_kickoff_placement(world, ref, "yellow")


def test_after_half_time_a_goal_at_the_other_end_counts_for_the_right_team(match):
    world, ref = match(half_seconds=1.0, halves=2)
    while ref.half == 1:
        world.step(1)
        ref.update()
    park_all(world)
    # the +x goal is blue's now: a ball into it is yellow's goal
    events, _ = shoot_into(world, ref, side=1)
    assert [(e.kind, e.team) for e in events] == [("goal", "yellow"), ("kickoff", "blue")]
    assert ref.score == {"blue": 0, "yellow": 1}
    assert_kickoff_placement(world, ref, "blue")
    park_all(world)
    events, _ = shoot_into(world, ref, side=-1)  # yellow's goal now: blue scores
    assert [(e.kind, e.team) for e in events] == [("goal", "blue"), ("kickoff", "yellow")]
    assert ref.score == {"blue": 1, "yellow": 1}


def test_a_goal_as_the_half_ends_counts_and_the_half_time_kickoff_follows(match):
    world, ref = match(half_seconds=1.0, halves=2)
    park_all(world)
    hl = world.pitch.half_length
    end_frame = int(round(1.0 / world.control_dt))
    # the ball sits just short of wholly in; one frame of travel takes it in at the whistle
    world.step(end_frame - 1)
    world.place_ball(hl + world.ball_radius - 0.005, 0.0, 0.6, 0.0)
    world.step(1)
    assert world.frame == end_frame
    events = ref.update()
    kinds = [(e.kind, e.team) for e in events]
    assert kinds == [("goal", "blue"), ("half_time", None), ("kickoff", "yellow")]
    assert ref.score == {"blue": 1, "yellow": 0}


def test_update_before_start_is_refused(league):
    import pytest

    from mirosot_sim import World
    from mirosot_sim.referee import Referee

    ref = Referee(World.from_config(league()))
    with pytest.raises(RuntimeError, match="start"):
        ref.update()
