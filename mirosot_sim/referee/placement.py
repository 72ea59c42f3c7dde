"""Restart placements: put the ball and robots where a law says, never overlapping.

One helper, :meth:`Placer.free_spot`, finds the free point nearest a target; every
restart goes through :meth:`Placer.arrange`, which places the robots a law names, then
moves any robot left in their way.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from mirosot_sim.pitch import Pitch

Allowed = Callable[[np.ndarray], np.ndarray]  # (K, 2) points -> (K,) bool


class PlacementError(RuntimeError):
    """No free spot anywhere on the pitch (more robots than the pitch can hold)."""


class Placer:
    """Finds free spots for robots (bounding radius ``robot_radius``) and the ball.

    A robot's spot keeps ``robot_radius + gap`` from the ball's and ``2 * robot_radius + gap``
    from other robots' centres, and ``wall_margin`` from every wall.
    """

    def __init__(
        self,
        pitch: Pitch,
        robot_radius: float,
        ball_radius: float,
        wall_margin: float,
        gap: float = 0.005,
        step: float = 0.01,
        reach: float = 0.6,
        chunk: int = 512,
    ):
        self.pitch = pitch
        self.robot_radius = robot_radius
        self.ball_radius = ball_radius
        self.wall_margin = wall_margin
        self.gap = gap
        self.chunk = chunk
        rings = [np.zeros((1, 2))]
        for k in range(1, int(round(reach / step)) + 1):
            r = k * step
            m = max(8, int(np.ceil(2 * np.pi * r / step)))
            a = np.arange(m) * (2 * np.pi / m)
            rings.append(r * np.column_stack([np.cos(a), np.sin(a)]))
        self._offsets = np.concatenate(rings)  # nearest first
        # the target alone, its first rings, then whole chunks: most targets are free, and a
        # chunk's cost is in its points (the same first free point, found sooner)
        edges = [0, 1, min(65, len(self._offsets))]
        edges += list(range(edges[-1] + chunk, len(self._offsets), chunk)) + [len(self._offsets)]
        self._chunks = [(a, b) for a, b in zip(edges, edges[1:], strict=False) if b > a]
        hl, hw = pitch.half_length + pitch.goal_depth, pitch.half_width
        gx, gy = np.meshgrid(np.arange(-hl, hl + step, step), np.arange(-hw, hw + step, step))
        self._grid = np.column_stack([gx.ravel(), gy.ravel()])

    def _valid(
        self, pts: np.ndarray, obstacles: np.ndarray, clear: np.ndarray, allowed: Allowed | None
    ) -> np.ndarray:
        ok = self.pitch.wall_distance(pts) >= self.wall_margin
        if obstacles.shape[0]:
            d2 = ((pts[:, None, :] - obstacles[None, :, :]) ** 2).sum(-1)
            ok &= (d2 >= clear[None, :] ** 2).all(1)
        if allowed is not None:
            ok &= allowed(pts)
        return ok

    def free_spot(
        self,
        target: np.ndarray,
        obstacles: np.ndarray,
        clear: np.ndarray,
        allowed: Allowed | None = None,
    ) -> np.ndarray:
        """The free point nearest ``target`` (to the search step): at least ``clear[k]`` from
        ``obstacles[k]`` (M, 2), ``wall_margin`` inside the walls, and ``allowed``."""
        target = np.asarray(target, dtype=float)
        obstacles = np.asarray(obstacles, dtype=float).reshape(-1, 2)
        clear = np.asarray(clear, dtype=float).reshape(-1)
        for start, stop in self._chunks:
            pts = target + self._offsets[start:stop]
            ok = np.flatnonzero(self._valid(pts, obstacles, clear, allowed))
            if ok.size:
                return pts[ok[0]].copy()
        pts = self._grid
        ok = self._valid(pts, obstacles, clear, allowed)
        if not ok.any():
            raise PlacementError(f"no free spot on the pitch near {target.tolist()}")
        d2 = ((pts - target) ** 2).sum(1)
        d2[~ok] = np.inf
        return pts[int(np.argmin(d2))].copy()

    def arrange(
        self,
        xy: np.ndarray,
        ball_xy: np.ndarray,
        priority: Sequence[tuple[int, np.ndarray]] = (),
        moves: Sequence[tuple[int, np.ndarray, Allowed | None]] = (),
        bump: bool = True,
    ) -> dict[int, np.ndarray]:
        """New centres {robot: (2,)} for a restart with the ball at ``ball_xy``.

        ``xy`` (N, 2) are the robots' centres now. ``priority`` robots go to (the free spot
        nearest) their targets first, in order, clear of the ball and of each other only;
        ``moves`` robots then go to the free spot nearest their target where ``allowed``;
        any other robot that overlaps a placed robot, or the ball if ``bump`` (the ball has
        just been placed), moves to the free spot nearest where it stands. Robots not
        returned stay where they are.
        """
        rr, br, gap = self.robot_radius, self.ball_radius, self.gap
        placed: dict[int, np.ndarray] = {}

        def obstacles(others: list[int]) -> tuple[np.ndarray, np.ndarray]:
            pts = [np.asarray(ball_xy, dtype=float)] + [placed[i] for i in placed]
            pts += [xy[j] for j in others]
            clear = [rr + br + gap] + [2 * rr + gap] * (len(pts) - 1)
            return np.array(pts), np.array(clear)

        for i, target in priority:
            placed[i] = self.free_spot(target, *obstacles([]))
        todo: dict[int, tuple[np.ndarray, Allowed | None]] = {
            i: (np.asarray(t, dtype=float), a) for i, t, a in moves if i not in placed
        }
        pts, clear = obstacles([])
        if not bump:
            pts, clear = pts[1:], clear[1:]
        for j in range(xy.shape[0]):
            if j in placed or j in todo:
                continue
            d2 = ((pts - xy[j]) ** 2).sum(1)
            if (d2 < clear**2).any():
                todo[j] = (xy[j].copy(), None)
        stay = [j for j in range(xy.shape[0]) if j not in placed and j not in todo]
        for i, (target, allowed) in todo.items():
            placed[i] = self.free_spot(target, *obstacles(stay), allowed)
        return placed
