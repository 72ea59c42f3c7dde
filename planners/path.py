"""The one path type every planner returns, so every planner is tracked the same way."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from .geometry import cumulative_length, discrete_curvature, segment_distances


@dataclass(frozen=True, slots=True, eq=False)
class Path:
    """A planned path sampled from start to goal (SI units unless the caller used others).

    points (m, 2), s (m,) arc length from the start, curvature (m,) signed 1/m (CCW > 0),
    heading (m,) tangent angle in rad; goal (3,) the requested pose (x, y, theta).
    clear: the polyline keeps ``clearance`` from every obstacle; repaired: the planner had
    to modify its first path; min_clearance: smallest obstacle distance (inf if none).
    control_points: (n+1, 2) for Bézier-family paths, else None.
    """

    points: np.ndarray
    s: np.ndarray
    curvature: np.ndarray
    heading: np.ndarray
    goal: np.ndarray
    clear: bool = True
    repaired: bool = False
    min_clearance: float = float("inf")
    clearance: float = 0.0
    control_points: np.ndarray | None = None
    lam: float | None = None
    planner: str = ""

    @property
    def length(self) -> float:
        """Total arc length of the sampled polyline."""
        return float(self.s[-1])

    @property
    def repair_succeeded(self) -> bool:
        """True when a repair was needed and the repaired path is clear."""
        return self.repaired and self.clear

    @property
    def min_turning_radius(self) -> float:
        """1 / max|curvature| (inf for a straight path)."""
        kmax = float(np.abs(self.curvature).max())
        return float("inf") if kmax == 0.0 else 1.0 / kmax


def clearance_report(points: np.ndarray, obstacles: np.ndarray, clearance: float):
    """(clear, min_clearance) of one polyline (m, 2) against obstacles (k, 2)."""
    if obstacles.shape[0] == 0:
        return True, float("inf")
    d = segment_distances(points[None], obstacles[None])[0][0]
    dmin = float(d.min())
    return dmin >= clearance, dmin


def path_from_points(
    points: np.ndarray,
    goal: Sequence[float],
    obstacles: np.ndarray,
    clearance: float,
    planner: str,
    repaired: bool = False,
) -> Path:
    """Build a Path from a sampled polyline (field and straight planners)."""
    points = np.ascontiguousarray(points, dtype=np.float64)
    # Drop repeated points so tangents and curvature are defined; keep at least two.
    if points.shape[0] > 2:
        keep = np.ones(points.shape[0], bool)
        keep[1:] = np.hypot(*np.diff(points, axis=0).T) > 1e-12
        keep[-1] = True
        points = points[keep]
    if points.shape[0] == 1:
        points = np.vstack([points, points])
    goal_arr = np.asarray(goal, dtype=np.float64)
    s = cumulative_length(points)
    d = np.gradient(points, axis=0) if points.shape[0] > 2 else np.diff(points, axis=0)[[0, 0]]
    heading = np.arctan2(d[:, 1], d[:, 0])
    if s[-1] == 0.0:
        heading = np.full(points.shape[0], goal_arr[2])
    clear, dmin = clearance_report(points, obstacles, clearance)
    return Path(
        points=points,
        s=s,
        curvature=discrete_curvature(points),
        heading=heading,
        goal=goal_arr,
        clear=clear,
        repaired=repaired,
        min_clearance=dmin,
        clearance=clearance,
        planner=planner,
    )


class PathBatch(Sequence):
    """B paths stored as stacked arrays; indexing gives a :class:`Path`.

    The controller reads the stacked arrays directly, so nothing is split per robot in the
    hot loop. Paths of different lengths are padded the way the controller pads a list of
    paths (points, s and heading repeat the last sample, curvature is 0); ``count`` (B,)
    then holds each robot's number of samples (None: all have m).
    Bézier-family batches carry padded ``control_points`` (B, N, 2) and orders ``order`` (B,).
    """

    def __init__(self, **arrays) -> None:
        self.points: np.ndarray = arrays["points"]  # (B, m, 2)
        self.s: np.ndarray = arrays["s"]  # (B, m)
        self.curvature: np.ndarray = arrays["curvature"]
        self.heading: np.ndarray = arrays["heading"]
        self.goal: np.ndarray = arrays["goal"]  # (B, 3)
        self.clear: np.ndarray = arrays["clear"]  # (B,)
        self.repaired: np.ndarray = arrays["repaired"]
        self.min_clearance: np.ndarray = arrays["min_clearance"]
        self.control_points: np.ndarray | None = arrays.get("control_points")  # (B, N, 2)
        self.order: np.ndarray | None = arrays.get("order")  # (B,) curve order n
        self.count: np.ndarray | None = arrays.get("count")  # (B,) samples per path
        self.clearance: float = arrays["clearance"]
        self.lam: float | None = arrays.get("lam")
        self.planner: str = arrays["planner"]

    def __len__(self) -> int:
        return self.points.shape[0]

    @property
    def length(self) -> np.ndarray:
        return self.s[:, -1]

    def __getitem__(self, i):  # type: ignore[override]
        if isinstance(i, slice):
            return [self[j] for j in range(*i.indices(len(self)))]
        if i < 0:
            i += len(self)
        if not 0 <= i < len(self):
            raise IndexError(i)
        n = self.points.shape[1] if self.count is None else int(self.count[i])
        cp = self.control_points
        return Path(
            points=self.points[i, :n],
            s=self.s[i, :n],
            curvature=self.curvature[i, :n],
            heading=self.heading[i, :n],
            goal=self.goal[i],
            clear=bool(self.clear[i]),
            repaired=bool(self.repaired[i]),
            min_clearance=float(self.min_clearance[i]),
            clearance=self.clearance,
            control_points=None if cp is None else cp[i, : self.order[i] + 1],
            lam=self.lam,
            planner=self.planner,
        )


def paths_from_points_batch(
    points: np.ndarray,
    count: np.ndarray | None,
    goals: np.ndarray,
    obstacles: np.ndarray,
    clearance: float,
    planner: str,
) -> PathBatch:
    """path_from_points for B polylines at once: points (B, M, 2), row b valid up to count[b].

    Rows whose polyline has repeated points (which path_from_points drops) are built one by
    one; the others in one vectorised pass with the same arithmetic. The result is padded
    the way the controller pads a list of paths.
    """
    points = np.array(points, dtype=np.float64)  # a copy: the padding is written into it
    B, M, _ = points.shape
    n = np.full(B, M, dtype=np.intp) if count is None else np.asarray(count, dtype=np.intp)
    rows = np.arange(B)
    px, py = points[..., 0], points[..., 1]
    seg = np.hypot(px[:, 1:] - px[:, :-1], py[:, 1:] - py[:, :-1])  # (B, M-1)
    real = np.arange(M - 1) < (n - 1)[:, None]  # segments inside each polyline
    slow = ((seg <= 1e-12) & real).any(1) | (n < 2)
    s = np.empty((B, M))
    s[:, 0] = 0.0
    np.cumsum(seg, axis=1, out=s[:, 1:])
    # Tangents: central differences inside, one-sided at both ends (np.gradient).
    dx, dy = np.empty((B, M)), np.empty((B, M))
    if M > 2:
        dx[:, 1:-1] = (px[:, 2:] - px[:, :-2]) / 2.0
        dy[:, 1:-1] = (py[:, 2:] - py[:, :-2]) / 2.0
    dx[:, 0], dy[:, 0] = px[:, 1] - px[:, 0], py[:, 1] - py[:, 0]
    last = np.maximum(n - 1, 1)
    dx[rows, last] = px[rows, last] - px[rows, last - 1]
    dy[rows, last] = py[rows, last] - py[rows, last - 1]
    heading = np.arctan2(dy, dx)
    total = s[rows, last]
    zero_len = total == 0.0
    if zero_len.any():
        heading[zero_len] = goals[zero_len, 2:3]
    # Signed Menger curvature inside, ends copied, 0 on the padding.
    kap = np.zeros((B, M))
    if M >= 3:
        ax, ay = px[:, 1:-1] - px[:, :-2], py[:, 1:-1] - py[:, :-2]
        bx, by = px[:, 2:] - px[:, 1:-1], py[:, 2:] - py[:, 1:-1]
        cx, cy = px[:, 2:] - px[:, :-2], py[:, 2:] - py[:, :-2]
        cross = ax * by - ay * bx
        den = np.hypot(ax, ay) * np.hypot(bx, by) * np.hypot(cx, cy)
        ok = den > 1e-300
        kap[:, 1:-1] = np.where(ok, 2.0 * cross / np.where(ok, den, 1.0), 0.0)
        has = n >= 3
        kap[:, 0] = np.where(has, kap[:, 1], 0.0)
        lastk = np.where(has, n - 1, 0)
        kap[rows, lastk] = np.where(has, kap[rows, np.maximum(n - 2, 0)], 0.0)
        kap[np.arange(M) >= n[:, None]] = 0.0
        kap[~has] = 0.0
    # Clearance: distance from every obstacle to the real segments only.
    k = obstacles.shape[1]
    if k == 0:
        clear = np.ones(B, dtype=bool)
        dmin = np.full(B, np.inf)
    else:
        ox, oy = obstacles[..., 0][:, :, None], obstacles[..., 1][:, :, None]
        sx, sy = px[:, None, :-1], py[:, None, :-1]
        ex, ey = (px[:, 1:] - px[:, :-1])[:, None], (py[:, 1:] - py[:, :-1])[:, None]
        rx, ry = ox - sx, oy - sy
        dd = ex * ex + ey * ey
        u = (rx * ex + ry * ey) / np.where(dd > 0, dd, 1.0)
        u = np.minimum(np.maximum(u, 0.0), 1.0)
        qx, qy = rx - u * ex, ry - u * ey
        d2 = qx * qx + qy * qy
        d2 = np.where(real[:, None, :], d2, np.inf).reshape(B, -1)
        dmin = np.sqrt(d2[rows, d2.argmin(1)])
        clear = dmin >= clearance
    out = dict(points=points, s=s, curvature=kap, heading=heading, goal=goals.copy())
    out.update(clear=clear, repaired=np.zeros(B, dtype=bool), min_clearance=dmin, count=n)
    for b in np.flatnonzero(slow):
        p = path_from_points(points[b, : n[b]], goals[b], obstacles[b], clearance, planner)
        m = p.points.shape[0]
        n[b] = m
        out["points"][b, :m], out["points"][b, m:] = p.points, p.points[-1]
        s[b, :m], s[b, m:] = p.s, p.s[-1]
        kap[b, :m], kap[b, m:] = p.curvature, 0.0
        heading[b, :m], heading[b, m:] = p.heading, p.heading[-1]
        clear[b], dmin[b] = p.clear, p.min_clearance
    # Padding repeats the last sample of each path (the controller's convention).
    pad = np.arange(M) >= n[:, None]
    if pad.any():
        lp = points[rows, n - 1]
        points[pad] = np.repeat(lp, pad.sum(1), axis=0)
        s[pad] = np.repeat(s[rows, n - 1], pad.sum(1))
        heading[pad] = np.repeat(heading[rows, n - 1], pad.sum(1))
    return PathBatch(**out, clearance=clearance, lam=None, planner=planner)
