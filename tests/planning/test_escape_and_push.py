"""A robot boxed in by an obstacle gets out, and a striker may push a robot off its spot.

The escape (``BezierConfig.escape_within``, off by default): a robot standing within the
clearance of an obstacle, its path blocked right ahead, is sent straight out from that
obstacle first.
The push (``Planner.plan(push=...)``): robots contesting the ball may be touched where
the path is within the clearance of the goal, as the ball is.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from mirosot_sim.config import load_league
from mirosot_sim.physics import World
from mirosot_sim.scenarios import StrikeRunner, StrikeScene, trial
from mirosot_sim.team.striking import FIELD_MARGIN, contesting
from planners import WheelSpeedController, accel, get_planner
from planners.scenes import random_scene

LEAGUE = load_league("middle")
BEZIER = ["bezier_like", "bezier"]


@pytest.mark.parametrize("name", BEZIER)
def test_a_robot_facing_an_obstacle_it_touches_is_sent_straight_out_from_it(name):
    # the scene was drawn for a 4.5 cm margin (the obstacle within the clearance, 0.151 m)
    start, goal, ahead = (0.0, 0.0, 0.0, 0.0), (0.6, 0.0, 0.0), (0.12, 0.0)
    stuck = get_planner(name, escape_within=0.0, margin=0.045).plan(start, goal, [ahead])
    assert not stuck.clear and stuck.blocked_s < 0.05  # what the escape is for
    p = get_planner(name, escape_within=0.05, margin=0.045)
    R = p.config.clearance
    for compiled in (True, False) if accel.available() else (False,):
        with accel.forced(compiled):
            path = p.plan(start, goal, [ahead])
        # the point escape_gap beyond the clearance, straight back from the obstacle
        np.testing.assert_allclose(path.goal[:2], [0.12 - R - p.config.escape_gap, 0.0])
        assert path.clear
    # boxed in front and behind: the way out is no better, the blocked path stays
    boxed = p.plan(start, goal, [ahead, (-0.12, 0.0)])
    np.testing.assert_array_equal(boxed.goal, goal)
    assert boxed.blocked_s < 0.05
    # a robot the planner may touch at its goal (the ball) is no reason to escape
    near_ball = p.plan(start, goal, None, ball=(0.12, 0.0))
    np.testing.assert_array_equal(near_ball.goal, goal)


def _drive(planner, goal, others, seconds=4.0):
    """The blue robot from (0, 0) facing +x at rest to ``goal`` among still yellow robots:
    (closest robot-robot centre distance, where it ended)."""
    world = World(LEAGUE, blue=1, yellow=len(others))
    spec = world.robot
    ctrl = WheelSpeedController(
        wheel_radius=spec.wheel_radius,
        axle_length=spec.axle_length,
        max_wheel_speed=spec.max_wheel_speed,
        max_accel=spec.max_accel,
    )
    world.reset()
    world.place_ball(-0.9, 0.7)  # out of the way
    world.place_robot("blue", 0, 0.0, 0.0, 0.0)
    for i, (x, y) in enumerate(others):
        world.place_robot("yellow", i, x, y, 0.0)
    face, closest = 0, math.inf
    for _ in range(int(seconds / world.control_dt)):
        s = world.state()
        r = s.robots["blue"][0]
        v = r[3] * math.cos(r[2]) + r[4] * math.sin(r[2])
        path = planner.plan((r[0], r[1], r[2], v), goal, s.robots["yellow"][:, :2], face=face)
        face = path.face
        world.set_wheel_speeds(
            "blue", 0, *ctrl.command(path, r[:3], v, 0.0, world.control_dt, r[5])
        )
        world.step(1)
        after = world.state()
        d = np.hypot(*(after.robots["yellow"][:, :2] - after.robots["blue"][0][:2]).T).min()
        closest = min(closest, float(d))
    return closest, world.state().robots["blue"][0][:2]


@pytest.mark.parametrize("name", BEZIER)
def test_in_the_physics_a_robot_nose_to_nose_with_another_goes_round_it(name):
    """Nose to nose with a still robot 12 cm ahead (4.5 cm between their faces), its goal
    beyond it: with the escape at a 4.5 cm margin it backs off, goes round and arrives,
    never touching the other robot (7.5 cm squares: 7.5 cm apart at the least)."""
    goal, other = (0.6, 0.0, 0.0), [(0.12, 0.0)]
    planner = get_planner(name, escape_within=0.05, margin=0.045, **LEAGUE_FIELD)
    closest, end = _drive(planner, goal, other)
    assert math.hypot(end[0] - goal[0], end[1] - goal[1]) < 0.05, end
    assert closest > 0.075, closest


@pytest.mark.parametrize("name", BEZIER)
@pytest.mark.parametrize("ahead", [0.10, 0.12, 0.14, 0.16])
def test_by_default_a_robot_nose_to_nose_with_another_goes_round_it(name, ahead):
    """The same with the shipped parameters (no margin beyond the bounding circles, no
    escape), the still robot 10-16 cm ahead: it arrives, never touching it. (At a 4.5 cm
    margin it stood still behind a robot 12 cm ahead.)"""
    goal = (0.6, 0.0, 0.0)
    closest, end = _drive(get_planner(name, **LEAGUE_FIELD), goal, [(ahead, 0.0)])
    assert math.hypot(end[0] - goal[0], end[1] - goal[1]) < 0.05, end
    assert closest > 0.075, closest


LEAGUE_FIELD = World(LEAGUE, blue=1, yellow=0).pitch.planner_field(FIELD_MARGIN)


def test_push_lets_the_path_reach_a_contact_pose_beside_a_robot():
    ball = np.array([0.5, 0.0])
    goal = (0.5 - 0.059, 0.0, 0.0)  # square behind the ball, aiming +x
    robot = [(0.46, 0.10)]  # beside the ball, 0.102 m from the contact pose
    p = get_planner("bezier_like")
    start = (-0.3, 0.0, 0.0, 0.0)
    kept = p.plan(start, goal, robot, ball=ball, run_in=0.2)
    pushed = p.plan(start, goal, robot, ball=ball, run_in=0.2, push=[0])
    assert kept.blocked_s <= kept.s[-1]  # it would stop short of the ball
    assert pushed.clear
    # only at the goal: the same robot on the way stays an obstacle
    on_way = p.plan(start, goal, [(0.1, 0.0)], ball=ball, run_in=0.2, push=[0])
    assert on_way.min_clearance >= p.config.clearance - p.config.margin


@pytest.mark.parametrize("name", BEZIER)
def test_a_batch_pushes_what_one_robot_would(name):
    rng = np.random.default_rng(5)
    p = get_planner(name)
    s, g, o = random_scene(rng, 8, 6)
    balls = g[:, :2] + 0.059 * np.c_[np.cos(g[:, 2]), np.sin(g[:, 2])]
    o[:, :2] = balls[:, None, :] + rng.normal(0.0, 0.06, (8, 2, 2))  # two by each ball
    mask = rng.random((8, 6)) < 0.4
    batch = p.plan_batch(s, g, o, balls=balls, run_in=0.2, push=mask)
    differs = 0
    for b in range(8):
        one = p.plan(s[b], g[b], o[b], ball=balls[b], run_in=0.2, push=np.flatnonzero(mask[b]))
        np.testing.assert_array_equal(one.points, batch[b].points)
        assert one.blocked_s == batch[b].blocked_s and one.clear == batch[b].clear
        kept = p.plan(s[b], g[b], o[b], ball=balls[b], run_in=0.2)
        differs += int(kept.blocked_s != one.blocked_s or kept.clear != one.clear)
    assert differs >= 1  # the push changed something
    with pytest.raises(ValueError, match="push must be booleans"):
        p.plan_batch(s, g, o, balls=balls, push=mask.astype(int))
    with pytest.raises(ValueError, match="push must have shape"):
        p.plan_batch(s, g, o, balls=balls, push=mask[:, :3])
    with pytest.raises(ValueError, match="push needs the balls"):
        p.plan_batch(s, g, o, push=mask)


@pytest.mark.parametrize(
    ("push", "message"),
    [
        ([1], "push index 1 is not an obstacle row"),
        ([0, 0], "push lists an obstacle twice"),
        ([0.5], "push must be obstacle indices"),
        ("a", "push must be obstacle indices"),
        ([True], "push must be obstacle indices"),
    ],
)
def test_a_bad_push_names_the_value(push, message):
    p = get_planner("bezier_like")
    with pytest.raises(ValueError, match=message):
        p.plan((0, 0, 0, 0), (0.5, 0, 0), [(0.3, 0.1)], ball=(0.56, 0.0), push=push)
    with pytest.raises(ValueError, match="push needs the ball"):
        p.plan((0, 0, 0, 0), (0.5, 0, 0), [(0.3, 0.1)], push=[0])


def test_contesting_is_the_robots_at_the_ball_but_a_keeper_in_its_goal_area():
    pitch = World(LEAGUE, blue=1, yellow=0).pitch
    robots = [(0.0, 0.09), (0.0, -0.11), (0.07, 0.07)]
    assert contesting(0.0, 0.0, robots, 1, pitch) == [0, 2]
    # a ball in front of the +x goal: a robot in that goal area is its keeper
    keeper = [(1.02, 0.0)]
    assert contesting(0.95, 0.0, keeper, 1, pitch) == []
    assert contesting(0.95, 0.0, keeper, -1, pitch) == [0]


@pytest.mark.parametrize("other", [(0.28, 0.08), (0.28, -0.08), (0.27, 0.08)])
def test_a_striker_pushes_past_an_opponent_at_the_ball(other, monkeypatch):
    """A still opponent 8 cm from the ball, beside the contact pose (within the
    planners' clearance of it): the strike trial's striker, by the team's rule, may push
    it and strikes square; told to keep clear of it, it stalls beside it."""
    contact = (0.3 - 0.059, 0.0)  # the ball's centre less the robot's half size and its radius
    clearance = get_planner("bezier_like").config.clearance
    assert math.hypot(other[0] - contact[0], other[1] - contact[1]) < clearance
    scene = StrikeScene(
        "open", 0, (-0.5, 0.0, 0.0, 0.0), (0.3, 0.0, 0.0, 0.0), (1.1, 0.0),
        ((*other, 0.0),), (False,),
    )  # fmt: skip
    result = StrikeRunner("bezier_like", league=LEAGUE).run(scene)
    assert result.outcome == "hit" and abs(result.angle_deg) <= 5.0, result
    monkeypatch.setattr(trial, "contesting", lambda *a, **k: [])
    kept = StrikeRunner("bezier_like", league=LEAGUE).run(scene)
    assert kept.outcome == "stalled", kept
