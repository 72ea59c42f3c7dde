"""``Pitch.wall_distance`` compiled (numba): the referee asks it of every robot several
times a second and the placement of hundreds of candidate spots at every restart.

The numpy code in ``pitch`` is the reference and this repeats its arithmetic operation for
operation (a test holds them equal to the last bit). Used unless ``MIROSOT_NUMPY=1`` or
numba is missing.
"""

from __future__ import annotations

import math

import numba

_jit = numba.njit(cache=True, nogil=True, error_model="numpy")


@_jit
def wall_distance(xy, a, b, out):
    """Write ``out`` (P,): the signed distance (m) of each of the (P, 2) points ``xy`` to
    the outline with vertices ``a`` (E, 2) and their successors ``b``: > 0 inside."""
    for p in range(xy.shape[0]):
        x, y = xy[p, 0], xy[p, 1]
        dist = math.inf
        crossings = 0
        for e in range(a.shape[0]):
            ax, ay = a[e, 0], a[e, 1]
            abx, aby = b[e, 0] - ax, b[e, 1] - ay
            length2 = max(abx * abx + aby * aby, 1e-18)
            rx, ry = x - ax, y - ay
            t = min(max((rx * abx + ry * aby) / length2, 0.0), 1.0)
            gx, gy = rx - t * abx, ry - t * aby
            d = math.sqrt(gx * gx + gy * gy)
            if d < dist:
                dist = d
            if (ay > y) != (b[e, 1] > y) and x < ax + (y - ay) * abx / aby:
                crossings += 1
        out[p] = dist if crossings % 2 == 1 else -dist
