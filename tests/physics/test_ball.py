"""The ball: rolling resistance, restitution, walls that hold at 6 m/s, goals that catch it."""

from __future__ import annotations

import numpy as np
import pytest

from mirosot_sim import World
from mirosot_sim.config import GRAVITY

MAX_SHOT = 6.0  # m/s


def overlap(world: World) -> float:
    """How far (m) a ball at MAX_SHOT may press into a wall: one physics step's travel."""
    return MAX_SHOT * world.dt


@pytest.fixture
def empty():
    return World.from_config("middle", blue=0, yellow=0)


def test_a_rolled_ball_slows_at_the_configured_rolling_resistance(empty):
    decel = empty.league.ball.rolling_resistance * GRAVITY
    empty.place_ball(-1.0, 0.3, 2.0, 0.0)
    empty.step(60)
    b = empty.state().ball
    assert b[0] < 1.1 - empty.ball_radius  # no wall touched yet
    measured = (2.0 - b[2]) / 1.0
    assert measured == pytest.approx(decel, rel=0.1)
    assert b[0] - (-1.0) == pytest.approx(2.0 - decel / 2, rel=0.1)  # x = v t - a t² / 2


def test_a_rolled_ball_stops_where_the_rolling_resistance_says(empty):
    decel = empty.league.ball.rolling_resistance * GRAVITY
    v0 = 1.0
    empty.place_ball(-0.8, 0.0, v0, 0.0)
    stop_time = v0 / decel
    empty.step(int(stop_time * 60) + 30)
    b = empty.state().ball
    assert b[2] == 0.0 and b[3] == 0.0  # at rest, not creeping
    assert b[0] + 0.8 == pytest.approx(v0**2 / (2 * decel), rel=0.1)
    empty.step(60)
    assert np.array_equal(empty.state().ball, b)


@pytest.mark.parametrize("speed", [1.5, 3.0, 5.0])
def test_the_ball_bounces_off_a_side_wall_with_the_configured_restitution(empty, speed):
    e = empty.league.ball.wall_restitution
    empty.place_ball(0.3, 0.7, 0.0, speed)
    before = after = None
    for _ in range(60):
        prev = empty.state().ball
        empty.step(1)
        now = empty.state().ball
        if prev[3] > 0 >= now[3]:
            before, after = prev[3], now[3]
            break
    assert before is not None, "the ball never reached the wall"
    assert -after / before == pytest.approx(e, rel=0.1)


def test_a_thousand_shots_at_up_to_6_m_s_stay_on_the_pitch(empty):
    rng = np.random.default_rng(2026)
    p, rad = empty.pitch, empty.ball_radius
    worst = np.inf
    for _ in range(1000):
        while True:
            xy = rng.uniform([-p.half_length, -p.half_width], [p.half_length, p.half_width])
            if p.is_inside_playable(xy, rad):
                break
        speed, heading = rng.uniform(0.5, MAX_SHOT), rng.uniform(-np.pi, np.pi)
        empty.place_ball(*xy, speed * np.cos(heading), speed * np.sin(heading))
        for _ in range(45):
            empty.step(1)
            b = empty.state().ball
            # in contact a body overlaps a wall by at most one substep's travel
            assert p.is_inside_playable(b[:2], rad - overlap(empty)), (xy, speed, heading, b)
            worst = min(worst, float(p.wall_distance(b[:2])))
    assert worst < rad  # the shots did reach the walls


@pytest.mark.parametrize("side", [-1, 1])
def test_shots_into_the_mouth_cross_the_line_and_stay_in_the_goal(empty, side):
    rng = np.random.default_rng(side + 5)
    p, rad = empty.pitch, empty.ball_radius
    for _ in range(40):
        start = np.array([side * rng.uniform(0.2, 0.8), rng.uniform(-0.5, 0.5)])
        aim = np.array([side * p.half_length, rng.uniform(-0.7, 0.7) * p.goal_half_width])
        speed = rng.uniform(1.0, MAX_SHOT)
        d = (aim - start) / np.linalg.norm(aim - start)
        empty.place_ball(*start, *(speed * d))
        crossed = False
        for _ in range(120):
            empty.step(1)
            b = empty.state().ball
            crossed |= bool(p.in_goal(b[:2], side, rad))
            assert p.is_inside_playable(b[:2], rad - overlap(empty))
            assert abs(b[0]) < p.half_length + p.goal_depth  # never through the back
        assert crossed, (start, aim, speed)


@pytest.mark.parametrize("speed", [0.8, 1.4, 2.0, 3.0])
def test_a_shot_at_the_goal_back_rebounds_as_its_padding_says(empty, speed):
    """Rest position = back wall - (e·v_back)² / 2a, e = ball restitution × goal padding."""
    p, lg, rad = empty.pitch, empty.league, empty.ball_radius
    a = lg.ball.rolling_resistance * GRAVITY
    e = lg.ball.wall_restitution * lg.pitch.goal_wall_elasticity
    x0 = 0.75
    back = p.half_length + p.goal_depth - rad  # centre at the back wall
    v_back = np.sqrt(speed**2 - 2 * a * (back - x0))
    expect = back - (e * v_back) ** 2 / (2 * a)
    empty.place_ball(x0, 0.05, speed, 0.0)
    empty.step(600)
    b = empty.state().ball
    assert np.all(b[2:] == 0.0)
    assert b[0] == pytest.approx(expect, abs=0.01)
    if expect > p.half_length + rad:
        assert p.in_goal(b[:2], 1, rad)  # came to rest in the goal


def test_modest_shots_come_to_rest_inside_the_goal_box(empty):
    p, rad = empty.pitch, empty.ball_radius
    for speed in (0.8, 1.0, 1.2, 1.5):
        empty.place_ball(0.75, -0.1, speed, 0.0)
        empty.step(600)
        assert p.in_goal(empty.state().ball[:2], 1, rad), speed
