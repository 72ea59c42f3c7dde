"""The wheel-speed controller compiled with numba: ``controller``'s arithmetic, robot by robot.

``controller.WheelSpeedController.command_batch`` holds the reference (vectorised numpy)
and explains each step; this is the same computation as loops, imported only when
:func:`planners.accel.enabled`. Inputs are already sanitised (finite) by the caller.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from .controller import HYST_SPEED

# Indices into the parameter vector built by ``controller_params``.
(
    F_TWO_A, F_INV_ALAT, F_H_VMAX, F_INV_VMAX, F_SIN_HYST, F_COS_SPIN, F_LA0, F_LA1,
    F_ACCEL, F_LAT_ACCEL, F_HEADING_GAIN, F_GOAL_TOL, F_HALF_AXLE, F_INV_R, F_MAX_WHEEL,
) = range(15)  # fmt: skip

_BIG = np.finfo(np.float64).max


@numba.njit(cache=True, nogil=True, error_model="numpy")
def command(pts, s, kap, goal, hd, poses, v, va2, dt, fp, wheels):
    """Write wheels (B, 2) [ω_R, ω_L] for paths pts (B, M, 2), s, kap, hd (B, M) (rows
    padded by repeating their end), goal (B, 3), poses (B, 3), speeds v (B,) and squared
    arrival speeds va2 (B,)."""
    B, M = s.shape
    two_a = fp[F_TWO_A]
    inv_alat, h_vmax, inv_vmax = fp[F_INV_ALAT], fp[F_H_VMAX], fp[F_INV_VMAX]
    for b in range(B):
        x, y, th = poses[b, 0], poses[b, 1], poses[b, 2]
        vb = v[b]
        # nearest sampled point, then the lookahead point further along the path
        near, dbest = 0, np.inf
        for i in range(M):
            d = math.hypot(pts[b, i, 0] - x, pts[b, i, 1] - y)
            if d < dbest:
                near, dbest = i, d
        s2_near = s[b, near] * two_a
        s2_look = s2_near + (abs(vb) * fp[F_LA1] + fp[F_LA0])
        s2_end = s[b, M - 1] * two_a
        over = s2_look - s2_end
        if over > 0.0:  # past the end: aim along the final tangent
            over *= 1.0 / two_a
            tx = pts[b, M - 1, 0] + over * math.cos(hd[b, M - 1])
            ty = pts[b, M - 1, 1] + over * math.sin(hd[b, M - 1])
        else:
            look = 0
            while s[b, look] * two_a < s2_look:
                look += 1
            tx, ty = pts[b, look, 0], pts[b, look, 1]
        # speed profile: min over the samples ahead of v_lim² + 2a·(s - s_near), and
        # braking to the arrival speed at the end
        q_min = np.inf
        for i in range(near, M):
            k = abs(kap[b, i])
            q = k * h_vmax + inv_vmax
            q = 1.0 / max(q * q, k * inv_alat) + s[b, i] * two_a
            q_min = min(q_min, q)
        v_des = math.sqrt(min(q_min, s2_end + va2[b]) - s2_near)
        # forward or backwards, with hysteresis from the measured speed
        rx, ry = tx - x, ty - y
        c, sn = math.cos(th), math.sin(th)
        er, ei = rx * c + ry * sn, ry * c - rx * sn
        dist = math.hypot(rx, ry)
        if vb < -HYST_SPEED:
            ct = fp[F_SIN_HYST]
        elif vb <= HYST_SPEED:
            ct = 0.0
        else:
            ct = -fp[F_SIN_HYST]
        sgn = math.copysign(1.0, er - ct * dist)
        ar, ai = er * sgn, ei * sgn
        # pure pursuit
        dc = max(dist, 1e-9)
        cos_a = ar / dc
        kappa = (ai + ai) / (dc * dc)
        drive = cos_a >= fp[F_COS_SPIN]
        kk = abs(kappa)
        v_lim = 1.0 / max(math.sqrt(kk * inv_alat), kk * h_vmax + inv_vmax)
        v_cmd = min(v_des * (cos_a if drive else 0.0), v_lim)
        v_meas = sgn * vb
        dv = fp[F_ACCEL] * dt
        v_cmd = max(min(max(v_cmd, v_meas - dv), v_meas + dv), 0.0)
        if drive:
            omega = v_cmd * kappa
        else:
            omega = fp[F_HEADING_GAIN] * math.atan2(ai, ar)
        w_cap = fp[F_LAT_ACCEL] / max(v_cmd, 1e-9)
        omega = math.copysign(min(abs(omega), w_cap), omega)
        v_signed = sgn * v_cmd
        # at the goal: stop and align with the goal heading (either face)
        to_goal = math.hypot(goal[b, 0] - x, goal[b, 1] - y)
        if to_goal < fp[F_GOAL_TOL] or s[b, M - 1] <= 1e-12:
            v_signed = 0.0
            twice = 2.0 * (goal[b, 2] - th)
            omega = (0.5 * fp[F_HEADING_GAIN]) * math.atan2(math.sin(twice), math.cos(twice))
        h, inv_r, w_max = fp[F_HALF_AXLE], fp[F_INV_R], fp[F_MAX_WHEEL]
        wr = v_signed * inv_r + omega * (h * inv_r)
        wl = v_signed * inv_r - omega * (h * inv_r)
        if not (abs(wr) <= w_max and abs(wl) <= w_max):
            # scale both to the limit (keeps the curvature); never NaN
            wr = 0.0 if math.isnan(wr) else max(-_BIG, min(_BIG, wr))
            wl = 0.0 if math.isnan(wl) else max(-_BIG, min(_BIG, wl))
            peak = max(abs(wr), abs(wl))
            if peak > w_max:
                f = w_max / peak
                wr, wl = wr * f, wl * f
        wheels[b, 0], wheels[b, 1] = wr, wl


def controller_params(cfg) -> np.ndarray:
    """The parameter vector of :func:`command` for a ControllerConfig."""
    vmax = cfg.max_wheel_speed * cfg.wheel_radius
    h = 0.5 * cfg.axle_length
    fp = np.zeros(15)
    fp[F_TWO_A] = 2.0 * cfg.max_accel
    fp[F_INV_ALAT] = 1.0 / cfg.max_lat_accel
    fp[F_H_VMAX] = h / vmax
    fp[F_INV_VMAX] = 1.0 / vmax
    fp[F_SIN_HYST] = math.sin(cfg.reverse_hysteresis)
    fp[F_COS_SPIN] = math.cos(cfg.turn_in_place_angle)
    fp[F_LA0] = 2.0 * cfg.max_accel * cfg.lookahead_base
    fp[F_LA1] = 2.0 * cfg.max_accel * cfg.lookahead_gain
    fp[F_ACCEL] = cfg.max_accel
    fp[F_LAT_ACCEL] = cfg.max_lat_accel
    fp[F_HEADING_GAIN] = cfg.heading_gain
    fp[F_GOAL_TOL] = cfg.goal_tolerance
    fp[F_HALF_AXLE] = h
    fp[F_INV_R] = 1.0 / cfg.wheel_radius
    fp[F_MAX_WHEEL] = cfg.max_wheel_speed
    fp.setflags(write=False)
    return fp
