"""The team's wheel calibration, measured in the physics under the real preset: it learns
each wheel's factor (motor gain × tyre radius / nominal) from the camera, a calibrated
robot drives as it is told, pushing does not pull the fit off, and in a match every
robot is calibrated."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from mirosot_sim.config import load_league, with_preset
from mirosot_sim.match import Match
from mirosot_sim.match.commands import WheelCommand
from mirosot_sim.match.radio import Radio
from mirosot_sim.physics import World
from mirosot_sim.scenarios import StrikeRunner, strike_scenes
from mirosot_sim.team.calibration import WheelCalibration, calibration_drive
from mirosot_sim.team.perception import DriveModel
from mirosot_sim.vision import Camera
from planners import accel

REAL = with_preset(load_league("middle"), "real")
SEEDS = range(6)


def _truth(world: World) -> np.ndarray:
    """(n, 2) every wheel's real rim speed over its nominal one for a set-point."""
    return world.wheels.gain * world.wheels.radius / world.robot.wheel_radius


class Rig:
    """One robot in the world under ``real``, seen by its team's camera, driven through the
    team's calibration and the radio, as a match drives it."""

    def __init__(self, seed: int, calibrate: bool = True, league=REAL):
        self.world = w = World(league, blue=1, yellow=0)
        w.reset(seed=seed)
        pre, spec = league.preset, w.robot
        noise = (league.match.vision_noise_mm / 1000.0, math.radians(league.match.vision_noise_deg))
        self.camera = Camera(1, pre.vision, *noise, np.random.default_rng([seed, 7]), views=1)
        model = DriveModel.nominal(spec, pre.radio.delay_frames)
        self.cal = WheelCalibration.for_world(w, np.zeros(1), noise, model)
        self.calibrate = calibrate
        self.radio = Radio(1, pre.radio.delay_frames)

    def drive(self, command, seconds: float) -> None:
        """``command(t) -> (left, right)`` rad/s, the set-points the team means."""
        w = self.world
        for _ in range(int(round(seconds / w.control_dt))):
            s = w.state()
            self.cal.observe(*self.camera.capture(s.all_robots(), s.ball))
            meant = np.array([command(s.t)], dtype=float)
            out = self.cal.send(meant) if self.calibrate else meant
            w.set_wheel_speeds("blue", 0, *self.radio.send(out)[0])
            w.step(1)


def test_a_robot_drivingcalibration_drive_learns_each_wheel_within_1_percent_in_3_s():
    truth, est = [], []
    for seed in SEEDS:
        rig = Rig(seed)
        rig.world.place_robot("blue", 0, -0.4, 0.0, 0.0)
        rig.drive(calibration_drive, 3.0)
        truth.append(_truth(rig.world)[0])
        est.append(rig.cal.factors[0])
    truth, est = np.array(truth), np.array(est)
    print("wheel factors, truth - estimate (%):", np.round(100 * (truth - est), 2).tolist())
    assert np.abs(truth - 1.0).mean() > 0.02  # robots that differ: there is something to learn
    assert np.abs(est - truth).max() <= 0.01
    assert np.abs(est - truth).mean() <= np.abs(truth - 1.0).mean() / 5


def test_a_calibrated_robot_told_to_drive_straight_does():
    """Equal set-points on both wheels: the uncalibrated robot curves on its wheels'
    difference, the calibrated one (after 3 s of arcs) holds its heading."""
    drifts = {}
    for calibrate in (False, True):
        out = []
        for seed in SEEDS:
            rig = Rig(seed, calibrate)
            rig.world.place_robot("blue", 0, -0.6, 0.0, 0.0)
            rig.drive(calibration_drive, 3.0)
            s = rig.world.state().robots["blue"][0]
            rig.world.place_robot("blue", 0, -0.9, 0.0, 0.0)  # room for 1.5 m
            rig.drive(lambda t: (40.0, 40.0), 1.0)
            s = rig.world.state().robots["blue"][0]
            out.append(abs(math.degrees(math.remainder(s[2], 2 * math.pi))))
        drifts[calibrate] = np.array(out)
    print("heading after 1 s straight (deg), uncalibrated:", drifts[False].round(1))
    print("calibrated:", drifts[True].round(1))
    assert drifts[False].max() > 10.0  # the spread is there to see
    assert drifts[True].max() <= 3.0
    assert drifts[True].mean() <= drifts[False].mean() / 4


@pytest.mark.parametrize("seed", SEEDS[:3])
def test_pushing_against_a_wall_or_a_robot_does_not_pull_the_fit_off(seed):
    """A robot driving into the end wall, then into a robot (wheels stalled or slipping
    under the torque limit), moves unlike any wheel factor: the fit leaves it out."""
    rig = Rig(seed)
    w = rig.world
    w.place_robot("blue", 0, 0.2, 0.0, 0.0)
    truth = _truth(w)[0]
    rig.drive(calibration_drive, 3.0)
    assert np.abs(rig.cal.factors[0] - truth).max() <= 0.01
    w.place_robot("blue", 0, 0.9, 0.3, 0.0)
    rig.drive(lambda t: (40.0, 40.0), 2.0)
    x, y = w.state().robots["blue"][0][:2]
    assert w.pitch.wall_distance(np.array([x, y])) < w.robot.size, (x, y)  # it pushes
    assert np.abs(rig.cal.factors[0] - truth).max() <= 0.01, (rig.cal.factors[0], truth)


def test_the_compiled_calibration_is_the_reference():
    if not accel.available():
        pytest.skip("numba is not installed: only the reference runs")
    factors = []
    for on in (True, False):
        with accel.forced(on):
            rig = Rig(3)
            rig.world.place_robot("blue", 0, -0.4, 0.0, 0.0)
            rig.drive(calibration_drive, 2.0)
            factors.append((rig.cal.factors.copy(), rig.cal.used.copy(), rig.cal.rejected.copy()))
    np.testing.assert_allclose(factors[0][0], factors[1][0], rtol=0, atol=1e-12)
    assert (factors[0][1] == factors[1][1]).all() and (factors[0][2] == factors[1][2]).all()


@pytest.fixture(scope="module")
def real_match():
    m = Match.from_config("middle", seed=3, preset="real")
    m.run(seconds=60.0)
    return m


def test_in_a_match_every_robot_is_calibrated_within_1_5_percent_after_a_minute(real_match):
    m = real_match
    truth, est = _truth(m.world), m._calibration.factors
    print("wheel factors, truth - estimate (%):", np.round(100 * (truth - est), 2).tolist())
    assert np.abs(truth - 1.0).max() > 0.03
    assert np.abs(est - truth).max() <= 0.015


def test_an_agents_wheel_commands_reach_its_robot_as_given():
    m = Match.from_config("middle", seed=1, preset="real")
    m.run(seconds=5.0)  # calibrated a little: the team's own set-points are scaled
    assert np.abs(m._calibration.factors - 1.0).max() > 0.005
    delay = m.world.league.preset.radio.delay_frames
    for _ in range(delay + 1):
        m.step({("blue", 1): WheelCommand(12.5, -7.25)})
    np.testing.assert_array_equal(m.world.state().commands["blue"][1], [12.5, -7.25])


def test_window_frames_0_turns_the_calibration_off():
    pre = dataclasses.replace(
        REAL.preset, calibration=dataclasses.replace(REAL.preset.calibration, window_frames=0)
    )
    m = Match.from_config("middle", seed=1, preset=pre)
    assert m._calibration is None
    m.run(seconds=1.0)  # and plays


def test_a_strike_trials_robot_is_calibrated_before_the_trial_as_in_a_match():
    """StrikeRunner under real: the trial's own robot (its spread drawn from the scene's
    seed) has driven the calibration drive clear of the others and the ball first."""
    runner = StrikeRunner("bezier_like", league="middle", preset="real")
    for scene in strike_scenes(6, "open"):
        world = runner._world(len(scene.others))
        world.reset(seed=scene.seed)
        cal = runner._senses(world, scene.seed)[2]
        runner._warm_up(world, cal, scene)
        err = np.abs(cal.factors[0] - _truth(world)[0]).max()
        assert err <= 0.01, (scene.seed, cal.factors[0], _truth(world)[0])
        assert cal.frames == 0  # the motion in flight is dropped, the fit kept
