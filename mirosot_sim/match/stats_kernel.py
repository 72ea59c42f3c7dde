"""The per-frame geometry of the match statistics in one compiled call (numba).

``StatsKeeper.update`` reads a handful of numbers off every frame: the distance each team's
robots moved, who is nearest the ball and within touch of it, which robots stand in their
own goal area. In numpy that is a dozen array calls on ten-row arrays (~10 µs a frame);
this is one. The numpy code in ``stats`` stays the reference (a test holds the two
equal). Imported only when :func:`planners.accel.enabled`.
"""

from __future__ import annotations

import numba
import numpy as np

_jit = numba.njit(cache=True, nogil=True, error_model="numpy")


@_jit
def frame_geometry(a, b, owner, own, keeper, ball, touch, area_x, area_hw, out):
    """From the (N, ≥2) robot rows before (``a``) and after (``b``) a frame, each robot's
    team index ``owner``, defended side ``own`` and whether it keeps goal (``keeper``)
    (N,), and the ball [x, y, …] after: writes ``out`` (4,) each team's distance moved
    (m, summed in robot order as ``np.bincount`` sums), then each team's field robots with
    their centres in their own goal area; returns the team index of the robot nearest the
    ball if it is within ``touch`` m (the first of equals), else -1."""
    for c in range(4):
        out[c] = 0.0
    bx, by = ball[0], ball[1]
    near, best = -1, np.inf
    for i in range(b.shape[0]):
        x, y = b[i, 0], b[i, 1]
        out[owner[i]] += np.hypot(x - a[i, 0], y - a[i, 1])
        gap = np.hypot(x - bx, y - by)
        if gap < best:
            near, best = i, gap
        if not keeper[i] and x * own[i] >= area_x and abs(y) <= area_hw:
            out[2 + owner[i]] += 1.0
    if near >= 0 and best < touch:
        return owner[near]
    return -1
