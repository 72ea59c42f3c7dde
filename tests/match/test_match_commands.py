"""Match.step(actions): an outside agent drives some robots, the built-in team the rest;
Match.reset(seed) starts afresh in place."""

from __future__ import annotations

import math

import numpy as np
import pytest

from mirosot_sim.match import Match, TargetCommand, WheelCommand


def test_wheel_commands_replace_the_teams_set_points_for_those_robots_only():
    m = Match.from_config("small", seed=0)
    m.step({("blue", 1): WheelCommand(30.0, -20.0)})
    s = m.world.state()
    assert s.commands["blue"][1].tolist() == [30.0, -20.0]
    assert np.abs(s.commands["blue"][[0, 2]]).max() > 0  # still played by the team
    assert np.abs(s.commands["yellow"]).max() > 0
    assert m.teams["blue"].last is not None  # the team planned its own robots


def test_a_team_driven_wholly_by_wheels_is_not_planned():
    m = Match.from_config("small", seed=0)
    cmds = {("yellow", i): WheelCommand(10.0 * i, 5.0) for i in range(3)}
    m.step(cmds)
    assert m.teams["yellow"].last is None
    assert m.world.state().commands["yellow"].tolist() == [[0, 5], [10, 5], [20, 5]]
    assert m.teams["blue"].last is not None


def test_a_target_command_is_reached_through_the_robots_planner():
    m = Match.from_config("small", seed=0, yellow_size=0)
    goal = (0.3, -0.35, math.pi / 2)
    for _ in range(4 * 60):
        events = m.step({("blue", 2): TargetCommand(*goal, speed=0.0)})
        if any(e.kind == "goal" for e in events):
            break  # the unopposed striker scored: the kick-off moves everyone
        x, y, th = m.world.state().robots["blue"][2, :3]
        if math.hypot(x - goal[0], y - goal[1]) < 0.04 and abs(math.sin(th - goal[2])) < 0.1:
            break  # there, on the goal heading (either face)
    assert math.hypot(x - goal[0], y - goal[1]) < 0.04
    assert abs(math.sin(th - goal[2])) < math.sin(math.radians(20))


@pytest.mark.parametrize(
    "actions, words",
    [
        ({("blue", 0): WheelCommand(float("nan"), 0.0)}, "robot blue 0: left"),
        ({("yellow", 2): TargetCommand(0.0, math.inf, 0.0)}, "robot yellow 2: y"),
        ({("blue", 7): WheelCommand(0.0, 0.0)}, "no robot blue 7"),
        ({("green", 0): WheelCommand(0.0, 0.0)}, "team in"),
        ({("blue", 0): (1.0, 2.0)}, "WheelCommand or a TargetCommand"),
    ],
)
def test_bad_commands_name_the_robot_and_change_nothing(actions, words):
    m = Match.from_config("small", seed=0)
    twin = Match.from_config("small", seed=0)
    good = {("blue", 1): WheelCommand(40.0, 40.0)}
    with pytest.raises(ValueError, match=words.replace("(", r"\(")):
        m.step({**good, **actions})
    assert m.world.frame == 0
    m.step(good)
    twin.step(good)
    assert np.array_equal(m.world.state().all_robots(), twin.world.state().all_robots())


def test_reset_replays_bit_for_bit_after_any_play():
    m = Match.from_config("small", seed=5)

    def play():
        out = []
        for k in range(240):
            m.step({("blue", 1): WheelCommand(70 * math.sin(k / 20), 70 * math.cos(k / 25))})
            out.append(m.world.state().all_robots())
        return np.array(out), m.result().stats

    first, stats = play()
    world = m.world
    m.reset(5)
    assert m.world is world and m.world.t == 0 and m.referee.score == {"blue": 0, "yellow": 0}
    again, stats2 = play()
    assert np.array_equal(first, again)
    assert stats["blue"]["distance_m"] == stats2["blue"]["distance_m"]
    m.reset(6)
    other, _ = play()
    assert not np.array_equal(first, other)  # the seed reaches the vision noise
