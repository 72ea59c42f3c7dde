"""Baseline: a straight line to the goal; the shared controller does the final pose."""

from __future__ import annotations

import dataclasses

import numpy as np

from . import approach
from .base import ClearanceConfig, Planner, Request
from .path import PathBatch
from .polyline import finish


@dataclasses.dataclass(frozen=True)
class StraightConfig(ClearanceConfig):
    num_points: int = 16


class StraightPlanner(Planner):
    """Straight segment start -> approach end (no avoidance; clearance is only reported)."""

    name = "straight"
    Config = StraightConfig

    def _plan_arrays(self, req: Request) -> PathBatch:
        cfg = self.config
        prep = approach.prepare(req, cfg)
        t = np.linspace(0.0, 1.0, max(cfg.num_points, 2))[:, None]
        lines = [s[:2] + t * (e[:2] - s[:2]) for s, e in zip(req.starts, prep.ends, strict=True)]
        return finish(lines, req, prep, cfg, self.name)
