"""Baseline: Jolly et al.'s cubic Bézier with polygon sides d1, d2 searched until clear.

P0 = robot, P1 = P0 + d1·(leaving direction), P2 = goal - d2·(goal heading), P3 = goal.
Jolly et al. iterate d1 and d2 until the curve misses the obstacles; here the candidate
(d1, d2) grid is evaluated in one batch and the shortest clear candidate wins (if none is
clear, the one with the largest clearance, reported as not clear).
"""

from __future__ import annotations

import dataclasses
from functools import lru_cache

import numpy as np

from . import _validate
from .base import ClearanceConfig, Planner
from .bezier import bernstein_like_derivatives, signed_curvature
from .geometry import cumulative_length, segment_distances
from .path import Path


@dataclasses.dataclass(frozen=True)
class JollyConfig(ClearanceConfig):
    """d1, d2 candidates are fractions of the start-goal distance (plus d_min in metres)."""

    d_min: float = 0.02
    num_fractions: int = 7
    max_fraction: float = 1.5
    num_points: int = 48
    allow_reverse: bool = True


@lru_cache(maxsize=8)
def _cubic(m: int) -> np.ndarray:
    t = np.linspace(0.0, 1.0, m)
    out = np.vstack(bernstein_like_derivatives(3, t, 0.0))
    out.setflags(write=False)
    return out


class JollyCubicPlanner(Planner):
    name = "jolly_cubic"
    Config = JollyConfig

    def plan(self, start, goal, obstacles=None) -> Path:
        cfg = self.config
        s, g = _validate.start_goal(start, goal)
        obs = _validate.obstacles(obstacles)
        p0, p3 = np.array(s[:2]), np.array(g[:2])
        chord = p3 - p0
        dist = float(np.hypot(*chord))
        hd = np.array([np.cos(s[2]), np.sin(s[2])])
        sgn = -1.0 if s[3] < 0 else 1.0
        if cfg.allow_reverse and abs(s[3]) < 0.05 and hd @ chord < 0:
            sgn = -1.0
        gh = np.array([np.cos(g[2]), np.sin(g[2])])
        fr = np.linspace(0.1, cfg.max_fraction, cfg.num_fractions)
        d = np.minimum(cfg.d_min + fr * dist, 3.0 * dist)
        d1, d2 = (a.ravel() for a in np.meshgrid(d, d, indexing="ij"))
        C = d1.shape[0]
        ctrl = np.empty((C, 4, 2))
        ctrl[:, 0] = p0
        ctrl[:, 1] = p0 + (sgn * d1)[:, None] * hd
        ctrl[:, 2] = p3 - d2[:, None] * gh
        ctrl[:, 3] = p3
        m = cfg.num_points
        out = _cubic(m) @ ctrl
        if dist == 0.0:  # exactly zero length
            out[:] = 0.0
            out[:, :m] = p0
        pts = out[:, :m]
        length = cumulative_length(pts)[:, -1]
        if obs.shape[0]:
            dmin = segment_distances(pts, np.broadcast_to(obs, (C, *obs.shape)))[0].min(1)
        else:
            dmin = np.full(C, np.inf)
        ok = dmin >= cfg.clearance
        best = int(np.argmin(np.where(ok, length, np.inf))) if ok.any() else int(np.argmax(dmin))
        d1v, d2v = out[best, m : 2 * m], out[best, 2 * m :]
        tan = np.where((np.abs(d1v) < 1e-12).all(-1, keepdims=True), d2v, d1v)
        heading = np.arctan2(tan[:, 1], tan[:, 0])
        if dist == 0.0:
            heading[:] = g[2]
        return Path(
            points=pts[best],
            s=cumulative_length(pts[best]),
            curvature=signed_curvature(d1v, d2v),
            heading=heading,
            goal=np.array(g),
            clear=bool(ok[best]),
            repaired=best != 0 and obs.shape[0] > 0 and not ok[0],
            min_clearance=float(dmin[best]),
            clearance=cfg.clearance,
            control_points=ctrl[best],
            lam=0.0,
            planner=self.name,
        )
