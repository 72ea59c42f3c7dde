"""The command guard compiled with numba: ``guard.guard_wheels``, line for line, and a
team's robots in one call.

``guard`` holds the reference (plain floats, one robot at a time) and explains each step;
imported only when :func:`planners.accel.enabled`.
"""

from __future__ import annotations

import math

import numba
import numpy as np

# Indices into ``GuardConfig.vector``.
G_HORIZON, G_STEPS, G_GAP, G_BACK, G_HALF, G_R, G_AXLE, G_ACCEL = range(8)

_jit = numba.njit(cache=True, nogil=True, error_model="numpy")


@_jit
def _gap(dx, dy, ca, sa, cb, sb, half):
    reach = half * (1.0 + abs(ca * cb + sa * sb) + abs(sa * cb - ca * sb))
    along = max(
        max(abs(dx * ca + dy * sa), abs(dy * ca - dx * sa)),
        max(abs(dx * cb + dy * sb), abs(dy * cb - dx * sb)),
    )
    return along - reach


@_jit
def _closest(gp, x, y, th, v0, w0, v, w, near, k, bs, bf, bh):
    steps = int(gp[G_STEPS])
    h = gp[G_HORIZON] / steps
    half, axle = gp[G_HALF], gp[G_AXLE]
    left, right = v0 - 0.5 * axle * w0, v0 + 0.5 * axle * w0
    left_to, right_to = v - 0.5 * axle * w, v + 0.5 * axle * w
    dv = gp[G_ACCEL] * h
    out = math.inf
    for step in range(1, steps + 1):
        left += min(max(left_to - left, -dv), dv)
        right += min(max(right_to - right, -dv), dv)
        u, turn = 0.5 * (left + right), (right - left) / axle
        mid = th + 0.5 * turn * h
        x, y, th = x + u * h * math.cos(mid), y + u * h * math.sin(mid), th + turn * h
        t = step * h
        if bs != 0.0 and bs * x > bf and abs(y) < bh:
            return -math.inf
        ca, sa = math.cos(th), math.sin(th)
        for j in range(k):
            b = near[j]
            out = min(out, _gap(b[0] + b[4] * t - x, b[1] + b[5] * t - y, ca, sa, b[2], b[3], half))
    return out


@_jit
def _guard_one(gp, x, y, th, v0, w0, v, w, near, k, bs, bf, bh):
    if bs != 0.0 and bs * x > bf and abs(y) < bh:
        bs = 0.0  # inside already: no box
    brake = math.nan
    for i in range(6):
        if i == 3 and not abs(v) > 0.05:
            continue
        vc = 0.5 * v if i == 4 else 0.25 * v if i == 5 else v
        wc = w if i == 0 else 0.5 * w if i in (1, 4) else 0.25 * w if i in (2, 5) else 0.0
        g = _closest(gp, x, y, th, v0, w0, vc, wc, near, k, 0.0 if i == 0 else bs, bf, bh)
        if g >= gp[G_GAP]:
            return vc, wc
        if math.isnan(brake):
            brake = _closest(gp, x, y, th, v0, w0, 0.0, 0.0, near, k, 0.0, bf, bh)
        if g >= brake - 1e-4:
            return vc, wc
    back = gp[G_BACK]
    ahead = _closest(gp, x, y, th, v0, w0, back, 0.0, near, k, bs, bf, bh)
    behind = _closest(gp, x, y, th, v0, w0, -back, 0.0, near, k, bs, bf, bh)
    if max(ahead, behind) < gp[G_GAP] and max(ahead, behind) < brake - 1e-4:
        return 0.0, 0.0
    if abs(ahead - behind) < 1e-4:
        best, nearest = math.inf, 0
        for j in range(k):
            d = math.hypot(near[j, 0] - x, near[j, 1] - y)
            if d < best:
                best, nearest = d, j
        ahead = -((near[nearest, 0] - x) * math.cos(th) + (near[nearest, 1] - y) * math.sin(th))
        behind = -ahead
    return (back, 0.0) if ahead >= behind else (-back, 0.0)


@_jit
def guard_row(gp, wheels, me, bodies, skip, box):
    """``guard.guard_wheels`` for wheels (2,) [left, right] rad/s (changed in place), the
    robot's row me (6,) and bodies (K, >= 5); ``skip`` (K,) bodies not guarded against;
    ``box`` (3,) the keep-out box (side 0: none)."""
    if gp[G_HORIZON] <= 0.0:
        return
    r, axle = gp[G_R], gp[G_AXLE]
    left, right = wheels[0], wheels[1]
    v, w = 0.5 * r * (left + right), r * (right - left) / axle
    x, y, th = me[0], me[1], me[2]
    v0 = me[3] * math.cos(th) + me[4] * math.sin(th)
    moves = gp[G_HORIZON] * max(max(abs(v0), abs(v)), gp[G_BACK])
    reach = 2.0 * math.sqrt(2.0) * gp[G_HALF] + gp[G_GAP] + moves
    near = np.empty((bodies.shape[0], 6))
    k = 0
    for j in range(bodies.shape[0]):
        if skip[j]:
            continue
        bvx, bvy = bodies[j, 3], bodies[j, 4]
        if math.hypot(bodies[j, 0] - x, bodies[j, 1] - y) < reach + gp[G_HORIZON] * math.hypot(
            bvx, bvy
        ):
            b = near[k]
            b[0], b[1], b[2], b[3] = (
                bodies[j, 0],
                bodies[j, 1],
                math.cos(bodies[j, 2]),
                math.sin(bodies[j, 2]),
            )
            b[4], b[5] = bvx, bvy
            k += 1
    if k == 0:
        return
    vg, wg = _guard_one(gp, x, y, th, v0, me[5], v, w, near, k, box[0], box[1], box[2])
    if vg == v and wg == w:
        return
    wheels[0] = (vg - 0.5 * axle * wg) / r
    wheels[1] = (vg + 0.5 * axle * wg) / r


@_jit
def guard_team(
    gp, wheels, own, others, ball, run_in, keep, free, side, contest, line, half_width, front,
    half,
):  # fmt: skip
    """Every robot of a team (own (n, 6) rows, wheels (n, 2) changed in place) guarded
    against the other robots (its team mates, then ``others`` (m, 6)), except, for a robot
    striking (``run_in`` > 0), the opponents contesting the ball as the team's preparation
    decides it (within ``contest`` m of it, not in the goal area attacked: ``line`` m from
    the centre line, ``half_width`` m; ``side`` the team's end, ±1); ``keep`` (n,) the
    side of the keep-out box each robot keeps out of (0: none), ``front`` and ``half`` m
    its front line and half width; ``free`` (n,) robots not guarded at all."""
    n, m = own.shape[0], others.shape[0]
    if gp[G_HORIZON] <= 0.0 or n == 0:
        return
    bodies = np.empty((n + m, 5))
    for j in range(n):
        for c in range(5):
            bodies[j, c] = own[j, c]
    for j in range(m):
        for c in range(5):
            bodies[n + j, c] = others[j, c]
    near = np.zeros(m, dtype=np.bool_)
    bx, by = ball[0], ball[1]
    for j in range(m):
        x, y = others[j, 0], others[j, 1]
        if abs(x - bx) >= contest or abs(y - by) >= contest:
            continue
        if not math.hypot(x - bx, y - by) < contest:
            continue
        if not (-side * x >= line and abs(y) <= half_width):
            near[j] = True
    skip = np.zeros(n + m, dtype=np.bool_)
    box = np.empty(3)
    box[1], box[2] = front, half
    for i in range(n):
        if free[i]:
            continue
        for j in range(n + m):
            skip[j] = j == i or (j >= n and run_in[i] > 0.0 and near[j - n])
        box[0] = float(keep[i])
        guard_row(gp, wheels[i], own[i], bodies, skip, box)
