"""Is a path clear, and where is it first blocked? One set of rules for every planner.

A path (a polyline of samples) must keep ``clearance`` R = robot radius + obstacle radius
+ margin from every obstacle centre, with three refinements a robot needs:

- an obstacle the robot already touches (closer than R to the start) may not come closer
  than it is now, less ``NEAR_SLACK``, nor (when their bounding circles are still apart)
  closer than the circles' touching distance R - margin: the path must lead away from it,
  not through it, and replanning frame after frame cannot creep it into contact;
- the ball the robot plays (given apart from the robots, and centred within
  ``strike_radius`` of the goal), and what the caller says contests it, are not checked
  where the path is within R of the goal and not ahead of them (along the goal's
  heading): touching them there is the point, but a path that reaches the goal round the
  ball's far side must go round it, not through it (it struck the ball backwards: 30 of
  the 59 strikes off by more than 30° in 600 open strike scenes for bezier; with this
  rule 53 such strikes, 45 instead of 50 for bezier_like, a few more stalls);
- samples are checked with the polyline allowance h²/4 (h the longest segment): if every
  sample is at least sqrt(r² + h²/4) from an obstacle, every point of the polyline is at
  least r from it;
- a field robot's path may not enter its own goal area's keep-out box (see
  :mod:`planners.field`) once it is outside it (a robot inside leaves it first).

``clear``: no sample breaks a rule; ``tight_s``: the arc length (m) of the first sample
that does (inf when clear); ``blocked_s``: the arc length of the first sample that breaks
the rules with the margin taken off (robot radius + obstacle radius: the
bounding circles would overlap, so the robots may touch there; inf when none does): a
path that is not clear but not blocked squeezes past within the margin, one that is
blocked must not be driven beyond that point; ``min_clearance``: the smallest distance of
the polyline to an obstacle where the rules apply (a lower bound), when it is below
``FAR`` clearances (inf otherwise: an obstacle that far is no concern, and the compiled
kernel need not look at it).
Plain numpy, one robot at a time; the compiled Bézier kernel repeats these rules.
"""

from __future__ import annotations

import math

import numpy as np

# A robot touching an obstacle may not come closer to it than it is now, less this (m) ...
NEAR_SLACK = 0.005
# ... and, creeping (the path is tight there), less this before it counts as blocked.
NEAR_SLACK_BLOCKED = 0.02
# Distances of this many clearances and more are not reported.
FAR = 2.0


def required(
    start: np.ndarray,
    obstacles: np.ndarray,
    clearance: float,
    struck: np.ndarray | None = None,
    margin: float = 0.0,
) -> tuple[np.ndarray, np.ndarray]:
    """Per obstacle: the distance a path must keep (k,), and (k,) whether the robot may
    touch it at its goal (``struck``, see :func:`planners.approach.touchable`; None:
    none)."""
    d0 = np.hypot(obstacles[:, 0] - start[0], obstacles[:, 1] - start[1])
    floor = np.where(d0 >= clearance - margin, clearance - margin, 0.0)
    need = np.where(d0 < clearance, np.maximum(d0 - NEAR_SLACK, floor), clearance)
    if struck is None:
        struck = np.zeros(obstacles.shape[0], dtype=bool)
    return need, struck


def checked(
    points: np.ndarray,
    goal: np.ndarray,
    struck: np.ndarray,
    clearance: float,
    obstacles: np.ndarray | None = None,
):
    """(m, k) mask of the (sample, obstacle) pairs the rules apply to. With the goal's
    heading (goal [x, y, θ]) and the obstacles, a sample ahead of a struck obstacle's
    centre along that heading is checked against it even near the goal (see the module
    docstring)."""
    near_goal = np.hypot(points[:, 0] - goal[0], points[:, 1] - goal[1]) < clearance
    exempt = near_goal[:, None] & struck[None, :]
    if obstacles is not None and goal.shape[0] > 2:
        c, s = math.cos(goal[2]), math.sin(goal[2])
        ahead = (points[:, None, 0] - obstacles[None, :, 0]) * c + (
            points[:, None, 1] - obstacles[None, :, 1]
        ) * s
        exempt &= ahead <= 0.0
    return ~exempt


def report(
    points: np.ndarray,
    s: np.ndarray,
    obstacles: np.ndarray,
    need: np.ndarray,
    struck: np.ndarray,
    goal: np.ndarray,
    clearance: float,
    margin: float,
    box=(0.0, math.inf, 0.0),
) -> tuple[bool, float, float, float]:
    """(clear, min_clearance m, tight_s m, blocked_s m) of one polyline (m, 2) with arc
    lengths s, which must also keep out of the keep-out ``box`` (side, front, half width)."""
    m = points.shape[0]
    into = entering(points, box)  # entering the box is tight and blocked at once
    if obstacles.shape[0] == 0:
        if into < m:
            return False, math.inf, float(s[into]), float(s[into])
        return True, math.inf, math.inf, math.inf
    h = np.hypot(*np.diff(points, axis=0).T)
    allow = 0.25 * float(h.max()) ** 2 if h.size else 0.0
    d2 = ((points[:, None, :] - obstacles[None, :, :]) ** 2).sum(-1)  # (m, k)
    mask = checked(points, goal, struck, clearance, obstacles)
    low = np.where(mask, d2, np.inf).min() - allow
    dmin = math.sqrt(max(low, 0.0)) if math.isfinite(low) else math.inf
    if dmin >= FAR * clearance:
        dmin = math.inf
    tight = np.flatnonzero(((d2 < need[None, :] ** 2 + allow) & mask).any(1))
    first_tight = min(int(tight[0]) if tight.size else m, into)
    if first_tight == m:
        return True, dmin, math.inf, math.inf
    # the bounding circles' touching distance, or less than the robot stands now
    apart = clearance - margin
    touch = np.where(
        need >= apart, apart, np.maximum(need - (NEAR_SLACK_BLOCKED - NEAR_SLACK), 0.0)
    )
    rows = np.flatnonzero(((d2 < touch[None, :] ** 2 + allow) & mask).any(1))
    first_blocked = min(int(rows[0]) if rows.size else m, into)
    blocked = float(s[first_blocked]) if first_blocked < m else math.inf
    return False, dmin, float(s[first_tight]), blocked


def entering(points: np.ndarray, box) -> int:
    """Index of the first sample inside the keep-out box after one outside it (the
    number of samples when there is none)."""
    side, front, half = box
    m = points.shape[0]
    if side == 0.0:
        return m
    inside = (side * points[:, 0] > front) & (np.abs(points[:, 1]) < half)
    out = np.flatnonzero(~inside)
    if out.size == 0:
        return m  # it never leaves: it is leaving (the team takes it out)
    later = np.flatnonzero(inside[out[0] :])
    return int(out[0] + later[0]) if later.size else m


def entering_any(paths: np.ndarray, box) -> np.ndarray:
    """(C,) which of C polylines (C, m, 2) enter the keep-out box (see :func:`entering`)."""
    side, front, half = box
    if side == 0.0:
        return np.zeros(paths.shape[0], dtype=bool)
    inside = (side * paths[..., 0] > front) & (np.abs(paths[..., 1]) < half)
    left = np.logical_or.accumulate(~inside, axis=1)  # has been outside by then
    return (inside & left).any(1)
