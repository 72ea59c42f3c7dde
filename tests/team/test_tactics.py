"""Roles and targets: facts about where each role is sent."""

from __future__ import annotations

import math

import numpy as np
import pytest

from mirosot_sim import World
from mirosot_sim.team import Role, RoleKeeper, Tactics, layout
from mirosot_sim.team.striking import strike_config
from mirosot_sim.team.tactics import strike_fits, wall_normal


@pytest.fixture(scope="module")
def world():
    return World.from_config("middle")


@pytest.fixture
def tactics(world):
    lg = world.league
    return Tactics(
        world.pitch,
        world.robot.radius,
        world.ball_radius,
        lg.ball.rolling_resistance,
        world.robot.max_speed,
        strike_config(lg),
    )


def test_layouts():
    assert layout(5) == [
        Role.GOALKEEPER,
        Role.STRIKER,
        Role.DEFENDER,
        Role.SUPPORTER,
        Role.DEFENDER,
    ]
    assert layout(3) == [Role.GOALKEEPER, Role.STRIKER, Role.DEFENDER]
    assert layout(1) == [Role.STRIKER] and layout(0) == []


def test_the_striker_role_changes_hands_only_for_a_clear_gain():
    keeper = RoleKeeper(5, striker_margin_s=0.3)
    depth = np.array([0.0, 1.0, 0.5, 1.2, 0.4])
    roles = keeper.assign(np.array([9.0, 1.0, 2.0, 1.1, 3.0]), depth)
    assert roles.index(Role.STRIKER) == 1
    for wobble in np.linspace(-0.25, 0.25, 11):  # robot 3 a little faster or slower
        roles = keeper.assign(np.array([9.0, 1.0, 2.0, 1.0 + wobble, 3.0]), depth)
        assert roles.index(Role.STRIKER) == 1
    roles = keeper.assign(np.array([9.0, 1.0, 2.0, 0.6, 3.0]), depth)
    assert roles.index(Role.STRIKER) == 3
    assert roles[0] == Role.GOALKEEPER
    assert sorted(roles) == sorted(layout(5))
    # the two deepest other field players defend
    assert {i for i, r in enumerate(roles) if r == Role.DEFENDER} == {2, 4}


@pytest.mark.parametrize("side", [-1, 1])
def test_targets_stay_on_the_pitch_and_out_of_the_own_goal_area(world, tactics, side):
    p, rng = world.pitch, np.random.default_rng(side + 2)
    roles = layout(5)
    for _ in range(300):
        robots = np.zeros((5, 6))
        robots[:, :2] = rng.uniform([-1.0, -0.8], [1.0, 0.8], (5, 2))
        while True:
            ball = np.r_[rng.uniform([-1.08, -0.88], [1.08, 0.88]), rng.normal(0, 1, 2)]
            if p.is_inside_playable(ball[:2], world.ball_radius):
                break
        goals, arrive, run_in = tactics.targets(roles, robots, ball, side)
        assert np.isfinite(goals).all()
        assert p.is_inside_playable(goals[:, :2], world.robot.size / 2).all()
        field = goals[1:, :2]
        assert not p.in_goal_area(field, side).any()
        keeper_x = goals[0, 0]
        if keeper_x * side > p.half_length - p.penalty_area_depth - 0.01:
            # the mouth's width, or beside it, stood between the mouth and a ball at the line
            at_line = ball[0] * side > tactics.keeper_line - tactics.strike.contact_distance
            by_ball = at_line and abs(goals[0, 1]) < abs(ball[1])
            assert abs(goals[0, 1]) <= p.goal_half_width or arrive[0] > 0 or by_ball
        # the striker strikes (a run-in, driving on), or waits on its goal area's front
        # line where the strike would take it into the area
        front = p.half_length - p.goal_area_depth - tactics.margin
        assert (arrive[1] > 0 and run_in[1] > 0) or goals[1, 0] * side == pytest.approx(front)


def test_the_striker_aims_at_the_goal_mouth_in_open_play(world, tactics):
    p = world.pitch
    robots = np.zeros((5, 6))
    robots[1, :2] = (-0.5, 0.2)
    for bx, by in [(0.0, 0.0), (0.3, 0.5), (-0.2, -0.6), (0.7, 0.1)]:
        goals, _, _ = tactics.targets(layout(5), robots, np.array([bx, by, 0, 0.0]), -1)
        th = goals[1, 2]
        # the line from the ball along the hitting angle crosses the mouth at +x
        y_at = by + math.tan(th) * (p.half_length - bx)
        assert math.cos(th) > 0 and abs(y_at) < p.goal_half_width


def test_a_ball_on_a_wall_is_struck_along_it(world, tactics):
    robots = np.zeros((5, 6))
    robots[1, :2] = (-0.5, 0.5)
    ball = np.array([0.0, world.pitch.half_width - world.ball_radius - 0.005, 0, 0])
    goals, _, _ = tactics.targets(layout(5), robots, ball, -1)
    th = goals[1, 2]
    assert math.cos(th) > 0.8  # along the wall, towards the attacked goal
    assert strike_fits(*ball[:2], th, world.pitch, tactics.strike)  # as it can be struck
    assert not strike_fits(*ball[:2], th - 0.3, world.pitch, tactics.strike)  # not into it
    d, nx, ny = wall_normal(*ball[:2], world.pitch)
    assert d < 0.03 and (nx, ny) == (0.0, -1.0)


def test_the_keeper_guards_the_line_where_the_ball_will_cross(world, tactics):
    p = world.pitch
    robots = np.zeros((5, 6))
    ball = np.array([0.0, 0.0, -2.0, 0.3])  # heading for the -x goal
    goals, arrive, _ = tactics.targets(layout(5), robots, ball, -1)
    line = -tactics.keeper_line
    expect = 0.0 + 0.3 * (line - 0.0) / -2.0
    assert goals[0, 0] == pytest.approx(line)
    assert goals[0, 1] == pytest.approx(max(min(expect, p.goal_half_width), -p.goal_half_width))
    assert arrive[0] == 0.0


def test_a_striker_gets_round_a_parked_robot_to_the_ball_without_pushing_it():
    from mirosot_sim.physics.contacts import EpisodeCounter
    from mirosot_sim.team import Team

    world = World.from_config("middle", blue=2, yellow=1)
    lg = world.league
    team = Team(
        "blue", 2, world.pitch, world.robot, world.ball_radius, lg.ball.rolling_resistance,
        "bezier_like",
    )  # fmt: skip
    # blue's striker faces a parked yellow robot with the ball behind it
    world.place_robot("blue", 1, -0.30, 0.0, 0.0)
    world.place_robot("yellow", 0, -0.20, 0.0, 0.0)
    world.place_ball(0.2, 0.0)
    episodes, contacts, touched = EpisodeCounter(), 0, False
    for _ in range(240):
        s = world.state()
        wheels = team.act(s.robots["blue"], s.robots["yellow"], s.ball, -1, world.control_dt)
        world.set_team_wheel_speeds("blue", wheels)
        world.step(1)
        contacts += sum(1 for a, b in episodes.update(world.contacts) if (a, b) == (1, 2))
        touched |= 1 in world.contacts.ball_touches()
        if touched:
            break
    assert touched and contacts == 0
    assert np.hypot(*(world.state().robots["yellow"][0, :2] - [-0.2, 0.0])) < 0.005


def random_balls(world, rng, n):
    p = world.pitch
    out = []
    while len(out) < n:
        ball = np.r_[rng.uniform([-1.08, -0.88], [1.08, 0.88]), rng.normal(0, 0.5, 2)]
        if p.is_inside_playable(ball[:2], world.ball_radius):
            out.append(ball)
    return out


@pytest.mark.parametrize("side", [-1, 1])
def test_defenders_stand_on_the_penalty_area_line_between_ball_and_goal(world, tactics, side):
    p = world.pitch
    roles = layout(5)  # defenders are robots 2 and 4
    robots = np.zeros((5, 6))
    line = p.half_length - p.penalty_area_depth
    for ball in random_balls(world, np.random.default_rng(5 + side), 300):
        goals, arrive, _ = tactics.targets(roles, robots, ball, side)
        d = goals[[2, 4], :2]
        # outside the penalty area (arc included), by at most the arc and a few cm
        assert not p.in_penalty_area(d, side).any()
        u = d[:, 0] * side
        assert (u <= line).all() and (u >= line - p.penalty_arc_depth - 0.03).all()
        # never beside the posts: within the area's width, and apart
        assert (np.abs(d[:, 1]) <= p.penalty_area_half_width + 1e-9).all()
        assert abs(d[0, 1] - d[1, 1]) >= 2 * world.robot.radius
        # between the ball and the goal centre: the pair straddles the ball's line there
        bx, by = ball[:2]
        if bx * side < line - 0.05:
            t = (p.half_length - line) / (p.half_length - side * bx)
            y = t * by
            if abs(y) < p.penalty_area_half_width - tactics.DEFENCE_SPREAD:
                assert min(d[:, 1]) <= y + 1e-9 <= max(d[:, 1]) + 2e-9
        assert (arrive[[2, 4]] == 0).all()


@pytest.mark.parametrize("side", [-1, 1])
def test_the_keeper_clears_the_ball_only_within_its_own_penalty_area(world, tactics, side):
    p = world.pitch
    roles = layout(5)
    robots = np.zeros((5, 6))
    robots[0, :2] = (side * (p.half_length - 0.06), 0.0)
    cleared = 0
    rng = np.random.default_rng(11 + side)
    balls = random_balls(world, rng, 400)
    # and many slow balls round its own penalty area
    for _ in range(400):
        x = side * rng.uniform(p.half_length - p.penalty_area_depth - 0.1, p.half_length - 0.03)
        balls.append(np.array([x, rng.uniform(-0.5, 0.5), *rng.normal(0, 0.1, 2)]))
    for ball in balls:
        goals, arrive, run_in = tactics.targets(roles, robots, ball, side)
        if run_in[0] > 0:  # a strike: the ball and the keeper's contact pose in its area
            cleared += 1
            assert p.in_penalty_area(ball[None, :2], side)[0]
            assert p.penalty_area(side).contains(goals[None, 0, :2])[0]
        else:  # else it guards its line
            assert goals[0, 0] == pytest.approx(side * tactics.keeper_line)
    assert cleared > 50


@pytest.mark.parametrize("side", [-1, 1])
def test_a_ball_lying_at_the_goal_line_is_cleared_along_it_towards_the_corner(world, tactics, side):
    """The keeper cannot get behind a ball at its goal line (its contact pose would lie in
    the goal): it strikes it along the line, towards the nearer corner, from the mouth's
    side, never across the mouth."""
    p = world.pitch
    roles = layout(5)
    robots = np.zeros((5, 6))
    robots[0, :2] = (side * tactics.keeper_line, 0.0)
    for y in (-0.3, -0.24, -0.12, 0.12, 0.24, 0.3):
        ball = np.array([side * (p.half_length - 0.03), y, 0.0, 0.0])
        goals, arrive, run_in = tactics.targets(roles, robots, ball, side)
        th = goals[0, 2]
        assert arrive[0] > 0  # a strike
        assert math.sin(th) * math.copysign(1.0, y) > 0.99  # along the line, outwards
        assert abs(goals[0, 1]) < abs(y)  # from the mouth's side of the ball
