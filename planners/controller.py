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

from .kinematics import wrap_angle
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


def _stack_paths(paths) -> tuple[np.ndarray, ...]:
    """(points (B, M, 2), s (B, M), |κ| (B, M), goal (B, 3), heading (B, M)) padded by the end."""
    if hasattr(paths, "points") and np.ndim(paths.points) == 3:  # PathBatch
        return paths.points, paths.s, np.abs(paths.curvature), paths.goal, paths.heading
    seq: Sequence[Path] = list(paths)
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
        B = pts.shape[0]
        poses = np.asarray(poses, dtype=np.float64).reshape(B, 3)
        v = np.broadcast_to(np.asarray(v, dtype=np.float64), (B,))
        v_arr = np.broadcast_to(np.asarray(arrival_speed, dtype=np.float64), (B,))
        # Noisy or missing measurements must not poison the output.
        poses = np.nan_to_num(poses)
        v = np.nan_to_num(v)
        v_arr = np.clip(np.nan_to_num(np.abs(v_arr)), 0.0, self.max_speed)
        xy, th = poses[:, :2], poses[:, 2]
        rows = np.arange(B)

        # Nearest sampled point, then a lookahead point further along the path.
        d2 = ((pts - xy[:, None, :]) ** 2).sum(-1)
        near = d2.argmin(1)
        s_near = s[rows, near]
        total = s[:, -1]
        look = c.lookahead_base + c.lookahead_gain * np.abs(v)
        s_look = s_near + look
        idx = np.minimum((s < s_look[:, None]).sum(1), s.shape[1] - 1)
        target = pts[rows, idx]
        # Past the end, aim along the final tangent so the arrival heading is kept.
        over = np.maximum(s_look - total, 0.0)
        end_dir = np.stack([np.cos(hd[:, -1]), np.sin(hd[:, -1])], 1)
        target = np.where((over > 0)[:, None], pts[:, -1] + over[:, None] * end_dir, target)

        # Speed profile: curvature limit ahead, braking to the arrival speed at the end.
        ahead = s >= s_near[:, None]
        v_lim = self.speed_limit(kabs)
        brake = np.sqrt(v_lim**2 + 2.0 * c.max_accel * np.maximum(s - s_near[:, None], 0.0))
        v_prof = np.where(ahead, brake, np.inf).min(1)
        v_end = np.sqrt(v_arr**2 + 2.0 * c.max_accel * np.maximum(total - s_near, 0.0))
        v_des = np.minimum(np.minimum(v_prof, v_end), self.max_speed)

        # Forward or backwards: whichever face points along the path (with hysteresis).
        rel = target - xy
        bearing = np.arctan2(rel[:, 1], rel[:, 0])
        err_fwd = wrap_angle(bearing - th)
        # Stateless hysteresis from the measured motion: keep the current driving
        # direction unless the path clearly lies on the other side.
        moving = np.abs(v) > 0.05
        hyst = np.where(moving, c.reverse_hysteresis, 0.0)
        thresh = 0.5 * np.pi + np.where(v < 0, -hyst, hyst)
        rev = np.abs(err_fwd) > thresh
        sgn = np.where(rev, -1.0, 1.0)
        alpha = wrap_angle(err_fwd + np.where(rev, np.pi, 0.0))  # error of the driving face

        # Pure pursuit: κ = 2 sin α / distance to the target point.
        dist_t = np.maximum(np.hypot(rel[:, 0], rel[:, 1]), 1e-9)
        kappa = 2.0 * np.sin(alpha) / dist_t
        v_cmd = v_des * np.clip(np.cos(alpha), 0.0, 1.0)
        v_cmd = np.minimum(v_cmd, self.speed_limit(kappa))
        v_cmd = np.where(np.abs(alpha) > c.turn_in_place_angle, 0.0, v_cmd)
        # Acceleration limit relative to the measured speed (in the driving direction).
        v_meas = sgn * v
        v_cmd = np.clip(v_cmd, v_meas - c.max_accel * dt, v_meas + c.max_accel * dt)
        v_cmd = np.maximum(v_cmd, 0.0)
        omega = v_cmd * kappa
        omega = np.where(np.abs(alpha) > c.turn_in_place_angle, c.heading_gain * alpha, omega)
        # If braking cannot bring v under sqrt(a_lat/κ) this frame, widen the turn instead:
        # |v ω| <= a_lat keeps the lateral acceleration (and v <= sqrt(a_lat/κ)) in bounds.
        w_cap = c.max_lat_accel / np.maximum(v_cmd, 1e-9)
        omega = np.clip(omega, -w_cap, w_cap)

        # At the goal: stop and align with the goal heading (either face).
        to_goal = np.hypot(goal[:, 0] - xy[:, 0], goal[:, 1] - xy[:, 1])
        done = (to_goal < c.goal_tolerance) | (total <= 1e-12)
        h_err = wrap_angle(goal[:, 2] - th)
        h_err = wrap_angle(2.0 * h_err) / 2.0  # nearest of θg, θg + π
        v_signed = np.where(done, 0.0, sgn * v_cmd)
        omega = np.where(done, c.heading_gain * h_err, omega)

        w_r = (v_signed + 0.5 * c.axle_length * omega) / c.wheel_radius
        w_l = (v_signed - 0.5 * c.axle_length * omega) / c.wheel_radius
        wheels = np.stack([w_r, w_l], 1)
        # Saturate by scaling both wheels: keeps the curvature, respects the wheel limit.
        peak = np.abs(wheels).max(1, keepdims=True)
        scale = np.where(
            peak > c.max_wheel_speed, c.max_wheel_speed / np.maximum(peak, 1e-300), 1.0
        )
        return np.nan_to_num(wheels * scale)
