"""Baseline: univector field navigation (Lim et al.; used by IEEE VSS teams).

Move-to-goal field: two hyperbolic spirals (radius ``de``, smoothing ``kr``) around
centres at ±de beside the goal, so every streamline arrives at the goal along its
heading; avoid-obstacle field: radial, blended in with a Gaussian of width ``delta``
outside ``d_min`` (pure repulsion inside). The unit field is integrated into a path
with step ``step``. Default de, kr and delta are Lim et al.'s evolved values in metres;
d_min is our clearance so that the path keeps it.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from . import _validate
from .base import ClearanceConfig, Planner
from .path import Path, path_from_points


@dataclasses.dataclass(frozen=True)
class UnivectorConfig(ClearanceConfig):
    de: float = 0.0537
    kr: float = 0.0415
    delta: float = 0.0457
    d_min: float = 0.13
    step: float = 0.01
    max_steps: int = 800


def _spiral(px: float, py: float, cw: bool, de: float, kr: float) -> float:
    theta = math.atan2(py, px)
    rho = math.hypot(px, py)
    turn = 0.5 * math.pi * (2.0 - (de + kr) / (rho + kr) if rho > de else math.sqrt(rho / de))
    return theta - turn if cw else theta + turn


def move_to_goal_angle(px: float, py: float, de: float, kr: float) -> float:
    """Field direction (rad, goal frame: goal at origin, heading +x) at (px, py)."""
    if py >= de:
        return _spiral(px, py - de, False, de, kr)
    if py < -de:
        return _spiral(px, py + de, True, de, kr)
    a_ccw = _spiral(px, py - de, False, de, kr)
    a_cw = _spiral(px, py + de, True, de, kr)
    w_ccw, w_cw = (py + de) / (2 * de), (de - py) / (2 * de)
    return math.atan2(
        w_ccw * math.sin(a_ccw) + w_cw * math.sin(a_cw),
        w_ccw * math.cos(a_ccw) + w_cw * math.cos(a_cw),
    )


class UnivectorPlanner(Planner):
    name = "univector"
    Config = UnivectorConfig

    def field(self, x: float, y: float, goal, obs: np.ndarray) -> float:
        """Field direction (rad, world frame) at (x, y)."""
        cfg = self.config
        gx, gy, gth = goal
        c, s = math.cos(gth), math.sin(gth)
        dx, dy = x - gx, y - gy
        phi = move_to_goal_angle(c * dx + s * dy, -s * dx + c * dy, cfg.de, cfg.kr) + gth
        if obs.shape[0]:
            rel = np.array([x, y]) - obs
            d = np.hypot(rel[:, 0], rel[:, 1])
            j = int(d.argmin())
            r = float(d[j])
            phi_auf = math.atan2(rel[j, 1], rel[j, 0])
            if r <= cfg.d_min:
                return phi_auf
            gw = math.exp(-((r - cfg.d_min) ** 2) / (2 * cfg.delta**2))
            return math.atan2(
                gw * math.sin(phi_auf) + (1 - gw) * math.sin(phi),
                gw * math.cos(phi_auf) + (1 - gw) * math.cos(phi),
            )
        return phi

    def plan(self, start, goal, obstacles=None) -> Path:
        cfg = self.config
        s, g = _validate.start_goal(start, goal)
        obs = _validate.obstacles(obstacles)
        x, y = s[0], s[1]
        pts = [(x, y)]
        for _ in range(cfg.max_steps):
            if math.hypot(g[0] - x, g[1] - y) <= cfg.step:
                break
            phi = self.field(x, y, g, obs)
            x, y = x + cfg.step * math.cos(phi), y + cfg.step * math.sin(phi)
            pts.append((x, y))
        pts.append((g[0], g[1]))
        return path_from_points(np.array(pts), g, obs, cfg.clearance, self.name)
