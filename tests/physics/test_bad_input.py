"""Bad input to the world: clear errors, nothing half-applied."""

from __future__ import annotations

import math

import numpy as np
import pytest

from mirosot_sim import World


@pytest.fixture
def world():
    return World.from_config("middle")


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_a_non_finite_set_point_names_the_robot(world, bad):
    world.set_wheel_speeds("yellow", 3, 10.0, 10.0)
    with pytest.raises(ValueError, match=r"robot yellow 3.*right must be a finite number"):
        world.set_wheel_speeds("yellow", 3, 5.0, bad)
    assert world.state().commands["yellow"][3].tolist() == [10.0, 10.0]  # untouched


def test_a_batch_with_one_bad_row_changes_nothing(world):
    cmd = np.full((10, 2), 20.0)
    cmd[7] = [np.nan, 1.0]
    with pytest.raises(ValueError, match=r"robot yellow 2"):
        world.set_all_wheel_speeds(cmd)
    assert not world.state().commands["blue"].any()
    with pytest.raises(ValueError, match=r"robot blue 1"):
        world.set_team_wheel_speeds("blue", np.array([[1, 1], [np.inf, 0], [0, 0], [0, 0], [0, 0]]))
    assert not world.state().commands["blue"].any()
    with pytest.raises(ValueError, match=r"shape \(10, 2\)"):
        world.set_all_wheel_speeds(np.zeros((9, 2)))


def test_set_points_beyond_the_motor_limit_are_clipped():
    world = World.from_config("middle", blue=2, yellow=0)
    m = world.robot.max_wheel_speed
    world.place_robot("blue", 1, -0.9, 0.5, 0.0)
    world.set_wheel_speeds("blue", 1, 10 * m, 10 * m)
    assert world.state().commands["blue"][1].tolist() == [m, m]
    world.step(40)
    v = world.state().robots["blue"][1][3]
    assert v == pytest.approx(world.robot.max_speed, rel=0.01)


@pytest.mark.parametrize(
    "team,index,pattern",
    [
        ("red", 0, r"unknown team 'red'"),
        ("blue", 5, r"no robot blue 5: blue has robots 0..4"),
        ("blue", -1, r"no robot blue -1"),
        ("yellow", 1.5, r"no robot yellow 1.5"),
        ("blue", True, r"no robot blue True"),
    ],
)
def test_unknown_team_or_index_is_a_clear_error(world, team, index, pattern):
    with pytest.raises(ValueError, match=pattern):
        world.set_wheel_speeds(team, index, 1.0, 1.0)
    with pytest.raises(ValueError, match=pattern):
        world.place_robot(team, index, 0.0, 0.0, 0.0)


def test_placing_off_the_pitch_is_refused_and_changes_nothing(world):
    before = world.state()
    with pytest.raises(ValueError, match=r"place_robot blue 2: \(2.0, 0.0\) is not inside"):
        world.place_robot("blue", 2, 2.0, 0.0, 0.0)
    with pytest.raises(ValueError, match=r"place_ball: \(0.0, 0.95\) is not inside"):
        world.place_ball(0.0, 0.95)
    with pytest.raises(ValueError, match=r"place_ball: vx must be a finite number"):
        world.place_ball(0.0, 0.0, math.nan)
    after = world.state()
    assert np.array_equal(before.all_robots(), after.all_robots())
    assert np.array_equal(before.ball, after.ball)


def test_bad_frames_and_team_sizes(world):
    with pytest.raises(ValueError, match="frames must be a whole number"):
        world.step(-1)
    with pytest.raises(ValueError, match="frames must be a whole number"):
        world.step(1.5)
    with pytest.raises(ValueError, match="team size for yellow"):
        World.from_config("middle", yellow=6)
    empty = World.from_config("small", blue=0, yellow=0)
    empty.step(10)
    assert empty.state().robots["blue"].shape == (0, 6)


def test_reset_restores_the_kickoff_formation(world):
    first = world.reset(seed=0)
    world.set_all_wheel_speeds(np.full((10, 2), 50.0))
    world.step(30)
    again = world.reset(seed=0)
    assert np.array_equal(first.all_robots(), again.all_robots())
    assert again.t == 0.0 and not again.commands["blue"].any()
    blue, yellow = again.robots["blue"], again.robots["yellow"]
    assert (blue[:, 0] < 0).all() and (yellow[:, 0] > 0).all()  # each in its own half
    p = world.pitch  # blue kicks off: the defending yellow team stays out of the circle
    assert (np.hypot(yellow[:, 0], yellow[:, 1]) > p.centre_circle_radius).all()
