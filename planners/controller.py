"""Wheel-speed controller: path + noisy pose -> (ω_R, ω_L) set-points (eq. 10, 15-16).

Each call projects the robot onto the path (nearest sampled point), looks ahead along
it, and steers with pure pursuit: on the path, the pursuit curvature equals the path's
curvature (the tangent/curvature relation of eq. 15-16, ω = κ v). The speed follows a
profile limited by the wheel speed limit, the lateral acceleration (v ≤ sqrt(a_lat/κ)),
the braking distance to the arrival speed and the acceleration limit. The robot is
symmetric, so it drives backwards when the path leaves behind it. Near the goal it
turns on the spot to the goal heading (modulo π, the robot has two equal faces).
Everything is vectorised over robots; single calls use the batch code with B = 1. With
numba (``accel.enabled()``) the same arithmetic runs compiled, robot by robot
(``controller_kernel``); this numpy code is the reference it is tested against.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from . import accel
from .path import Path, stack_paths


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


class WheelSpeedController:
    """Turns paths into wheel-speed set-points; never returns NaN, never exceeds the limits."""

    def __init__(self, **params: float) -> None:
        names = {f.name for f in dataclasses.fields(ControllerConfig)}
        unknown = sorted(set(params) - names)
        if unknown:
            raise ValueError(f"unknown controller parameter(s) {unknown}; valid: {sorted(names)}")
        self.config = ControllerConfig(**{k: float(v) for k, v in params.items()})
        self._consts_for: ControllerConfig | None = None
        self._shape: tuple[int, int] | None = None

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

    def _consts(self) -> tuple:
        """Per-config scalars of command_batch, as plain floats (computed once)."""
        c = self.config
        if self._consts_for is not c:
            vmax = self.max_speed
            h = 0.5 * c.axle_length
            sh = math.sin(c.reverse_hysteresis)
            self._const = (
                2.0 * c.max_accel,
                1.0 / c.max_lat_accel,
                h / vmax,
                1.0 / vmax,
                # rev <=> cos(heading error) < cos(π/2 ± hysteresis) = ∓sin(hysteresis)
                np.array([sh, 0.0, -sh]),
                math.cos(c.turn_in_place_angle),
                np.array([[1.0, 1.0], [h, -h]]) / c.wheel_radius,
                2.0 * c.max_accel * c.lookahead_base,  # lookahead, scaled like s2
                2.0 * c.max_accel * c.lookahead_gain,
            )
            self._consts_for = c
        return self._const

    def command_batch(self, paths, poses, v, arrival_speed=0.0, dt: float = 1 / 60) -> np.ndarray:
        """(B, 2) wheel speeds [ω_R, ω_L] for B robots; paths a PathBatch, or a list of Paths
        and PathBatches (stacked by ``path.stack_paths``).

        paths may be any object with stacked ``points`` (B, M, 2), ``s``, ``curvature``,
        ``heading`` (B, M) and ``goal`` (B, 3) arrays, each row padded by repeating its end
        (s nondecreasing along a row, as arc length is).
        """
        c = self.config
        two_a, inv_alat, h_vmax, inv_vmax, cos_rev, cos_spin, wheel_matrix, la0, la1 = (
            self._consts()
        )
        pts, s, kap, goal, hd = stack_paths(paths)
        B, M = s.shape
        poses = np.asarray(poses, dtype=np.float64)
        if poses.shape != (B, 3):
            poses = poses.reshape(B, 3)
        v = _per_robot(v, B)
        if isinstance(arrival_speed, _SCALARS):
            va2 = float(arrival_speed) ** 2
            check = va2
        else:
            va = _per_robot(arrival_speed, B)
            va2 = va * va
            check = sum(va.tolist())
        # Noisy or missing measurements must not poison the output (rare: a slow path).
        check += sum(poses.ravel().tolist()) + sum(v.tolist())
        if not math.isfinite(check):
            return self._command_sanitised(paths, poses, v, arrival_speed, dt)
        if accel.enabled():
            return self._command_compiled(pts, s, kap, goal, hd, poses, v, va2, dt)
        # Points as complex numbers: x and y in one array, one op for both.
        if pts.dtype != np.float64 or pts.strides[-1] != 8:
            pts = np.ascontiguousarray(pts, dtype=np.float64)
        z = pts.view(np.complex128)[..., 0]
        if pts.strides[1] != 16 or pts.strides[0] != 16 * M:  # not C-contiguous
            z = z.copy()
        if poses.strides[1] != 8:
            poses = np.ascontiguousarray(poses)
        zp = poses[:, :2].view(np.complex128)[:, 0]
        th = poses[:, 2]
        if self._shape != (B, M):
            self._index_arrays(B, M)
        offs, seg_ends = self._offs, self._seg_ends
        # Arc length scaled by 2a, the form the braking profile uses (v² = v0² + 2a·ds).
        s2 = s * two_a

        # Nearest sampled point, then a lookahead point further along the path.
        near = np.abs(z - zp[:, None]).argmin(1)
        # reduceat segments [row start + near, next row start): flat indices interleaved
        seg = seg_ends.copy()
        fnear = np.add(near, offs, out=seg[0::2])
        s2_near = s2.reshape(-1)[fnear]
        s2_look = s2_near + (np.abs(v) * la1 + la0)
        # First sample at or beyond s_look (s is sorted; 0 when the lookahead is past the end).
        tz = z.reshape(-1)[(s2 < s2_look[:, None]).argmin(1) + offs]
        s2_end = s2[:, -1]
        over = s2_look - s2_end
        if max(over.tolist()) > 0.0:
            # Past the end, aim along the final tangent so the arrival heading is kept.
            over = over * (1.0 / two_a)
            tz = np.where(over > 0.0, z[:, -1] + over * np.exp(1j * hd[:, -1]), tz)

        # Speed profile: min over the samples ahead of sqrt(v_lim² + 2a·ds), and braking to
        # the arrival speed at the end. sqrt is monotonic, so the min is taken on squares,
        # and v_lim² + 2a(s - s_near) = (v_lim² + 2a s) - 2a s_near: one reduction per row
        # over [near, M), by reduceat on the flat (B, M) array.
        k = np.abs(kap)
        q = k * h_vmax
        q += inv_vmax
        np.square(q, out=q)
        k *= inv_alat
        # 1/v_lim² = max(|κ|/a_lat, ((1 + L|κ|/2)/v_max)²): lateral and wheel limits.
        np.maximum(q, k, out=q)
        np.divide(1.0, q, out=q)
        q += s2
        q_min = np.minimum.reduceat(q.reshape(-1), seg)[0::2]
        # Every term is >= 2a·s_near in floating point too (rounding is monotonic): the
        # difference is >= 0 and its sqrt is never NaN.
        v_des = np.sqrt(np.minimum(q_min, s2_end + va2) - s2_near)

        # Forward or backwards: whichever face points along the path (with hysteresis).
        # e: target in the robot frame; |heading error| > π/2 ± hyst <=> e.x < ∓sin(hyst)|e|.
        r = tz - zp
        e = r * np.exp(th * -1j)
        dist = np.abs(r)
        # Stateless hysteresis from the measured motion: keep the current driving
        # direction unless the path clearly lies on the other side.
        ct = cos_rev[np.searchsorted(_HYST_EDGES, v, "right")]
        sgn = np.copysign(1.0, e.real - ct * dist)  # -1: drive backwards
        a = e * sgn  # target seen from the driving face
        ar, ai = a.real, a.imag

        # Pure pursuit: κ = 2 sin α / distance to the target point.
        dc = np.maximum(dist, 1e-9)
        cos_a = ar / dc
        kappa = (ai + ai) / (dc * dc)
        drive = cos_a >= cos_spin  # else |α| > turn_in_place_angle: turn on the spot
        kk = np.abs(kappa)
        v_lim = 1.0 / np.maximum(np.sqrt(kk * inv_alat), kk * h_vmax + inv_vmax)
        v_cmd = np.minimum(v_des * (cos_a * drive), v_lim)
        # Acceleration limit relative to the measured speed (in the driving direction).
        v_meas = sgn * v
        dv = c.max_accel * dt
        v_cmd = np.maximum(np.minimum(np.maximum(v_cmd, v_meas - dv), v_meas + dv), 0.0)
        vo = np.empty((2, B))  # (v, ω) of each robot
        v_signed, omega = vo[0], vo[1]
        np.multiply(v_cmd, kappa, out=omega)
        if np.count_nonzero(drive) != B:
            spin = np.logical_not(drive)
            np.copyto(omega, c.heading_gain * np.arctan2(ai, ar), where=spin)
        # If braking cannot bring v under sqrt(a_lat/κ) this frame, widen the turn instead:
        # |v ω| <= a_lat keeps the lateral acceleration (and v <= sqrt(a_lat/κ)) in bounds.
        w_cap = c.max_lat_accel / np.maximum(v_cmd, 1e-9)
        np.copysign(np.minimum(np.abs(omega), w_cap), omega, out=omega)

        # At the goal: stop and align with the goal heading (either face).
        np.multiply(sgn, v_cmd, out=v_signed)
        if goal.strides[1] != 8:
            goal = np.ascontiguousarray(goal)
        to_goal = np.abs(goal[:, :2].view(np.complex128)[:, 0] - zp)
        if min(to_goal.tolist()) < c.goal_tolerance or min(s2_end.tolist()) <= 1e-12 * two_a:
            done = (to_goal < c.goal_tolerance) | (s[:, -1] <= 1e-12)
            g2 = np.exp((goal[:, 2] - th) * 2j)  # nearest of θg, θg + π
            np.copyto(v_signed, 0.0, where=done)
            np.copyto(omega, (0.5 * c.heading_gain) * np.arctan2(g2.imag, g2.real), where=done)

        # ω_R,L = (v ± ω L/2) / r for every robot in one product.
        wheels = vo.T @ wheel_matrix
        flat = wheels.ravel().tolist()
        w_max = c.max_wheel_speed
        if not (max(flat) <= w_max and min(flat) >= -w_max and math.isfinite(sum(flat))):
            wheels = self._saturate(wheels)
        return wheels

    def _command_compiled(self, pts, s, kap, goal, hd, poses, v, va2, dt) -> np.ndarray:
        """command_batch's arithmetic compiled (``controller_kernel``), robot by robot."""
        from . import controller_kernel

        B = s.shape[0]
        params = self.__dict__.get("_kernel_params")
        if params is None or params[0] is not self.config:
            params = (self.config, controller_kernel.controller_params(self.config))
            self._kernel_params = params
        c = np.ascontiguousarray
        va2 = np.full(B, va2) if isinstance(va2, float) else c(va2, dtype=np.float64)
        wheels = np.empty((B, 2))
        controller_kernel.command(
            c(pts, dtype=np.float64), c(s, dtype=np.float64), c(kap, dtype=np.float64),
            c(goal, dtype=np.float64), c(hd, dtype=np.float64), c(poses), c(v), va2,
            float(dt), params[1], wheels,
        )  # fmt: skip
        return wheels

    def _index_arrays(self, B: int, M: int) -> None:
        """Flat index of each row's first sample, and a template of reduceat's segments
        (each row ends where the next one starts), cached for the last shape."""
        self._offs = np.arange(0, B * M, M)
        self._seg_ends = np.zeros(2 * B - 1, dtype=np.intp)
        self._seg_ends[1::2] = self._offs[1:]
        self._shape = (B, M)

    def _saturate(self, wheels: np.ndarray) -> np.ndarray:
        """Scale both wheels of a row to the wheel limit (keeps the curvature); no NaN."""
        c = self.config
        wheels = np.nan_to_num(wheels)
        peak = np.abs(wheels).max(1)
        over = peak > c.max_wheel_speed
        if over.any():
            wheels[over] *= (c.max_wheel_speed / peak[over])[:, None]
        return _finite(wheels)

    def _command_sanitised(self, paths, poses, v, arrival_speed, dt) -> np.ndarray:
        """command_batch with NaN/inf measurements replaced (np.nan_to_num)."""
        B = poses.shape[0]
        va = np.minimum(np.nan_to_num(np.abs(_per_robot(arrival_speed, B))), self.max_speed)
        return self.command_batch(
            paths, np.nan_to_num(poses), np.nan_to_num(v), np.ascontiguousarray(va), dt
        )


_SCALARS = (int, float)

# Below this measured speed (m/s, either way) the driving direction has no hysteresis.
HYST_SPEED = 0.05
# Edges of the measured speed for the reverse hysteresis: v < -0.05, |v| <= 0.05, v > 0.05.
_HYST_EDGES = np.array([-HYST_SPEED, np.nextafter(HYST_SPEED, 1.0)])
