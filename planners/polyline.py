"""Turn approach polylines into finished paths: run-in, field, geometry and clearance.

The field planners (straight, Jolly's cubic, APF, univector) produce a polyline from the
robot to the approach end E; this appends the straight run-in to the goal, keeps every
sample after the start on the field, computes arc length, heading and curvature, and
judges the result by the shared clearance rules, robot by robot. With numba
(:func:`planners.accel.enabled`) each robot's row is one compiled call
(``polyline_kernel.row``: the same numbers to the last bit; the headings stay here).
"""

from __future__ import annotations

import math
from functools import cache

import numpy as np

from . import accel
from . import clearance as rules
from .base import Request
from .field import clamp
from .geometry import cumulative_length, discrete_curvature
from .path import PathBatch, empty_batch


def run_in_points(ex: float, ey: float, goal: np.ndarray, length: float, count: int):
    """(count, 2) samples of the run-in from E (excluded) to the goal (included); none
    when the run-in is empty."""
    if length <= 0.0:
        return np.zeros((0, 2))
    t = np.arange(1, count + 1) / count
    return np.column_stack([ex + t * (goal[0] - ex), ey + t * (goal[1] - ey)])


def _tangents(points: np.ndarray, fallback: float) -> np.ndarray:
    """Direction of travel at each sample (rad): central differences inside, one-sided at
    the ends; ``fallback`` where the polyline has no length."""
    m = points.shape[0]
    if m < 2:
        return np.full(m, fallback)
    d = np.empty_like(points)
    d[1:-1] = points[2:] - points[:-2]
    d[0], d[-1] = points[1] - points[0], points[-1] - points[-2]
    out = np.arctan2(d[:, 1], d[:, 0])
    still = np.hypot(d[:, 0], d[:, 1]) < 1e-12
    out[still] = fallback
    return out


def _headings(pts: np.ndarray, goal: np.ndarray, end: np.ndarray, n_run: int) -> np.ndarray:
    """Headings (rad) of a finished polyline: its tangents, the run-in's own direction
    along the run-in and at E."""
    heading = _tangents(pts, float(goal[2]))
    if n_run:
        heading[-n_run - 1 :] = math.atan2(goal[1] - end[1], goal[0] - end[0])
    return heading


@cache
def _kernel():
    """The compiled module, imported on first use (it imports numba)."""
    from . import polyline_kernel

    return polyline_kernel


def _row_compiled(kernel, approach, b: int, req: Request, prep, cfg):
    """One robot's row of :func:`finish` by ``polyline_kernel.row`` (the same numbers)."""
    goals, ends, lengths, faces, direct, fields, touched = prep
    limits, box = fields[b]
    obs = req.obstacles[b]
    struck = touched[b] if touched[b] is not None else np.zeros(obs.shape[0], dtype=bool)
    pts, s, kap, n_run, clear, dmin, tight, blocked = kernel.row(
        np.asarray(approach, dtype=np.float64),
        bool(direct[b]),
        float(req.starts[b, 0]),
        float(req.starts[b, 1]),
        ends[b],
        goals[b],
        float(lengths[b]),
        int(cfg.run_in_points),
        np.asarray(limits, dtype=np.float64),
        np.asarray(box, dtype=np.float64),
        obs,
        np.asarray(struck, dtype=np.bool_),
        float(cfg.clearance),
        float(cfg.margin),
        2.0,
    )
    heading = _headings(pts, goals[b], ends[b], n_run)
    run_at = 0.0 if direct[b] else (float(s[-n_run - 1]) if n_run else math.inf)
    return pts, s, kap, heading, (bool(clear), float(dmin), float(tight), float(blocked)), run_at


def finish(
    approach: list[np.ndarray],
    req: Request,
    prep,
    cfg,
    planner: str,
    control: np.ndarray | None = None,
) -> PathBatch:
    """A PathBatch from per-robot approach polylines (m_b, 2) ending at their approach
    ends, then the run-in to the goals kept on the field (``prep``: what
    :func:`planners.approach.prepare` decided); a ``direct`` robot (in its run-in's funnel)
    approaches E in a straight segment instead. ``control`` (B, n+1, 2): the approach
    curves' control points, for Bézier-family planners."""
    goals, ends, lengths, faces, direct, fields, touched = prep
    B = len(req)
    R = cfg.clearance
    rows = []
    compiled = _kernel() if accel.enabled() else None
    for b in range(B):
        if compiled is not None:
            rows.append(_row_compiled(compiled, approach[b], b, req, prep, cfg))
            continue
        pts = np.asarray(approach[b], dtype=np.float64)
        if direct[b]:
            pts = np.array([req.starts[b, :2], ends[b, :2]])
        keep = np.ones(pts.shape[0], dtype=bool)
        keep[1:] = np.hypot(*np.diff(pts, axis=0).T) > 1e-12  # repeated samples add nothing
        pts = pts[keep]
        goal = goals[b]
        run = run_in_points(ends[b, 0], ends[b, 1], goal, lengths[b], cfg.run_in_points)
        pts = np.vstack([pts, run])
        if pts.shape[0] == 1:
            pts = np.vstack([pts, pts])
        limits, box = fields[b]
        pts[1:] = clamp(pts[1:], limits)  # the robot may stand nearer a wall than the margin
        n_run = run.shape[0]
        heading = _headings(pts, goal, ends[b], n_run)
        kap = discrete_curvature(pts)
        if n_run:
            kap[-n_run:] = 0.0
        s = cumulative_length(pts)
        need, struck = rules.required(
            req.starts[b, :2], req.obstacles[b], R, touched[b], cfg.margin
        )
        report = rules.report(pts, s, req.obstacles[b], need, struck, goal, R, cfg.margin, box)
        run_at = float(s[-n_run - 1]) if n_run else math.inf
        if direct[b]:
            run_at = 0.0
        rows.append((pts, s, kap, heading, report, run_at))
    M = max(r[0].shape[0] for r in rows)
    extra = {}
    if control is not None:
        extra = dict(control_points=control, order=np.full(B, control.shape[1] - 1))
    out = empty_batch(
        B, M, goal=np.array(goals, dtype=np.float64), face=np.asarray(faces, dtype=np.intp), **extra
    )
    for b, (pts, s, kap, heading, (clear, dmin, tight, blocked), run_at) in enumerate(rows):
        out["run_in_s"][b] = run_at
        m = pts.shape[0]
        out["points"][b, :m], out["points"][b, m:] = pts, pts[-1]
        out["s"][b, :m], out["s"][b, m:] = s, s[-1]
        out["curvature"][b, :m] = kap
        out["heading"][b, :m], out["heading"][b, m:] = heading, heading[-1]
        out["count"][b] = m
        out["clear"][b], out["min_clearance"][b] = clear, dmin
        out["tight_s"][b], out["blocked_s"][b] = tight, blocked
    return PathBatch(**out, clearance=R, lam=None, planner=planner)


def resample(pts: np.ndarray, count: np.ndarray, ends: np.ndarray, num_points: int):
    """Integrated polylines (field planners) closed to their ends and resampled.

    pts (B, N) complex holds each row's samples up to count[b]; a straight segment closes
    each row to its end E, and the polyline is resampled to num_points samples evenly
    spaced along its length; one (num_points, 2) array per robot.
    """
    out = []
    t = np.linspace(0.0, 1.0, num_points)
    for b in range(pts.shape[0]):
        e = ends[b, 0] + 1j * ends[b, 1]
        raw = np.append(pts[b, : count[b]], e)
        s = np.concatenate([[0.0], np.cumsum(np.abs(np.diff(raw)))])
        z = np.interp(t * s[-1], s, raw) if s[-1] > 0 else np.full(num_points, raw[0])
        z[-1] = e
        out.append(np.column_stack([z.real, z.imag]))
    return out
