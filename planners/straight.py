"""Baseline: a straight line to the goal; the shared controller does the final pose."""

from __future__ import annotations

import dataclasses

import numpy as np

from .base import ClearanceConfig, Planner
from .path import PathBatch


@dataclasses.dataclass(frozen=True)
class StraightConfig(ClearanceConfig):
    num_points: int = 16


class StraightPlanner(Planner):
    """Straight segment start -> goal (no avoidance; clearance is only reported)."""

    name = "straight"
    Config = StraightConfig

    def _plan_arrays(self, s: np.ndarray, g: np.ndarray, obs: np.ndarray) -> PathBatch:
        """Built directly: s = t·length, κ = 0, one heading, clearance to the one segment."""
        B = s.shape[0]
        m = max(self.config.num_points, 2)
        t = np.linspace(0.0, 1.0, m)
        a = s[:, 0] + 1j * s[:, 1]
        e = (g[:, 0] + 1j * g[:, 1]) - a  # (B,) the segment
        z = np.empty((B, m), dtype=np.complex128)
        np.multiply.outer(e, t, out=z)
        z += a[:, None]
        z[:, -1] = g[:, 0] + 1j * g[:, 1]  # exactly the goal
        length = np.abs(e)
        heading = np.arctan2(e.imag, e.real)
        zero = length == 0.0
        if zero.any():
            heading[zero] = g[zero, 2]
        k = obs.shape[1]
        if k:
            r = (obs[..., 0] + 1j * obs[..., 1]) - a[:, None]  # (B, k)
            dd = length * length
            inv = np.divide(1.0, dd, out=np.zeros(B), where=dd > 0)
            u = (r * e.conj()[:, None]).real * inv[:, None]
            np.clip(u, 0.0, 1.0, out=u)
            dmin = np.abs(r - u * e[:, None]).min(1)
        else:
            dmin = np.full(B, np.inf)
        cfg = self.config
        return PathBatch(
            points=z.view(np.float64).reshape(B, m, 2),
            s=length[:, None] * t,
            curvature=np.zeros((B, m)),
            heading=np.repeat(heading[:, None], m, axis=1),
            goal=g.copy(),
            clear=dmin >= cfg.clearance,
            repaired=np.zeros(B, dtype=bool),
            min_clearance=dmin,
            clearance=cfg.clearance,
            lam=None,
            planner=self.name,
        )
