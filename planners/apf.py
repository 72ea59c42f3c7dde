"""Baseline: artificial potential field (Khatib), integrated into a path.

Attraction towards the goal (conical far away, quadratic within ``att_radius``) plus a
repulsion from each obstacle within ``influence`` of its surface. The path follows the
normalised force with step ``step`` (outside every influence zone the streamline is the
straight line to the goal, followed in one jump up to the next zone); it stops at the
goal or after ``max_steps``, or when it stalls in a local minimum (the method's known
failure: it then oscillates in place), then a straight segment closes to the goal and the
clearance check reports the result honestly. The polyline is resampled to ``num_points``
samples evenly spaced along it. All robots are integrated together (complex positions).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from . import approach
from .base import ClearanceConfig, Planner, Request
from .path import PathBatch
from .polyline import finish, resample

# Every STALL_WINDOW steps, a path that moved less than STALL_FRACTION of the distance
# it travelled is oscillating in a local minimum: it is closed there.
STALL_WINDOW = 16
STALL_FRACTION = 0.25


@dataclasses.dataclass(frozen=True)
class APFConfig(ClearanceConfig):
    k_att: float = 1.0
    att_radius: float = 0.1
    k_rep: float = 0.002
    influence: float = 0.15
    step: float = 0.03
    max_steps: int = 200
    num_points: int = 48


class APFPlanner(Planner):
    name = "apf"
    Config = APFConfig

    def _plan_arrays(self, req: Request) -> PathBatch:
        cfg = self.config
        prep = approach.prepare(req, cfg)
        starts, goals, obs = req.starts, prep.ends, req.obstacles
        B, k = starts.shape[0], obs.shape[1]
        h = cfg.step
        x = starts[:, 0] + 1j * starts[:, 1]
        g = goals[:, 0] + 1j * goals[:, 1]
        o = obs[..., 0] + 1j * obs[..., 1]  # (B, k)
        body = cfg.robot_radius + cfg.obstacle_radius
        reach = body + cfg.influence  # centre distance where the repulsion starts
        # k_rep (1/ρ - 1/influence) / ρ² = (c/ρ - c/influence) (c/ρ)² with c³ = k_rep
        c = cfg.k_rep ** (1.0 / 3.0)
        c_infl = c / cfg.influence
        k_att, att_radius = cfg.k_att, cfg.att_radius
        pts = np.empty((B, cfg.max_steps + 2), dtype=np.complex128)
        pts[:, 0] = x
        count = np.ones(B, dtype=np.intp)  # samples so far
        active = np.ones(B, dtype=bool)
        ref = x
        for i in range(cfg.max_steps):
            to_g = g - x
            dg = np.abs(to_g)
            active &= dg > h
            if i % STALL_WINDOW == 0 and i:
                active &= np.abs(x - ref) >= (STALL_FRACTION * STALL_WINDOW) * h
                ref = x
            if not np.count_nonzero(active):
                break
            force = to_g * (k_att / np.maximum(dg, att_radius))
            # Outside every influence zone the force is the attraction alone, whose
            # streamline is the straight line to the goal: jump to the nearest zone.
            free = dg - h
            if k:
                rel = x[:, None] - o
                d = np.abs(rel)
                inv = c / np.maximum(d - body, 1e-3)
                mag = np.maximum(inv - c_infl, 0.0)  # 0 outside the influence zone
                mag *= inv * inv
                mag /= np.maximum(d, 1e-9)
                force += np.vecdot(mag, rel)  # Σ_j mag_j rel_j
                np.minimum(free, np.minimum.reduce(d, 1) - reach, out=free)
            fn = np.abs(force)
            active &= fn >= 1e-12  # exact equilibrium: a local minimum
            np.maximum(free, h, out=free)
            x = x + force * np.divide(free, fn, out=np.zeros(B), where=active)
            pts[:, i + 1] = x
            count += active
        lines = resample(pts, count, goals, cfg.num_points)
        return finish(lines, req, prep, cfg, self.name)
