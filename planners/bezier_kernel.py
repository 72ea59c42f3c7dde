"""The Bézier planner compiled with numba: the algorithm of ``bezier_planner``, robot by robot.

``bezier_planner`` holds the reference, vectorised over robots with numpy, and its
docstring explains the method; this module repeats it as loops over one robot's few
control points, samples and obstacles, which numba compiles (imported only when
:func:`planners.accel.enabled`). Each robot's repair stops as soon as its path is
clear, which is what the batched passes amount to for that robot. Distances are
computed as (p - o)², not expanded, so results agree with the reference to rounding
(tests check it), not bit for bit.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from .bezier_planner import _MIN_WEIGHT2, _OVERSHOOT  # the reference's constants

# Indices into the parameter vectors built by ``kernel_params``.
F_AHEAD_BASE, F_AHEAD_GAIN, F_AHEAD_FRAC, F_REV_EPS, F_CORRIDOR = 0, 1, 2, 3, 4
F_CLEARANCE, F_BEHIND, F_BEHIND_FRAC, F_REPAIR_MARGIN = 5, 6, 7, 8
I_MAX_OBS, I_HEADING, I_REVERSE, I_ITERS, I_INSERT = 0, 1, 2, 3, 4

_jit = numba.njit(cache=True, nogil=True, error_model="numpy")


@_jit
def _evaluate(cx, cy, W, n, zero_length, x0, y0, px, py):
    """Samples px, py (m,) of the order-n curve with control points cx, cy; W (N, m) basis."""
    m = px.shape[0]
    if zero_length:  # start == goal: exactly the start, not the basis' sum-to-1 rounding
        px[:] = x0
        py[:] = y0
        return
    px[:] = 0.0
    py[:] = 0.0
    for j in range(n + 1):
        a, c = cx[j], cy[j]
        for i in range(m):
            w = W[j, i]
            px[i] += a * w
            py[i] += c * w


@_jit
def _measure(px, py, ox, oy, ia, dj2):
    """Sampling allowance h²/4 (h the longest segment); each obstacle's closest sample ia
    and its squared distance dj2."""
    m = px.shape[0]
    hmax = 0.0
    for i in range(1, m):
        hx, hy = px[i] - px[i - 1], py[i] - py[i - 1]
        h2 = hx * hx + hy * hy
        if h2 > hmax:
            hmax = h2
    for j in range(ox.shape[0]):
        best, at = np.inf, 0
        qx, qy = ox[j], oy[j]
        for i in range(m):
            dx, dy = px[i] - qx, py[i] - qy
            d = dx * dx + dy * dy
            if d < best:
                best, at = d, i
        ia[j], dj2[j] = at, best
    return 0.25 * hmax


@_jit
def plan(starts, goals, obs, lam_rows, VT, DT, fp, ip, points, s, curv, heading, flags, dmin,
         ctrl, order):  # fmt: skip
    """Plan B robots. starts (B, 4), goals (B, 3), obs (B, k, 2); lam_rows (B,) index into
    the basis stacks VT (L, N, N, m) and DT (L, N, N, 2m) (``_stacks`` of the reference).
    Writes points (B, m, 2), s, curv, heading (B, m), flags (B, 2) [clear, repaired],
    dmin (B,), ctrl (B, N, 2) and order (B,)."""
    B, k = starts.shape[0], obs.shape[1]
    N, m = VT.shape[2], VT.shape[3]
    K = min(ip[I_MAX_OBS], k)
    hp = ip[I_HEADING]
    last_fixed = 2 if hp else 1
    R2 = fp[F_CLEARANCE] * fp[F_CLEARANCE]
    cx, cy = np.empty(N), np.empty(N)
    px, py = np.empty(m), np.empty(m)
    ox, oy = np.empty(k), np.empty(k)
    proj, lat = np.empty(k), np.empty(k)
    on_way = np.zeros(k, dtype=np.bool_)
    used = np.zeros(k, dtype=np.bool_)
    ignored = np.zeros(k, dtype=np.bool_)
    ia = np.zeros(k, dtype=np.int64)
    dj2 = np.empty(k)
    w0, w1 = np.empty(N), np.empty(N)
    for b in range(B):
        p0x, p0y, th, v = starts[b, 0], starts[b, 1], starts[b, 2], starts[b, 3]
        gx, gy, gth = goals[b, 0], goals[b, 1], goals[b, 2]
        chx, chy = gx - p0x, gy - p0y
        dd = chx * chx + chy * chy
        dist = math.sqrt(dd)
        zl = dd == 0.0
        hx, hy = math.cos(th), math.sin(th)
        # --- the control polygon
        av = abs(v)
        d_ahead = min(fp[F_AHEAD_BASE] + fp[F_AHEAD_GAIN] * av, fp[F_AHEAD_FRAC] * dist)
        if ip[I_REVERSE] and av < fp[F_REV_EPS]:
            rev = hx * chx + hy * chy < 0.0
        else:
            rev = v < 0.0
        if rev:
            d_ahead = -d_ahead
        cx[0], cy[0] = p0x, p0y
        cx[1], cy[1] = p0x + d_ahead * hx, p0y + d_ahead * hy
        cx[2:] = gx
        cy[2:] = gy
        n_on = 0
        for j in range(k):
            ox[j], oy[j] = obs[b, j, 0], obs[b, j, 1]
            rx, ry = ox[j] - p0x, oy[j] - p0y
            proj[j] = rx * chx + ry * chy
            lat[j] = abs(rx * chy - ry * chx)
            on_way[j] = proj[j] > 0.0 and proj[j] < dd and lat[j] < fp[F_CORRIDOR] * dist
            n_on += on_way[j]
            gx_, gy_ = rx - chx, ry - chy
            ignored[j] = rx * rx + ry * ry < R2 or gx_ * gx_ + gy_ * gy_ < R2
            used[j] = False
        if n_on > K:  # keep the K closest to the chord (ties kept, as the reference)
            keys = np.sort(lat[on_way])
            cut = keys[K - 1] if K > 0 else -np.inf
            for j in range(k):
                on_way[j] = on_way[j] and lat[j] <= cut
        nv = 0
        for slot in range(K):  # along the chord, first index first among equals
            best, bp = -1, np.inf
            for j in range(k):
                if on_way[j] and not used[j] and proj[j] < bp:
                    best, bp = j, proj[j]
            if best < 0:
                break
            used[best] = True
            cx[2 + slot], cy[2 + slot] = ox[best], oy[best]
            nv += 1
        if hp:
            d_b = min(fp[F_BEHIND], fp[F_BEHIND_FRAC] * dist)
            cx[2 + nv] = gx - d_b * math.cos(gth)
            cy[2 + nv] = gy - d_b * math.sin(gth)
        n = 2 + hp + nv
        li = lam_rows[b]
        _evaluate(cx, cy, VT[li, n], n, zl, p0x, p0y, px, py)
        allow = _measure(px, py, ox, oy, ia, dj2)

        # --- the repair
        repaired = False
        inserted = False
        for it in range(ip[I_ITERS] if k else 0):
            j0, j1, e0, e1 = 0, 0, np.inf, np.inf  # the two worst obstacles, worst first
            for j in range(k):
                if ignored[j]:
                    continue
                if dj2[j] < e0:
                    j1, e1 = j0, e0
                    j0, e0 = j, dj2[j]
                elif dj2[j] < e1:
                    j1, e1 = j, dj2[j]
            viol = e0 < R2 + allow
            if it == 0:
                repaired = viol
            if not viol:
                break
            tgt = math.sqrt(R2 + allow) + fp[F_REPAIR_MARGIN]
            # unit vectors obstacle -> closest sample (sideways if on the curve)
            dw0 = math.sqrt(max(e0, 1e-24))
            i0 = ia[j0]
            ux0, uy0 = (px[i0] - ox[j0]) / dw0, (py[i0] - oy[j0]) / dw0
            if e0 < allow:
                ux0, uy0 = _sideways(px, py, i0, ux0, uy0)
            n_max = n - last_fixed
            g11 = 0.0
            W = VT[li, n]
            for c in range(N):
                w0[c] = W[c, i0] if 2 <= c <= n_max else 0.0
                g11 += w0[c] * w0[c]
            push = g11 > _MIN_WEIGHT2
            ins = not push and not inserted and ip[I_INSERT] > 0
            if not (push or ins):
                break  # nothing a pass could change (e.g. an obstacle at the goal)
            if push:
                n1 = (tgt - dw0) * _OVERSHOOT
                second = k > 1 and e1 < np.inf
                dw1 = math.sqrt(max(e1, 1e-24)) if second else 0.0
                second = second and dw1 < tgt + 0.25 * fp[F_CLEARANCE]
                l1 = l2 = ux1 = uy1 = 0.0
                if second:
                    i1 = ia[j1]
                    ux1, uy1 = (px[i1] - ox[j1]) / dw1, (py[i1] - oy[j1]) / dw1
                    if e1 < allow:
                        ux1, uy1 = _sideways(px, py, i1, ux1, uy1)
                    g12 = g22 = 0.0
                    for c in range(N):
                        w1[c] = W[c, i1] if 2 <= c <= n_max else 0.0
                        g12 += w0[c] * w1[c]
                        g22 += w1[c] * w1[c]
                    n2 = max(tgt - dw1, 0.0)
                    g12 *= ux0 * ux1 + uy0 * uy1
                    g22 += 1e-4
                else:
                    n2, g12, g22 = 0.0, 0.0, 1.0
                    w1[:] = 0.0
                g11 += 1e-4
                inv = 1.0 / (g11 * g22 - g12 * g12)
                l1 = (g22 * n1 - g12 * n2) * inv
                l2 = (g11 * n2 - g12 * n1) * inv
                big = 0.0
                for c in range(N):
                    dx = l1 * ux0 * w0[c] + l2 * ux1 * w1[c]
                    dy = l1 * uy0 * w0[c] + l2 * uy1 * w1[c]
                    w0[c], w1[c] = dx, dy  # reuse the rows for the displacement
                    big = max(big, abs(dx), abs(dy))
                scale = min(1.0, 8.0 * tgt / max(big, 1e-300))
                for c in range(N):
                    cx[c] += w0[c] * scale
                    cy[c] += w1[c] * scale
            else:
                # one offset point beyond the worst obstacle, between the control points
                # around its closest sample
                inserted = True
                pos = int(math.floor(i0 * (1.0 / (m - 1)) * n)) + 1
                pos = min(max(pos, 2), n + 1 - last_fixed)
                for c in range(N - 1, pos, -1):
                    cx[c], cy[c] = cx[c - 1], cy[c - 1]
                cx[pos] = ox[j0] + 2.0 * tgt * ux0
                cy[pos] = oy[j0] + 2.0 * tgt * uy0
                n += 1
            _evaluate(cx, cy, VT[li, n], n, zl, p0x, p0y, px, py)
            allow = _measure(px, py, ox, oy, ia, dj2)

        # --- derivatives, curvature, arc length, clearance report
        D = DT[li, n]
        s[b, 0] = 0.0
        for i in range(m):
            d1x = d1y = d2x = d2y = 0.0
            if not zl:
                for j in range(n + 1):
                    a, c = cx[j], cy[j]
                    u, w = D[j, i], D[j, m + i]
                    d1x += a * u
                    d1y += c * u
                    d2x += a * w
                    d2y += c * w
            sp2 = d1x * d1x + d1y * d1y
            curv[b, i] = (d1x * d2y - d1y * d2x) / (sp2 * math.sqrt(sp2)) if sp2 > 1e-200 else 0.0
            if sp2 < 1e-24:  # stationary: the curve leaves along P''; zero length: goal heading
                if abs(d2x) < 1e-12 and abs(d2y) < 1e-12:
                    heading[b, i] = gth
                else:
                    heading[b, i] = math.atan2(d2y, d2x)
            else:
                heading[b, i] = math.atan2(d1y, d1x)
            points[b, i, 0], points[b, i, 1] = px[i], py[i]
            if i:
                hx, hy = px[i] - px[i - 1], py[i] - py[i - 1]
                s[b, i] = s[b, i - 1] + math.sqrt(hx * hx + hy * hy)
        if k:
            lb2 = np.inf
            for j in range(k):
                lb2 = min(lb2, dj2[j])
            lb2 -= allow
            flags[b, 0] = lb2 >= R2
            dmin[b] = math.sqrt(max(lb2, 0.0))
        else:
            flags[b, 0] = True
            dmin[b] = np.inf
        flags[b, 1] = repaired
        for c in range(N):
            ctrl[b, c, 0], ctrl[b, c, 1] = cx[c], cy[c]
        order[b] = n


@_jit
def _sideways(px, py, i, ux, uy):
    """The normal of the curve at sample i, on the side of (ux, uy) (an obstacle on the
    curve is pushed across it)."""
    m = px.shape[0]
    nxt, prv = min(i + 1, m - 1), max(i - 1, 0)
    tx, ty = px[nxt] - px[prv], py[nxt] - py[prv]
    side = -1.0 if uy * tx - ux * ty < 0.0 else 1.0
    side /= max(math.sqrt(tx * tx + ty * ty), 1e-300)
    return -ty * side, tx * side


def kernel_params(cfg) -> tuple[np.ndarray, np.ndarray]:
    """The float and integer parameter vectors of :func:`plan` for a BezierConfig."""
    fp = np.zeros(9)
    fp[F_AHEAD_BASE], fp[F_AHEAD_GAIN], fp[F_AHEAD_FRAC] = (
        cfg.ahead_base, cfg.ahead_gain, cfg.ahead_max_fraction,
    )  # fmt: skip
    fp[F_REV_EPS], fp[F_CORRIDOR], fp[F_CLEARANCE] = (
        cfg.reverse_speed_eps, cfg.corridor, cfg.clearance,
    )  # fmt: skip
    fp[F_BEHIND], fp[F_BEHIND_FRAC], fp[F_REPAIR_MARGIN] = (
        cfg.behind_distance, cfg.behind_max_fraction, cfg.repair_margin,
    )  # fmt: skip
    ip = np.zeros(5, dtype=np.int64)
    ip[I_MAX_OBS] = cfg.max_obstacles
    ip[I_HEADING] = int(cfg.use_goal_heading)
    ip[I_REVERSE] = int(cfg.allow_reverse)
    ip[I_ITERS] = cfg.max_repair_iters if cfg.repair else 0
    ip[I_INSERT] = cfg.max_inserted if cfg.repair else 0
    for a in (fp, ip):
        a.setflags(write=False)
    return fp, ip
