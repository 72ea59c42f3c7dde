"""The referee's per-frame counts in one compiled call (numba): robots in each area.

``Referee._area_counts`` (plain floats, the reference) counts every robot's centre in its
own goal area, its own penalty area and the other team's goal area each frame; this is
the same arithmetic compiled. Used where the world's substeps are compiled (numba there,
``MIROSOT_NUMPY`` unset); a test holds the two equal.
"""

from __future__ import annotations

import numba

_jit = numba.njit(cache=True, nogil=True, error_model="numpy")


@_jit
def area_counts(xy, own, nb, p, out):
    """Write ``out`` (3, 2) per law [goal area, penalty area, other's goal area] and team
    [blue, yellow] from (N, ≥2) centres ``xy`` and each robot's defended side ``own``;
    ``p``: [goal-area front, goal-area half width, penalty reach, penalty front, penalty
    half width, arc depth, arc half width] (m)."""
    area_x, area_hw, reach, front, pen_hw, arc_d, arc_w = p[0], p[1], p[2], p[3], p[4], p[5], p[6]
    for r in range(3):
        out[r, 0] = 0
        out[r, 1] = 0
    for k in range(xy.shape[0]):
        x, y = xy[k, 0], xy[k, 1]
        u = x * own[k]  # towards its own goal
        team = 0 if k < nb else 1
        if u >= reach:
            ay = abs(y)
            if u >= front:
                if ay <= pen_hw:
                    out[1, team] += 1
                    if u >= area_x and ay <= area_hw:
                        out[0, team] += 1
            elif arc_d > 0 and arc_w > 0:
                a, b = (front - u) / arc_d, y / arc_w
                if a * a + b * b <= 1.0:
                    out[1, team] += 1
        elif u <= -area_x and abs(y) <= area_hw:
            out[2, team] += 1
