"""Wheel-speed controller: path + measured pose -> wheel set-points [left, right] (eq. 10, 15-16).

Each call projects the robot onto the path, looks ahead along it, and steers with pure
pursuit: on the path, the pursuit curvature equals the path's curvature (the tangent and
curvature relation of eq. 15-16, ω = κ v). The speed follows a profile limited by the
wheel speed limit, the lateral acceleration (v ≤ sqrt(a_lat/κ)), the braking distance to
the arrival speed at the end, the braking distance to where the path is blocked
(``Path.blocked_s``: a path that is not clear is never driven into what blocks it) and
the acceleration limit. The robot drives on the face the planner chose (``Path.face``).
With an arrival speed of 0 it stops at the goal and turns on the spot to the goal heading
(modulo π, the robot has two equal faces); with an arrival speed above 0 it drives
through the goal along the final tangent (a strike).

Wheel order: every public boundary of this package and of the simulator says
[left, right] (the paper's eq. 10 writes (ω_R, ω_L)).

This module is the reference, one robot at a time in plain floats, written to be read;
with numba (``accel.enabled()``) the same arithmetic runs compiled (``controller_kernel``)
and tests hold the two to each other.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from . import accel
from .path import Path, stack_paths


@dataclasses.dataclass(frozen=True)
class ControllerConfig:
    """SI units: m, s, rad/s, m/s²."""

    wheel_radius: float = 0.025
    axle_length: float = 0.066
    max_wheel_speed: float = 80.0
    max_accel: float = 6.0
    max_lat_accel: float = 4.0
    lookahead_base: float = 0.04
    lookahead_gain: float = 0.08  # s: lookahead grows with speed
    goal_tolerance: float = 0.02  # m: inside it, stop translating and align the heading
    heading_gain: float = 8.0  # 1/s: turn-on-the-spot gain
    turn_in_place_angle: float = 1.2  # rad: above this heading error, rotate before driving
    strike_turn_angle: float = 0.35  # rad: the same on a strike's run-in (Path.run_in_s)
    stop_margin: float = 0.02  # m: stop this far short of where a path is blocked
    creep_speed: float = 0.3  # m/s: where a path is tight (inside the clearance margin)
    latency: float = 0.04  # s: the pose is predicted this far ahead (motor lag, frame)
    run_in_alignment: float = 8.0  # on a run-in, speed scales with cos(heading error)^this
    brake_fraction: float = 0.45  # the speed profile brakes at this share of max_accel

    def __post_init__(self) -> None:
        for f in dataclasses.fields(self):
            value = getattr(self, f.name)
            if f.name == "latency" and math.isfinite(value) and value >= 0:
                continue  # 0: no prediction
            if not math.isfinite(value) or value <= 0:
                raise ValueError(f"{f.name} must be a finite value > 0, got {value!r}")

    @property
    def max_speed(self) -> float:
        """Straight-line speed limit (m/s) from the wheel speed limit."""
        return self.max_wheel_speed * self.wheel_radius


def speed_limit(cfg: ControllerConfig, curvature: float) -> float:
    """Largest |v| (m/s) at curvature κ: sqrt(a_lat/|κ|) and the wheel speed limit
    (|ω_R| = |v|/r + L|vκ|/(2r) <= ω_max)."""
    k = abs(curvature)
    v_wheel = cfg.max_speed / (1.0 + 0.5 * cfg.axle_length * k)
    return min(math.sqrt(cfg.max_lat_accel / k), v_wheel) if k > 0.0 else v_wheel


def _project(pts: np.ndarray, s: np.ndarray, x: float, y: float) -> tuple[int, float]:
    """(segment index, arc length) of the point of the polyline nearest (x, y)."""
    d2 = (pts[:, 0] - x) ** 2 + (pts[:, 1] - y) ** 2
    near = int(np.argmin(d2))
    best, seg, at = math.inf, max(near - 1, 0), float(s[near])
    for i in (near - 1, near):  # the two segments around the nearest sample
        if i < 0 or i + 1 >= pts.shape[0]:
            continue
        ax, ay = pts[i]
        dx, dy = pts[i + 1, 0] - ax, pts[i + 1, 1] - ay
        dd = dx * dx + dy * dy
        u = min(max(((x - ax) * dx + (y - ay) * dy) / dd, 0.0), 1.0) if dd > 0 else 0.0
        e = (ax + u * dx - x) ** 2 + (ay + u * dy - y) ** 2
        if e < best:
            best, seg, at = e, i, float(s[i] + u * (s[i + 1] - s[i]))
    return seg, at


def _point_at(pts: np.ndarray, s: np.ndarray, heading_end: float, at: float):
    """The point at arc length ``at`` (past the end: on along the final heading)."""
    end = float(s[-1])
    if at >= end:
        over = at - end
        return pts[-1, 0] + over * math.cos(heading_end), pts[-1, 1] + over * math.sin(heading_end)
    i = int(np.searchsorted(s, at, side="right")) - 1
    i = min(max(i, 0), pts.shape[0] - 2)
    ds = s[i + 1] - s[i]
    u = (at - s[i]) / ds if ds > 0 else 0.0
    return pts[i, 0] + u * (pts[i + 1, 0] - pts[i, 0]), pts[i, 1] + u * (pts[i + 1, 1] - pts[i, 1])


def command_one(
    cfg: ControllerConfig,
    pts: np.ndarray,
    s: np.ndarray,
    kap: np.ndarray,
    heading: np.ndarray,
    goal: np.ndarray,
    face: int,
    tight_s: float,
    blocked_s: float,
    run_in_s: float,
    pose: np.ndarray,
    v: float,
    omega: float,
    arrival_speed: float,
    dt: float,
) -> tuple[float, float]:
    """(left, right) wheel speeds (rad/s) for one robot at pose (x, y, θ), forward speed
    v (m/s) and yaw rate ω (rad/s); the arrays are one path's rows (padding by repeating
    the end is fine)."""
    # where the robot will be when these set-points take effect
    tau = cfg.latency
    th = float(pose[2]) + omega * tau
    mid = float(pose[2]) + 0.5 * omega * tau
    x, y = float(pose[0]) + v * tau * math.cos(mid), float(pose[1]) + v * tau * math.sin(mid)
    a = cfg.max_accel * cfg.brake_fraction
    # where the robot is along the path, and the point it pursues
    seg, s_near = _project(pts, s, x, y)
    s_end = float(s[-1])
    tx, ty = _point_at(
        pts, s, float(heading[-1]), s_near + cfg.lookahead_base + cfg.lookahead_gain * abs(v)
    )
    # speed profile: every sample ahead caps v at sqrt(v_lim(κ)² + 2a·(s - s_near)); the
    # end at sqrt(v_arrive² + 2a·(s_end - s_near)); a blocked point at a stop before it
    v_des = math.sqrt(arrival_speed**2 + 2.0 * a * max(s_end - s_near, 0.0))
    for i in range(seg, pts.shape[0]):
        v_des = min(
            v_des, math.sqrt(speed_limit(cfg, kap[i]) ** 2 + 2.0 * a * max(s[i] - s_near, 0.0))
        )
    if math.isfinite(blocked_s):
        v_des = min(v_des, math.sqrt(2.0 * a * max(blocked_s - cfg.stop_margin - s_near, 0.0)))
    if math.isfinite(tight_s):  # squeeze past within the clearance margin at a creep
        v_des = min(v_des, math.sqrt(cfg.creep_speed**2 + 2.0 * a * max(tight_s - s_near, 0.0)))
    # the pursued point seen from the driving face
    lead = th if face > 0 else th + math.pi
    rx, ry = tx - x, ty - y
    ar = rx * math.cos(lead) + ry * math.sin(lead)
    ai = ry * math.cos(lead) - rx * math.sin(lead)
    dist = max(math.hypot(rx, ry), 1e-9)
    cos_a = ar / dist
    kappa = 2.0 * ai / (dist * dist)  # pure pursuit: κ = 2 sin α / distance
    # on a strike's run-in the face must square up before it drives on
    on_run_in = arrival_speed > 0.0 and s_near >= run_in_s - cfg.lookahead_base
    spin = cfg.strike_turn_angle if on_run_in else cfg.turn_in_place_angle
    if cos_a >= math.cos(spin):
        # on a run-in, slow down while the face is not square: the lookahead shortens
        # with the speed, and so does the way it takes to straighten up
        shape = cos_a**cfg.run_in_alignment if on_run_in else cos_a
        v_cmd = min(v_des * shape, speed_limit(cfg, kappa))
        omega_of_v = True
    else:  # too far round: turn on the spot (braking first)
        v_cmd = 0.0
        omega_of_v = False
    # the acceleration limit on the signed speed: a robot still moving the other way
    # brakes first
    dv = cfg.max_accel * dt
    v_signed = min(max(face * v_cmd, v - dv), v + dv)
    u = face * v_signed  # along the driving face (< 0 while it still moves the other way)
    omega = u * kappa if omega_of_v else cfg.heading_gain * math.atan2(ai, ar)
    # if braking cannot bring v under sqrt(a_lat/κ) this frame, widen the turn instead
    cap = cfg.max_lat_accel / max(abs(u), 1e-9)
    omega = math.copysign(min(abs(omega), cap), omega)
    # at the goal (measured, not predicted; a robot at rest keeps counting as there a
    # little farther out, so noise cannot make it turn back and forth): stop and align
    # with the goal heading (either face)
    to_goal = math.hypot(goal[0] - pose[0], goal[1] - pose[1])
    near = cfg.goal_tolerance * (1.5 if abs(v) < 0.05 else 1.0)
    if arrival_speed <= 0.0 and (to_goal < near or s_end <= 1e-12):
        v_signed = 0.0
        twice = 2.0 * (float(goal[2]) - th)
        omega = 0.5 * cfg.heading_gain * math.atan2(math.sin(twice), math.cos(twice))
    return wheels_for(cfg, v_signed, omega)


def wheels_for(cfg: ControllerConfig, v: float, omega: float) -> tuple[float, float]:
    """(left, right) rad/s for body speed v (m/s) and yaw rate ω (rad/s), eq. 10, both
    scaled down together to the wheel limit (the curvature is kept)."""
    h = 0.5 * cfg.axle_length
    left, right = (v - h * omega) / cfg.wheel_radius, (v + h * omega) / cfg.wheel_radius
    peak = max(abs(left), abs(right))
    if peak > cfg.max_wheel_speed:
        left, right = left * cfg.max_wheel_speed / peak, right * cfg.max_wheel_speed / peak
    return left, right


def _per_robot(x, B: int) -> np.ndarray:
    """x as a float64 array (B,): a scalar is repeated."""
    a = np.asarray(x, dtype=np.float64)
    return a if a.shape == (B,) else np.full(B, float(a)) if a.ndim == 0 else a.reshape(B)


def _finite(x: np.ndarray) -> np.ndarray:
    """x with NaN and infinities replaced by 0 (a fast path when all is finite)."""
    # |x| summed: +inf and -inf together make no invalid-value warning
    finite = math.isfinite(float(np.abs(x).sum()))
    return x if finite else np.nan_to_num(x, nan=0.0, posinf=0.0, neginf=0.0)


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
        return self.config.max_speed

    def speed_limit(self, curvature) -> np.ndarray:
        """Largest |v| (m/s) allowed at curvature κ by a_lat and by the wheel speed limit."""
        k = np.abs(np.asarray(curvature, dtype=np.float64))
        c = self.config
        v_lat = np.sqrt(c.max_lat_accel / np.maximum(k, 1e-300))
        return np.minimum(v_lat, self.max_speed / (1.0 + 0.5 * c.axle_length * k))

    def command(
        self,
        path: Path,
        pose,
        v: float,
        arrival_speed: float = 0.0,
        dt: float = 1 / 60,
        omega: float = 0.0,
    ):
        """(left, right) in rad/s for one robot at pose (x, y, θ) moving at v m/s (signed,
        along θ) and turning at ω rad/s."""
        out = self.command_batch(
            [path], np.asarray(pose, float)[None], [v], [arrival_speed], dt, [omega]
        )
        return float(out[0, 0]), float(out[0, 1])

    def command_batch(
        self, paths, poses, v, arrival_speed=0.0, dt: float = 1 / 60, omega=0.0
    ) -> np.ndarray:
        """(B, 2) wheel speeds [left, right] for B robots at poses (B, 3), forward speeds
        v (B,) and yaw rates ω (B,); paths a PathBatch, or a list of Paths and PathBatches
        (stacked by ``path.stack_paths``).

        NaN or infinite measurements are replaced by 0 so they never reach the motors;
        arrival speeds are clipped to [0, max speed].
        """
        st = stack_paths(paths)
        B = st.s.shape[0]
        meas = np.empty((B, 6))
        meas[:, :3] = np.asarray(poses, dtype=np.float64).reshape(B, 3)
        meas[:, 3] = _per_robot(v, B)
        meas[:, 4] = _per_robot(omega, B)
        meas[:, 5] = _per_robot(arrival_speed, B)
        return self._command(st, meas, dt)

    def command_rows(self, paths, meas: np.ndarray, dt: float = 1 / 60) -> np.ndarray:
        """:meth:`command_batch` with the measurements in one (B, 6) float64 array, a row
        per robot [x, y, θ, v, ω, arrival speed], which it sanitises in place (one array
        to check and hand to the kernel: at a match's sizes the cost is per array)."""
        st = stack_paths(paths)
        B = st.s.shape[0]
        if meas.shape != (B, 6) or meas.dtype != np.float64:
            raise ValueError(f"meas must be float64 of shape ({B}, 6), got {meas.shape}")
        return self._command(st, meas, dt)

    def kernel_params(self) -> np.ndarray:
        """The compiled controller's parameter vector (``controller_kernel``), built once:
        the config is frozen."""
        fp = self.__dict__.get("_kernel_params")
        if fp is None:
            from . import controller_kernel

            fp = self.__dict__["_kernel_params"] = controller_kernel.controller_params(self.config)
        return fp

    def _command(self, st, meas: np.ndarray, dt: float) -> np.ndarray:
        B = st.s.shape[0]
        if accel.enabled():
            from . import controller_kernel

            meas = np.ascontiguousarray(meas)
            controller_kernel.sanitise(meas, self.config.max_speed)
            return controller_kernel.command_compiled(self.kernel_params(), st, meas, float(dt))
        meas = _finite(meas)
        arrive = meas[:, 5]  # clipped to [0, max speed] (two ufuncs: np.clip costs 2 µs more)
        np.minimum(np.maximum(arrive, 0.0, out=arrive), self.config.max_speed, out=arrive)
        poses, v, w, va = meas[:, :3], meas[:, 3], meas[:, 4], meas[:, 5]
        out = np.empty((B, 2))
        for b in range(B):
            out[b] = command_one(
                self.config,
                st.points[b],
                st.s[b],
                st.curvature[b],
                st.heading[b],
                st.goal[b],
                int(st.face[b]),
                float(st.tight_s[b]),
                float(st.blocked_s[b]),
                float(st.run_in_s[b]),
                poses[b],
                float(v[b]),
                float(w[b]),
                float(va[b]),
                float(dt),
            )
        return out
