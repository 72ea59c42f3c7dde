"""Baseline: a straight line to the goal; the shared controller does the final pose."""

from __future__ import annotations

import dataclasses

import numpy as np

from . import _validate
from .base import ClearanceConfig, Planner
from .path import Path, PathBatch, path_from_points, paths_from_points_batch


@dataclasses.dataclass(frozen=True)
class StraightConfig(ClearanceConfig):
    num_points: int = 16


class StraightPlanner(Planner):
    """Straight segment start -> goal (no avoidance; clearance is only reported)."""

    name = "straight"
    Config = StraightConfig

    def plan(self, start, goal, obstacles=None) -> Path:
        s, g = _validate.start_goal(start, goal)
        obs = _validate.obstacles(obstacles)
        t = np.linspace(0.0, 1.0, max(self.config.num_points, 2))[:, None]
        pts = (1 - t) * np.array(s[:2]) + t * np.array(g[:2])
        return path_from_points(pts, g, obs, self.config.clearance, self.name)

    def plan_batch(self, starts, goals, obstacles=None) -> PathBatch:
        """All B segments in one vectorised pass (the same arithmetic as plan)."""
        s, g = _validate.batch_arrays(starts, goals)
        obs = _validate.obstacles(obstacles, batch=s.shape[0])
        t = np.linspace(0.0, 1.0, max(self.config.num_points, 2))[None, :, None]
        pts = (1 - t) * s[:, None, :2] + t * g[:, None, :2]
        return paths_from_points_batch(pts, None, g, obs, self.config.clearance, self.name)
