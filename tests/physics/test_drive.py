"""The wheel-force differential drive, measured against the robot config's numbers."""

from __future__ import annotations

import math

import numpy as np
import pytest
from motion import forward_speed, side_slip

from mirosot_sim import World
from mirosot_sim.config import GRAVITY, load_league
from mirosot_sim.state import wrap_angle


@pytest.mark.parametrize("omega", [10.0, 40.0, 79.0, -50.0])
def test_equal_wheels_drive_straight_at_omega_r(solo, omega):
    r = solo.robot.wheel_radius
    x0 = -0.9 if omega > 0 else 0.9
    solo.place_robot("blue", 0, x0, 0.1, 0.0)
    solo.set_wheel_speeds("blue", 0, omega, omega)
    solo.step(30)  # past the motor's transient
    start = solo.state().robots["blue"][0].copy()
    while abs(solo.state().robots["blue"][0][0] - x0) < 1.0 + abs(start[0] - x0):
        solo.step(1)
    end = solo.state().robots["blue"][0]
    assert forward_speed(end) == pytest.approx(omega * r, rel=0.03)
    assert abs(math.degrees(end[2] - start[2])) < 0.5
    assert abs(end[1] - 0.1) < 0.005


# (left, right) rad/s pairs whose turn needs less lateral acceleration than the tyres give
TURNS = [(30.0, 40.0), (50.0, 60.0), (-20.0, -35.0), (10.0, 25.0), (5.0, 30.0), (-10.0, 12.0)]


@pytest.mark.parametrize("left,right", TURNS)
def test_unequal_wheels_follow_paper_eq_7_8(solo, left, right):
    spec = solo.robot
    r, L = spec.wheel_radius, spec.axle_length
    v_expect = r * (right + left) / 2
    w_expect = r * (right - left) / L
    assert abs(v_expect * w_expect) < 0.8 * spec.wheel_friction * GRAVITY  # a fair case
    solo.place_robot("blue", 0, 0.0, 0.0, 0.3)
    solo.set_wheel_speeds("blue", 0, left, right)
    solo.step(30)
    row = solo.state().robots["blue"][0]
    assert forward_speed(row) == pytest.approx(v_expect, rel=0.03)
    assert row[5] == pytest.approx(w_expect, rel=0.03)


def test_a_turn_beyond_the_tyres_grip_skids_at_the_friction_limit(solo):
    spec = solo.robot
    solo.place_robot("blue", 0, 0.0, 0.0, 0.0)
    solo.set_wheel_speeds("blue", 0, 20.0, 70.0)  # asks for v·ω ≈ 17 m/s² of side grip
    limit = spec.wheel_friction * GRAVITY  # the floor can push the body no harder
    prev = solo.state().robots["blue"][0].copy()
    peak_accel, peak_slip = 0.0, 0.0
    for _ in range(40):
        solo.step(1)
        row = solo.state().robots["blue"][0]
        accel = np.hypot(row[3] - prev[3], row[4] - prev[4]) / solo.control_dt
        peak_accel, peak_slip = max(peak_accel, accel), max(peak_slip, side_slip(row))
        prev = row.copy()
    assert peak_accel < limit * 1.02
    assert peak_accel > limit * 0.9  # it did use all the grip there is
    assert peak_slip > 0.05  # m/s sideways: a skid


def test_side_slip_stays_below_one_percent_in_free_motion(solo):
    """Eq. 12 under random wheel commands that the tyres can hold, transients included."""
    spec = solo.robot
    rng = np.random.default_rng(7)
    r, L, mu_g = spec.wheel_radius, spec.axle_length, spec.wheel_friction * GRAVITY
    checked = 0
    for _ in range(40):
        solo.place_robot("blue", 0, 0.0, 0.0, rng.uniform(-np.pi, np.pi))
        while True:
            left, right = rng.uniform(-60, 60, 2)
            if abs(r * (left + right) / 2 * r * (right - left) / L) < 0.7 * mu_g:
                break
        solo.set_wheel_speeds("blue", 0, left, right)
        for _ in range(20):
            solo.step(1)
            row = solo.state().robots["blue"][0]
            speed = float(np.hypot(row[3], row[4]))
            if speed > 0.05:
                assert side_slip(row) < 0.01 * speed, (left, right, row)
                checked += 1
    assert checked > 500


def test_spinning_in_place_keeps_the_centre_put(solo):
    """Wheels at ±max: the body turns at r·2ω_max/L (eq. 8), as measured by its heading
    over five turns, and its centre drifts under 5 mm a turn."""
    spec = solo.robot
    solo.place_robot("blue", 0, 0.2, -0.1, 0.0)
    m = spec.max_wheel_speed
    solo.set_wheel_speeds("blue", 0, -m, m)
    omega = spec.wheel_radius * 2 * m / spec.axle_length
    solo.step(30)  # past the motors' spin-up
    start = solo.state().robots["blue"][0].copy()
    frames = int(round(5 * 2 * np.pi / omega / solo.control_dt))
    turned, prev = 0.0, start[2]
    for _ in range(frames):
        solo.step(1)
        row = solo.state().robots["blue"][0]
        turned += wrap_angle(row[2] - prev)  # the heading's own steps, unwrapped
        prev = row[2]
    seconds = frames * solo.control_dt
    assert turned / seconds == pytest.approx(omega, rel=0.03)
    assert row[5] == pytest.approx(omega, rel=0.03)
    turns = turned / (2 * np.pi)
    assert turns > 4.8
    drift = float(np.hypot(row[0] - start[0], row[1] - start[1]))
    assert drift / turns < 0.005


def time_to_90_percent(world: World) -> float:
    world.place_robot("blue", 0, -0.9, 0.0, 0.0)
    world.place_ball(0.0, 0.7)  # out of the way
    m = world.robot.max_wheel_speed
    world.set_wheel_speeds("blue", 0, m, m)
    for frame in range(1, 600):
        world.step(1)
        if forward_speed(world.state().robots["blue"][0]) >= 0.9 * world.robot.max_speed:
            return frame * world.control_dt
    raise AssertionError("never reached 90 % of top speed")


def test_acceleration_is_set_by_the_motor_model(solo):
    spec = solo.robot
    t90 = time_to_90_percent(solo)
    # a first-order loop with time constant τ under a torque (acceleration) limit
    accel_time = 0.9 * spec.max_speed / (spec.max_wheel_accel * spec.wheel_radius)
    assert spec.max_wheel_accel * spec.wheel_radius < spec.wheel_friction * GRAVITY
    assert accel_time <= t90 <= accel_time + 3 * spec.motor_time_constant + 2 * solo.control_dt


def test_acceleration_on_a_slippery_floor_is_set_by_friction(tmp_path):
    league = tmp_path / "ice.toml"
    league.write_text("team_size = 1\n[robot]\nwheel_friction = 0.2\n")
    world = World.from_config(league, yellow=0)
    t90 = time_to_90_percent(world)
    # the tyres push at μ·g; rolling resistance takes c·g of that
    expect = 0.9 * world.robot.max_speed / ((0.2 - world.robot.rolling_resistance) * GRAVITY)
    assert t90 == pytest.approx(expect, rel=0.1)


def test_a_robot_rammed_from_the_side_at_full_speed_skids():
    world = World.from_config("middle", blue=1, yellow=1)
    world.place_robot("blue", 0, 0.0, 0.0, 0.0)  # wheels stopped: its tyres hold it
    world.place_robot("yellow", 0, 0.0, -0.4, np.pi / 2)
    world.place_ball(0.6, 0.6)
    m = world.robot.max_wheel_speed
    world.set_wheel_speeds("yellow", 0, m, m)
    peak_slip = 0.0
    for _ in range(60):
        world.step(1)
        peak_slip = max(peak_slip, side_slip(world.state().robots["blue"][0]))
    blue = world.state().robots["blue"][0]
    assert peak_slip > 0.3  # m/s sideways: the nonholonomic constraint broke
    assert blue[1] > 0.1  # shoved along +y


def test_a_stopped_robot_holds_still_and_the_league_numbers_are_the_configs():
    cfg = load_league("middle")
    world = World.from_config("middle", blue=1, yellow=0)
    assert world.robot.wheel_radius == cfg.robot.wheel_radius_cm / 100
    assert world.robot.axle_length == cfg.robot.axle_length_cm / 100
    assert world.robot.max_wheel_speed == cfg.robot.max_wheel_speed_rad_s
    world.place_robot("blue", 0, 0.3, 0.3, 1.0)
    world.step(120)
    row = world.state().robots["blue"][0]
    assert np.allclose(row[:3], [0.3, 0.3, 1.0], atol=1e-9)


def test_wheel_speeds_follow_the_documented_motor_model(solo):
    """The world's motors follow motor_step, substep for substep."""
    from mirosot_sim.physics.drive import motor_gain, motor_step

    solo.place_robot("blue", 0, 0.0, 0.0, 0.0)
    gain, limit = motor_gain(solo.robot, solo.dt)
    wheel = np.zeros((1, 2))
    for left, right in [(80.0, -30.0), (-80.0, 80.0), (5.0, 5.0)]:
        solo.set_wheel_speeds("blue", 0, left, right)
        for _ in range(10):
            solo.step(1)
            for _ in range(solo.substeps):
                motor_step(wheel, np.array([[left, right]]), gain, limit)
            # the world evaluates the same recursion in closed form
            np.testing.assert_allclose(solo.state().wheels["blue"], wheel, rtol=1e-12, atol=1e-9)
    # the torque limit: from -80 to +80 rad/s takes at least 160 / max_wheel_accel seconds
    solo.set_wheel_speeds("blue", 0, -80.0, -80.0)
    solo.step(60)
    solo.set_wheel_speeds("blue", 0, 80.0, 80.0)
    frames = 0
    while solo.state().wheels["blue"][0, 0] < 79.0:
        solo.step(1)
        frames += 1
    assert frames * solo.control_dt >= 159.0 / solo.robot.max_wheel_accel


def test_the_fast_batch_path_matches_pymunk_batch():
    from mirosot_sim.physics.batch import BodyIO

    worlds = [World.from_config("small"), World.from_config("small")]
    worlds[1]._io = BodyIO(
        worlds[1].space,
        worlds[1]._io.read_fields,
        worlds[1]._io.write_fields,
        worlds[1]._vel,
        fast=False,
    )
    worlds[1]._snap = worlds[1]._io.view.reshape(-1, worlds[1]._io.stride)
    assert worlds[0]._io.fast and not worlds[1]._io.fast
    for w in worlds:
        w.set_all_wheel_speeds(np.tile([[60.0, 20.0]], (w.n_robots, 1)))
        w.step(120)
    assert np.array_equal(worlds[0].state().all_robots(), worlds[1].state().all_robots())
