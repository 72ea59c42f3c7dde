"""The compiled controller is the reference's arithmetic; the reference does what it says."""

from __future__ import annotations

import math

import numpy as np
import pytest

from planners import WheelSpeedController, accel, get_planner, list_planners
from planners.controller import ControllerConfig, command_one, speed_limit
from planners.path import Path
from planners.scenes import random_scene

needs_kernels = pytest.mark.skipif(
    not accel.available(), reason="compiled kernels are off (MIROSOT_NUMPY=1 or no numba)"
)


def _scene(rng, name):
    starts, goals, obs = random_scene(rng, 10, 6)
    run = np.where(rng.random(10) < 0.5, 0.15, 0.0)
    paths = get_planner(name).plan_batch(starts, goals, obs, run_in=run)
    poses = starts[:, :3] + rng.normal(0.0, 0.03, (10, 3))
    omega = rng.normal(0.0, 3.0, 10)
    arrive = np.where(run > 0, rng.uniform(0.5, 1.6, 10), 0.0)
    return paths, poses, starts[:, 3], arrive, omega


@needs_kernels
@pytest.mark.parametrize("name", list_planners())
def test_compiled_controller_is_the_reference_to_rounding(name):
    rng = np.random.default_rng(list_planners().index(name))
    ctrl = WheelSpeedController()
    for _ in range(20):
        paths, poses, v, arrive, omega = _scene(rng, name)
        with accel.forced(False):
            ref = ctrl.command_batch(paths, poses, v, arrive, 1 / 60, omega)
        with accel.forced(True):
            fast = ctrl.command_batch(paths, poses, v, arrive, 1 / 60, omega)
        np.testing.assert_allclose(fast, ref, rtol=0, atol=1e-9)


@pytest.mark.parametrize("on", [False, True] if accel.available() else [False])
def test_bad_measurements_never_reach_the_motors(on):
    rng = np.random.default_rng(5)
    ctrl = WheelSpeedController()
    paths, poses, v, arrive, omega = _scene(rng, "bezier")
    poses[0, 0], v[1], arrive[2], omega[3] = np.nan, np.inf, -np.inf, np.nan
    with accel.forced(on):
        out = ctrl.command_batch(paths, poses, v, arrive, 1 / 60, omega)
    assert np.isfinite(out).all()
    assert np.abs(out).max() <= ctrl.config.max_wheel_speed + 1e-9


def _line(
    length: float, m: int = 40, blocked: float = math.inf, run_in_s: float = math.inf, face: int = 1
) -> Path:
    x = np.linspace(0.0, length, m)
    return Path(
        points=np.column_stack([x, np.zeros(m)]),
        s=x,
        curvature=np.zeros(m),
        heading=np.zeros(m),
        goal=np.array([length, 0.0, 0.0]),
        blocked_s=blocked,
        tight_s=blocked,
        clear=not math.isfinite(blocked),
        face=face,
        run_in_s=run_in_s,
    )


def _body(cfg: ControllerConfig, left: float, right: float) -> tuple[float, float]:
    return (
        cfg.wheel_radius * (left + right) / 2,
        cfg.wheel_radius * (right - left) / cfg.axle_length,
    )


def test_it_drives_on_the_face_the_path_chose():
    cfg = ControllerConfig()
    args = (np.array([0.0, 0.0, math.pi]), 0.0, 0.0, 0.0, 1 / 60)
    for face, sign in ((-1, 1.0), (1, 0.0)):  # heading π: face -1 leads along +x
        p = _line(1.0, face=face)
        left, right = command_one(
            cfg,
            p.points,
            p.s,
            p.curvature,
            p.heading,
            p.goal,
            p.face,
            p.tight_s,
            p.blocked_s,
            p.run_in_s,
            *args,
        )
        v, w = _body(cfg, left, right)
        if sign:
            assert v < 0 and abs(w) < 1e-9  # backwards along the path, no turn
        else:
            assert v == 0 and abs(w) > 1.0  # the other face points away: it turns first


def _speed(cfg, path: Path, v: float, arrive: float = 0.0, x: float = 0.0) -> float:
    left, right = command_one(
        cfg,
        path.points,
        path.s,
        path.curvature,
        path.heading,
        path.goal,
        path.face,
        path.tight_s,
        path.blocked_s,
        path.run_in_s,
        np.array([x, 0.0, 0.0]),
        v,
        0.0,
        arrive,
        1 / 60,
    )
    return _body(cfg, left, right)[0]


def test_it_brakes_for_a_blocked_point_and_creeps_where_the_path_is_tight():
    cfg = ControllerConfig()
    dv = cfg.max_accel / 60
    blocked = _line(1.0, blocked=0.03)  # the robots would touch 3 cm ahead
    assert _speed(cfg, blocked, 1.5) == pytest.approx(1.5 - dv, abs=1e-9)  # all it may
    assert _speed(cfg, _line(1.0), 1.5) == pytest.approx(1.5 + dv, abs=1e-9)  # else speeds up
    tight = Path(
        **{
            **{f: getattr(blocked, f) for f in Path.__slots__},
            "blocked_s": math.inf,
            "tight_s": 0.0,
        }
    )
    assert _speed(cfg, tight, cfg.creep_speed) == pytest.approx(cfg.creep_speed, abs=1e-9)


def test_a_strike_drives_through_the_goal_and_a_stop_does_not():
    cfg = ControllerConfig()
    p = _line(0.3, run_in_s=0.0)
    # 1 cm short of the goal: through it, or a stop there
    assert _speed(cfg, p, 1.2, arrive=1.2, x=0.29) >= 1.2 - 1e-9
    assert _speed(cfg, p, 1.2, arrive=0.0, x=0.29) == 0.0


def test_the_speed_profile_respects_the_lateral_acceleration():
    cfg = ControllerConfig()
    for k in (0.5, 2.0, 10.0):
        v = speed_limit(cfg, k)
        assert v * v * k <= cfg.max_lat_accel + 1e-9
        wheel = v / cfg.wheel_radius * (1 + cfg.axle_length * k / 2)
        assert wheel <= cfg.max_wheel_speed + 1e-9
