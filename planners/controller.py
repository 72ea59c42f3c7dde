"""Wheel-speed controller: path + noisy pose -> (ω_R, ω_L) set-points (eq. 10, 15-16).

Each call projects the robot onto the path (nearest sampled point), looks ahead along
it, and steers with pure pursuit: on the path, the pursuit curvature equals the path's
curvature (the tangent/curvature relation of eq. 15-16, ω = κ v). The speed follows a
profile limited by the wheel speed limit, the lateral acceleration (v ≤ sqrt(a_lat/κ)),
the braking distance to the arrival speed and the acceleration limit. The robot is
symmetric, so it drives backwards when the path leaves behind it. Near the goal it
turns on the spot to the goal heading (modulo π, the robot has two equal faces).
Everything is vectorised over robots; single calls use the batch code with B = 1.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence

import numpy as np

from .path import Path


@dataclasses.dataclass(frozen=True)
class ControllerConfig:
    """SI units: m, rad/s, m/s²."""

    wheel_radius: float = 0.025
    axle_length: float = 0.066
    max_wheel_speed: float = 80.0
    max_accel: float = 6.0
    max_lat_accel: float = 4.0
    lookahead_base: float = 0.04
    lookahead_gain: float = 0.12  # s: lookahead grows with speed
    goal_tolerance: float = 0.02  # m: inside it, stop translating and align the heading
    heading_gain: float = 8.0  # 1/s: turn-on-the-spot gain
    turn_in_place_angle: float = 1.2  # rad: above this heading error, rotate before driving
    reverse_hysteresis: float = 0.3  # rad: avoid flipping direction at 90° error

    def __post_init__(self) -> None:
        for f in dataclasses.fields(self):
            value = getattr(self, f.name)
            if not math.isfinite(value) or value <= 0:
                raise ValueError(f"{f.name} must be a finite value > 0, got {value!r}")


_TWO_PI = 2.0 * np.pi


def _wrap(a: np.ndarray) -> np.ndarray:
    """kinematics.wrap_angle for a float64 array (the same arithmetic, fewer calls)."""
    w = np.mod(a + np.pi, _TWO_PI) - np.pi
    np.copyto(w, np.pi, where=w == -np.pi)
    return w


def _per_robot(x, B: int) -> np.ndarray:
    """x as a float64 array of shape (B,) (a scalar is broadcast)."""
    x = np.asarray(x, dtype=np.float64)
    return x if x.shape == (B,) else np.broadcast_to(x, (B,))


def _finite(x: np.ndarray) -> np.ndarray:
    """np.nan_to_num(x), with a fast path when everything is already finite."""
    return x if np.isfinite(x).all() else np.nan_to_num(x)


def _stack_paths(paths) -> tuple[np.ndarray, ...]:
    """(points (B, M, 2), s (B, M), |κ| (B, M), goal (B, 3), heading (B, M)) padded by the end."""
    if hasattr(paths, "points") and np.ndim(paths.points) == 3:  # PathBatch
        return paths.points, paths.s, np.abs(paths.curvature), paths.goal, paths.heading
    seq: Sequence[Path] = paths if isinstance(paths, list | tuple) else list(paths)
    if len(seq) == 1:  # one path: nothing to pad
        p = seq[0]
        return (
            p.points[None],
            p.s[None],
            np.abs(p.curvature)[None],
            np.asarray(p.goal, dtype=np.float64).reshape(1, 3),
            p.heading[None],
        )
    M = max(p.points.shape[0] for p in seq)
    B = len(seq)
    pts = np.empty((B, M, 2))
    s = np.empty((B, M))
    k = np.empty((B, M))
    hd = np.empty((B, M))
    goal = np.empty((B, 3))
    for b, p in enumerate(seq):
        m = p.points.shape[0]
        pts[b, :m], pts[b, m:] = p.points, p.points[-1]
        s[b, :m], s[b, m:] = p.s, p.s[-1]
        k[b, :m], k[b, m:] = np.abs(p.curvature), 0.0
        hd[b, :m], hd[b, m:] = p.heading, p.heading[-1]
        goal[b] = p.goal
    return pts, s, k, goal, hd


class WheelSpeedController:
    """Turns paths into wheel-speed set-points; never returns NaN, never exceeds the limits."""

    def __init__(self, **params: float) -> None:
        names = {f.name for f in dataclasses.fields(ControllerConfig)}
        unknown = sorted(set(params) - names)
        if unknown:
            raise ValueError(f"unknown controller parameter(s) {unknown}; valid: {sorted(names)}")
        self.config = ControllerConfig(**{k: float(v) for k, v in params.items()})

    @property
    def max_speed(self) -> float:
        """Straight-line speed limit (m/s) from the wheel speed limit."""
        return self.config.max_wheel_speed * self.config.wheel_radius

    def speed_limit(self, curvature: np.ndarray) -> np.ndarray:
        """Largest |v| (m/s) allowed at curvature κ by a_lat and by the wheel speed limit."""
        c = self.config
        k = np.abs(curvature)
        v_lat = np.sqrt(c.max_lat_accel / np.maximum(k, 1e-12))
        # |ω_R| = |v|/r + L|vκ|/(2r) <= ω_max  =>  |v| <= ω_max r / (1 + L|κ|/2)
        v_wheel = self.max_speed / (1.0 + 0.5 * c.axle_length * k)
        return np.minimum(v_lat, v_wheel)

    def _speed_limit(self, k: np.ndarray) -> np.ndarray:
        """speed_limit for |κ| already taken (the same arithmetic, fewer calls)."""
        c = self.config
        v_lat = np.sqrt(c.max_lat_accel / np.maximum(k, 1e-12))
        return np.minimum(v_lat, self.max_speed / (1.0 + 0.5 * c.axle_length * k))

    def command(self, path: Path, pose, v: float, arrival_speed: float = 0.0, dt: float = 1 / 60):
        """(ω_R, ω_L) in rad/s for one robot at pose (x, y, θ) moving at v m/s (signed)."""
        out = self.command_batch(
            [path],
            np.asarray(pose, float)[None],
            np.array([v], float),
            np.array([arrival_speed], float),
            dt,
        )
        return float(out[0, 0]), float(out[0, 1])

    def command_batch(self, paths, poses, v, arrival_speed=0.0, dt: float = 1 / 60) -> np.ndarray:
        """(B, 2) wheel speeds [ω_R, ω_L] for B robots; paths a PathBatch or list of Path."""
        c = self.config
        pts, s, kabs, goal, hd = _stack_paths(paths)
        B, M = s.shape
        poses = np.asarray(poses, dtype=np.float64).reshape(B, 3)
        v = _per_robot(v, B)
        v_arr = _per_robot(arrival_speed, B)
        # Noisy or missing measurements must not poison the output.
        poses = _finite(poses)
        v = _finite(v)
        v_arr = np.minimum(np.maximum(_finite(np.abs(v_arr)), 0.0), self.max_speed)
        # Work on x and y separately: reductions over a length-2 axis are slow.
        px, py = pts[..., 0], pts[..., 1]
        x, y, th = poses[:, 0], poses[:, 1], poses[:, 2]
        rows = np.arange(B)

        # Nearest sampled point, then a lookahead point further along the path.
        dx = px - x[:, None]
        dy = py - y[:, None]
        near = (dx * dx + dy * dy).argmin(1)
        s_near = s[rows, near]
        total = s[:, -1]
        look = c.lookahead_base + c.lookahead_gain * np.abs(v)
        s_look = s_near + look
        idx = np.minimum((s < s_look[:, None]).sum(1), M - 1)
        tx, ty = px[rows, idx], py[rows, idx]
        # Past the end, aim along the final tangent so the arrival heading is kept.
        over = np.maximum(s_look - total, 0.0)
        past = over > 0
        if past.any():
            h_end = hd[:, -1]
            tx = np.where(past, px[:, -1] + over * np.cos(h_end), tx)
            ty = np.where(past, py[:, -1] + over * np.sin(h_end), ty)

        # Speed profile: curvature limit ahead, braking to the arrival speed at the end.
        two_a = 2.0 * c.max_accel
        v_lim = self._speed_limit(kabs)
        ds = s - s_near[:, None]
        brake = np.sqrt(v_lim * v_lim + two_a * np.maximum(ds, 0.0))
        v_prof = np.where(ds >= 0.0, brake, np.inf).min(1)
        v_end = np.sqrt(v_arr * v_arr + two_a * np.maximum(total - s_near, 0.0))
        v_des = np.minimum(np.minimum(v_prof, v_end), self.max_speed)

        # Forward or backwards: whichever face points along the path (with hysteresis).
        rx, ry = tx - x, ty - y
        err_fwd = _wrap(np.arctan2(ry, rx) - th)
        # Stateless hysteresis from the measured motion: keep the current driving
        # direction unless the path clearly lies on the other side.
        hyst = np.where(np.abs(v) > 0.05, c.reverse_hysteresis, 0.0)
        thresh = 0.5 * np.pi + np.where(v < 0, -hyst, hyst)
        rev = np.abs(err_fwd) > thresh
        sgn = np.where(rev, -1.0, 1.0)
        alpha = _wrap(err_fwd + np.where(rev, np.pi, 0.0))  # error of the driving face

        # Pure pursuit: κ = 2 sin α / distance to the target point.
        dist_t = np.maximum(np.hypot(rx, ry), 1e-9)
        kappa = 2.0 * np.sin(alpha) / dist_t
        v_cmd = v_des * np.minimum(np.maximum(np.cos(alpha), 0.0), 1.0)
        v_cmd = np.minimum(v_cmd, self._speed_limit(np.abs(kappa)))
        spin = np.abs(alpha) > c.turn_in_place_angle
        v_cmd = np.where(spin, 0.0, v_cmd)
        # Acceleration limit relative to the measured speed (in the driving direction).
        v_meas = sgn * v
        dv = c.max_accel * dt
        v_cmd = np.minimum(np.maximum(v_cmd, v_meas - dv), v_meas + dv)
        v_cmd = np.maximum(v_cmd, 0.0)
        omega = np.where(spin, c.heading_gain * alpha, v_cmd * kappa)
        # If braking cannot bring v under sqrt(a_lat/κ) this frame, widen the turn instead:
        # |v ω| <= a_lat keeps the lateral acceleration (and v <= sqrt(a_lat/κ)) in bounds.
        w_cap = c.max_lat_accel / np.maximum(v_cmd, 1e-9)
        omega = np.minimum(np.maximum(omega, -w_cap), w_cap)

        # At the goal: stop and align with the goal heading (either face).
        to_goal = np.hypot(goal[:, 0] - x, goal[:, 1] - y)
        done = (to_goal < c.goal_tolerance) | (total <= 1e-12)
        h_err = _wrap(goal[:, 2] - th)
        h_err = _wrap(2.0 * h_err) / 2.0  # nearest of θg, θg + π
        v_signed = np.where(done, 0.0, sgn * v_cmd)
        omega = np.where(done, c.heading_gain * h_err, omega)

        wheels = np.empty((B, 2))
        half = 0.5 * c.axle_length * omega
        np.divide(v_signed + half, c.wheel_radius, out=wheels[:, 0])
        np.divide(v_signed - half, c.wheel_radius, out=wheels[:, 1])
        # Saturate by scaling both wheels: keeps the curvature, respects the wheel limit.
        peak = np.maximum(np.abs(wheels[:, 0]), np.abs(wheels[:, 1]))
        if (peak > c.max_wheel_speed).any():
            scale = np.where(
                peak > c.max_wheel_speed, c.max_wheel_speed / np.maximum(peak, 1e-300), 1.0
            )
            wheels *= scale[:, None]
        return _finite(wheels)
