"""The wheel-speed controller compiled with numba: ``controller.command_one``, line for line.

``controller`` holds the reference (plain floats, one robot at a time) and explains each
step; this is the same arithmetic as loops, imported only when
:func:`planners.accel.enabled`. Inputs are already sanitised (finite) by the caller.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numba
import numpy as np

# Indices into the parameter vector built by ``controller_params``.
(
    F_R,
    F_AXLE,
    F_WMAX,
    F_ACCEL,
    F_ALAT,
    F_LA0,
    F_LA1,
    F_GOAL_TOL,
    F_HEADING_GAIN,
    F_SPIN,
    F_STRIKE_SPIN,
    F_STOP_MARGIN,
    F_CREEP,
    F_LATENCY,
    F_BRAKE,
    F_ALIGN,
) = range(16)

_jit = numba.njit(cache=True, nogil=True, error_model="numpy")


@_jit
def _speed_limit(fp, k):
    k = abs(k)
    v_wheel = fp[F_WMAX] * fp[F_R] / (1.0 + 0.5 * fp[F_AXLE] * k)
    return min(math.sqrt(fp[F_ALAT] / k), v_wheel) if k > 0.0 else v_wheel


@_jit
def _command(fp, pts, s, kap, hd, n, goal, face, tight_s, blocked_s, run_in_s, pose, v, w, va, dt):
    tau = fp[F_LATENCY]
    th = pose[2] + w * tau
    mid = pose[2] + 0.5 * w * tau
    x, y = pose[0] + v * tau * math.cos(mid), pose[1] + v * tau * math.sin(mid)
    a = fp[F_ACCEL] * fp[F_BRAKE]
    # projection onto the two segments around the nearest sample
    near, best = 0, np.inf
    for i in range(n):
        d = (pts[i, 0] - x) ** 2 + (pts[i, 1] - y) ** 2
        if d < best:
            near, best = i, d
    best, seg, s_near = np.inf, max(near - 1, 0), s[near]
    for i in (near - 1, near):
        if i < 0 or i + 1 >= n:
            continue
        ax, ay = pts[i, 0], pts[i, 1]
        dx, dy = pts[i + 1, 0] - ax, pts[i + 1, 1] - ay
        dd = dx * dx + dy * dy
        u = min(max(((x - ax) * dx + (y - ay) * dy) / dd, 0.0), 1.0) if dd > 0 else 0.0
        e = (ax + u * dx - x) ** 2 + (ay + u * dy - y) ** 2
        if e < best:
            best, seg, s_near = e, i, s[i] + u * (s[i + 1] - s[i])
    s_end = s[n - 1]
    # the pursued point
    at = s_near + fp[F_LA0] + fp[F_LA1] * abs(v)
    if at >= s_end:
        over = at - s_end
        tx, ty = (
            pts[n - 1, 0] + over * math.cos(hd[n - 1]),
            pts[n - 1, 1] + over * math.sin(hd[n - 1]),
        )
    else:
        i = np.searchsorted(s[:n], at, side="right") - 1
        i = min(max(i, 0), n - 2)
        ds = s[i + 1] - s[i]
        u = (at - s[i]) / ds if ds > 0 else 0.0
        tx = pts[i, 0] + u * (pts[i + 1, 0] - pts[i, 0])
        ty = pts[i, 1] + u * (pts[i + 1, 1] - pts[i, 1])
    # speed profile
    v_des = math.sqrt(va * va + 2.0 * a * max(s_end - s_near, 0.0))
    for i in range(seg, n):
        lim = _speed_limit(fp, kap[i])
        v_des = min(v_des, math.sqrt(lim * lim + 2.0 * a * max(s[i] - s_near, 0.0)))
    if blocked_s < np.inf:
        v_des = min(v_des, math.sqrt(2.0 * a * max(blocked_s - fp[F_STOP_MARGIN] - s_near, 0.0)))
    if tight_s < np.inf:
        c = fp[F_CREEP]
        v_des = min(v_des, math.sqrt(c * c + 2.0 * a * max(tight_s - s_near, 0.0)))
    lead = th if face > 0 else th + math.pi
    rx, ry = tx - x, ty - y
    ar = rx * math.cos(lead) + ry * math.sin(lead)
    ai = ry * math.cos(lead) - rx * math.sin(lead)
    dist = max(math.hypot(rx, ry), 1e-9)
    cos_a = ar / dist
    kappa = 2.0 * ai / (dist * dist)
    on_run_in = va > 0.0 and s_near >= run_in_s - fp[F_LA0]
    spin = fp[F_STRIKE_SPIN] if on_run_in else fp[F_SPIN]
    if cos_a >= math.cos(spin):
        shape = cos_a ** fp[F_ALIGN] if on_run_in else cos_a
        v_cmd = min(v_des * shape, _speed_limit(fp, kappa))
        omega_of_v = True
    else:
        v_cmd = 0.0
        omega_of_v = False
    dv = fp[F_ACCEL] * dt
    v_signed = min(max(face * v_cmd, v - dv), v + dv)
    u = face * v_signed
    omega = u * kappa if omega_of_v else fp[F_HEADING_GAIN] * math.atan2(ai, ar)
    cap = fp[F_ALAT] / max(abs(u), 1e-9)
    omega = math.copysign(min(abs(omega), cap), omega)
    to_goal = math.hypot(goal[0] - pose[0], goal[1] - pose[1])
    near = fp[F_GOAL_TOL] * (1.5 if abs(v) < 0.05 else 1.0)
    if va <= 0.0 and (to_goal < near or s_end <= 1e-12):
        v_signed = 0.0
        twice = 2.0 * (goal[2] - th)
        omega = 0.5 * fp[F_HEADING_GAIN] * math.atan2(math.sin(twice), math.cos(twice))
    h = 0.5 * fp[F_AXLE]
    left, right = (v_signed - h * omega) / fp[F_R], (v_signed + h * omega) / fp[F_R]
    peak = max(abs(left), abs(right))
    if peak > fp[F_WMAX]:
        left, right = left * fp[F_WMAX] / peak, right * fp[F_WMAX] / peak
    return left, right


@_jit
def command(fp, pts, s, kap, hd, count, goal, face, tight, blocked, run_in, meas, dt, out):
    """Write out (B, 2) [left, right] for paths pts (B, M, 2), s, kap, hd (B, M) valid up
    to count[b], goal (B, 3), face (B,), tight, blocked, run_in (B,) their tight_s,
    blocked_s and run_in_s; meas (B, 6) each robot's [x, y, θ, v, ω, arrival speed]."""
    for b in range(pts.shape[0]):
        out[b, 0], out[b, 1] = _command(
            fp,
            pts[b],
            s[b],
            kap[b],
            hd[b],
            count[b],
            goal[b],
            face[b],
            tight[b],
            blocked[b],
            run_in[b],
            meas[b],
            meas[b, 3],
            meas[b, 4],
            meas[b, 5],
            dt,
        )


@_jit
def sanitise(meas, top_speed):
    """The controller's inputs made safe in place: (B, 6) measurements with NaN and
    infinities set to 0 and the arrival speeds (column 5) clipped to [0, top_speed] m/s
    (``controller._finite`` and the clip in ``WheelSpeedController._command``)."""
    for b in range(meas.shape[0]):
        for c in range(6):
            if not np.isfinite(meas[b, c]):
                meas[b, c] = 0.0
        meas[b, 5] = min(max(meas[b, 5], 0.0), top_speed)


def controller_params(cfg) -> np.ndarray:
    """The parameter vector of :func:`command` for a ControllerConfig."""
    fp = np.array(
        [
            cfg.wheel_radius,
            cfg.axle_length,
            cfg.max_wheel_speed,
            cfg.max_accel,
            cfg.max_lat_accel,
            cfg.lookahead_base,
            cfg.lookahead_gain,
            cfg.goal_tolerance,
            cfg.heading_gain,
            cfg.turn_in_place_angle,
            cfg.strike_turn_angle,
            cfg.stop_margin,
            cfg.creep_speed,
            cfg.latency,
            cfg.brake_fraction,
            cfg.run_in_alignment,
        ]
    )
    fp.setflags(write=False)
    return fp


def command_compiled(fp, st, meas, dt: float) -> np.ndarray:
    """The kernel for stacked paths (``path.Stacked``) and sanitised measurements meas
    (B, 6) [x, y, θ, v, ω, arrival speed]; fp from :func:`controller_params`."""
    c = np.ascontiguousarray
    B, M = st.s.shape
    out = np.empty((B, 2))
    command(
        fp,
        c(st.points, dtype=np.float64),
        c(st.s, dtype=np.float64),
        c(st.curvature, dtype=np.float64),
        c(st.heading, dtype=np.float64),
        _full_count(B, M),
        c(st.goal, dtype=np.float64),
        c(st.face, dtype=np.int64),
        c(st.tight_s, dtype=np.float64),
        c(st.blocked_s, dtype=np.float64),
        c(st.run_in_s, dtype=np.float64),
        c(meas),
        dt,
        out,
    )
    return out


@lru_cache(maxsize=16)
def _full_count(B: int, M: int) -> np.ndarray:
    """(B,) M: stacked rows are padded, every sample of each is valid (read-only)."""
    out = np.full(B, M, dtype=np.int64)
    out.setflags(write=False)
    return out
