"""What every trial measures of the robot under test, frame by frame, read-only.

The robot is world index 0 (blue 0); every other robot is an obstacle. Distances in m,
times in s, impulses in N·s, curvature in 1/m.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from mirosot_sim.physics.contacts import BALL, Contacts, EpisodeCounter

CURVATURE_STEP = 0.02  # m: the driven path is resampled this finely before its curvature


@dataclass(frozen=True)
class TrialMetrics:
    """The metrics of one trial that every suite shares (see :class:`Tracker`)."""

    distance_m: float
    contacts: int
    contact_impulse: float
    min_clearance_m: float
    max_curvature: float
    plan_us_mean: float
    plan_us_p95: float
    replans: int


def max_curvature(points: np.ndarray, step: float = CURVATURE_STEP) -> float:
    """Largest turn per metre (1/m) of a polyline resampled every ``step`` m: the change of
    direction between consecutive resampled segments over ``step``. Resampling keeps the
    wheels' millimetre jitter out; a turn on the spot between two straight runs is a cusp
    and shows as up to π / ``step``."""
    if len(points) < 2:
        return 0.0
    seg = np.hypot(*np.diff(points, axis=0).T)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    if s[-1] < 2 * step:
        return 0.0
    grid = np.arange(0.0, s[-1], step)
    xs, ys = np.interp(grid, s, points[:, 0]), np.interp(grid, s, points[:, 1])
    heading = np.arctan2(np.diff(ys), np.diff(xs))
    if len(heading) < 2:
        return 0.0
    turn = np.abs(np.remainder(np.diff(heading) + math.pi, 2 * math.pi) - math.pi)
    return float(turn.max() / step)


def _corners(poses: np.ndarray, half: float) -> np.ndarray:
    """(k, 4, 2) corners of squares of half side ``half`` at poses (k, 3) [x, y, θ]."""
    c, s = np.cos(poses[:, 2]), np.sin(poses[:, 2])
    local = np.array([[1, 1], [-1, 1], [-1, -1], [1, -1]]) * half
    x = poses[:, None, 0] + local[:, 0] * c[:, None] - local[:, 1] * s[:, None]
    y = poses[:, None, 1] + local[:, 0] * s[:, None] + local[:, 1] * c[:, None]
    return np.stack([x, y], axis=-1)


def _to_box(points: np.ndarray, poses: np.ndarray, half: float) -> np.ndarray:
    """Distance of points (k, 4, 2) to the squares at poses (k, 3) (0 inside)."""
    d = points - poses[:, None, :2]
    c, s = np.cos(poses[:, 2])[:, None], np.sin(poses[:, 2])[:, None]
    u, v = d[..., 0] * c + d[..., 1] * s, -d[..., 0] * s + d[..., 1] * c
    return np.hypot(np.maximum(np.abs(u) - half, 0.0), np.maximum(np.abs(v) - half, 0.0))


def body_gap(robot: np.ndarray, others: np.ndarray, side: float) -> float:
    """Smallest gap (m) between square robot bodies of side ``side``: ``robot`` [x, y, θ]
    against each of ``others`` (k, 3); 0 when touching or overlapping. Two convex
    polygons apart are nearest at a corner of one of them, so corners against boxes both
    ways give the exact distance."""
    half = side / 2
    me = np.broadcast_to(np.asarray(robot, dtype=float)[:3], others[:, :3].shape)
    theirs = others[:, :3].astype(float)
    a = _to_box(_corners(theirs, half), me, half).min(axis=1)
    b = _to_box(_corners(me, half), theirs, half).min(axis=1)
    return float(np.minimum(a, b).min())


class Tracker:
    """Accumulates :class:`TrialMetrics` for world robot 0 from each frame's states and
    contacts; ``body`` is the robot's side (m): clearance is the gap between bodies."""

    def __init__(self, start_xy: tuple[float, float], body: float) -> None:
        self.body = body
        self._points = [tuple(start_xy)]
        self._episodes = EpisodeCounter()
        self.contacts = 0
        self.impulse = 0.0
        self.clearance = math.inf
        self._plan: list[float] = []

    def plan_timer(self) -> _PlanTimer:
        """``with tracker.plan_timer(): ...`` times one replan (wall clock)."""
        return _PlanTimer(self._plan)

    def update(self, robot: np.ndarray, others: np.ndarray, contacts: Contacts) -> None:
        """One frame: the robot's pose [x, y, θ] after it, the other robots' (k, ≥3), the
        step's contacts."""
        self._points.append((float(robot[0]), float(robot[1])))
        if len(others):
            self.clearance = min(self.clearance, body_gap(robot, others, self.body))
        self.contacts += sum(1 for a, b in self._episodes.update(contacts) if a == 0 and b != BALL)
        for (a, _), j in (contacts.impulse or {}).items():
            if a == 0:  # pairs are (a < b): robot 0 is always first
                self.impulse += j

    @property
    def distance(self) -> float:
        p = np.asarray(self._points)
        return float(np.hypot(*np.diff(p, axis=0).T).sum()) if len(p) > 1 else 0.0

    def finish(self) -> TrialMetrics:
        plan = np.asarray(self._plan) * 1e6
        return TrialMetrics(
            distance_m=self.distance,
            contacts=self.contacts,
            contact_impulse=self.impulse,
            min_clearance_m=self.clearance if math.isfinite(self.clearance) else math.nan,
            max_curvature=max_curvature(np.asarray(self._points)),
            plan_us_mean=float(plan.mean()) if len(plan) else math.nan,
            plan_us_p95=float(np.percentile(plan, 95)) if len(plan) else math.nan,
            replans=len(plan),
        )


class _PlanTimer:
    def __init__(self, sink: list[float]) -> None:
        self._sink = sink

    def __enter__(self) -> None:
        self._t0 = time.perf_counter()

    def __exit__(self, *exc) -> None:
        self._sink.append(time.perf_counter() - self._t0)
