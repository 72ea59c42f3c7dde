"""The region a robot's centre may use: the pitch inside its walls, corners cut (metres).

Planners keep their paths inside it. The region is convex (a rectangle with its corners
cut off), so a Bézier curve whose control points lie inside lies inside too (the Bernstein
and Bernstein-like bases are non-negative and sum to 1 for every λ in [-1, 1]); field
planners project their integrated points into it. Everything here is plain numpy: the
planners never import the simulator's pitch.

A field robot must also keep out of its own goal area (a second robot of a team in it is
a penalty kick): the *keep-out box* of the goal at ``side`` (±1) is the area grown by the
robot's half-diagonal, x·side beyond ``front``, |y| below ``half_width``. A field robot's
path is planned in one half-plane beside the box (one more straight line, so the region
stays convex): in front of it (x·side <= front) when its goal is in front, or when it
must first come out in front; beside it (y·sy >= half_width) when its goal lies beside
the box on the side sy and it can get there without passing the box's front. Every path
is checked against the box too.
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
    def limits(self) -> tuple[float, float, float, float, float, float]:
        """(x limit, y limit, |x| + |y| limit, a, b, c) of the allowed centres: |x|, |y|
        and |x| + |y| below their limits and a·x + b·y <= c (a, b = 0: no half-plane, see
        :func:`with_plane`)."""
        if not self.bounded:
            return math.inf, math.inf, math.inf, 0.0, 0.0, math.inf
        hl, hw = self.half_length, self.half_width
        xl, yl = max(hl - self.margin, 0.0), max(hw - self.margin, 0.0)
        cut = hl + hw - self.corner - self.margin * SQRT2 if self.corner > 0 else math.inf
        return xl, yl, max(cut, 0.0), 0.0, 0.0, math.inf


def with_plane(limits, a: float, b: float, c: float):
    """limits that also keep a·x + b·y <= c ((a, b) a unit axis: one side of a line
    parallel to a wall)."""
    return limits[0], limits[1], limits[2], float(a), float(b), float(c)


def clamp(xy: np.ndarray, limits: tuple[float, float, float]) -> np.ndarray:
    """Points (..., 2) moved to the nearest allowed point (inside points unchanged).

    The half-plane first, then the rectangle, then along the corner cut's normal (the
    nearest point whenever the cut is the only line violated, which is the case here).
    """
    xl, yl, cut, a, b, c = limits
    out = np.array(xy, dtype=np.float64)
    if a != 0.0 or b != 0.0:
        excess = np.maximum(a * out[..., 0] + b * out[..., 1] - c, 0.0)
        out[..., 0] -= a * excess
        out[..., 1] -= b * excess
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
    xl, yl, cut, a, b, c = limits
    excess = a * x + b * y - c
    if excess > 0.0:
        x, y = x - a * excess, y - b * excess
    if xl == math.inf:
        return x, y
    x, y = min(max(x, -xl), xl), min(max(y, -yl), yl)
    excess = abs(x) + abs(y) - cut
    if excess > 0.0:
        x -= math.copysign(0.5 * excess, x)
        y -= math.copysign(0.5 * excess, y)
    return x, y


def keep_out_box(cfg, side: int) -> tuple[float, float, float]:
    """(side, front, half width) of the keep-out box of the goal area at ``side`` for a
    planner config (side 0, or no goal area configured: none)."""
    if side == 0 or cfg.field_goal_area_depth <= 0.0 or not cfg.field.bounded:
        return 0.0, math.inf, 0.0
    front = cfg.field_half_length - cfg.field_goal_area_depth - cfg.keep_out_margin
    return float(side), front, cfg.field_goal_area_half_width + cfg.keep_out_margin


def in_box(x: float, y: float, box) -> bool:
    side, front, half = box
    return side != 0.0 and side * x > front and abs(y) < half


def leave_box(x: float, y: float, box) -> tuple[float, float]:
    """The nearest point on the box's edge to a point inside it (else the point)."""
    if not in_box(x, y, box):
        return x, y
    side, front, half = box
    ahead = side * x - front  # how far past the front line
    beside = half - abs(y)  # how far inside the side lines
    if ahead <= beside:
        return side * front, y
    return x, math.copysign(half, y) if y != 0.0 else half
