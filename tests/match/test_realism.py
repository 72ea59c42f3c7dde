"""Vision, estimator and radio as the real preset has them, measured end to end."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from mirosot_sim.config import EstimatorConfig, VisionConfig, load_league, with_preset
from mirosot_sim.match import Match, WheelCommand
from mirosot_sim.match.radio import Radio
from mirosot_sim.team.perception import Perception
from mirosot_sim.vision import Camera
from mirosot_sim.vision import camera as camera_module

REAL = with_preset(load_league("small"), "real")


def quiet(league, **vision):
    """``league`` with no vision noise and the vision keys given."""
    preset = league.preset
    preset = dataclasses.replace(preset, vision=dataclasses.replace(preset.vision, **vision))
    match = dataclasses.replace(league.match, vision_noise_mm=0.0, vision_noise_deg=0.0)
    return dataclasses.replace(league, preset=preset, match=match)


def test_the_camera_latency_measured_end_to_end():
    """The ball is moved at frame F; the teams' estimates move at frame F + latency."""
    lg = quiet(REAL, robot_dropout=0.0, ball_dropout=0.0)
    latency = lg.preset.vision.latency_frames
    assert latency == 2
    match = Match.from_config(lg, seed=0)
    match.run(seconds=0.5)
    match.world.place_ball(0.4, 0.3)
    moved = match.world.frame
    for _ in range(6):
        _, balls = match.perceive()
        if np.hypot(*(balls[0][:2] - (0.4, 0.3))) < 0.01:
            break
        match.step()
    assert match.world.frame - moved == latency
    np.testing.assert_allclose(balls[1][:2], (0.4, 0.3), atol=1e-9)  # yellow's camera too


def test_the_radio_delay_measured_end_to_end():
    match = Match.from_config(REAL, seed=0)
    delay = REAL.preset.radio.delay_frames
    assert delay == 1
    match.run(seconds=0.3)
    sent = match.world.frame
    for _ in range(4):
        if np.array_equal(match.world.state().commands["blue"][1], [12.5, -7.0]):
            break
        match.step({("blue", 1): WheelCommand(left=12.5, right=-7.0)})
    assert match.world.frame - sent == delay + 1  # it acts during the frame it arrives in
    line = Radio(3, 4)
    out = [line.send(np.full((3, 2), float(k)))[0, 0] for k in range(8)]
    assert out == [0, 0, 0, 0, 0, 1, 2, 3]  # sent at k, it arrives at k + 4


def test_missed_detections_at_the_configured_rates():
    vision = VisionConfig(latency_frames=1, robot_dropout=0.07, ball_dropout=0.2)
    cam = Camera(10, vision, 0.001, 0.01, np.random.default_rng(3), views=2)
    robots, ball = np.zeros((10, 6)), np.zeros(4)
    frames = 4000
    missed = np.zeros(11)
    for _ in range(frames):
        _, seen = cam.capture(robots, ball)
        missed += (~seen).sum(axis=0)
    for rate, count, trials in ((0.07, missed[:-1].sum(), 2 * 10 * frames),
                                (0.2, missed[-1], 2 * frames)):  # fmt: skip
        sigma = math.sqrt(rate * (1 - rate) / trials)
        assert abs(count / trials - rate) < 4 * sigma


def test_the_compiled_picture_is_the_numpy_reference(monkeypatch):
    """Two cameras on one seed, one putting its pictures together in numpy: the same noisy
    poses and the same misses, picture for picture, each the truth plus its noise."""
    vision = VisionConfig(latency_frames=2, robot_dropout=0.1, ball_dropout=0.2)
    rng = np.random.default_rng(8)
    cams = [Camera(6, vision, 0.002, 0.02, np.random.default_rng(5), views=2) for _ in range(2)]
    for k in range(40):
        robots, ball = rng.uniform(-1, 1, (6, 6)), rng.uniform(-1, 1, 4)
        got = [cams[0].capture(robots, ball)]
        with monkeypatch.context() as mp:
            mp.setattr(camera_module, "picture", camera_module.picture_numpy)
            got.append(cams[1].capture(robots, ball))
        (p0, s0), (p1, s1) = got
        assert np.array_equal(p0, p1) and np.array_equal(s0, s1), k
    truth = np.vstack([robots[:, :3], [ball[0], ball[1], 0.0]])
    now = cams[0]._poses[(cams[0].taken - 1) % 3]  # the picture just taken
    assert 0 < np.abs(now - truth).max() < 0.02 * 6  # noisy, within six sigma
    assert np.all(now[:, -1, 2] == 0.0)  # the ball has no heading


def track(perception: Perception, camera: Camera, frames: int, dt: float, turn: bool):
    """Drive a robot at 1.2 m/s (round a 0.4 m circle at 3 rad/s, or straight) and a ball
    from 2 m/s slowing at 0.59 m/s²; the estimate's errors against the truth now, after a
    settling second."""
    errors = []
    for k in range(frames):
        t = k * dt
        th = 0.3
        if turn:
            x, y = -0.4 + 0.4 * math.sin(3.0 * t), 0.4 * (1 - math.cos(3.0 * t))
            v = (1.2 * math.cos(3.0 * t), 1.2 * math.sin(3.0 * t))
            th = 3.0 * t
        else:
            v = (1.2 * math.cos(0.3), 1.2 * math.sin(0.3))
            x, y = -0.8 + v[0] * t, v[1] * t
        truth = np.array([[x, y, th, v[0], v[1], 3.0 if turn else 0.0]])
        bx, bvx = -0.6 + 2.0 * t - 0.295 * t * t, 2.0 - 0.59 * t
        ball = np.array([bx, 0.2, bvx, 0.0])
        poses, seen = camera.capture(truth, ball)
        if k >= camera.latency:
            rob, bal = perception.update(poses, seen)
            if t > 1.0 + camera.latency * dt:  # compared with what is true now
                pose = rob[0, 0, :3] - truth[0, :3]
                pose[2] = math.remainder(pose[2], 2 * math.pi)
                errors.append((pose, rob[0, 0, 3:] - truth[0, 3:], bal[0] - ball))
    return errors


@pytest.mark.parametrize("turn", [False, True])
def test_the_estimator_tracks_within_its_error_bounds(turn):
    """1 mm / 0.5° noise, 2 frames late, 1 % of robots and 3 % of balls missed: positions
    predicted to now within a few mm, velocities within a few cm/s (the alpha-beta filter's
    noise gain, plus its lag in a turn)."""
    dt, vision = 1 / 60, REAL.preset.vision
    cfg = REAL.preset.estimator
    cam = Camera(1, vision, 0.001, math.radians(0.5), np.random.default_rng(1), views=1)
    est = Perception(cfg, 1, dt, vision.latency_frames, views=1)
    errs = track(est, cam, 200, dt, turn)
    pos = np.array([e[0] for e in errs])
    vel = np.array([e[1] for e in errs])
    ball = np.array([e[2] for e in errs])
    # noise alone: the alpha-beta filter's velocity noise gain (Kalata) times σ / dt
    a, b = cfg.robot_alpha, cfg.robot_beta
    sigma_v = 0.001 / dt * math.sqrt(2 * b * b / (a * (4 - 2 * a - b)))
    rms = lambda e: float(np.sqrt(np.mean(e**2)))  # noqa: E731
    if not turn:
        assert rms(vel[:, :2]) < 1.5 * sigma_v * math.sqrt(2)
        assert rms(pos[:, :2]) < 0.002
    else:
        # an alpha-beta filter lags an acceleration a by about a·dt·α/β in velocity: the
        # centripetal 3.6 m/s² gives ~0.15 m/s, a few mm of position once predicted on
        assert rms(vel[:, :2]) < 3.6 * dt * a / b * 1.5
        assert rms(pos[:, :2]) < 0.01
        assert abs(np.mean(vel[:, 2])) < 0.2
    assert rms(pos[:, 2]) < math.radians(2.0)
    assert rms(ball[:, :2]) < 0.004
    assert rms(ball[:, 2:]) < 0.1


def test_a_jump_restarts_a_track():
    est = Perception(EstimatorConfig(), 1, 1 / 60, 0, views=1)
    seen = np.ones((1, 2), dtype=bool)
    for k in range(30):
        est.update(np.array([[[0.01 * k, 0.0, 0.0], [0.0, 0.0, 0.0]]]), seen)
    rob, _ = est.update(np.array([[[0.7, -0.5, 1.0], [0.0, 0.0, 0.0]]]), seen)
    np.testing.assert_allclose(rob[0, 0], [0.7, -0.5, 1.0, 0.0, 0.0, 0.0])


def test_teams_see_estimates_not_the_truth_and_a_seed_replays_bit_for_bit():
    runs = []
    for _ in range(2):
        m = Match.from_config(REAL, seed=7)
        m.run(seconds=3)
        s = m.world.state()
        rob, ball = m.perceive()
        runs.append((s.all_robots().copy(), rob.copy(), ball.copy(), m.referee.score))
        truth = s.all_robots()
        err = np.abs(rob[0] - truth)
        assert 0 < err[:, 3:5].max() < 0.5  # estimated velocities, not the true ones
        assert not np.array_equal(rob[0], rob[1])  # each team its own camera
    for a, b in zip(runs[0][:3], runs[1][:3], strict=True):
        np.testing.assert_array_equal(a, b)
    other = Match.from_config(REAL, seed=8)
    other.run(seconds=3)
    assert not np.array_equal(other.world.state().all_robots(), runs[0][0])


def test_the_radio_delay_is_predicted_once():
    """By the estimator, whose estimate is of when the commands act (real), or, where the
    camera hands out exact velocities, by the controller."""
    ideal = Match.from_config("small", seed=0)
    real = Match.from_config(REAL, seed=0)
    base = ideal.controller.config.latency
    assert real.controller.config.latency == base
    assert real._perception.delay == REAL.preset.radio.delay_frames
    exact = Match.from_config("small", seed=0, preset={"radio": {"delay_frames": 2}})
    assert exact.controller.config.latency == pytest.approx(base + 2 * exact.world.control_dt)


def test_own_commands_fed_forward_track_a_robot_spinning_up_without_lag():
    """A robot driven by set-points through the radio and the nominal motors: its team's
    estimate (knowing the commands) is its yaw rate when the commands sent now act, where
    one that does not know them lags by the filter's lag."""
    from mirosot_sim.team.perception import DriveModel

    dt, vision = 1 / 60, REAL.preset.vision
    r, axle, tau, acc, delay = 0.025, 0.066, 0.03, 240.0, REAL.preset.radio.delay_frames
    model = DriveModel(r, axle, tau, acc, delay)
    cams = [Camera(1, vision, 0.0, 0.0, np.random.default_rng(0), views=1) for _ in range(2)]
    own = [np.ones((1, 1), dtype=bool), np.zeros((1, 1), dtype=bool)]
    ests = [
        Perception(REAL.preset.estimator, 1, dt, vision.latency_frames, 1, o, model) for o in own
    ]
    line, wheels, pose = Radio(1, delay), np.zeros((1, 2)), np.zeros(3)
    rates, seen = [], [[], []]
    gain, limit = -math.expm1(-dt / tau), acc * dt
    for k in range(90):
        cmd = np.array([[-60.0, 60.0]]) if (k // 30) % 2 == 0 else np.array([[40.0, -40.0]])
        v = r * wheels[0].sum() / 2
        w = r * (wheels[0, 1] - wheels[0, 0]) / axle
        truth = np.array(
            [[pose[0], pose[1], pose[2], v * math.cos(pose[2]), v * math.sin(pose[2]), w]]
        )
        rates.append(w)
        for i, (est, cam) in enumerate(zip(ests, cams, strict=True)):
            rob, _ = est.update(*cam.capture(truth, np.zeros(4)))
            est.sent(cmd)
            seen[i].append(rob[0, 0, 5])
        acting = line.send(cmd)
        wheels += np.clip((acting - wheels) * gain, -limit, limit)
        w_new = r * (wheels[0, 1] - wheels[0, 0]) / axle
        pose[2] += 0.5 * (w + w_new) * dt
    top = 2 * r * 60.0 / axle  # 45 rad/s
    then = np.array(rates[10 + delay :])  # the rate when the commands sent at k act
    worst = [float(np.abs(np.array(e[10 : len(e) - delay]) - then).max()) for e in seen]
    assert worst[0] < 0.01 * top, worst  # knowing its commands
    assert worst[1] > 0.2 * top  # not knowing them: the filter's lag


def test_the_compiled_estimator_does_what_the_numpy_reference_does():
    from mirosot_sim.team.perception import DriveModel

    lg = REAL
    vision = dataclasses.replace(lg.preset.vision, robot_dropout=0.2, ball_dropout=0.3)
    own = np.zeros((2, 6), dtype=bool)
    own[0, :3], own[1, 3:] = True, True
    model = DriveModel(0.025, 0.066, 0.03, 240.0, 1)
    outs = []
    for on in (True, False):
        est = Perception(lg.preset.estimator, 6, 1 / 60, 2, 2, own, model)
        est.compiled = on  # numba is a dependency: the kernel runs even under MIROSOT_NUMPY
        cam = Camera(6, vision, 0.001, 0.01, np.random.default_rng(4), views=2)
        rng = np.random.default_rng(5)
        rows = []
        for k in range(200):
            t = k / 60
            robots = np.zeros((6, 6))
            robots[:, 0] = np.linspace(-0.5, 0.5, 6) + 0.3 * np.sin(2 * t + np.arange(6))
            robots[:, 1] = 0.3 * np.cos(1.5 * t + np.arange(6))
            robots[:, 2] = 3 * t + np.arange(6)
            if k == 100:
                robots[2, :2] += 0.5  # a jump: that track restarts
            ball = np.array([0.2 * math.sin(t), 0.1, 0.0, 0.0])
            rob, bal = est.update(*cam.capture(robots, ball))
            est.sent(rng.uniform(-80, 80, (6, 2)))
            rows.append(np.concatenate([rob.ravel(), bal.ravel()]))
        outs.append(np.array(rows))
    assert est.compiled is False
    np.testing.assert_allclose(outs[0], outs[1], rtol=0, atol=1e-9)
