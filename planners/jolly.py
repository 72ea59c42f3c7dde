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

from .base import ClearanceConfig, Planner
from .bezier import bernstein_like_derivatives, signed_curvature
from .geometry import cumulative_length, segment_distances_xy
from .path import PathBatch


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


def _min_dist(pts: np.ndarray, ox: np.ndarray, oy: np.ndarray) -> np.ndarray:
    """Smallest obstacle distance of each polyline: pts (R, m, 2), ox/oy (R, k) -> (R,)."""
    d = segment_distances_xy(
        np.ascontiguousarray(pts[..., 0]), np.ascontiguousarray(pts[..., 1]), ox, oy
    )[0]
    return d[np.arange(d.shape[0]), d.argmin(1)]


class JollyCubicPlanner(Planner):
    """Batched over robots; clearance is checked lazily, shortest candidates first.

    The pick is the same as checking every candidate: the shortest clear one (lowest index
    among equal lengths), else the one with the largest clearance.
    """

    name = "jolly_cubic"
    Config = JollyConfig
    chunk: int = 8  # candidates per robot checked in the first pass

    def _plan_arrays(self, starts: np.ndarray, goals: np.ndarray, obs: np.ndarray) -> PathBatch:
        cfg = self.config
        B = starts.shape[0]
        rows = np.arange(B)
        p0, p3 = starts[:, :2], goals[:, :2]
        chx, chy = p3[:, 0] - p0[:, 0], p3[:, 1] - p0[:, 1]
        dist = np.hypot(chx, chy)
        th, v = starts[:, 2], starts[:, 3]
        hx, hy = np.cos(th), np.sin(th)
        sgn = np.where(v < 0, -1.0, 1.0)
        if cfg.allow_reverse:
            sgn = np.where((np.abs(v) < 0.05) & (hx * chx + hy * chy < 0), -1.0, sgn)
        gx, gy = np.cos(goals[:, 2]), np.sin(goals[:, 2])
        fr = np.linspace(0.1, cfg.max_fraction, cfg.num_fractions)
        d = np.minimum(cfg.d_min + fr * dist[:, None], 3.0 * dist[:, None])  # (B, F)
        F = d.shape[1]
        C = F * F
        d1 = np.repeat(d, F, axis=1)  # candidate i*F + j: (d[i], d[j])
        d2 = np.tile(d, (1, F))
        ctrl = np.empty((B, C, 4, 2))
        ctrl[:, :, 0] = p0[:, None]
        sd1 = sgn[:, None] * d1
        ctrl[:, :, 1, 0] = p0[:, :1] + sd1 * hx[:, None]
        ctrl[:, :, 1, 1] = p0[:, 1:] + sd1 * hy[:, None]
        ctrl[:, :, 2, 0] = p3[:, :1] - d2 * gx[:, None]
        ctrl[:, :, 2, 1] = p3[:, 1:] - d2 * gy[:, None]
        ctrl[:, :, 3] = p3[:, None]
        m = cfg.num_points
        cub = _cubic(m)
        pts = cub[:m] @ ctrl  # (B, C, m, 2)
        zl = dist == 0.0
        if zl.any():  # exactly zero length
            pts[zl] = p0[zl][:, None, None, :]
        px, py = pts[..., 0], pts[..., 1]
        seg = np.hypot(px[..., 1:] - px[..., :-1], py[..., 1:] - py[..., :-1])
        length = np.cumsum(seg, axis=-1)[..., -1]  # (B, C), as cumulative_length
        k = obs.shape[1]
        best = np.empty(B, dtype=np.intp)
        ok0 = np.ones(B, dtype=bool)
        if k == 0:
            best[:] = np.argmin(length, axis=1)
            dbest = np.full(B, np.inf)
            okb = np.ones(B, dtype=bool)
        else:
            ox, oy = np.ascontiguousarray(obs[..., 0]), np.ascontiguousarray(obs[..., 1])
            # Shortest candidates first (stable: the lowest index among equal lengths).
            srt = np.argsort(length, axis=1, kind="stable")
            L = min(self.chunk, C)
            cand = np.concatenate([np.zeros((B, 1), np.intp), srt[:, :L]], axis=1)
            dm = _min_dist(
                pts[rows[:, None], cand].reshape(-1, m, 2),
                np.repeat(ox, L + 1, axis=0),
                np.repeat(oy, L + 1, axis=0),
            ).reshape(B, L + 1)
            ok = dm >= cfg.clearance
            ok0 = ok[:, 0]
            hit = ok[:, 1:]
            found = hit.any(1)
            first = hit.argmax(1)
            best[:] = cand[rows, 1 + first]
            dbest = dm[rows, 1 + first]
            okb = found.copy()
            left = np.flatnonzero(~found)
            if left.size:  # check all their candidates, as the unbatched search does
                R = left.size
                dall = _min_dist(
                    pts[left].reshape(-1, m, 2),
                    np.repeat(ox[left], C, axis=0),
                    np.repeat(oy[left], C, axis=0),
                ).reshape(R, C)
                okall = dall >= cfg.clearance
                anyok = okall.any(1)
                pick = np.where(
                    anyok,
                    np.argmin(np.where(okall, length[left], np.inf), axis=1),
                    np.argmax(dall, axis=1),
                )
                best[left] = pick
                dbest[left] = dall[np.arange(R), pick]
                okb[left] = okall[np.arange(R), pick]
        cb = ctrl[rows, best]  # (B, 4, 2)
        out = cub @ cb  # (B, 3m, 2)
        if zl.any():
            out[zl] = 0.0
            out[zl, :m] = p0[zl][:, None, :]
        bp = out[:, :m]
        d1v, d2v = out[:, m : 2 * m], out[:, 2 * m :]
        still = (np.abs(d1v) < 1e-12).all(-1, keepdims=True)
        tan = np.where(still, d2v, d1v)
        heading = np.arctan2(tan[..., 1], tan[..., 0])
        if zl.any():
            heading[zl] = goals[zl, 2:3]
        return PathBatch(
            points=bp,
            s=cumulative_length(bp),
            curvature=signed_curvature(d1v, d2v),
            heading=heading,
            goal=goals,
            clear=okb,
            repaired=(best != 0) & (k > 0) & ~ok0,
            min_clearance=dbest,
            control_points=cb,
            order=np.full(B, 3),
            clearance=cfg.clearance,
            lam=0.0,
            planner=self.name,
        )
