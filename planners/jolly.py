"""Baseline: Jolly et al.'s cubic Bézier with polygon sides d1, d2 searched until clear.

P0 = robot, P1 = P0 + d1·(leaving direction), P2 = E - d2·(goal heading), P3 = E (the
goal, or the start of its run-in). Jolly et al. iterate d1 and d2 until the curve misses
the obstacles; here the candidate (d1, d2) grid is evaluated at once and the shortest
clear candidate wins (if none is clear, the one with the largest clearance).
"""

from __future__ import annotations

import dataclasses
from functools import cache, lru_cache

import numpy as np

from . import accel, approach
from . import clearance as rules
from .base import ClearanceConfig, Planner, Request
from .bezier import bernstein_like_derivatives
from .field import clamp
from .path import PathBatch
from .polyline import finish


@dataclasses.dataclass(frozen=True)
class JollyConfig(ClearanceConfig):
    """d1, d2 candidates are fractions of the start-goal distance (plus d_min in metres)."""

    d_min: float = 0.02
    num_fractions: int = 7
    max_fraction: float = 1.5
    num_points: int = 48


def choose(pts, length, obs, need, struck, goal, clearance: float, box) -> int:
    """Index of the shortest clear candidate curve (pts (C, m, 2), lengths (C,) m): one
    that keeps every obstacle's need (:func:`planners.clearance.required`) where the
    rules check it and does not enter the keep-out ``box``; with none clear, the one
    with the largest slack. The reference; ``jolly_kernel.choose`` is its compiled twin."""
    # candidates that would enter the keep-out box are never clear
    slack = np.zeros(len(pts))
    if box[0] != 0.0:
        slack[rules.entering_any(pts, box)] = -1.0
    if obs.shape[0]:
        d_obs = np.hypot(*(pts[:, :, None, :] - obs[None, None]).transpose(3, 0, 1, 2))
        mask = rules.checked(pts.reshape(-1, 2), goal, struck, clearance, obs)
        free = np.where(mask.reshape(d_obs.shape), d_obs - need, np.inf).min((1, 2))
        slack = np.minimum(slack, free)
    ok = slack >= 0.0
    return int(np.argmin(np.where(ok, length, np.inf))) if ok.any() else int(np.argmax(slack))


@cache
def _kernel():
    """The compiled module, imported on first use (it imports numba)."""
    from . import jolly_kernel

    return jolly_kernel


@lru_cache(maxsize=8)
def _cubic(m: int) -> np.ndarray:
    out = bernstein_like_derivatives(3, np.linspace(0.0, 1.0, m), 0.0)[0]
    out.setflags(write=False)
    return out


class JollyCubicPlanner(Planner):
    """The shortest clear candidate of the (d1, d2) grid, robot by robot."""

    name = "jolly_cubic"
    Config = JollyConfig

    def _plan_arrays(self, req: Request) -> PathBatch:
        cfg = self.config
        prep = approach.prepare(req, cfg)
        goals, ends, faces, fields = prep.goals, prep.ends, prep.faces, prep.fields
        m = cfg.num_points
        cub = _cubic(m)
        fr = np.linspace(0.1, cfg.max_fraction, cfg.num_fractions)
        curves, control = [], np.empty((len(req), 4, 2))
        for b in range(len(req)):
            x0, y0, th, _ = req.starts[b]
            limits, box = fields[b]
            e, gth = ends[b, :2], ends[b, 2]
            p0 = np.array([x0, y0])
            dist = float(np.hypot(*(e - p0)))
            d = np.minimum(cfg.d_min + fr * dist, 3.0 * dist)
            d1, d2 = np.repeat(d, d.size), np.tile(d, d.size)  # every (d1, d2) pair
            lead = faces[b] * np.array([np.cos(th), np.sin(th)])
            ctrl = np.empty((d1.size, 4, 2))
            ctrl[:, 0], ctrl[:, 3] = p0, e
            ctrl[:, 1] = clamp(p0 + d1[:, None] * lead, limits)
            ctrl[:, 2] = clamp(e - d2[:, None] * np.array([np.cos(gth), np.sin(gth)]), limits)
            pts = cub @ ctrl  # (C, m, 2)
            if dist == 0.0:
                pts[:] = p0
            length = np.hypot(*np.diff(pts, axis=1).transpose(2, 0, 1)).sum(1)
            obs = req.obstacles[b]
            need, struck = rules.required(p0, obs, cfg.clearance, prep.struck[b], cfg.margin)
            args = (obs, need, struck, goals[b], cfg.clearance, box)
            if accel.enabled():
                order = np.argsort(length, kind="stable")
                pick = int(_kernel().choose(pts, order, *args[:-1], *map(float, box)))
            else:
                pick = choose(pts, length, *args)
            curves.append(pts[pick])
            control[b] = ctrl[pick]
        return finish(curves, req, prep, cfg, self.name, control)
