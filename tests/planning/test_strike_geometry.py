"""The strike geometry, the run-in, the faces and the clearance rules, as plain facts."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from planners import StrikeConfig, approach, clearance, get_planner, strike_goal
from planners.approach import touchable
from planners.field import Field, clamp
from planners.strike import face_normal

CFG = StrikeConfig()


def test_a_ball_at_rest_is_met_face_on_behind_it():
    ball = (0.3, -0.2, 0.0, 0.0)
    goal, run_in, speed = strike_goal((-0.5, 0.4, 1.0, 0.0), ball, (1.1, 0.0), CFG)
    aim = math.atan2(0.2, 0.8)
    assert goal[2] == pytest.approx(aim)
    np.testing.assert_allclose(
        goal[:2],
        np.array(ball[:2]) - CFG.contact_distance * np.array([math.cos(aim), math.sin(aim)]),
        atol=1e-12,
    )
    assert (run_in, speed) == (CFG.run_in, CFG.speed)


@pytest.mark.parametrize("vb", [(0.0, 0.8), (-0.6, 0.3), (0.4, -0.5), (0.9, 0.0)])
def test_the_face_is_turned_against_the_balls_sideways_motion(vb):
    # after the impact the ball moves at v + (1 + e)(V - v·n) n: along the aim
    aim, speed, e = 0.3, 1.2, CFG.restitution
    phi = face_normal(aim, *vb, speed, e, limit=1.0)
    n = np.array([math.cos(phi), math.sin(phi)])
    v = np.array(vb)
    out = v + (1 + e) * (speed - v @ n) * n
    assert math.atan2(out[1], out[0]) == pytest.approx(aim, abs=1e-5)


def test_a_rolling_ball_is_met_where_it_will_be():
    ball = (0.0, 0.0, 0.0, 0.6)  # rolling up the pitch
    goal, _, _ = strike_goal((-0.8, 0.0, 0.0, 0.0), ball, (1.1, 0.0), CFG)
    assert goal[1] > 0.1  # ahead of where the ball is now


def test_a_strike_along_a_wall_keeps_the_robot_where_it_can_turn():
    """A ball against the end wall struck along it: the robot's centre keeps its
    half-diagonal from the wall (it can turn there), and the ball still meets its face
    within max_offset of the centre; in the open nothing moves."""
    cfg = StrikeConfig(half_length=1.1 - 0.02135, half_width=0.9 - 0.02135)
    ball = (1.1 - 0.02135 - 0.002, -0.5, 0.0, 0.0)
    goal, _, _ = strike_goal((0.3, 0.0, 0.0, 0.0), ball, (ball[0], 0.5), cfg)
    assert goal[2] == pytest.approx(math.pi / 2)
    assert 1.1 - goal[0] >= cfg.wall_clearance - 1e-9
    assert 0.0 < ball[0] - goal[0] <= cfg.max_offset + 1e-9  # met off-centre, on the face
    assert goal[1] == pytest.approx(ball[1] - cfg.contact_distance)
    free, _, _ = strike_goal((0.3, 0.0, 0.0, 0.0), (0.2, -0.5, 0.0, 0.0), (0.2, 0.5), cfg)
    np.testing.assert_allclose(free[:2], (0.2, -0.5 - cfg.contact_distance), atol=1e-12)


def test_bad_strike_settings_are_refused_by_name():
    with pytest.raises(ValueError, match="run_in"):
        StrikeConfig(run_in=-1.0)


LIM = Field(1.1, 0.9, 0.07, 0.045).limits


def test_the_field_clamp_keeps_points_inside_the_walls_and_corners():
    pts = np.array([[2.0, 0.0], [1.09, 0.89], [0.0, 0.0], [-5.0, -5.0]])
    out = clamp(pts, LIM)
    xl, yl, cut = LIM[:3]
    assert (np.abs(out[:, 0]) <= xl + 1e-12).all() and (np.abs(out[:, 1]) <= yl + 1e-12).all()
    assert (np.abs(out).sum(1) <= cut + 1e-12).all()
    np.testing.assert_array_equal(out[2], [0.0, 0.0])  # inside: unchanged


def test_the_run_in_starts_behind_the_goal_and_fits_the_field():
    e = approach.run_in_end(-0.5, 0.5, 0.0, 0.0, 0.2, 0.0, 0.0, 0.15, LIM)
    assert e[:3] == pytest.approx((0.05, 0.0, 0.15)) and not e[3]
    # near the wall behind the goal the run-in is what the field leaves
    e = approach.run_in_end(0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.15, LIM)
    assert e[2] == pytest.approx(1.1 - 0.045 - 1.0) and e[0] == pytest.approx(-1.055)


def test_a_robot_in_the_funnel_joins_the_line_ahead_instead_of_going_back():
    # 10 cm behind the goal, 1 cm off the line: a straight approach onto the line
    ex, ey, length, direct = approach.run_in_end(-0.1, 0.01, 0.5, 0.0, 0.0, 0.0, 0.0, 0.15)
    assert direct and length == pytest.approx(0.1 - approach.RUN_IN_GAP)
    # beside the ball: all the way round, to the start of a full run-in
    ex, ey, length, direct = approach.run_in_end(0.0, 0.08, 0.0, 0.0, 0.0, 0.0, 0.0, 0.15)
    assert not direct and length == 0.15


def test_an_obstacle_on_the_line_shortens_the_run_in():
    obs = np.array([[-0.3, 0.02]])
    left = approach.free_behind(0.0, 0.0, 0.0, 0.5, obs, 0.121)
    assert left == pytest.approx(0.3 - math.sqrt(0.121**2 - 0.02**2))


NONE = np.zeros((0, 2))


def _face(theta, v=0.0, hint=0, obs=NONE, target=(1.0, 0.0)):
    return approach.choose_face(theta, v, 0.0, 0.0, *target, 0.0, hint, obs, 0.121, 0.3, 1.0, True)


def test_a_robot_drives_on_the_face_that_needs_the_least_turn_with_hysteresis():
    assert _face(0.0) == 1 and _face(math.pi) == -1
    # just past square, the face it drove last keeps winning
    assert _face(math.pi / 2 + 0.1) == -1 and _face(math.pi / 2 + 0.1, hint=1) == 1
    # moving fast one way it does not flip for a small gain
    assert _face(math.pi / 2 + 0.5, v=1.0) == 1


def test_a_face_pointing_into_a_touching_obstacle_is_refused():
    obs = np.array([[0.09, 0.0]])  # touching the front
    assert _face(0.0, obs=obs) == -1


def test_a_touching_obstacle_may_not_come_closer_and_the_ball_at_the_goal_is_not_checked():
    start, goal = np.array([0.0, 0.0]), np.array([1.0, 0.0])
    obs = np.array([[0.0, 0.1], [0.5, 0.5], [1.05, 0.0]])  # the last: the ball played
    played = touchable(obs, *goal, 1, 0.07, 0.121)
    need, struck = clearance.required(start, obs, 0.121, played, 0.015)
    assert need[0] == pytest.approx(0.1 - clearance.NEAR_SLACK) and need[1] == 0.121
    assert struck.tolist() == [False, False, True]
    line = np.column_stack([np.linspace(0, 1, 50), np.zeros(50)])
    s = np.linspace(0, 1, 50)
    ok, dmin, tight, blocked = clearance.report(line, s, obs, need, struck, goal, 0.121, 0.015)
    assert ok and math.isinf(tight) and math.isinf(blocked)
    # a robot where the ball was is no ball: it blocks the end of the path
    assert not touchable(obs, *goal, 0, 0.07, 0.121).any()
    need, struck = clearance.required(start, obs, 0.121, None, 0.015)
    ok, dmin, tight, blocked = clearance.report(line, s, obs, need, struck, goal, 0.121, 0.015)
    assert not ok and 0.85 < tight <= blocked <= 1.0
    # nor one beside the goal, farther than the ball could be
    obs[2] = [1.09, 0.0]
    need, struck = clearance.required(start, obs, 0.121, touchable(obs, *goal, 1, 0.07, 0.121))
    ok, dmin, tight, blocked = clearance.report(line, s, obs, need, struck, goal, 0.121, 0.015)
    assert not ok and 0.9 < tight <= blocked <= 1.0


def test_a_robot_beside_its_bounding_circle_distance_may_not_creep_into_contact():
    # 11 cm apart (bounding circles 10.6 cm): the path may come no closer than 10.6 cm
    start, obs = np.array([0.0, 0.0]), np.array([[0.11, 0.0]])
    need, _ = clearance.required(start, obs, 0.121, None, 0.015)
    assert need[0] == pytest.approx(0.106)
    line = np.column_stack([np.linspace(0, 0.1, 20), np.zeros(20)])
    s = line[:, 0].copy()
    none = np.zeros(1, dtype=bool)
    ok, _, tight, blocked = clearance.report(line, s, obs, need, none, line[-1], 0.121, 0.015)
    assert not ok and tight == blocked and blocked <= 0.11 - 0.106 + 0.006
    # already closer than that: no closer than now, less the slack
    need, _ = clearance.required(start, np.array([[0.09, 0.0]]), 0.121, None, 0.015)
    assert need[0] == pytest.approx(0.09 - clearance.NEAR_SLACK)


@pytest.mark.parametrize(
    "name", ["apf", "bezier", "bezier_like", "jolly_cubic", "straight", "univector"]
)
def test_every_planner_keeps_its_paths_on_the_field(name):
    rng = np.random.default_rng(4)
    p = get_planner(name, field_half_length=1.1, field_half_width=0.9, field_corner=0.07)
    xl, yl, cut = p.config.field.limits[:3]
    for _ in range(20):
        starts = np.c_[
            rng.uniform(-1.0, 1.0, (10, 1)),
            rng.uniform(-0.8, 0.8, (10, 1)),
            rng.uniform(-np.pi, np.pi, (10, 1)),
            rng.uniform(-1, 2, (10, 1)),
        ]
        goals = np.c_[rng.uniform(-1.2, 1.2, (10, 2)), rng.uniform(-np.pi, np.pi, (10, 1))]
        obs = rng.uniform(-1.1, 1.1, (10, 9, 2)) * [1.0, 0.8]
        run = np.where(rng.random(10) < 0.5, 0.2, 0.0)
        batch = p.plan_batch(starts, goals, obs, run_in=run)
        for b in range(10):
            pts = batch[b].points[1:]  # the start is where the robot stands
            assert (np.abs(pts[:, 0]) <= xl + 1e-9).all(), name
            assert (np.abs(pts[:, 1]) <= yl + 1e-9).all(), name
            assert (np.abs(pts).sum(1) <= cut + 1e-9).all(), name


def test_a_ball_against_a_corner_face_is_struck_at_the_corner_speed():
    """A ball 2 mm off a corner triangle's face (as the wall suite places it), at any of
    the four corners, is struck at corner_speed; one against a side wall, an end wall or
    in the open at the strike speed; without the corner's size nothing changes."""
    r = 0.02135
    cfg = StrikeConfig(half_length=1.1 - r, half_width=0.9 - r, corner=0.07, ball_radius=r)
    off = 0.07 / 2 + (r + 0.002) * math.sqrt(0.5)
    start = (0.0, 0.0, 0.0, 0.0)
    for sx in (-1.0, 1.0):
        for sy in (-1.0, 1.0):
            ball = (sx * (1.1 - off), sy * (0.9 - off), 0.0, 0.0)
            _, _, speed = strike_goal(start, ball, (ball[0] - sx, ball[1] + sy), cfg)
            assert speed == cfg.corner_speed
            _, _, plain = strike_goal(start, ball, (0.0, 0.0), replace(cfg, corner=0.0))
            assert plain == cfg.speed
    for ball in ((0.5, 0.9 - r - 0.002), (1.1 - r - 0.002, 0.5), (0.8, 0.6), (1.0, 0.9 - 0.08)):
        _, _, speed = strike_goal(start, (*ball, 0.0, 0.0), (0.0, 0.0), cfg)
        assert speed == cfg.speed, ball
