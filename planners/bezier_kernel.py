"""The Bézier planner compiled with numba: ``bezier_planner.plan_one``, line for line.

``bezier_planner`` holds the reference (plain numpy, one robot at a time) and its
docstring explains the method; ``approach`` and ``clearance`` hold the shared rules. This
module repeats all of it as loops over one robot's few control points, samples and
obstacles, which numba compiles (imported only when :func:`planners.accel.enabled`).
Results agree with the reference to rounding (tests hold them to it), not bit for bit.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numba
import numpy as np

from . import accel, approach, clearance, tuning
from .approach import (
    BLOCKED_CONE,
    CORNER_STEP,
    FUNNEL_SLOPE,
    FUNNEL_SLOPE_IN,
    FUNNEL_SPEED,
    FUNNEL_WIDTH,
    MOVING_SPEED,
    RUN_IN_GAP,
    TWO_PI,
    WAY_BLEND,
)
from .bezier import bernstein_like_derivatives
from .clearance import FAR, NEAR_SLACK, NEAR_SLACK_BLOCKED
from .field import keep_out_box
from .path import Path, PathBatch
from .tuning import MIN_PUSH_WEIGHT, OVERSHOOT, STEP_LIMIT

# the constants above are frozen into the cached machine code: a change to them must
# drop the cache (see accel.guard_cache)
DEPENDS = (approach.__file__, clearance.__file__, tuning.__file__)
accel.guard_cache(__file__, *DEPENDS)

_jit = numba.njit(cache=True, nogil=True, error_model="numpy")

# Indices into the parameter vectors built by ``kernel_params``.
(
    F_AHEAD_BASE,
    F_AHEAD_GAIN,
    F_AHEAD_FRAC,
    F_BEHIND,
    F_BEHIND_FRAC,
    F_CORRIDOR,
    F_OFFSET,
    F_CLEARANCE,
    F_MARGIN,
    F_REPAIR_MARGIN,
    F_FREE_START,
    F_HYST,
    F_SPEED_COST,
    F_STRIKE,
    F_XL,
    F_YL,
    F_CUT,
    F_KEEP_FRONT,
    F_KEEP_HALF,
    F_ESCAPE_WITHIN,
    F_ESCAPE_GAP,
    F_SPEED_MARGIN,
    F_SPEED_MARGIN_MAX,
    F_SPEED_MARGIN_END,
) = range(24)
I_HEADING, I_STRAIGHT_END, I_MAX_OBS, I_ITERS, I_REVERSE, I_RUN_POINTS = range(6)


@_jit
def _clamp(x, y, xl, yl, cut, pa, pb, pc):
    excess = pa * x + pb * y - pc
    if excess > 0.0:
        x, y = x - pa * excess, y - pb * excess
    if xl == np.inf:
        return x, y
    x, y = min(max(x, -xl), xl), min(max(y, -yl), yl)
    excess = abs(x) + abs(y) - cut
    if excess > 0.0:
        x -= math.copysign(0.5 * excess, x)
        y -= math.copysign(0.5 * excess, y)
    return x, y


@_jit
def _room_behind(gx, gy, gth, xl, yl, cut, pa, pb, pc):
    ux, uy = -math.cos(gth), -math.sin(gth)
    room = np.inf
    d = pa * ux + pb * uy
    if d > 1e-12:
        room = (pc - pa * gx - pb * gy) / d
    for k in range(2):
        lim, p, d = (xl, gx, ux) if k == 0 else (yl, gy, uy)
        if d > 1e-12:
            room = min(room, (lim - p) / d)
        elif d < -1e-12:
            room = min(room, (-lim - p) / d)
    for sx in (-1.0, 1.0):
        for sy in (-1.0, 1.0):
            d = sx * ux + sy * uy
            if d > 1e-12:
                room = min(room, (cut - sx * gx - sy * gy) / d)
    return max(room, 0.0)


@_jit
def _free_behind(gx, gy, gth, length, obs, clearance, struck):
    ux, uy = math.cos(gth), math.sin(gth)
    for j in range(obs.shape[0]):
        if struck[j]:
            continue
        rx, ry = obs[j, 0] - gx, obs[j, 1] - gy
        back = -(rx * ux + ry * uy)
        lat = rx * uy - ry * ux
        if abs(lat) >= clearance:
            continue
        half = math.sqrt(clearance * clearance - lat * lat)
        if back - half > 0.0:
            length = min(length, back - half)
    return length


@_jit
def _run_in_end(
    x0, y0, theta, v, gx, gy, gth, run_in, xl, yl, cut, pa, pb, pc, obs, clearance, struck
):
    if run_in <= 0.0:
        return gx, gy, 0.0, False
    run_in = min(run_in, _room_behind(gx, gy, gth, xl, yl, cut, pa, pb, pc))
    run_in = _free_behind(gx, gy, gth, run_in, obs, clearance, struck)
    ux, uy = math.cos(gth), math.sin(gth)
    rx, ry = x0 - gx, y0 - gy
    behind = -(rx * ux + ry * uy)
    lat = abs(rx * uy - ry * ux)
    slope = FUNNEL_SLOPE_IN if v * math.cos(theta - gth) > FUNNEL_SPEED else FUNNEL_SLOPE
    if 0.0 < behind <= run_in + RUN_IN_GAP and lat <= min(FUNNEL_WIDTH, slope * behind):
        length = max(behind - RUN_IN_GAP, 0.0)
        return gx - length * ux, gy - length * uy, length, True
    return gx - run_in * ux, gy - run_in * uy, run_in, False


@_jit
def _choose_face(
    theta,
    v,
    x0,
    y0,
    ex,
    ey,
    gth,
    hint,
    obs,
    clearance,
    hysteresis,
    speed_cost,
    allow_reverse,
    struck,
):
    if not allow_reverse:
        return 1
    dx = ex - x0 + WAY_BLEND * math.cos(gth)
    dy = ey - y0 + WAY_BLEND * math.sin(gth)
    way = math.atan2(dy, dx)
    best, best_cost = 1, np.inf
    for face in (1, -1):
        heading = theta if face > 0 else theta + math.pi
        a = heading - way
        turn = abs(a - TWO_PI * np.round(a / TWO_PI))
        cost = turn
        if abs(v) > MOVING_SPEED and face * v < 0.0:
            cost += speed_cost * abs(v)
        if hint != 0 and face != hint:
            cost += hysteresis
        c, s = math.cos(heading), math.sin(heading)
        for j in range(obs.shape[0]):
            if struck[j]:
                continue
            ox, oy = obs[j, 0] - x0, obs[j, 1] - y0
            d = math.hypot(ox, oy)
            if 1e-9 < d < clearance and (ox * c + oy * s) > d * math.cos(BLOCKED_CONE):
                cost += 2.0 * math.pi
                break
        if cost < best_cost:
            best, best_cost = face, cost
    return best


@_jit
def _evaluate(cx, cy, n, V, px, py):
    """Samples px, py (m,) of the order-n polygon cx, cy; V (n+1, m) basis rows; exactly the
    start when the polygon has no size."""
    m = px.shape[0]
    same = True
    for j in range(1, n + 1):
        if cx[j] != cx[0] or cy[j] != cy[0]:
            same = False
    if same:
        px[:] = cx[0]
        py[:] = cy[0]
        return
    for i in range(m):
        x = y = 0.0
        for j in range(n + 1):
            x += cx[j] * V[j, i]
            y += cy[j] * V[j, i]
        px[i], py[i] = x, y


@_jit
def _bbox(px, py):
    return px.min(), px.max(), py.min(), py.max()


@_jit
def _within(ox, oy, box, reach):
    return box[0] - reach <= ox <= box[1] + reach and box[2] - reach <= oy <= box[3] + reach


@_jit
def _closest(px, py, obs, gx, gy, gth, struck, clearance, idx, d2, look):
    """Each obstacle's closest checked sample (the struck one is not checked within the
    clearance of the goal, where not ahead of it: clearance.checked); obstacles with
    ``look`` False are skipped (d2 = inf)."""
    m, k = px.shape[0], obs.shape[0]
    for j in range(k):
        best, at = np.inf, 0
        if look[j]:
            ox, oy = obs[j, 0], obs[j, 1]
            if not struck[j]:
                for i in range(m):
                    dx, dy = px[i] - ox, py[i] - oy
                    d = dx * dx + dy * dy
                    if d < best:
                        best, at = d, i
            else:
                c, s = math.cos(gth), math.sin(gth)
                for i in range(m):
                    dx, dy = px[i] - ox, py[i] - oy
                    d = dx * dx + dy * dy
                    if d < best and (
                        math.hypot(px[i] - gx, py[i] - gy) >= clearance or dx * c + dy * s > 0.0
                    ):
                        best, at = d, i
        idx[j], d2[j] = at, best


@_jit
def _root(group, a):
    while group[a] != a:
        a = group[a]
    return a


@_jit
def _passing_sides(px, py, idx, obs, clearance, xl, yl, cut, pa, pb, pc, sides, seen):
    """bezier_planner.passing_sides for the obstacles ``seen`` (the others get 0)."""
    k, m = obs.shape[0], px.shape[0]
    nx, ny, lean = np.empty(k), np.empty(k), np.empty(k)
    for j in range(k):
        i = idx[j]
        tx = px[min(i + 1, m - 1)] - px[max(i - 1, 0)]
        ty = py[min(i + 1, m - 1)] - py[max(i - 1, 0)]
        t = max(math.hypot(tx, ty), 1e-12)
        tx, ty = tx / t, ty / t
        nx[j], ny[j] = -ty, tx
        lean[j] = (obs[j, 0] - px[i]) * nx[j] + (obs[j, 1] - py[i]) * ny[j]
    group = np.arange(k)
    for a in range(k):
        if not seen[a]:
            continue
        for b in range(a + 1, k):
            if (
                seen[b]
                and math.hypot(obs[a, 0] - obs[b, 0], obs[a, 1] - obs[b, 1]) < 2.0 * clearance
            ):
                group[_root(group, b)] = _root(group, a)
    for j in range(k):
        if not seen[j]:
            sides[j, 0] = sides[j, 1] = 0.0
            continue
        rj = _root(group, j)
        total = 0.0
        for a in range(k):
            if seen[a] and _root(group, a) == rj:
                total += lean[a]
        side = -1.0 if total >= 0.0 else 1.0
        ox, oy = obs[j, 0], obs[j, 1]
        here = _room(ox, oy, side * nx[j], side * ny[j], clearance, xl, yl, cut, pa, pb, pc)
        there = _room(ox, oy, -side * nx[j], -side * ny[j], clearance, xl, yl, cut, pa, pb, pc)
        if not here and there:
            side = -side
        sides[j, 0], sides[j, 1] = side * nx[j], side * ny[j]


@_jit
def _room(ox, oy, nx, ny, clearance, xl, yl, cut, pa, pb, pc):
    qx, qy = ox + clearance * nx, oy + clearance * ny
    cx, cy = _clamp(qx, qy, xl, yl, cut, pa, pb, pc)
    return cx == qx and cy == qy


@_jit
def plan(
    starts,
    goals,
    obs,
    run_in,
    hints,
    keep,
    touch,
    lam_rows,
    stacks,
    fp,
    ip,
    goals_out,
    points,
    rows,
    per,
    ints,
    ctrl,
):
    """Plan B robots (``bezier_planner.plan_one`` each, then its ``escape``); the
    arguments of :func:`_plan_rows`."""
    _plan_rows(
        starts, goals, obs, run_in, hints, keep, touch, lam_rows, stacks, fp, ip,
        goals_out, points, rows, per, ints, ctrl,
    )  # fmt: skip
    if fp[F_ESCAPE_WITHIN] <= 0.0:
        return
    B, k = starts.shape[0], obs.shape[1]
    for b in range(B):
        if ints[0, b] != 0 or not per[2, b] < fp[F_ESCAPE_WITHIN]:
            continue
        ok, wx, wy, wth = _escape_point(
            starts[b, 0], starts[b, 1], obs[b], k - 1 if touch[b] > 0 else k, fp
        )
        if not ok:
            continue
        # a robot that needs it is rare: one robot's buffers only then
        one = (
            np.empty((1, 3)),
            np.empty((1, points.shape[1], 2)),
            np.empty((3, 1, points.shape[1])),
            np.empty((4, 1)),
            np.empty((5, 1), dtype=np.int64),
            np.empty((1, ctrl.shape[1], 2)),
        )
        g1 = np.empty((1, 3))
        g1[0, 0], g1[0, 1], g1[0, 2] = wx, wy, wth
        _plan_rows(
            starts[b : b + 1].copy(), g1, obs[b : b + 1].copy(), np.zeros(1),
            hints[b : b + 1].copy(), keep[b : b + 1].copy(), np.zeros(1, dtype=np.int64),
            lam_rows[b : b + 1].copy(), stacks, fp, ip, *one,
        )  # fmt: skip
        if one[4][0, 0] == 0 and not one[3][2, 0] > max(per[2, b], fp[F_ESCAPE_WITHIN]):
            continue  # no better: keep the blocked path (the controller stops short)
        g, pts, trio, p1, i1, c1 = one
        goals_out[b] = g[0]
        points[b] = pts[0]
        for a in range(3):
            rows[a, b] = trio[a, 0]
        for a in range(4):
            per[a, b] = p1[a, 0]
        for a in range(5):
            ints[a, b] = i1[a, 0]
        ctrl[b] = c1[0]


@_jit
def _escape_point(x0, y0, ob, n, fp):
    """(found, x, y, θ): ``bezier_planner.escape_point`` of a robot at (x0, y0) among the
    first n obstacle rows of ``ob``."""
    R = fp[F_CLEARANCE]
    best, bd = -1, R
    for j in range(n):
        d = math.hypot(ob[j, 0] - x0, ob[j, 1] - y0)
        if d < bd and d > 1e-9:
            best, bd = j, d
    if best < 0:
        return False, 0.0, 0.0, 0.0
    ux, uy = (x0 - ob[best, 0]) / bd, (y0 - ob[best, 1]) / bd
    r = R + fp[F_ESCAPE_GAP]
    return True, ob[best, 0] + r * ux, ob[best, 1] + r * uy, math.atan2(uy, ux)


@_jit
def _plan_rows(
    starts,
    goals,
    obs,
    run_in,
    hints,
    keep,
    touch,
    lam_rows,
    stacks,
    fp,
    ip,
    goals_out,
    points,
    rows,
    per,
    ints,
    ctrl,
):
    """Plan B robots (``bezier_planner.plan_one`` each); keep (B,) the side of the goal
    area each keeps out of (0: none); touch (B,) how many of its last obstacles it may
    touch at its goal. stacks (3, L, N, N, m): basis values and
    derivatives, [kind, λ row, order, point, sample]. Writes the PathBatch rows: goals_out
    (B, 3); points (B, M, 2); rows (3, B, M) s, curvature, heading; per (4, B)
    min_clearance, tight_s, blocked_s, run_in_s; ints (5, B) clear, repaired, face, count,
    order; ctrl."""
    V, D1, D2 = stacks[0], stacks[1], stacks[2]
    s, curv, heading = rows[0], rows[1], rows[2]
    dmin, tight, blocked, run_at = per[0], per[1], per[2], per[3]
    B, k = starts.shape[0], obs.shape[1]
    m = V.shape[3]
    R = fp[F_CLEARANCE]
    xl, yl, cut = fp[F_XL], fp[F_YL], fp[F_CUT]
    K = ip[I_MAX_OBS]
    n_run = ip[I_RUN_POINTS]
    N = ctrl.shape[1]
    cx, cy = np.empty(N), np.empty(N)
    px, py = np.empty(m), np.empty(m)
    mem_j = np.empty(max(K, 1), dtype=np.int64)
    mem_x, mem_y = np.empty(max(K, 1)), np.empty(max(K, 1))
    tail_x, tail_y = np.empty(3), np.empty(3)
    need, struck = np.empty(k), np.zeros(k, dtype=np.bool_)
    aim = np.empty(k)
    idx, d2 = np.zeros(k, dtype=np.int64), np.empty(k)
    sides = np.zeros((k, 2))
    near = np.empty(k, dtype=np.int64)
    bad = np.zeros(k, dtype=np.bool_)
    seen = np.zeros(k, dtype=np.bool_)
    for b in range(B):
        ob = obs[b]
        x0, y0, th, v = starts[b, 0], starts[b, 1], starts[b, 2], starts[b, 3]
        # approach.robot_field: the goal on the field and out of the keep-out box
        kside = float(keep[b]) if fp[F_KEEP_FRONT] < np.inf else 0.0
        kfront, khalf = fp[F_KEEP_FRONT], fp[F_KEEP_HALF]
        gx, gy = _clamp(goals[b, 0], goals[b, 1], xl, yl, cut, 0.0, 0.0, np.inf)
        gx, gy = _leave_box(gx, gy, kside, kfront, khalf)
        gth, rin = goals[b, 2], run_in[b]
        pa, pb, pc = 0.0, 0.0, np.inf
        if kside != 0.0:
            gx, gy, gth, rin, pa, pb, pc = _keep_plane(
                x0, y0, gx, gy, gth, rin, kside, kfront, khalf, xl, yl, cut
            )
        goals_out[b, 0], goals_out[b, 1], goals_out[b, 2] = gx, gy, gth
        for j in range(k):  # approach.touchable
            r = fp[F_STRIKE] if j == k - 1 else R
            struck[j] = j >= k - touch[b] and math.hypot(ob[j, 0] - gx, ob[j, 1] - gy) < r
        ex, ey, length, direct = _run_in_end(
            x0, y0, th, v, gx, gy, gth, rin, xl, yl, cut, pa, pb, pc, ob, R, struck
        )
        face = _choose_face(
            th,
            v,
            x0,
            y0,
            ex,
            ey,
            gth,
            hints[b],
            ob,
            R,
            fp[F_HYST],
            fp[F_SPEED_COST],
            ip[I_REVERSE] != 0,
            struck,
        )
        li = lam_rows[b]

        # --- the polygon without obstacles
        dist = math.hypot(ex - x0, ey - y0)
        d_ahead = min(fp[F_AHEAD_BASE] + fp[F_AHEAD_GAIN] * abs(v), fp[F_AHEAD_FRAC] * dist)
        ax, ay = _clamp(
            x0 + face * d_ahead * math.cos(th),
            y0 + face * d_ahead * math.sin(th),
            xl,
            yl,
            cut,
            pa,
            pb,
            pc,
        )
        n_tail = 1
        tail_x[0], tail_y[0] = ex, ey
        if direct:
            ax, ay = 0.5 * (x0 + ex), 0.5 * (y0 + ey)
        elif ip[I_HEADING]:
            d_b = min(fp[F_BEHIND], fp[F_BEHIND_FRAC] * dist)
            d_b = max(_free_behind(ex, ey, gth, d_b, ob, R - fp[F_MARGIN], struck), 0.25 * d_b)
            n_tail = 0
            for f in (2.0, 1.0):
                if f == 2.0 and not ip[I_STRAIGHT_END]:
                    continue
                tail_x[n_tail], tail_y[n_tail] = _clamp(
                    ex - f * d_b * math.cos(gth),
                    ey - f * d_b * math.sin(gth),
                    xl,
                    yl,
                    cut,
                    pa,
                    pb,
                    pc,
                )
                n_tail += 1
            tail_x[n_tail], tail_y[n_tail] = ex, ey
            n_tail += 1
        _required(ob, k, x0, y0, R, fp[F_MARGIN], need)
        extra = min(fp[F_SPEED_MARGIN] * abs(v), fp[F_SPEED_MARGIN_MAX])
        for j in range(k):  # bezier_planner.aimed (at rest, or at 0, the need itself)
            aim[j] = need[j]
            plain = extra == 0.0 or need[j] != R or struck[j]  # (then no hypot to take)
            if not plain and math.hypot(ob[j, 0] - ex, ob[j, 1] - ey) > fp[F_SPEED_MARGIN_END]:
                aim[j] = R + extra
        free_start = abs(v) < fp[F_FREE_START]

        # --- obstacles near the way
        n_mem = 0
        if k and not direct:
            n = 1 + n_tail
            cx[0], cy[0], cx[1], cy[1] = x0, y0, ax, ay
            for t in range(n_tail):
                cx[2 + t], cy[2 + t] = tail_x[t], tail_y[t]
            _evaluate(cx, cy, n, V[li, n], px, py)
            box = _bbox(px, py)
            for j in range(k):
                seen[j] = _within(ob[j, 0], ob[j, 1], box, fp[F_CORRIDOR] + R)
            _closest(px, py, ob, gx, gy, gth, struck, R, idx, d2, seen)
            _passing_sides(px, py, idx, ob, R, xl, yl, cut, pa, pb, pc, sides, seen)
            n_near = 0
            for j in range(k):
                if d2[j] < fp[F_CORRIDOR] ** 2 and need[j] == R:
                    near[n_near] = j
                    n_near += 1
            # the K closest (by distance, then index) ...
            for a in range(n_near):
                for c in range(a + 1, n_near):
                    ja, jc = near[a], near[c]
                    if d2[jc] < d2[ja] or (d2[jc] == d2[ja] and jc < ja):
                        near[a], near[c] = jc, ja
            n_near = min(n_near, K)
            # ... in the order the way passes them (by sample, then index)
            for a in range(n_near):
                for c in range(a + 1, n_near):
                    ja, jc = near[a], near[c]
                    if idx[jc] < idx[ja] or (idx[jc] == idx[ja] and jc < ja):
                        near[a], near[c] = jc, ja
            for a in range(n_near):
                j = near[a]
                qx = ob[j, 0] + fp[F_OFFSET] * R * sides[j, 0]
                qy = ob[j, 1] + fp[F_OFFSET] * R * sides[j, 1]
                mem_j[n_mem] = j
                mem_x[n_mem], mem_y[n_mem] = _clamp(qx, qy, xl, yl, cut, pa, pb, pc)
                n_mem += 1

        # --- repair
        n = _polygon(x0, y0, ax, ay, mem_x, mem_y, n_mem, tail_x, tail_y, n_tail, cx, cy)
        _evaluate(cx, cy, n, V[li, n], px, py)
        repaired = False
        iters = ip[I_ITERS] if (k and not direct) else 0
        for it in range(iters):
            hmax = 0.0
            for i in range(1, m):
                hx, hy = px[i] - px[i - 1], py[i] - py[i - 1]
                hmax = max(hmax, math.sqrt(hx * hx + hy * hy))
            allow = 0.25 * hmax * hmax
            box = _bbox(px, py)
            reach = math.sqrt((R + extra) * (R + extra) + allow)
            for j in range(k):  # farther obstacles cannot be too close; members are needed
                seen[j] = _within(ob[j, 0], ob[j, 1], box, reach)
            for a in range(n_mem):
                seen[mem_j[a]] = True
            _closest(px, py, ob, gx, gy, gth, struck, R, idx, d2, seen)
            any_bad = False
            for j in range(k):
                bad[j] = d2[j] < aim[j] * aim[j] + allow
                any_bad = any_bad or bad[j]
            if it == 0:
                repaired = any_bad
            if not any_bad:
                break
            for j in range(k):  # newcomers first
                if not bad[j] or n_mem >= K or need[j] != R:
                    continue
                owned = False
                for a in range(n_mem):
                    owned = owned or mem_j[a] == j
                if owned:
                    continue
                pos = 0
                for a in range(n_mem):
                    if idx[mem_j[a]] <= idx[j]:
                        pos += 1
                for a in range(n_mem, pos, -1):
                    mem_j[a], mem_x[a], mem_y[a] = mem_j[a - 1], mem_x[a - 1], mem_y[a - 1]
                mem_j[pos], mem_x[pos], mem_y[pos] = j, px[idx[j]], py[idx[j]]
                n_mem += 1
            n = 1 + n_mem + n_tail
            W = V[li, n]
            changed = False
            turn_x = turn_y = 0.0
            for j in range(k):
                if not bad[j]:
                    continue
                i = idx[j]
                slot = -1
                for a in range(n_mem):
                    if mem_j[a] == j:
                        slot = a
                w = 0.0 if slot < 0 else W[2 + slot, i]
                lack = math.sqrt(aim[j] * aim[j] + allow) + fp[F_REPAIR_MARGIN] - math.sqrt(d2[j])
                if free_start and W[1, i] > w:
                    turn_x += OVERSHOOT * lack / W[1, i] * sides[j, 0]
                    turn_y += OVERSHOOT * lack / W[1, i] * sides[j, 1]
                    continue
                if slot < 0 or w < MIN_PUSH_WEIGHT:
                    continue
                step = min(OVERSHOOT * lack / w, STEP_LIMIT * R)
                mem_x[slot], mem_y[slot] = _clamp(
                    mem_x[slot] + step * sides[j, 0],
                    mem_y[slot] + step * sides[j, 1],
                    xl,
                    yl,
                    cut,
                    pa,
                    pb,
                    pc,
                )
                changed = True
            if turn_x * turn_x + turn_y * turn_y > 0.0:
                qx, qy = ax + turn_x, ay + turn_y
                d = math.hypot(qx - x0, qy - y0)
                if d > 1e-9:
                    ax, ay = _clamp(
                        x0 + d_ahead * (qx - x0) / d,
                        y0 + d_ahead * (qy - y0) / d,
                        xl,
                        yl,
                        cut,
                        pa,
                        pb,
                        pc,
                    )
                    changed = True
            n = _polygon(x0, y0, ax, ay, mem_x, mem_y, n_mem, tail_x, tail_y, n_tail, cx, cy)
            _evaluate(cx, cy, n, V[li, n], px, py)
            if not changed:
                break

        # --- the finished path
        same = True
        for j in range(1, n + 1):
            if cx[j] != cx[0] or cy[j] != cy[0]:
                same = False
        E1, E2 = D1[li, n], D2[li, n]
        for i in range(m):
            d1x = d1y = d2x = d2y = 0.0
            if not same:
                for j in range(n + 1):
                    d1x += cx[j] * E1[j, i]
                    d1y += cy[j] * E1[j, i]
                    d2x += cx[j] * E2[j, i]
                    d2y += cy[j] * E2[j, i]
            sp2 = d1x * d1x + d1y * d1y
            curv[b, i] = (d1x * d2y - d1y * d2x) / (sp2 * math.sqrt(sp2)) if sp2 >= 1e-24 else 0.0
            tx, ty = (d2x, d2y) if sp2 < 1e-24 else (d1x, d1y)
            heading[b, i] = gth if math.hypot(tx, ty) < 1e-12 else math.atan2(ty, tx)
            points[b, i, 0], points[b, i, 1] = px[i], py[i]
        M = m
        if length > 0.0:
            run_heading = math.atan2(gy - ey, gx - ex)
            for r in range(n_run):
                t = (r + 1) / n_run
                points[b, m + r, 0] = ex + t * (gx - ex)
                points[b, m + r, 1] = ey + t * (gy - ey)
                curv[b, m + r] = 0.0
                heading[b, m + r] = run_heading
            M = m + n_run
        s[b, 0] = 0.0
        for i in range(1, M):
            hx = points[b, i, 0] - points[b, i - 1, 0]
            hy = points[b, i, 1] - points[b, i - 1, 1]
            s[b, i] = s[b, i - 1] + math.sqrt(hx * hx + hy * hy)
        for i in range(M, points.shape[1]):  # padding repeats the end
            points[b, i, 0], points[b, i, 1] = points[b, M - 1, 0], points[b, M - 1, 1]
            s[b, i], heading[b, i], curv[b, i] = s[b, M - 1], heading[b, M - 1], 0.0
        clear, low, tight_s, blocked_s = _report(
            points[b], s[b], M, ob, need, struck, gx, gy, gth, R, fp[F_MARGIN], kside, kfront, khalf
        )
        ints[0, b], ints[1, b], ints[2, b], ints[3, b] = clear, repaired, face, M
        dmin[b], tight[b], blocked[b] = low, tight_s, blocked_s
        if direct:
            run_at[b] = 0.0
        elif length > 0.0:
            run_at[b] = s[b, m - 1]
        else:
            run_at[b] = np.inf
        for c in range(N):
            j = min(c, n)
            ctrl[b, c, 0], ctrl[b, c, 1] = cx[j], cy[j]
        ints[4, b] = n


@_jit
def _polygon(x0, y0, ax, ay, mem_x, mem_y, n_mem, tail_x, tail_y, n_tail, cx, cy):
    """Fill cx, cy with robot, point ahead, obstacle points, tail; returns the order."""
    cx[0], cy[0], cx[1], cy[1] = x0, y0, ax, ay
    for a in range(n_mem):
        cx[2 + a], cy[2 + a] = mem_x[a], mem_y[a]
    for t in range(n_tail):
        cx[2 + n_mem + t], cy[2 + n_mem + t] = tail_x[t], tail_y[t]
    return 1 + n_mem + n_tail


@_jit
def _report(pts, s, M, obs, need, struck, gx, gy, gth, clearance, margin, kside, kfront, khalf):
    """clearance.report for the first M samples of pts."""
    k = obs.shape[0]
    into = _entering(pts, M, kside, kfront, khalf)
    if k == 0:
        if into < M:
            return False, np.inf, s[into], s[into]
        return True, np.inf, np.inf, np.inf
    hmax = 0.0
    lo_x, hi_x, lo_y, hi_y = np.inf, -np.inf, np.inf, -np.inf
    for i in range(M):
        if i:
            hx, hy = pts[i, 0] - pts[i - 1, 0], pts[i, 1] - pts[i - 1, 1]
            hmax = max(hmax, hx * hx + hy * hy)
        lo_x, hi_x = min(lo_x, pts[i, 0]), max(hi_x, pts[i, 0])
        lo_y, hi_y = min(lo_y, pts[i, 1]), max(hi_y, pts[i, 1])
    allow = 0.25 * hmax
    reach = FAR * clearance + math.sqrt(allow)  # no farther obstacle matters here
    near_goal = np.empty(M, dtype=np.bool_)
    for i in range(M):
        near_goal[i] = math.hypot(pts[i, 0] - gx, pts[i, 1] - gy) < clearance
    cg, sg = math.cos(gth), math.sin(gth)
    low = np.inf
    first_tight = first_blocked = M  # the first sample breaking each rule
    for j in range(k):
        ox, oy = obs[j, 0], obs[j, 1]
        if not (lo_x - reach <= ox <= hi_x + reach and lo_y - reach <= oy <= hi_y + reach):
            continue
        apart = clearance - margin
        touch = apart if need[j] >= apart else max(need[j] - (NEAR_SLACK_BLOCKED - NEAR_SLACK), 0.0)
        lim_tight, lim_touch = need[j] * need[j] + allow, touch * touch + allow
        skip = struck[j]
        for i in range(M):
            dx, dy = pts[i, 0] - ox, pts[i, 1] - oy
            if skip and near_goal[i] and dx * cg + dy * sg <= 0.0:
                continue
            d = dx * dx + dy * dy
            if d < low:
                low = d
            if d < lim_tight and i < first_tight:
                first_tight = i
            if d < lim_touch and i < first_blocked:
                first_blocked = i
    first_tight, first_blocked = min(first_tight, into), min(first_blocked, into)
    low -= allow
    dmin = math.sqrt(max(low, 0.0)) if low < np.inf else np.inf
    if dmin >= FAR * clearance:
        dmin = np.inf
    tight_s = s[first_tight] if first_tight < M else np.inf
    blocked_s = s[first_blocked] if first_blocked < M else np.inf
    return first_tight == M, dmin, tight_s, blocked_s


@_jit
def _required(obs, k, x0, y0, clearance, margin, need):
    """clearance.required for the first k obstacles of a robot at (x0, y0), into need."""
    for j in range(k):
        d0 = math.hypot(obs[j, 0] - x0, obs[j, 1] - y0)
        floor = clearance - margin if d0 >= clearance - margin else 0.0
        need[j] = max(d0 - NEAR_SLACK, floor) if d0 < clearance else clearance


@_jit
def _inside(x, y, kside, kfront, khalf):
    return kside != 0.0 and kside * x > kfront and abs(y) < khalf


@_jit
def _entering(pts, M, kside, kfront, khalf):
    """clearance.entering for the first M samples."""
    if kside == 0.0:
        return M
    i = 0
    while i < M and _inside(pts[i, 0], pts[i, 1], kside, kfront, khalf):
        i += 1
    while i < M and not _inside(pts[i, 0], pts[i, 1], kside, kfront, khalf):
        i += 1
    return i


@_jit
def _leave_box(x, y, kside, kfront, khalf):
    """field.leave_box."""
    if not _inside(x, y, kside, kfront, khalf):
        return x, y
    if kside * x - kfront <= khalf - abs(y):
        return kside * kfront, y
    return x, math.copysign(khalf, y) if y != 0.0 else khalf


@_jit
def _keep_plane(x0, y0, gx, gy, gth, rin, kside, kfront, khalf, xl, yl, cut):
    """approach.robot_field past the box: (gx, gy, gth, run-in, a, b, c)."""
    at_f, at_p, at_m = kside * x0 <= kfront, y0 >= khalf, y0 <= -khalf
    to_f, to_p, to_m = kside * gx <= kfront, gy >= khalf, gy <= -khalf
    if not (at_f or at_p or at_m):  # in the box
        gx, gy = _clamp(gx, gy, xl, yl, cut, kside, 0.0, kfront)
        return gx, gy, gth, rin, kside, 0.0, kfront
    if at_f and to_f:
        return gx, gy, gth, rin, kside, 0.0, kfront
    if at_p and to_p:
        return gx, gy, gth, rin, 0.0, -1.0, -khalf
    if at_m and to_m:
        return gx, gy, gth, rin, 0.0, 1.0, -khalf
    if at_f:
        sy = 1.0 if to_p else -1.0
        pa, pb, pc = kside, 0.0, kfront
    else:
        sy = 1.0 if at_p else -1.0
        pa, pb, pc = 0.0, -sy, -khalf
    wx, wy = kside * (kfront - CORNER_STEP), sy * (khalf + CORNER_STEP)
    return wx, wy, math.atan2(gy - wy, gx - wx), 0.0, pa, pb, pc


def kernel_params(cfg) -> tuple[np.ndarray, np.ndarray]:
    """The float and integer parameter vectors of :func:`plan` for a BezierConfig."""
    xl, yl, cut = cfg.field.limits[:3]
    _, keep_front, keep_half = keep_out_box(cfg, 1)
    fp = np.array(
        [
            cfg.ahead_base,
            cfg.ahead_gain,
            cfg.ahead_max_fraction,
            cfg.behind_distance,
            cfg.behind_max_fraction,
            cfg.corridor,
            cfg.obstacle_offset,
            cfg.clearance,
            cfg.margin,
            cfg.repair_margin,
            cfg.free_start_speed,
            cfg.face_hysteresis,
            cfg.face_speed_cost,
            cfg.strike_radius,
            xl,
            yl,
            cut,
            keep_front,
            keep_half,
            cfg.escape_within,
            cfg.escape_gap,
            cfg.speed_margin,
            cfg.speed_margin_max,
            cfg.speed_margin_end,
        ]
    )
    ip = np.array(
        [
            int(cfg.use_goal_heading),
            int(cfg.straight_end),
            cfg.max_obstacles,
            cfg.max_repair_iters if cfg.repair else 0,
            int(cfg.allow_reverse),
            cfg.run_in_points,
        ],
        dtype=np.int64,
    )
    for a in (fp, ip):
        a.setflags(write=False)
    return fp, ip


@lru_cache(maxsize=16)
def basis_stacks(lams: tuple[float, ...], m: int, N: int) -> np.ndarray:
    """(3, L, N, N, m): each λ's basis rows, d/dt and d²/dt² by order < N, zero-padded."""
    out = np.zeros((3, len(lams), N, N, m))
    t = np.linspace(0.0, 1.0, m)
    for li, lam in enumerate(lams):
        for n in range(2, N):
            for a, mat in enumerate(bernstein_like_derivatives(n, t, lam)):
                out[a, li, n, : n + 1] = mat.T
    out.setflags(write=False)
    return out


def _lam_rows(lams: np.ndarray) -> tuple[tuple[float, ...], np.ndarray]:
    """The distinct λ values and each robot's index among them (cached: a match plans the
    same teams' λ every frame)."""
    key = lams.tobytes()
    hit = _LAM_ROWS.get(key)
    if hit is None:
        listed = lams.tolist()
        values = tuple(dict.fromkeys(listed)) if listed else (0.0,)
        rows = np.array([values.index(x) for x in listed], dtype=np.int64)
        rows.setflags(write=False)
        if len(_LAM_ROWS) >= 64:  # a bound for callers whose λ change every call
            _LAM_ROWS.clear()
        hit = _LAM_ROWS[key] = (values, rows)
    return hit


_LAM_ROWS: dict[bytes, tuple[tuple[float, ...], np.ndarray]] = {}


@lru_cache(maxsize=16)
def _zeros(B: int) -> np.ndarray:
    out = np.zeros(B, dtype=np.int64)
    out.setflags(write=False)
    return out


def _keep(keep_out, B: int) -> np.ndarray:
    if keep_out is None:
        return _zeros(B)
    return np.ascontiguousarray(keep_out, dtype=np.int64)


def _touch(touch, B: int) -> np.ndarray:
    if touch is None:
        return _zeros(B)
    return np.ascontiguousarray(touch, dtype=np.int64)


def planner_inputs(planner, lams: np.ndarray) -> tuple:
    """What :func:`plan` reads of a planner besides the request: (fp, ip, M, N, λ rows,
    basis stacks, λ values); lams (B,) each robot's λ."""
    cached = planner.__dict__.get("_kernel")
    if cached is None:  # the config is frozen: build these once
        from .bezier_planner import polygon_width

        cfg = planner.config
        m = cfg.num_points
        cached = planner.__dict__["_kernel"] = (
            *kernel_params(cfg),
            m,
            m + cfg.run_in_points,
            polygon_width(cfg),
        )
    fp, ip, m, M, N = cached
    values, rows = _lam_rows(lams)
    return fp, ip, M, N, rows, basis_stacks(values, m, N + 1), values


def batch_buffers(B: int, M: int, N: int) -> tuple:
    """Fresh output arrays of :func:`plan` for B robots: (goals, points, [s, curvature,
    heading], per-robot floats, per-robot integers, control points)."""
    return (
        np.empty((B, 3)),
        np.empty((B, M, 2)),
        np.empty((3, B, M)),
        np.empty((4, B)),
        np.empty((5, B), dtype=np.int64),
        np.empty((B, N, 2)),
    )


def as_batch(planner, values: tuple[float, ...], out: tuple) -> PathBatch:
    """The PathBatch of :func:`plan`'s filled output arrays ``out`` (:func:`batch_buffers`)."""
    goals, points, trio, per, ints, ctrl = out
    return PathBatch(
        points=points,
        s=trio[0],
        curvature=trio[1],
        heading=trio[2],
        goal=goals,
        clear=ints[0].astype(bool),
        repaired=ints[1].astype(bool),
        min_clearance=per[0],
        tight_s=per[1],
        blocked_s=per[2],
        run_in_s=per[3],
        face=ints[2],
        count=ints[3],
        order=ints[4],
        control_points=ctrl,
        clearance=planner.config.clearance,
        lam=values[0] if len(values) == 1 else None,
        planner=planner.name,
    )


def plan_compiled(planner, req, lams: np.ndarray) -> PathBatch:
    """The kernel for a validated request; lams (B,) each robot's λ."""
    B = len(req)
    fp, ip, M, N, rows, stacks, values = planner_inputs(planner, lams)
    out = batch_buffers(B, M, N)
    c = np.ascontiguousarray
    plan(
        c(req.starts),
        c(req.goals),
        c(req.obstacles),
        c(req.run_in),
        c(req.faces, dtype=np.int64),
        _keep(req.keep_out, B),
        _touch(req.touch, B),
        rows,
        stacks,
        fp,
        ip,
        *out,
    )
    return as_batch(planner, values, out)


def plan_one_compiled(planner, arrays: tuple) -> Path:
    """The kernel for one robot's validated arrays (``_validate.one_robot``: C-ordered
    float64 and int64 copies), its Path built at once: a robot replanning every frame
    pays for no batch around it."""
    inputs = planner.__dict__.get("_one_inputs")
    if inputs is None:  # the config is frozen: one robot's inputs are the same every call
        lams = np.array([planner.config.lam_value])
        lams.setflags(write=False)
        inputs = planner.__dict__["_one_inputs"] = planner_inputs(planner, lams)
    fp, ip, M, N, rows, stacks, values = inputs
    out = batch_buffers(1, M, N)
    goals, points, trio, per, ints, ctrl = out
    plan(*arrays, rows, stacks, fp, ip, *out)
    clear, repaired, face, n, order = ints[:, 0].tolist()
    dmin, tight, blocked, run_at = per[:, 0].tolist()
    # positional, in Path's field order (keywords cost about a microsecond a call)
    return Path(
        points[0, :n],
        trio[0, 0, :n],
        trio[1, 0, :n],
        trio[2, 0, :n],
        goals[0],
        bool(clear),
        bool(repaired),
        dmin,
        tight,
        blocked,
        face,
        run_at,
        planner.config.clearance,
        ctrl[0, : order + 1],
        values[0],
        planner.name,
    )
