"""The region a robot's centre may use: the pitch inside its walls, corners cut (metres).

Planners keep their paths inside it. The region is convex (a rectangle with its corners
cut off), so a Bézier curve whose control points lie inside lies inside too (the Bernstein
and Bernstein-like bases are non-negative and sum to 1 for every λ in [-1, 1]); field
planners project their integrated points into it. Everything here is plain numpy: the
planners never import the simulator's pitch.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

SQRT2 = math.sqrt(2.0)


@dataclass(frozen=True)
class Field:
    """Half length (x) and half width (y) of the pitch, the legs of its corner triangles and
    the margin a robot centre keeps from every wall (m). half_length = 0: unbounded."""

    half_length: float = 0.0
    half_width: float = 0.0
    corner: float = 0.0
    margin: float = 0.0

    @property
    def bounded(self) -> bool:
        return self.half_length > 0.0 and self.half_width > 0.0

    @property
    def limits(self) -> tuple[float, float, float]:
        """(x limit, y limit, |x| + |y| limit) of the allowed centres."""
        if not self.bounded:
            return math.inf, math.inf, math.inf
        hl, hw = self.half_length, self.half_width
        xl, yl = max(hl - self.margin, 0.0), max(hw - self.margin, 0.0)
        cut = hl + hw - self.corner - self.margin * SQRT2 if self.corner > 0 else math.inf
        return xl, yl, max(cut, 0.0)


def clamp(xy: np.ndarray, limits: tuple[float, float, float]) -> np.ndarray:
    """Points (..., 2) moved to the nearest allowed point (inside points unchanged).

    The rectangle first, then along the corner cut's normal: that is the nearest point
    whenever the cut is the only line violated, which is the case here.
    """
    xl, yl, cut = limits
    out = np.array(xy, dtype=np.float64)
    if not math.isfinite(xl):
        return out
    np.clip(out[..., 0], -xl, xl, out=out[..., 0])
    np.clip(out[..., 1], -yl, yl, out=out[..., 1])
    excess = np.abs(out[..., 0]) + np.abs(out[..., 1]) - cut
    over = excess > 0.0
    if over.any():
        half = np.where(over, 0.5 * excess, 0.0)
        out[..., 0] -= np.copysign(half, out[..., 0])
        out[..., 1] -= np.copysign(half, out[..., 1])
    return out


def clamp_point(x: float, y: float, limits: tuple[float, float, float]) -> tuple[float, float]:
    """:func:`clamp` for one point, in plain floats."""
    xl, yl, cut = limits
    if xl == math.inf:
        return x, y
    x, y = min(max(x, -xl), xl), min(max(y, -yl), yl)
    excess = abs(x) + abs(y) - cut
    if excess > 0.0:
        x -= math.copysign(0.5 * excess, x)
        y -= math.copysign(0.5 * excess, y)
    return x, y
