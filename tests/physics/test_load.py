"""Motors under load (the torque drive): a wheel pushes with the smaller of its motor's
force and its tyre's grip, a blocked wheel stalls, free motion is as before; robots differ
by the preset's spread."""

from __future__ import annotations

import math

import numpy as np
import pytest
from motion import forward_speed, side_slip

from mirosot_sim import World
from mirosot_sim.config import GRAVITY, load_league, with_preset
from mirosot_sim.physics.world import ROBOT, WALL

TORQUE = {"drive": {"model": "torque"}}


def torque_world(blue: int = 1, yellow: int = 0, league: str = "middle", preset=TORQUE) -> World:
    return World(with_preset(load_league(league), preset), blue=blue, yellow=yellow)


def wall_force(world: World, frames: int = 60) -> float:
    """Mean normal force (N) of robot-wall contacts over ``frames``, from pymunk's arbiters."""
    impulse = [0.0]

    def post_solve(arbiter, space, data):
        impulse[0] += arbiter.total_impulse.length

    world.space.on_collision(ROBOT, WALL, post_solve=post_solve)
    world.step(frames)
    return impulse[0] / (frames * world.control_dt)


def assert_push(force: float, traction: float, world: World) -> None:
    """``force`` is ``traction`` to 1 %, give or take rolling resistance's largest force:
    at rest that velocity constraint holds like static friction, up to c·m·g either way
    (0.11 N here, 3 % of the motors' push)."""
    drag = world.robot.rolling_resistance * world.robot.mass * GRAVITY
    assert abs(force - traction) <= drag + 0.01 * traction, (force, traction, drag)


def push_the_wall(world: World) -> float:
    hl = world.pitch.half_length
    world.place_robot("blue", 0, hl - world.robot.size / 2 - 0.01, 0.5, 0.0)  # beside the goal
    world.place_ball(0.0, -0.5)
    world.set_wheel_speeds("blue", 0, 80.0, 80.0)
    world.step(60)  # at the wall and settled
    return wall_force(world)


def test_a_blocked_robot_pushes_the_wall_with_its_motors_force_and_its_wheels_stall():
    world = torque_world()
    spec = world.robot
    motor = 2 * spec.mass / 2 * spec.max_wheel_accel * spec.wheel_radius  # 3.3 N
    assert motor < 2 * spec.grip_force  # these motors are weaker than the tyres
    force = push_the_wall(world)
    assert_push(force, motor, world)
    s = world.state()
    # the stall: wheels at rest against the wall, the set-points still commanded
    assert np.abs(s.wheels["blue"]).max() < 0.01 * spec.max_wheel_speed
    np.testing.assert_array_equal(s.commands["blue"], [[80.0, 80.0]])
    assert abs(s.robots["blue"][0][3]) < 1e-3


def test_the_ideal_drive_pushes_with_the_whole_grip_and_its_wheels_spin_on():
    world = World.from_config("middle", blue=1, yellow=0)
    force = push_the_wall(world)
    grip = 2 * world.robot.grip_force
    assert_push(force, grip, world)
    np.testing.assert_allclose(world.state().wheels["blue"], [[80.0, 80.0]])


def test_on_a_slippery_floor_the_push_is_the_grip_and_the_wheels_spin(tmp_path):
    league = tmp_path / "ice.toml"
    league.write_text('team_size = 1\npreset = { drive = { model = "torque" } }\n[robot]\n'
                      "wheel_friction = 0.3\n")  # fmt: skip
    world = World.from_config(league, yellow=0)
    spec = world.robot
    grip = spec.wheel_friction * spec.mass * GRAVITY
    assert grip < 2 * spec.motor_force
    assert_push(push_the_wall(world), grip, world)
    assert world.state().wheels["blue"].min() > 0.95 * spec.max_wheel_speed  # spinning


def robot_force(world: World, frames: int = 60) -> float:
    """Mean robot-robot contact force (N) over ``frames`` from the world's contact log."""
    total = 0.0
    for _ in range(frames):
        world.step(1)
        total += sum((world.contacts.impulse or {}).values())
    return total / (frames * world.control_dt)


@pytest.mark.parametrize("across", [False, True])
def test_pushing_another_robot_takes_the_pushers_motor_force(across):
    """Blue drives into yellow, which holds still with its motors (head-on: its motors
    hold as hard as blue's push) or its side grip (across: more than blue's motors)."""
    world = torque_world(blue=1, yellow=1)
    spec = world.robot
    world.place_ball(0.0, 0.7)
    world.place_robot("blue", 0, -0.3, 0.0, 0.0)
    world.place_robot("yellow", 0, -0.3 + spec.size + 0.01, 0.0, math.pi / 2 if across else 0.0)
    world.set_wheel_speeds("blue", 0, 80.0, 80.0)
    world.step(90)  # the impact's momentum spent, the two at rest against each other
    before = world.state().robots["yellow"][0].copy()
    force = robot_force(world)
    motor = 2 * spec.motor_force
    assert_push(force, motor, world)
    s = world.state()
    assert np.abs(s.wheels["blue"]).max() < 0.01 * spec.max_wheel_speed  # blue's wheels stall
    assert np.abs(s.robots["yellow"][0][:2] - before[:2]).max() < 1e-3  # yellow holds


def test_free_motion_is_as_with_the_ideal_drive():
    """Top speed, turns and side slip as the grip drive's; acceleration within a frame of
    what the motors' force less rolling resistance gives."""
    ideal, loaded = World.from_config("middle", blue=1, yellow=0), torque_world()
    for world in (ideal, loaded):
        world.place_robot("blue", 0, -0.9, 0.0, 0.0)
        world.place_ball(0.0, 0.7)
    rows = {}
    for cmd in ((80.0, 80.0), (30.0, 50.0), (-40.0, 40.0)):
        for name, world in (("ideal", ideal), ("torque", loaded)):
            world.place_robot("blue", 0, -0.9, 0.0, 0.0)
            world.set_wheel_speeds("blue", 0, *cmd)
            world.step(45)
            rows[name] = world.state().robots["blue"][0]
        assert forward_speed(rows["torque"]) == pytest.approx(
            forward_speed(rows["ideal"]), abs=0.02
        )
        assert rows["torque"][5] == pytest.approx(rows["ideal"][5], abs=0.3)
        assert side_slip(rows["torque"]) < 0.01 * max(np.hypot(*rows["torque"][3:5]), 0.05)
    spec = loaded.robot
    loaded.place_robot("blue", 0, -0.9, 0.0, 0.0)
    loaded.set_wheel_speeds("blue", 0, 80.0, 80.0)
    frames = 0
    while forward_speed(loaded.state().robots["blue"][0]) < 0.9 * spec.max_speed:
        loaded.step(1)
        frames += 1
    accel = (2 * spec.motor_force - spec.rolling_resistance * spec.mass * GRAVITY) / spec.mass
    expect = 0.9 * spec.max_speed / accel
    t90 = frames * loaded.control_dt
    assert expect <= t90 <= expect + 3 * spec.motor_time_constant + 2 * loaded.control_dt


def test_a_turn_beyond_the_grip_skids_within_the_tyres_box():
    """The two limits make a box: side grip up to the friction limit, traction up to the
    motor's force, together at most √(1 + (F_motor / F_grip)²) of the friction circle."""
    world = torque_world()
    spec = world.robot
    world.place_robot("blue", 0, 0.0, 0.0, 0.0)
    world.set_wheel_speeds("blue", 0, 20.0, 70.0)
    box = spec.wheel_friction * GRAVITY * math.hypot(1.0, spec.motor_force / spec.grip_force)
    prev, peak_accel, peak_slip = world.state().robots["blue"][0].copy(), 0.0, 0.0
    for _ in range(40):
        world.step(1)
        row = world.state().robots["blue"][0]
        peak_accel = max(peak_accel, np.hypot(*(row[3:5] - prev[3:5])) / world.control_dt)
        peak_slip, prev = max(peak_slip, side_slip(row)), row.copy()
    assert spec.wheel_friction * GRAVITY < peak_accel < box * 1.02
    assert peak_slip > 0.05


def test_robots_differ_within_the_configured_spread_and_the_seed_fixes_them():
    world = torque_world(blue=5, yellow=5, preset="real")
    sp = world.league.preset.spread
    spec = world.robot
    world.reset(seed=3)
    a = world.wheels
    assert np.all(np.abs(a.radius / spec.wheel_radius - 1) <= sp.wheel_radius)
    assert np.all(np.abs(a.gain - 1) <= sp.motor_gain)
    assert np.all(np.abs(a.top / spec.max_wheel_speed - 1) <= sp.top_speed)
    assert len(np.unique(a.radius)) == a.radius.size  # no two wheels alike
    assert np.abs(a.gain - 1).max() > sp.motor_gain / 2  # the range is used
    world.reset(seed=4)
    assert not np.array_equal(world.wheels.radius, a.radius)
    world.reset(seed=3)
    np.testing.assert_array_equal(world.wheels.gain, a.gain)
    # a robot whose wheels are commanded alike drives at its own wheels' speed
    world.place_robot("blue", 0, -0.9, 0.75, 0.0)  # clear of the kick-off formation
    world.set_wheel_speeds("blue", 0, 40.0, 40.0)
    world.step(30)
    row = world.state().robots["blue"][0]
    rim = 40.0 * a.gain[0] * a.radius[0]
    assert forward_speed(row) == pytest.approx(rim.mean(), rel=0.02)
    assert row[5] == pytest.approx((rim[1] - rim[0]) / spec.axle_length, abs=0.05)


def _drive(compiled: bool, frames: int) -> np.ndarray:
    w = torque_world(blue=5, yellow=5, preset="real")
    w.compiled = compiled
    w.reset(seed=0)
    rng = np.random.default_rng(0)
    out = []
    for f in range(frames):
        if f % 20 == 0:
            w.set_all_wheel_speeds(rng.uniform(-80, 80, (w.n_robots, 2)))
        w.step(1)
        s = w.state()
        out.append(np.concatenate([s.all_robots().ravel(), s.ball, s.wheels["blue"].ravel()]))
    return np.array(out)


def test_compiled_and_numpy_torque_substeps_agree():
    fast, ref = _drive(True, 60), _drive(False, 60)
    assert np.abs(fast - ref).max() < 1e-9
    assert np.abs(fast[-1] - fast[0]).max() > 0.1


def test_torque_worlds_replay_bit_for_bit_and_copy():
    w = torque_world(blue=3, yellow=3, preset="real")
    runs = []
    for _ in range(2):
        w.reset(seed=5)
        w.set_all_wheel_speeds(np.tile([[60.0, 20.0]], (w.n_robots, 1)))
        w.step(90)
        runs.append(w.state().all_robots().copy())
    np.testing.assert_array_equal(runs[0], runs[1])
    twin = w.copy()
    w.step(60)
    twin.step(60)
    np.testing.assert_array_equal(w.state().all_robots(), twin.state().all_robots())
    np.testing.assert_array_equal(w.state().wheels["blue"], twin.state().wheels["blue"])
