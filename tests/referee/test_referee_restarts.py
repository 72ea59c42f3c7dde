"""Law 13 (free ball after a stalemate) and the goal kick (a stalemate in a goal area)."""

from __future__ import annotations

import math

import numpy as np
from referee_helpers import assert_clear, park_all, run

CM = 0.01


def wait_for_call(world, ref, max_seconds: float):
    for _ in range(int(round(max_seconds / world.control_dt))):
        world.step(1)
        events = ref.update()
        if events:
            return events
    raise AssertionError(f"no call in {max_seconds} s")


def test_free_ball_after_the_stalemate_time_on_the_spot_of_the_ball_quarter(match):
    world, ref = match(stalemate_seconds=2.0)
    rules, pitch = world.league.rules, world.pitch
    park_all(world)
    # the ball rests in the +x, -y quarter; a blue and a yellow robot near it, and a third
    # robot standing on the free-ball spot itself
    world.place_ball(0.40, -0.35)
    world.place_robot("blue", 1, 0.30, -0.45, 0.0)
    world.place_robot("yellow", 1, 0.55, -0.30, math.pi)
    world.place_robot("yellow", 2, 0.56, -0.60, math.pi)  # on the spot (0.55, -0.6)
    world.place_robot("blue", 2, 0.70, -0.70, 0.0)
    placed_at = world.t
    events = wait_for_call(world, ref, rules.stalemate_seconds + 1.0)
    assert [(e.kind, e.team) for e in events] == [("free_ball", None)]
    e = events[0]
    dt = world.control_dt
    assert rules.stalemate_seconds <= e.t - placed_at <= rules.stalemate_seconds + 2 * dt + 1e-9
    spot = np.array([pitch.free_ball_x, -pitch.free_ball_y])
    assert (e.x, e.y) == tuple(spot)
    s = world.state()
    np.testing.assert_array_equal(s.ball, [*spot, 0.0, 0.0])
    d = rules.free_ball_robot_distance_cm * CM
    xy = s.all_robots()[:, :2]
    dist = np.hypot(*(xy - spot).T)
    nb = world.team_sizes["blue"]
    for team, o in (("blue", 0), ("yellow", nb)):
        side = ref.sides[team]
        k = o + int(np.argmin(dist[o : o + world.team_sizes[team]]))
        # one robot of each team exactly d from the ball, on the side of its own goal,
        # facing the ball
        np.testing.assert_allclose(xy[k], spot + [side * d, 0.0], atol=1e-12)
        theta = s.all_robots()[k, 2]
        assert math.isclose(math.cos(theta), -side)
        others = np.delete(np.arange(world.n_robots), [k])
        assert (dist[others] >= d - 1e-9).all()
    # the robot that stood on the spot was moved clear, and no robot overlaps another
    assert_clear(world)
    assert ref.kicking_team is None


def test_free_ball_spot_is_the_quarter_of_the_ball(match):
    pitch_spots = None
    for bx, by in [(-0.2, 0.3), (-0.2, -0.3), (0.2, 0.3), (0.2, -0.3)]:
        world, ref = match(stalemate_seconds=1.0)
        park_all(world)
        world.place_ball(bx, by)
        (e,) = wait_for_call(world, ref, 2.0)
        pitch_spots = world.pitch.free_ball_spots
        assert e.kind == "free_ball"
        assert (np.sign(e.x), np.sign(e.y)) == (np.sign(bx), np.sign(by))
        assert any(np.allclose([e.x, e.y], p) for p in pitch_spots)


def test_a_moving_ball_is_no_stalemate(match):
    world, ref = match(stalemate_seconds=1.0)
    park_all(world)
    radius = world.league.rules.stalemate_radius_cm * CM
    # nudge the ball a little more than the stalemate radius every half stalemate
    pos = [np.array([0.3, 0.3]), np.array([0.3 + 1.5 * radius, 0.3])]
    for k in range(8):
        world.place_ball(*pos[k % 2])
        assert run(world, ref, 0.5) == []


def test_goal_kick_for_the_defender_when_the_ball_stalls_in_its_goal_area(match):
    world, ref = match(stalemate_seconds=2.0)
    rules, pitch = world.league.rules, world.pitch
    park_all(world)
    hl = pitch.half_length
    # the ball stuck in yellow's goal area (+x), blue attackers around it in the penalty area
    world.place_ball(hl - 0.06, -0.10)
    world.place_robot("blue", 1, hl - 0.15, -0.10, 0.0)
    world.place_robot("blue", 2, hl - 0.25, 0.20, 0.0)
    world.place_robot("yellow", 0, hl - 0.05, 0.10, math.pi)
    assert pitch.in_goal_area(np.array([hl - 0.06, -0.10]), 1)
    placed_at = world.t
    events = wait_for_call(world, ref, rules.stalemate_seconds + 1.0)
    assert [(e.kind, e.team) for e in events] == [("goal_kick", "yellow")]
    e = events[0]
    dt = world.control_dt
    assert rules.stalemate_seconds <= e.t - placed_at <= rules.stalemate_seconds + 2 * dt + 1e-9
    s = world.state()
    ball = s.ball[:2]
    assert pitch.in_goal_area(ball, 1) and ball[1] < 0  # its goal area, the side it was
    assert (s.ball[2:] == 0).all()
    assert (e.x, e.y) == tuple(ball)
    blue = s.robots["blue"][:, :2]
    assert not pitch.in_penalty_area(blue, 1).any()
    assert_clear(world)
    assert ref.kicking_team == "yellow"


def test_goal_kick_after_half_time_is_for_the_team_now_defending_that_goal(match):
    world, ref = match(half_seconds=3.0, stalemate_seconds=1.0)
    while ref.half == 1:
        world.step(1)
        ref.update()
    park_all(world)
    hl = world.pitch.half_length
    world.place_ball(hl - 0.05, 0.1)  # +x is blue's goal now
    (e,) = wait_for_call(world, ref, 2.0)
    assert (e.kind, e.team) == ("goal_kick", "blue")
    assert world.pitch.in_goal_area(world.state().ball[:2], 1)
    assert not world.pitch.in_penalty_area(world.state().robots["yellow"][:, :2], 1).any()


def test_restarts_reset_the_stalemate_clock(match):
    world, ref = match(stalemate_seconds=1.0)
    park_all(world)
    world.place_ball(0.3, 0.3)
    (first,) = wait_for_call(world, ref, 2.0)
    (second,) = wait_for_call(world, ref, 2.0)  # the ball rests on the spot: again
    assert first.kind == second.kind == "free_ball"
    gap = second.t - first.t
    assert 1.0 <= gap <= 1.0 + 2 * world.control_dt + 1e-9
    assert (first.x, first.y) == (second.x, second.y)


def test_a_ball_stalled_on_the_goal_line_is_a_goal_kick(match):
    world, ref = match(stalemate_seconds=1.0)
    park_all(world)
    hl = world.pitch.half_length
    world.place_ball(-hl - world.ball_radius * 0.5, 0.05)  # over the line, not wholly
    (e,) = wait_for_call(world, ref, 2.0)
    assert (e.kind, e.team) == ("goal_kick", "blue")
    assert ref.score == {"blue": 0, "yellow": 0}


def test_restarts_with_a_team_of_none_and_a_team_of_one(league):
    from mirosot_sim import World
    from mirosot_sim.referee import Referee

    world = World.from_config(league(), blue=1, yellow=0)
    ref = Referee(world)
    ref.start()
    world.place_ball(0.3, 0.3)
    (e,) = wait_for_call(world, ref, world.league.rules.stalemate_seconds + 1.0)
    assert e.kind == "free_ball"
    d = world.league.rules.free_ball_robot_distance_cm * CM
    np.testing.assert_allclose(world.state().robots["blue"][0, :2], [e.x - d, e.y])
    ref._penalty("blue", 1, world.t, "a test")
    ref._goal_kick(1, world.t, -0.1)
    ref._kickoff("yellow", world.t)
    assert_clear(world)
