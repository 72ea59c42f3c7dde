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


_ROW_FIELDS = (
    "points", "s", "curvature", "heading", "goal", "clear", "repaired", "min_clearance",
    "control_points", "order", "count",
)  # fmt: skip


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
        # (batch, start, stop) when this batch is rows of another (see ``rows``)
        self.parent: tuple | None = None

    def __len__(self) -> int:
        return self.points.shape[0]

    def rows(self, start: int, stop: int, **override) -> PathBatch:
        """Robots start..stop-1 as a PathBatch (views, no copies); override e.g. ``planner``."""
        part = PathBatch.__new__(PathBatch)  # every field set below; no per-field lookups
        for key in _ROW_FIELDS:
            value = self.__dict__[key]
            part.__dict__[key] = None if value is None else value[start:stop]
        part.clearance, part.lam, part.planner = self.clearance, self.lam, self.planner
        part.__dict__.update(override)
        part.parent = (self, start, stop)
        return part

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
    one; the others in one vectorised pass (x, y as complex numbers; the same quantities up
    to rounding). The result is padded the way the controller pads a list of paths: the
    padding repeats each row's last point first, so that padded segments have zero length
    and every quantity can be computed on the whole array.
    """
    points = np.array(points, dtype=np.float64)  # a copy: the padding is written into it
    B, M, _ = points.shape
    goals = np.asarray(goals, dtype=np.float64)
    z = points.view(np.complex128)[..., 0]  # (B, M), writes go to points
    rows = np.arange(B)
    if count is None:
        n = np.full(B, M, dtype=np.intp)
        padded = False
    else:
        n = np.array(count, dtype=np.intp)
        padded = bool(np.count_nonzero(n < M))
    if padded:
        pad = np.arange(M) >= n[:, None]
        z[...] = np.where(pad, z[rows, np.maximum(n - 1, 0)][:, None], z)
    e = z[:, 1:] - z[:, :-1]  # (B, M-1) segments
    seg = np.abs(e)
    short = seg <= 1e-12
    if padded:
        short &= ~pad[:, 1:]
    slow = short.any(1) | (n < 2)
    s = np.empty((B, M))
    s[:, 0] = 0.0
    np.cumsum(seg, axis=1, out=s[:, 1:])
    # Tangents: central differences inside, one-sided at both ends (np.gradient).
    d = np.empty((B, M), dtype=np.complex128)
    if M > 2:
        np.subtract(z[:, 2:], z[:, :-2], out=d[:, 1:-1])
    d[:, 0] = e[:, 0]
    last = np.maximum(n - 1, 1)
    d[rows, last] = e[rows, last - 1]
    heading = np.arctan2(d.imag, d.real)
    total = s[:, -1]
    zero_len = total == 0.0
    if zero_len.any():
        heading[zero_len] = goals[zero_len, 2:3]
    # Signed Menger curvature inside, ends copied, 0 on the padding.
    kap = np.zeros((B, M))
    if M >= 3:
        cross = (e[:, :-1].conj() * e[:, 1:]).imag
        den = seg[:, :-1] * seg[:, 1:] * np.abs(z[:, 2:] - z[:, :-2])
        ok = den > 1e-300
        kap[:, 1:-1] = np.where(ok, 2.0 * cross / np.where(ok, den, 1.0), 0.0)
        kap[:, 0] = kap[:, 1]
        kap[rows, last] = kap[rows, np.maximum(last - 1, 0)]
        if padded:
            kap[pad] = 0.0
        small = n < 3
        if small.any():
            kap[small] = 0.0
    # Clearance: distance from every obstacle to every segment (padded ones have zero
    # length: the distance to the last point).
    k = obstacles.shape[1]
    if k == 0:
        clear = np.ones(B, dtype=bool)
        dmin = np.full(B, np.inf)
    else:
        o = obstacles[..., 0] + 1j * obstacles[..., 1]
        dd = seg * seg
        inv_dd = np.divide(1.0, dd, out=np.zeros_like(dd), where=dd > 0)
        r = o[:, :, None] - z[:, None, :-1]  # (B, k, M-1)
        u = (r * e.conj()[:, None, :]).real
        u *= inv_dd[:, None, :]
        np.clip(u, 0.0, 1.0, out=u)
        r -= u * e[:, None, :]
        dmin = np.abs(r).reshape(B, -1).min(1)
        clear = dmin >= clearance
    out = dict(points=points, s=s, curvature=kap, heading=heading, goal=goals.copy())
    out.update(clear=clear, repaired=np.zeros(B, dtype=bool), min_clearance=dmin, count=n)
    for b in np.flatnonzero(slow):
        p = path_from_points(points[b, : n[b]], goals[b], obstacles[b], clearance, planner)
        m = p.points.shape[0]
        n[b] = m
        points[b, :m], points[b, m:] = p.points, p.points[-1]
        s[b, :m], s[b, m:] = p.s, p.s[-1]
        kap[b, :m], kap[b, m:] = p.curvature, 0.0
        heading[b, :m], heading[b, m:] = p.heading, p.heading[-1]
        clear[b], dmin[b] = p.clear, p.min_clearance
    if padded:  # padding repeats the last sample of each path (the controller's convention)
        np.copyto(heading, heading[rows, n - 1][:, None], where=np.arange(M) >= n[:, None])
    return PathBatch(**out, clearance=clearance, lam=None, planner=planner)


def resampled_paths_batch(
    pts: np.ndarray,
    count: np.ndarray,
    goals: np.ndarray,
    obstacles: np.ndarray,
    clearance: float,
    planner: str,
    num_points: int,
) -> PathBatch:
    """Integrated polylines (field planners) closed to the goal and resampled.

    pts (B, N) complex holds each row's samples up to count[b]; a straight segment closes
    each row to its goal, and the polyline is resampled to num_points samples evenly spaced
    along its length (each row on its own: a row's result does not depend on the others).
    """
    B = pts.shape[0]
    g = goals[:, 0] + 1j * goals[:, 1]
    m = int(count.max()) + 1
    raw = np.where(np.arange(m) >= count[:, None], g[:, None], pts[:, :m])
    s = np.zeros((B, m))
    np.cumsum(np.abs(raw[:, 1:] - raw[:, :-1]), axis=1, out=s[:, 1:])
    t = np.linspace(0.0, 1.0, num_points)
    out = np.empty((B, num_points), dtype=np.complex128)
    for b in range(B):
        out[b] = np.interp(t * s[b, -1], s[b], raw[b])
    out[:, -1] = g
    xy = out.view(np.float64).reshape(B, num_points, 2)
    return paths_from_points_batch(xy, None, goals, obstacles, clearance, planner)


def stack_paths(paths) -> tuple[np.ndarray, ...]:
    """(points (B, M, 2), s (B, M), curvature (B, M), goal (B, 3), heading (B, M)) of a
    PathBatch (or any object with stacked arrays), a Path, or a sequence of Paths and
    PathBatches, rows padded to the longest the way a PathBatch pads them: points, s and
    heading repeat each row's end, curvature is 0. Consecutive rows of one batch covering
    it all (one joint planning call, see ``PathBatch.rows``) are read from it directly."""
    pts = getattr(paths, "points", None)
    if pts is not None and np.ndim(pts) == 3:
        return pts, paths.s, paths.curvature, paths.goal, paths.heading
    if isinstance(paths, Path):
        paths = [paths]
    seq = paths if isinstance(paths, list | tuple) else list(paths)
    if not seq:
        raise ValueError("no paths to stack")
    whole = _whole_parent(seq)
    if whole is not None:
        return stack_paths(whole)
    if len(seq) == 1 and isinstance(seq[0], PathBatch):
        return stack_paths(seq[0])
    parts = [_as_rows(p) for p in seq]
    B = sum(a[0].shape[0] for a in parts)
    M = max(a[0].shape[1] for a in parts)
    pts, s, kap, hd = np.empty((B, M, 2)), np.empty((B, M)), np.empty((B, M)), np.empty((B, M))
    goal = np.empty((B, 3))
    row = 0
    for p_, s_, k_, g_, h_ in parts:
        b, m = s_.shape
        rows = slice(row, row + b)
        pts[rows, :m], pts[rows, m:] = p_, p_[:, -1:]
        s[rows, :m], s[rows, m:] = s_, s_[:, -1:]
        kap[rows, :m], kap[rows, m:] = k_, 0.0
        hd[rows, :m], hd[rows, m:] = h_, h_[:, -1:]
        goal[rows] = g_
        row += b
    return pts, s, kap, goal, hd


def _as_rows(p) -> tuple[np.ndarray, ...]:
    """A Path as a batch of one, or a batch's stacked arrays (a PathBatch's own padding
    is kept: its rows are already padded to its width)."""
    if isinstance(p, Path):
        goal = np.asarray(p.goal, dtype=np.float64).reshape(1, 3)
        return p.points[None], p.s[None], p.curvature[None], goal, p.heading[None]
    return p.points, p.s, p.curvature, np.asarray(p.goal, dtype=np.float64), p.heading


def _whole_parent(seq: Sequence):
    """The batch that ``seq`` are consecutive rows of, covering it all, else None."""
    parent = getattr(seq[0], "parent", None)
    if parent is None:
        return None
    row = 0
    for b in seq:
        p = getattr(b, "parent", None)
        if p is None or p[0] is not parent[0] or p[1] != row:
            return None
        row = p[2]
    return parent[0] if row == len(parent[0]) else None
