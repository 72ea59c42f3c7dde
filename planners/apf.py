"""Baseline: artificial potential field (Khatib), integrated into a path.

Attraction towards the goal (conical far away, quadratic within ``att_radius``) plus a
repulsion from each obstacle within ``influence`` of its surface. The path follows the
normalised force with step ``step``; it stops at the goal or after ``max_steps`` (a local
minimum, the method's known failure), then a straight segment closes to the goal and the
clearance check reports the result honestly.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from . import _validate
from .base import ClearanceConfig, Planner
from .path import Path, path_from_points


@dataclasses.dataclass(frozen=True)
class APFConfig(ClearanceConfig):
    k_att: float = 1.0
    att_radius: float = 0.1
    k_rep: float = 0.002
    influence: float = 0.15
    step: float = 0.01
    max_steps: int = 600


class APFPlanner(Planner):
    name = "apf"
    Config = APFConfig

    def plan(self, start, goal, obstacles=None) -> Path:
        cfg = self.config
        s, g = _validate.start_goal(start, goal)
        obs = _validate.obstacles(obstacles)
        x = np.array(s[:2])
        goal_xy = np.array(g[:2])
        body = cfg.robot_radius + cfg.obstacle_radius
        pts = [x.copy()]
        for _ in range(cfg.max_steps):
            to_g = goal_xy - x
            dg = float(np.hypot(*to_g))
            if dg <= cfg.step:
                break
            force = cfg.k_att * to_g / max(dg, cfg.att_radius)
            if obs.shape[0]:
                rel = x - obs
                d = np.hypot(rel[:, 0], rel[:, 1])
                rho = np.maximum(d - body, 1e-3)
                mag = np.where(
                    rho < cfg.influence, cfg.k_rep * (1 / rho - 1 / cfg.influence) / rho**2, 0.0
                )
                force = force + (mag / np.maximum(d, 1e-9)) @ rel
            fn = float(np.hypot(*force))
            if fn < 1e-12:
                break  # exact equilibrium: a local minimum
            x = x + cfg.step * force / fn
            pts.append(x.copy())
        pts.append(goal_xy)
        return path_from_points(np.array(pts), g, obs, cfg.clearance, self.name)
