"""The fast controller, compiled and in numpy, gives the commands of its straightforward
formulation.

``reference_command`` is the controller as first written (wrap-angle arithmetic, np.where
chains, a masked minimum over the path): the fast path must agree with it on random paths
from every planner, poses off and on the path, both driving directions and the goal.
"""

import numpy as np
import pytest

from planners import WheelSpeedController, accel, get_planner
from planners.controller import ControllerConfig
from planners.scenes import random_scene


@pytest.fixture(autouse=True, params=["compiled", "numpy"])
def backend(request):
    """Every test runs on the compiled controller (numba) and on the numpy code."""
    if request.param == "compiled" and not accel.enabled():
        pytest.skip("compiled kernels are off (MIROSOT_NUMPY=1 or no numba)")
    with accel.forced(request.param == "compiled"):
        yield request.param


def _wrap(a):
    w = np.mod(a + np.pi, 2 * np.pi) - np.pi
    return np.where(w == -np.pi, np.pi, w)


def _speed_limit(c, k):
    v_lat = np.sqrt(c.max_lat_accel / np.maximum(k, 1e-12))
    return np.minimum(v_lat, c.max_wheel_speed * c.wheel_radius / (1 + 0.5 * c.axle_length * k))


def reference_command(c: ControllerConfig, paths, poses, v, v_arr, dt):
    pts, s, kabs = paths.points, paths.s, np.abs(paths.curvature)
    goal, hd = paths.goal, paths.heading
    B, M = s.shape
    vmax = c.max_wheel_speed * c.wheel_radius
    poses, v = np.nan_to_num(poses), np.nan_to_num(v)
    v_arr = np.minimum(np.nan_to_num(np.abs(v_arr)), vmax)
    px, py = pts[..., 0], pts[..., 1]
    x, y, th = poses[:, 0], poses[:, 1], poses[:, 2]
    rows = np.arange(B)
    near = ((px - x[:, None]) ** 2 + (py - y[:, None]) ** 2).argmin(1)
    s_near, total = s[rows, near], s[:, -1]
    s_look = s_near + c.lookahead_base + c.lookahead_gain * np.abs(v)
    idx = np.minimum((s < s_look[:, None]).sum(1), M - 1)
    over = np.maximum(s_look - total, 0.0)
    tx = np.where(over > 0, px[:, -1] + over * np.cos(hd[:, -1]), px[rows, idx])
    ty = np.where(over > 0, py[:, -1] + over * np.sin(hd[:, -1]), py[rows, idx])
    two_a = 2 * c.max_accel
    v_lim = _speed_limit(c, kabs)
    ds = s - s_near[:, None]
    brake = np.sqrt(v_lim**2 + two_a * np.maximum(ds, 0.0))
    v_prof = np.where(ds >= 0, brake, np.inf).min(1)
    v_end = np.sqrt(v_arr**2 + two_a * np.maximum(total - s_near, 0.0))
    v_des = np.minimum(np.minimum(v_prof, v_end), vmax)
    rx, ry = tx - x, ty - y
    err = _wrap(np.arctan2(ry, rx) - th)
    hyst = np.where(np.abs(v) > 0.05, c.reverse_hysteresis, 0.0)
    rev = np.abs(err) > 0.5 * np.pi + np.where(v < 0, -hyst, hyst)
    sgn = np.where(rev, -1.0, 1.0)
    alpha = _wrap(err + np.where(rev, np.pi, 0.0))
    kappa = 2 * np.sin(alpha) / np.maximum(np.hypot(rx, ry), 1e-9)
    v_cmd = np.minimum(v_des * np.clip(np.cos(alpha), 0, 1), _speed_limit(c, np.abs(kappa)))
    spin = np.abs(alpha) > c.turn_in_place_angle
    v_cmd = np.where(spin, 0.0, v_cmd)
    v_meas, dv = sgn * v, c.max_accel * dt
    v_cmd = np.maximum(np.minimum(np.maximum(v_cmd, v_meas - dv), v_meas + dv), 0.0)
    omega = np.where(spin, c.heading_gain * alpha, v_cmd * kappa)
    w_cap = c.max_lat_accel / np.maximum(v_cmd, 1e-9)
    omega = np.clip(omega, -w_cap, w_cap)
    done = (np.hypot(goal[:, 0] - x, goal[:, 1] - y) < c.goal_tolerance) | (total <= 1e-12)
    h_err = _wrap(2 * _wrap(goal[:, 2] - th)) / 2
    v_s = np.where(done, 0.0, sgn * v_cmd)
    omega = np.where(done, c.heading_gain * h_err, omega)
    half = 0.5 * c.axle_length * omega
    wheels = np.stack([(v_s + half) / c.wheel_radius, (v_s - half) / c.wheel_radius], 1)
    peak = np.abs(wheels).max(1)
    scale = np.where(peak > c.max_wheel_speed, c.max_wheel_speed / np.maximum(peak, 1e-300), 1)
    return np.nan_to_num(wheels * scale[:, None])


class Stacked:
    """The bare arrays the match hands over (several teams' batches stacked)."""

    def __init__(self, b):
        self.points, self.s, self.curvature = b.points, b.s, b.curvature
        self.heading, self.goal = b.heading, b.goal


def scene(rng, robots=10, k=9):
    return random_scene(rng, robots, k)


@pytest.mark.parametrize(
    "name", ["apf", "bezier", "bezier_like", "jolly_cubic", "straight", "univector"]
)
def test_fast_controller_equals_reference(name):
    rng = np.random.default_rng(17)
    ctrl = WheelSpeedController()
    planner = get_planner(name)
    for _ in range(6):
        st, gl, obs = scene(rng)
        batch = planner.plan_batch(st, gl, obs)
        for trial in range(6):
            poses = st[:, :3] + rng.normal(0, [0.05, 0.05, 0.5], (10, 3))
            if trial == 1:  # at the goal
                poses[:, :2] = gl[:, :2] + rng.normal(0, 0.01, (10, 2))
            if trial == 2:  # far past the end of short lookaheads
                poses[:, :2] = gl[:, :2] + rng.normal(0, 0.1, (10, 2))
            v = rng.uniform(-2, 2, 10)
            if trial == 3:
                v[:4] = [0.05, -0.05, 0.0, 0.0500001]  # hysteresis edges
            v_arr = rng.uniform(0, 1, 10) if trial != 4 else 0.0
            got = ctrl.command_batch(batch, poses, v, v_arr, 1 / 60)
            # a list of Path is padded first, as the controller pads it
            stacked = Stacked(batch if not isinstance(batch, list) else _pad(batch))
            want = reference_command(ctrl.config, stacked, poses, v, v_arr, 1 / 60)
            np.testing.assert_allclose(got, want, rtol=1e-9, atol=1e-9)


def _pad(paths):
    """A list of Path padded by repeating each end (curvature 0), as a batch would be."""
    m = max(p.points.shape[0] for p in paths)

    def pad(x, fill=None):
        out = np.concatenate([x, np.repeat(x[-1:], m - len(x), axis=0)])
        if fill is not None:
            out[len(x) :] = fill
        return out

    out = Stacked.__new__(Stacked)
    out.points = np.stack([pad(p.points) for p in paths])
    out.s = np.stack([pad(p.s) for p in paths])
    out.curvature = np.stack([pad(p.curvature, 0.0) for p in paths])
    out.heading = np.stack([pad(p.heading) for p in paths])
    out.goal = np.stack([p.goal for p in paths])
    return out


def test_fast_controller_sanitises_like_reference():
    rng = np.random.default_rng(4)
    ctrl = WheelSpeedController()
    st, gl, obs = scene(rng)
    batch = get_planner("bezier_like").plan_batch(st, gl, obs)
    poses = st[:, :3].copy()
    poses[0, 0], poses[1, 2], poses[2, 1] = np.nan, np.inf, -np.inf
    v = st[:, 3].copy()
    v[3] = np.nan
    v_arr = np.zeros(10)
    v_arr[4] = np.nan
    with np.errstate(all="ignore"):  # ±inf becomes ±1.8e308, which overflows later
        got = ctrl.command_batch(batch, poses, v, v_arr, 1 / 60)
        want = reference_command(ctrl.config, batch, poses, v, v_arr, 1 / 60)
    assert np.isfinite(got).all() and np.abs(got).max() <= 80.0
    # θ = inf becomes 1.8e308 rad, an arbitrary angle in both: row 1 is only checked above
    keep = np.arange(10) != 1
    np.testing.assert_allclose(got[keep], want[keep], rtol=1e-9, atol=1e-9)
