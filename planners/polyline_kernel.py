"""``polyline.finish`` for one robot compiled with numba: the same arithmetic, bit for bit.

``polyline`` holds the reference (numpy, robot by robot) and explains each step; this does
a robot's run-in, field clamp, arc length, curvature, clearance needs and clearance report
in one call instead of some forty small numpy calls (~300 µs a robot: most of what the
straight planner costs). Only operations whose results numpy and numba compute alike are
here (arithmetic, sqrt, hypot, cos and sin of the C library, sequential sums); the
headings (arctan2, which numpy may vectorise its own way) stay in numpy. Imported only
when :func:`planners.accel.enabled`.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from . import accel, bezier_kernel, clearance
from .bezier_kernel import _clamp, _entering, _required
from .clearance import FAR, NEAR_SLACK, NEAR_SLACK_BLOCKED

# the clearance rules' constants and the Bézier kernel's helpers are frozen into the
# machine code
accel.guard_cache(__file__, clearance.__file__, bezier_kernel.__file__)

_jit = numba.njit(cache=True, nogil=True, error_model="numpy")


@_jit
def row(approach, direct, sx, sy, end, goal, length, count, lim, box, obs, touched, R, margin, two):
    """One robot's finished polyline: (points (m, 2), s (m,), curvature (m,), run-in
    samples, clear, min_clearance, tight_s, blocked_s); see ``polyline.finish``. ``two``
    is 2.0: the reference squares the longest segment with Python's ``**``, the C
    library's pow, which a constant exponent here would let LLVM turn into a product
    (an ulp apart, now and then)."""
    ex, ey = end[0], end[1]
    gx, gy = goal[0], goal[1]
    # the approach, repeated samples dropped (a direct robot: start to E)
    if direct:
        src = np.empty((2, 2))
        src[0, 0], src[0, 1], src[1, 0], src[1, 1] = sx, sy, ex, ey
    else:
        src = approach
    n_run = count if length > 0.0 else 0
    buf = np.empty((src.shape[0] + n_run + 1, 2))
    m = 0
    for i in range(src.shape[0]):
        if i and not np.hypot(src[i, 0] - src[i - 1, 0], src[i, 1] - src[i - 1, 1]) > 1e-12:
            continue
        buf[m, 0], buf[m, 1] = src[i, 0], src[i, 1]
        m += 1
    for i in range(1, n_run + 1):  # the run-in from E (excluded) to the goal
        t = i / count
        buf[m, 0], buf[m, 1] = ex + t * (gx - ex), ey + t * (gy - ey)
        m += 1
    if m == 1:
        buf[1, 0], buf[1, 1] = buf[0, 0], buf[0, 1]
        m = 2
    pts = buf[:m].copy()
    lim_args = (lim[0], lim[1], lim[2], lim[3], lim[4], lim[5])
    for i in range(1, m):  # the robot may stand nearer a wall than the margin
        pts[i, 0], pts[i, 1] = _clamp(pts[i, 0], pts[i, 1], *lim_args)
    # arc length (a running sum, as cumsum) and Menger curvature
    s = np.zeros(m)
    for i in range(1, m):
        s[i] = s[i - 1] + np.hypot(pts[i, 0] - pts[i - 1, 0], pts[i, 1] - pts[i - 1, 1])
    kap = np.zeros(m)
    if m >= 3:
        for i in range(1, m - 1):
            ax, ay = pts[i, 0] - pts[i - 1, 0], pts[i, 1] - pts[i - 1, 1]
            bx, by = pts[i + 1, 0] - pts[i, 0], pts[i + 1, 1] - pts[i, 1]
            cx, cy = pts[i + 1, 0] - pts[i - 1, 0], pts[i + 1, 1] - pts[i - 1, 1]
            cross = ax * by - ay * bx
            den = np.hypot(ax, ay) * np.hypot(bx, by) * np.hypot(cx, cy)
            kap[i] = 2.0 * cross / den if den > 1e-300 else 0.0
        kap[0], kap[m - 1] = kap[1], kap[m - 2]
    for i in range(m - n_run, m):
        kap[i] = 0.0
    # the clearance each obstacle needs (clearance.required)
    k = obs.shape[0]
    need = np.empty(k)
    _required(obs, k, sx, sy, R, margin, need)
    # the report (clearance.report)
    into = _entering(pts, m, box[0], box[1], box[2])
    if k == 0:
        if into < m:
            return pts, s, kap, n_run, False, np.inf, s[into], s[into]
        return pts, s, kap, n_run, True, np.inf, np.inf, np.inf
    hmax = 0.0
    for i in range(1, m):
        hmax = max(hmax, np.hypot(pts[i, 0] - pts[i - 1, 0], pts[i, 1] - pts[i - 1, 1]))
    allow = 0.25 * math.pow(hmax, two)
    cg, sg = math.cos(goal[2]), math.sin(goal[2])
    apart = R - margin
    low = np.inf
    first_tight = first_blocked = m
    for i in range(m):
        px, py = pts[i, 0], pts[i, 1]
        near_goal = np.hypot(px - gx, py - gy) < R
        for j in range(k):
            dx, dy = px - obs[j, 0], py - obs[j, 1]
            if near_goal and touched[j] and dx * cg + dy * sg <= 0.0:
                continue  # touching what it plays, at its goal, is the point
            d2 = dx * dx + dy * dy
            low = min(low, d2)
            if i < first_tight and d2 < need[j] * need[j] + allow:
                first_tight = i
            if need[j] >= apart:
                touch = apart
            else:
                touch = max(need[j] - (NEAR_SLACK_BLOCKED - NEAR_SLACK), 0.0)
            if i < first_blocked and d2 < touch * touch + allow:
                first_blocked = i
    low -= allow
    dmin = math.sqrt(max(low, 0.0)) if math.isfinite(low) else np.inf
    if dmin >= FAR * R:
        dmin = np.inf
    first_tight = min(first_tight, into)
    if first_tight == m:
        return pts, s, kap, n_run, True, dmin, np.inf, np.inf
    first_blocked = min(first_blocked, into)
    blocked = s[first_blocked] if first_blocked < m else np.inf
    return pts, s, kap, n_run, False, dmin, s[first_tight], blocked
