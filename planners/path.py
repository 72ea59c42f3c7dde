"""The one path type every planner returns, so every planner is tracked the same way."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np


@dataclass(frozen=True, slots=True, eq=False)
class Path:
    """A planned path sampled from start to goal (SI units unless the caller used others).

    points (m, 2), s (m,) arc length from the start, curvature (m,) signed 1/m (CCW > 0),
    heading (m,) direction of travel along the path (rad); goal (3,) the pose the path
    ends at: the requested one, kept on the field and out of a keep-out box (a Bézier
    planner's escape ends it at the escape point instead: ``BezierConfig``).
    face: +1 the robot drives along its heading θ, -1 on its back face (along θ + π).
    clear: no sample breaks the clearance rules (:mod:`planners.clearance`); tight_s:
    arc length of the first sample that does (inf when clear); blocked_s: the first where
    the robots could touch (inf when none could); min_clearance: a lower
    bound of the polyline's distance to the obstacles the rules apply to (inf if none);
    repaired: the planner had to change its first path; run_in_s: arc length where the
    straight run-in to the goal begins (inf without one). control_points: (n+1, 2) of the
    approach curve for Bézier-family paths, else None.
    """

    points: np.ndarray
    s: np.ndarray
    curvature: np.ndarray
    heading: np.ndarray
    goal: np.ndarray
    clear: bool = True
    repaired: bool = False
    min_clearance: float = math.inf
    tight_s: float = math.inf
    blocked_s: float = math.inf
    face: int = 1
    run_in_s: float = math.inf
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
        return math.inf if kmax == 0.0 else 1.0 / kmax


_ROW_FIELDS = (
    "points",
    "s",
    "curvature",
    "heading",
    "goal",
    "clear",
    "repaired",
    "min_clearance",
    "tight_s",
    "blocked_s",
    "face",
    "run_in_s",
    "control_points",
    "order",
    "count",
)


class PathBatch(Sequence):
    """B paths stored as stacked arrays; indexing gives a :class:`Path`.

    The controller reads the stacked arrays directly, so nothing is split per robot in the
    hot loop. Rows are padded to a common length M by repeating their last sample (points,
    s and heading; curvature is 0 there); ``count`` (B,) holds each row's number of real
    samples (None: all have M). Bézier-family batches carry padded ``control_points``
    (B, N, 2) and curve orders ``order`` (B,).
    """

    def __init__(self, **arrays) -> None:
        self.points: np.ndarray = arrays["points"]  # (B, M, 2)
        self.s: np.ndarray = arrays["s"]  # (B, M)
        self.curvature: np.ndarray = arrays["curvature"]
        self.heading: np.ndarray = arrays["heading"]
        self.goal: np.ndarray = arrays["goal"]  # (B, 3)
        self.clear: np.ndarray = arrays["clear"]  # (B,)
        self.repaired: np.ndarray = arrays["repaired"]
        self.min_clearance: np.ndarray = arrays["min_clearance"]
        self.tight_s: np.ndarray = arrays["tight_s"]
        self.blocked_s: np.ndarray = arrays["blocked_s"]
        self.face: np.ndarray = arrays["face"]  # (B,) ±1
        self.run_in_s: np.ndarray = arrays["run_in_s"]  # (B,)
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
        """Robots start..stop-1 as a PathBatch (views, no copies); override e.g. ``planner``.
        Each array is sliced when first read (a match reads a few of them of every batch)."""
        part = _Rows.__new__(_Rows)
        for key in _SHADOWED:  # names the class has too (Sequence.count): not lazy
            value = getattr(self, key)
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
        # .item(i): the Python scalar at once, cheaper than indexing then converting
        n = self.points.shape[1] if self.count is None else int(self.count.item(i))
        cp = self.control_points
        return Path(
            points=self.points[i, :n],
            s=self.s[i, :n],
            curvature=self.curvature[i, :n],
            heading=self.heading[i, :n],
            goal=self.goal[i],
            clear=bool(self.clear.item(i)),
            repaired=bool(self.repaired.item(i)),
            min_clearance=float(self.min_clearance.item(i)),
            tight_s=float(self.tight_s.item(i)),
            blocked_s=float(self.blocked_s.item(i)),
            face=int(self.face.item(i)),
            run_in_s=float(self.run_in_s.item(i)),
            clearance=self.clearance,
            control_points=None if cp is None else cp[i, : int(self.order.item(i)) + 1],
            lam=self.lam,
            planner=self.planner,
        )


class _Rows(PathBatch):
    """Rows of another batch (``PathBatch.rows``): its arrays' views are made on first use."""

    def __getattr__(self, key: str):
        # only called for what is not set yet: the row arrays, and nothing else
        if key not in _ROW_SET or "parent" not in self.__dict__:
            raise AttributeError(key)
        batch, start, stop = self.parent
        value = getattr(batch, key)
        value = None if value is None else value[start:stop]
        self.__dict__[key] = value
        return value


# the row arrays made on first use, and those the class's own attributes would shadow
_SHADOWED = tuple(key for key in _ROW_FIELDS if hasattr(PathBatch, key))
_ROW_SET = frozenset(_ROW_FIELDS) - set(_SHADOWED)


def empty_batch(B: int, M: int, **fields) -> dict[str, np.ndarray]:
    """Freshly allocated arrays for a PathBatch of B rows of M samples."""
    out = dict(
        points=np.empty((B, M, 2)),
        s=np.empty((B, M)),
        curvature=np.zeros((B, M)),
        heading=np.empty((B, M)),
        clear=np.ones(B, dtype=bool),
        repaired=np.zeros(B, dtype=bool),
        min_clearance=np.full(B, math.inf),
        tight_s=np.full(B, math.inf),
        blocked_s=np.full(B, math.inf),
        face=np.ones(B, dtype=np.intp),
        run_in_s=np.full(B, math.inf),
        count=np.full(B, M, dtype=np.intp),
    )
    out.update(fields)
    return out


class Stacked(NamedTuple):
    """What the controller reads of a batch of paths (rows padded to M samples)."""

    points: np.ndarray  # (B, M, 2)
    s: np.ndarray  # (B, M)
    curvature: np.ndarray
    heading: np.ndarray
    goal: np.ndarray  # (B, 3)
    face: np.ndarray  # (B,)
    tight_s: np.ndarray  # (B,)
    blocked_s: np.ndarray  # (B,)
    run_in_s: np.ndarray  # (B,)


def stack_paths(paths) -> Stacked:
    """The controller's view of a PathBatch (or any object with its stacked arrays), a
    Path, or a sequence of Paths and PathBatches, rows padded to the longest the way a
    PathBatch pads them. Consecutive rows of one batch covering it all (one joint planning
    call, see ``PathBatch.rows``) are read from it directly."""
    pts = getattr(paths, "points", None)
    if pts is not None and np.ndim(pts) == 3:
        return Stacked(
            pts,
            paths.s,
            paths.curvature,
            paths.heading,
            np.asarray(paths.goal, dtype=np.float64),
            paths.face,
            paths.tight_s,
            paths.blocked_s,
            paths.run_in_s,
        )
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
    B = sum(a.s.shape[0] for a in parts)
    M = max(a.s.shape[1] for a in parts)
    pts, s, kap, hd = np.empty((B, M, 2)), np.empty((B, M)), np.empty((B, M)), np.empty((B, M))
    goal, face, blocked = np.empty((B, 3)), np.empty(B, dtype=np.intp), np.empty(B)
    run, tight = np.empty(B), np.empty(B)
    row = 0
    for a in parts:
        b, m = a.s.shape
        rows = slice(row, row + b)
        pts[rows, :m], pts[rows, m:] = a.points, a.points[:, -1:]
        s[rows, :m], s[rows, m:] = a.s, a.s[:, -1:]
        kap[rows, :m], kap[rows, m:] = a.curvature, 0.0
        hd[rows, :m], hd[rows, m:] = a.heading, a.heading[:, -1:]
        goal[rows], face[rows], tight[rows] = a.goal, a.face, a.tight_s
        blocked[rows], run[rows] = a.blocked_s, a.run_in_s
        row += b
    return Stacked(pts, s, kap, hd, goal, face, tight, blocked, run)


def _as_rows(p) -> Stacked:
    """A Path as a batch of one, or a batch's stacked arrays (its own padding is kept)."""
    if isinstance(p, Path):
        goal = np.asarray(p.goal, dtype=np.float64).reshape(1, 3)
        return Stacked(
            p.points[None],
            p.s[None],
            p.curvature[None],
            p.heading[None],
            goal,
            np.array([p.face]),
            np.array([p.tight_s]),
            np.array([p.blocked_s]),
            np.array([p.run_in_s]),
        )
    return stack_paths(p)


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
