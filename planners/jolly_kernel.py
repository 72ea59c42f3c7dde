"""Jolly's candidate choice compiled with numba: ``jolly.choose``, the same decision.

``jolly`` holds the reference (numpy over the whole (d1, d2) grid) and explains it; this
visits the candidates shortest first and stops at the first clear one, which is the
reference's pick (the shortest clear candidate, the first of equal ones): a robot with a
clear way checks one or a few curves instead of all 49 against every obstacle. Only when
none is clear does it go through them all for the largest slack (the first of equal ones,
as ``argmax`` picks), dropping each as soon as it cannot beat the best so far. The
arithmetic of a candidate's slack is the reference's, element for element, so the two
pick the same curve; imported only when ``jolly`` finds it enabled
(:func:`planners.accel.enabled`).
"""

from __future__ import annotations

import math

import numba
import numpy as np

from . import accel, bezier_kernel
from .bezier_kernel import _entering

# the Bézier kernel's box test is frozen into the machine code
accel.guard_cache(__file__, bezier_kernel.__file__)

_jit = numba.njit(cache=True, nogil=True, error_model="numpy")


# the largest double below 0: "at most this" is "below 0"
_BELOW_ZERO = -np.nextafter(0.0, 1.0)


@_jit
def _slack(pts, c, obs, need, struck, goal, R, side, front, half, floor):
    """The reference's slack of candidate c: -1 if it enters the box, else at most the
    smallest distance beyond the need of any checked (sample, obstacle) pair (0 when it
    keeps every need and with no obstacles). Returns as soon as the slack is known to be
    at most ``floor`` (then with some value at most ``floor``)."""
    m = pts.shape[1]
    slack = -1.0 if _entering(pts[c], m, side, front, half) < m else 0.0
    k = obs.shape[0]
    if slack <= floor or k == 0:
        return slack
    cg, sg = math.cos(goal[2]), math.sin(goal[2])
    free = np.inf
    for i in range(pts.shape[1]):
        px, py = pts[c, i, 0], pts[c, i, 1]
        near_goal = np.hypot(px - goal[0], py - goal[1]) < R
        for j in range(k):
            if near_goal and struck[j] and (px - obs[j, 0]) * cg + (py - obs[j, 1]) * sg <= 0.0:
                continue  # touching what it plays, at its goal, is the point
            f = np.hypot(px - obs[j, 0], py - obs[j, 1]) - need[j]
            if f < free:
                free = f
                if free <= floor:
                    return min(slack, free)
    return min(slack, free)


@_jit
def choose(pts, order, obs, need, struck, goal, R, side, front, half):
    """Index of the candidate curve (pts (C, m, 2)) the reference picks; ``order``: the
    candidates by length, shortest first (a stable sort, so equal lengths keep their
    index order)."""
    for c in order:
        if _slack(pts, c, obs, need, struck, goal, R, side, front, half, _BELOW_ZERO) >= 0.0:
            return c
    # none clear: the first of the largest slacks; a candidate stops being measured once
    # it cannot beat the best so far
    best, best_slack = 0, -np.inf
    for c in range(pts.shape[0]):
        s = _slack(pts, c, obs, need, struck, goal, R, side, front, half, best_slack)
        if s > best_slack:
            best, best_slack = c, s
    return best
