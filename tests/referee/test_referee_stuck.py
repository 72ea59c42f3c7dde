"""Stuck robots: pinned against a wall or another robot with the wheels turning."""

from __future__ import annotations

import math

import numpy as np
from referee_helpers import assert_clear, park_all

from mirosot_sim.referee import laws

CM = 0.01


def drive(world, ref, seconds: float, commands: dict):
    """Hold ``commands`` {(team, i): (left, right)} every frame (a placement stops the
    motors, as a team's controller would restart them); returns (events, states)."""
    events, states = [], []
    for _ in range(int(round(seconds / world.control_dt))):
        for (team, i), (left, right) in commands.items():
            world.set_wheel_speeds(team, i, left, right)
        world.step(1)
        states.append(world.state())
        events += ref.update()
    return events, states


def pinned_since(world, states, team: str, i: int) -> float:
    """When the robot came to rest touching a wall: the first frame from which it moves less
    than the stuck radius over the following stuck time and touches a wall."""
    radius = world.league.rules.stuck_radius_cm * CM
    xy = np.array([s.robots[team][i, :2] for s in states])
    near = world.pitch.wall_distance(xy) < laws.TOUCH_WALL * world.robot.size
    for k in range(len(states)):
        if near[k] and (np.hypot(*(xy[k:] - xy[k]).T)[:60] < radius).all():
            return states[k].t
    raise AssertionError("the robot never rested against the wall")


def test_a_robot_driving_into_a_wall_is_separated_and_never_pinned_long(match):
    world, ref = match(stalemate_seconds=60.0)  # the ball rests: judge only robots
    rules = world.league.rules
    park_all(world)
    hw = world.pitch.half_width
    world.place_robot("blue", 0, -0.3, hw - 0.25, math.pi / 2)  # facing the +y wall
    events, states = drive(world, ref, 10.0, {("blue", 0): (30.0, 30.0)})
    seps = [e for e in events if e.kind == "separation"]
    assert seps and all(e.team == "blue" and "robot 0 " in e.detail for e in seps)
    assert len(seps) == len(events)  # nothing else was called
    # the first call comes stuck_seconds after the robot came to rest at the wall
    rest = pinned_since(
        world, states[: int(round((seps[0].t - states[0].t) / world.control_dt))], "blue", 0
    )
    assert rules.stuck_seconds - 0.1 <= seps[0].t - rest <= rules.stuck_seconds + 0.1
    # ... and it keeps coming: the robot is never pinned for more than 10 s, nor for much
    # more than the stuck time plus the drive back to the wall
    times = [states[0].t] + [e.t for e in seps]
    assert max(np.diff(times)) < min(10.0, rules.stuck_seconds + 1.0)
    assert len(seps) >= int(10.0 // (rules.stuck_seconds + 1.0))
    for e in seps:  # called where it was pinned: at the wall
        assert world.pitch.wall_distance(np.array([e.x, e.y])) < laws.TOUCH_WALL * world.robot.size


def test_a_separation_moves_the_robot_a_short_way_clear_keeping_its_heading(match):
    world, ref = match(stalemate_seconds=60.0)  # the ball rests: judge only robots
    park_all(world)
    hw = world.pitch.half_width
    world.place_robot("yellow", 3, 0.4, -hw + 0.2, -math.pi / 2)  # facing the -y wall
    for _ in range(int(round(6.0 / world.control_dt))):
        world.set_wheel_speeds("yellow", 3, 25.0, 25.0)
        world.step(1)
        pre = world.state().robots["yellow"][3].copy()
        events = ref.update()
        if events:
            break
    (e,) = events
    assert (e.kind, e.team) == ("separation", "yellow")
    assert (e.x, e.y) == tuple(pre[:2])
    after = world.state().robots["yellow"][3]
    assert math.isclose(after[2], pre[2], abs_tol=1e-12)  # heading kept
    moved = float(np.hypot(*(after[:2] - pre[:2])))
    assert 0 < moved <= 3 * world.robot.size  # a short displacement ...
    assert after[1] > pre[1]  # ... away from the wall, towards the centre
    assert world.pitch.wall_distance(after[:2]) >= laws.TOUCH_WALL * world.robot.size
    assert_clear(world, moved=[world.team_sizes["blue"] + 3])


def test_two_robots_pushing_head_on_are_both_separated(match):
    world, ref = match(stalemate_seconds=60.0)  # the ball rests: judge only robots
    rules = world.league.rules
    park_all(world)
    world.place_robot("blue", 2, -0.3, 0.45, 0.0)
    world.place_robot("yellow", 2, -0.1, 0.45, math.pi)
    cmds = {("blue", 2): (40.0, 40.0), ("yellow", 2): (40.0, 40.0)}
    met = None
    events = []
    while not events:
        assert world.t < rules.stuck_seconds + 2.0
        events, states = drive(world, ref, world.control_dt, cmds)
        s = states[-1]
        gap = np.hypot(*(s.robots["blue"][2, :2] - s.robots["yellow"][2, :2]))
        if met is None and gap < laws.TOUCH_ROBOTS * world.robot.size:
            met = s.t
    assert {(e.kind, e.team) for e in events} == {("separation", "blue"), ("separation", "yellow")}
    assert all("robot 2 " in e.detail for e in events)
    # they met within the first half second and were separated a stuck time later
    assert met is not None and met < 0.5
    assert rules.stuck_seconds <= events[0].t - met <= rules.stuck_seconds + 0.2
    # apart now, each clear of the other and off the line of the push
    s = world.state()
    gap = np.hypot(*(s.robots["blue"][2, :2] - s.robots["yellow"][2, :2]))
    assert gap >= 2 * world.robot.radius
    nb = world.team_sizes["blue"]
    assert_clear(world, moved=[2, nb + 2])


def test_a_parked_robot_against_a_wall_is_never_separated(match):
    world, ref = match(stalemate_seconds=60.0)  # the ball rests: judge only robots
    park_all(world)
    hw = world.pitch.half_width
    size = world.robot.size
    world.place_robot("blue", 4, 0.2, hw - size / 2 - 0.001, 0.0)  # flat against the wall
    world.place_robot("yellow", 4, 0.5, -hw + size * 0.72, math.pi / 4)  # corner to it
    events, _ = drive(world, ref, 10.0, {})
    assert events == []


def test_a_robot_spinning_in_place_in_the_open_is_not_stuck(match):
    world, ref = match(stalemate_seconds=60.0)  # the ball rests: judge only robots
    park_all(world)
    world.place_robot("blue", 1, -0.5, 0.2, 0.0)
    events, states = drive(world, ref, 8.0, {("blue", 1): (20.0, -20.0)})
    assert events == []
    xy = np.array([s.robots["blue"][1, :2] for s in states])
    assert np.hypot(*(xy - xy[0]).T).max() < world.league.rules.stuck_radius_cm * CM


def test_a_parked_robot_pushed_into_a_wall_stays_and_the_pusher_is_separated(match):
    world, ref = match(stalemate_seconds=60.0)  # the ball rests: judge only robots
    rules = world.league.rules
    park_all(world)
    hw = world.pitch.half_width
    size = world.robot.size
    world.place_robot("yellow", 0, 0.6, hw - size / 2 - 0.002, 0.0)  # parked at the wall
    world.place_robot("blue", 3, 0.6, hw - size / 2 - 0.2, math.pi / 2)  # drives into it
    events, _ = drive(world, ref, rules.stuck_seconds + 1.5, {("blue", 3): (30.0, 30.0)})
    assert events and {(e.kind, e.team) for e in events} == {("separation", "blue")}


def scrum(world, x: float = 0.3, y: float = 0.45) -> dict:
    """A blue and a yellow robot pushing face to face, the ball wedged against both their
    sides where they meet (so it is held, and each robot touches the other); the commands
    that keep them pushing."""
    half = world.robot.size / 2
    world.place_robot("blue", 2, x - half - 0.001, y, 0.0)
    world.place_robot("yellow", 2, x + half + 0.001, y, math.pi)
    world.place_ball(x, y + half + world.ball_radius + 0.001)
    return {("blue", 2): (30.0, 30.0), ("yellow", 2): (30.0, 30.0)}


def test_a_scrum_holding_the_ball_is_a_free_ball_not_a_separation(match):
    world, ref = match()
    rules = world.league.rules
    park_all(world)
    placed_at = world.t
    events, states = drive(world, ref, rules.stalemate_seconds + 0.5, scrum(world))
    assert [(e.kind, e.team) for e in events] == [("free_ball", None)]
    e = events[0]
    assert rules.stalemate_seconds <= e.t - placed_at <= rules.stalemate_seconds + 0.05
    # both robots were pinned (moving less than the stuck radius) for longer than the stuck
    # time before the free ball, within the scrum radius of the ball, wheels commanded
    before = [s for s in states if s.t < e.t - 1e-9]
    nb = world.team_sizes["blue"]
    for k in (2, nb + 2):
        xy = np.array([s.all_robots()[k, :2] for s in before])
        pinned = xy[-1] - xy[int(-rules.stuck_seconds * 2 / world.control_dt) :]
        assert np.hypot(*pinned.T).max() < rules.stuck_radius_cm * CM
        gap = np.hypot(*(xy[-1] - before[-1].ball[:2]))
        assert gap <= rules.scrum_radius_cm * CM
    ball = np.array([s.ball[:2] for s in before])
    assert np.hypot(*(ball - ball[0]).T).max() < rules.stalemate_radius_cm * CM


def test_with_no_scrum_radius_the_same_scrum_is_separated(match):
    world, ref = match(scrum_radius_cm=0.0)
    rules = world.league.rules
    park_all(world)
    placed_at = world.t
    events, _ = drive(world, ref, rules.stuck_seconds + 1.0, scrum(world))
    assert {(e.kind, e.team) for e in events} == {("separation", "blue"), ("separation", "yellow")}
    assert all(rules.stuck_seconds <= e.t - placed_at <= rules.stuck_seconds + 0.6 for e in events)


def test_a_robot_pinned_before_the_ball_came_to_rest_by_it_is_separated(match):
    """The ball arrives at a robot already pinned against the wall: the robot was pinned
    where no law applied, and the ball's stalemate clock started after it."""
    world, ref = match()
    rules = world.league.rules
    park_all(world)
    hw = world.pitch.half_width
    world.place_robot("blue", 0, -0.3, hw - 0.25, math.pi / 2)  # facing the +y wall
    cmds = {("blue", 0): (30.0, 30.0)}
    events, states = drive(world, ref, 1.5, cmds)  # at the wall by now
    assert events == []
    x, y = states[-1].robots["blue"][0, :2]
    world.place_ball(x + 0.06, y - 0.02)  # beside it, well within the scrum radius
    events, _ = drive(world, ref, rules.stuck_seconds, cmds)
    assert [(e.kind, e.team) for e in events] == [("separation", "blue")]


def test_a_robot_pinned_outside_the_scrum_radius_of_a_held_ball_is_separated(match):
    world, ref = match()
    rules = world.league.rules
    park_all(world)
    hw = world.pitch.half_width
    world.place_ball(-0.3, hw - 0.03 - rules.scrum_radius_cm * CM)  # at rest from now on
    world.place_robot("blue", 0, -0.3 + 0.12, hw - 0.25, math.pi / 2)
    events, states = drive(world, ref, rules.stuck_seconds + 2.0, {("blue", 0): (30.0, 30.0)})
    assert [(e.kind, e.team) for e in events][:1] == [("separation", "blue")]
    gap = np.hypot(*(states[-1].robots["blue"][0, :2] - states[-1].ball[:2]))
    assert gap > rules.scrum_radius_cm * CM


def test_a_pinned_robot_left_for_the_free_ball_is_separated_once_the_ball_moves(match):
    world, ref = match(stalemate_seconds=20.0)
    rules = world.league.rules
    park_all(world)
    cmds = scrum(world)
    events, _ = drive(world, ref, rules.stuck_seconds + 1.0, cmds)
    assert events == []  # a scrum at a held ball: left alone
    world.place_ball(0.3, 0.2)  # the ball taken away: the robots are pinned on each other
    events, _ = drive(world, ref, 0.3, cmds)
    assert {(e.kind, e.team) for e in events} == {("separation", "blue"), ("separation", "yellow")}


def test_a_restart_elsewhere_does_not_restart_a_pinned_robots_clock(match):
    world, ref = match(stalemate_seconds=2.0)
    rules = world.league.rules
    park_all(world)
    hw = world.pitch.half_width
    world.place_ball(0.4, -0.3)  # at rest, far away: a free ball at 2 s, in the +x, -y quarter
    world.place_robot("blue", 0, -0.6, hw - 0.12, math.pi / 2)  # facing the +y wall, near it
    events, states = drive(world, ref, rules.stuck_seconds + 1.0, {("blue", 0): (30.0, 30.0)})
    kinds = [(e.kind, e.team) for e in events]
    assert kinds[0] == ("free_ball", None) and ("separation", "blue") in kinds
    sep = next(e for e in events if e.kind == "separation")
    rest = pinned_since(world, [s for s in states if s.t < sep.t - 1e-9], "blue", 0)
    # the free ball at 2 s did not move it, nor restart its clock
    assert rest < events[0].t < sep.t
    assert rules.stuck_seconds - 0.1 <= sep.t - rest <= rules.stuck_seconds + 0.1
