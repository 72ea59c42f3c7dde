"""Striking in the physics: the ball leaves along the aim, and replanning converges.

Every trial follows the documented call sequence (strike_goal -> plan -> command, every
frame) in the pymunk world through the project's controller.
"""

from __future__ import annotations

import math
import multiprocessing as mp
from concurrent.futures import ProcessPoolExecutor
from dataclasses import replace

import numpy as np
import pytest

from mirosot_sim.config import load_league
from mirosot_sim.physics import World
from mirosot_sim.scenarios import StrikeRunner, StrikeScene, strike_scenes
from mirosot_sim.scenarios.stats import wilson
from mirosot_sim.scenarios.trial import _set_scene
from mirosot_sim.team.striking import FIELD_MARGIN, strike_config
from planners import WheelSpeedController, get_planner
from planners.strike import at_corner

LEAGUE = load_league("middle")
AIM = (1.10, 0.0)  # the yellow goal's centre


def _scene(heading: float, others=()) -> StrikeScene:
    return StrikeScene(
        "open",
        0,
        (-0.36, -0.56, heading, 0.0),
        (0.50, 0.20, 0.0, 0.0),
        AIM,
        tuple((x, y, 0.0) for x, y in others),
        (False,) * len(others),
    )


@pytest.mark.parametrize("name", ["bezier_like", "bezier"])
@pytest.mark.parametrize("heading", [0.0, -2.98, math.pi, 1.5])
def test_the_ball_leaves_along_the_aim_from_any_heading(name, heading):
    runner = StrikeRunner(name, league=LEAGUE)
    # the two scenes: an open pitch, and two robots at rest near the way
    for others in ((), ((0.226, -0.038), (-0.148, -0.277))):
        r = runner.run(_scene(heading, others))
        assert r.outcome == "hit" and abs(r.angle_deg) <= 15.0, (others, r)
        assert r.contacts == 0 and r.time_s < 3.0


@pytest.mark.parametrize("name", ["bezier_like", "bezier"])
def test_the_strike_bounds_hold_under_the_real_preset(name):
    """Through the camera's latency, noise and missed detections, the estimator, the radio's
    delay, torque-limited motors and a robot of its own, the striker still sends the ball
    within 15° of the aim, touching nobody, within 3 s."""
    runner = StrikeRunner(name, league=LEAGUE, preset="real")
    for heading in (0.0, -2.98, math.pi, 1.5):
        for others in ((), ((0.226, -0.038), (-0.148, -0.277))):
            r = runner.run(_scene(heading, others))
            assert r.outcome == "hit" and abs(r.angle_deg) <= 15.0, (heading, others, r)
            assert r.contacts == 0 and r.time_s < 3.0


def test_under_real_a_moving_striker_starts_the_trial_tracked_and_its_commands_in_flight():
    """In a match the team has watched its striker drive for a while before it strikes: at
    a trial's first frame the estimate of a robot driving at 0.8 m/s says so (not at rest,
    as a fresh filter would) and what reaches its wheels is the command that holds that
    speed (not the radio's empty line)."""
    runner = StrikeRunner("bezier_like", league=LEAGUE, preset="real")
    scene = replace(_scene(0.4), robot=(-0.36, -0.56, 0.4, 0.8))
    world = runner._world(0)
    _set_scene(world, scene)
    cam, est, cal, radio = runner._senses(world, scene.seed)
    runner._prime(world, scene, cam, est, cal, radio)
    s = world.state()
    views, _ = est.update(*cam.capture(s.all_robots(), s.ball))
    seen = views[0, 0]
    speed = math.hypot(seen[3], seen[4])
    assert abs(speed - 0.8) < 0.05 and abs(math.remainder(seen[2] - 0.4, math.tau)) < 0.05
    # predicted on over the chain to when its commands act: ahead of where it stands
    ahead = math.hypot(seen[0] + 0.36, seen[1] + 0.56)
    assert 0.0 < ahead < 0.8 * 0.2
    arriving = radio.send(np.zeros((1, 2)))[0]
    cruise = 0.8 / world.robot.wheel_radius
    assert np.all(np.abs(arriving / cruise - 1.0) < 0.1)  # calibrated, within the spread
    # a fresh filter, for contrast, sees it at rest
    cam, est, cal, radio = runner._senses(world, scene.seed)
    views, _ = est.update(*cam.capture(s.all_robots(), s.ball))
    assert math.hypot(views[0, 0, 3], views[0, 0, 4]) < 0.1


@pytest.mark.parametrize("name", ["bezier_like", "bezier"])
def test_a_robot_sets_off_at_once_and_never_turns_back_on_the_way(name):
    """From rest, facing any way, and at speed either way: the robot moves off within
    0.2 s and its direction of travel changes at most once (a robot moving away from its
    target may brake and come back; one at rest never dithers)."""
    world = World(LEAGUE, blue=1, yellow=0)
    spec = world.robot
    planner = get_planner(name, **world.pitch.planner_field(FIELD_MARGIN))
    ctrl = WheelSpeedController(
        wheel_radius=spec.wheel_radius,
        axle_length=spec.axle_length,
        max_wheel_speed=spec.max_wheel_speed,
        max_accel=spec.max_accel,
    )
    goal = (0.6, 0.3, 0.4)
    for heading in np.linspace(-math.pi, math.pi, 12, endpoint=False):
        for v0 in (0.0, 0.8, -0.8):
            world.reset()
            world.place_robot("blue", 0, -0.5, -0.2, float(heading), speed=v0)
            face, signs, set_off = 0, [], None
            for f in range(240):
                s = world.state()
                r = s.robots["blue"][0]
                v = r[3] * math.cos(r[2]) + r[4] * math.sin(r[2])
                path = planner.plan((r[0], r[1], r[2], v), goal, None, face=face)
                face = path.face
                left, right = ctrl.command(path, r[:3], v, 0.0, world.control_dt, r[5])
                world.set_wheel_speeds("blue", 0, left, right)
                world.step(1)
                after = world.state().robots["blue"][0]
                moved = math.hypot(after[0] + 0.5, after[1] + 0.2)
                if set_off is None and moved > 0.005:
                    set_off = f * world.control_dt
                v = after[3] * math.cos(after[2]) + after[4] * math.sin(after[2])
                if abs(v) > 0.1:
                    signs.append(v > 0)
            changes = sum(a != b for a, b in zip(signs, signs[1:], strict=False))
            note = f"heading {heading:.2f} speed {v0}"
            assert set_off is not None and set_off <= 0.2, note
            assert changes <= (0 if v0 == 0.0 else 1), note
            end = world.state().robots["blue"][0]
            assert math.hypot(end[0] - goal[0], end[1] - goal[1]) < 0.05, note


SUITE = 60  # scenes per family here; scripts/bench_strike.py runs the full suite


_RUNNERS: dict[str, StrikeRunner] = {}


def _strike(job: tuple[str, str, int]):
    """One suite scene's trial (a worker keeps one runner per planner)."""
    name, family, seed = job
    if name not in _RUNNERS:
        _RUNNERS[name] = StrikeRunner(name, league=LEAGUE)
    return _RUNNERS[name].run(strike_scenes(1, family, first_seed=seed)[0])


@pytest.fixture(scope="module")
def strikes():
    """Both planners on the suite's scenes, two trials at a time (each trial depends on its
    scene alone)."""
    names = ("bezier_like", "univector")
    jobs = [(n, f, s) for n in names for f in ("open", "wall") for s in range(SUITE)]
    with ProcessPoolExecutor(max_workers=2, mp_context=mp.get_context("fork")) as pool:
        done = list(pool.map(_strike, jobs, chunksize=10))
    return {n: done[k * 2 * SUITE : (k + 1) * 2 * SUITE] for k, n in enumerate(names)}


def test_on_the_strike_suite_the_bezier_planner_hits_where_it_aims(strikes):
    valid = [r for r in strikes["bezier_like"] if r.outcome != "void"]
    p30 = wilson(sum(r.success(30) for r in valid), len(valid))[0]
    p15 = wilson(sum(r.success(15) for r in valid), len(valid))[0]
    # measured on these 120 scenes (118 valid): 108 within 30°, 99 within 15°, 0.051
    # contacts per trial (6; before the speed margin 105, 94 and 0.025: these first
    # scenes are kind to the code they were tuned on, and over thousands of fresh ones
    # the contacts are ~0.06 a trial, README "Benchmarks"); the bounds leave about two
    # standard errors of the sample (for contacts sqrt(6)/118 = 0.02)
    assert p30 >= 0.80, p30
    assert p15 >= 0.70, p15
    assert sum(r.contacts for r in valid) / len(valid) <= 0.09
    assert all(r.outcome in ("hit", "off_angle", "timeout", "stalled") for r in valid)


def test_the_bezier_planner_beats_the_univector_baseline_on_the_same_scenes(strikes):
    ok = {n: sum(r.success(30) for r in rs if r.outcome != "void") for n, rs in strikes.items()}
    assert ok["bezier_like"] > ok["univector"]


def test_on_the_strike_suite_under_real_the_bezier_planner_still_hits_where_it_aims():
    """The suite's bounds under the real preset (camera, estimator, radio, torque-limited
    motors, robots of their own that the striker calibrates as it drives), on half the
    scenes to keep the time down. Measured on these 60: 55 within 30°, 0.10 contacts a
    trial (55 and 0.05 before the speed margin; 52 and 0.07 before the trial's senses
    were primed; 52 without the calibration, 54 calibrated from nothing as it drives: on
    60 scenes these differ by chance; bench_strike.py shows the effects on thousands);
    the success bound leaves about two standard errors."""
    runner = StrikeRunner("bezier_like", league=LEAGUE, preset="real")
    results = [runner.run(s) for f in ("open", "wall") for s in strike_scenes(SUITE // 2, f)]
    valid = [r for r in results if r.outcome != "void"]
    p, lo, hi = wilson(sum(r.success(30) for r in valid), len(valid))
    assert p >= 0.80, p
    assert sum(r.contacts for r in valid) / len(valid) <= 0.15


def test_a_corner_ball_struck_slowly_squeezes_out_along_the_face():
    """A ball pressed into a corner triangle's face cannot be met square along it (the
    robot would stand in the walls): the robot presses it into the face and it squeezes
    out along it. At corner_speed it leaves within 15° of the aim more often than at the
    full strike speed over the ~100 corner balls of the wall suite's first 300 scenes
    (measured: 0.61 against 0.45; over 600 scenes 0.59 against 0.46, with the first 100
    alone 20 against 23 of 44: a small sample does not show it)."""
    cfg = strike_config(LEAGUE)
    scenes = [s for s in strike_scenes(300, "wall") if at_corner(s.ball[0], s.ball[1], cfg)]
    assert len(scenes) >= 90
    out = {}
    for speed in (cfg.corner_speed, cfg.speed):
        runner = StrikeRunner("bezier_like", league=LEAGUE, strike=replace(cfg, corner_speed=speed))
        valid = [r for r in (runner.run(s) for s in scenes) if r.outcome != "void"]
        out[speed] = [sum(r.success(d) for r in valid) / len(valid) for d in (15, 30)]
    slow, fast = out[cfg.corner_speed], out[cfg.speed]
    assert slow[0] > fast[0] + 0.08, out  # within 15°
    assert slow[1] >= 0.75, out  # within 30°
