"""Pitch geometry in metres, origin at the centre spot, +x towards the yellow goal.

Plain data and vectorised functions, shared by the physics, the referee and the renderer.
``side`` is -1 for the goal at -x and +1 for the goal at +x.
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np

from mirosot_sim.compiled import available as _compiled
from mirosot_sim.config.schema import PitchConfig

CM = 0.01


@dataclass(frozen=True)
class Rect:
    """Axis-aligned rectangle [x0, x1] × [y0, y1] (m)."""

    x0: float
    y0: float
    x1: float
    y1: float

    def contains(self, xy: np.ndarray, margin: float = 0.0) -> np.ndarray:
        """Which of the (…, 2) points lie inside, shrunk by ``margin`` (m)."""
        xy = np.asarray(xy, dtype=float)
        x, y = xy[..., 0], xy[..., 1]
        return (
            (x >= self.x0 + margin)
            & (x <= self.x1 - margin)
            & (y >= self.y0 + margin)
            & (y <= self.y1 - margin)
        )

    @property
    def corners(self) -> np.ndarray:
        """(4, 2) counter-clockwise."""
        return np.array(
            [[self.x0, self.y0], [self.x1, self.y0], [self.x1, self.y1], [self.x0, self.y1]]
        )


@dataclass(frozen=True)
class Pitch:
    """The playing field (m)."""

    half_length: float  # centre to goal line (x)
    half_width: float  # centre to side wall (y)
    wall_thickness: float
    wall_height: float
    corner: float  # legs of the corner triangles
    goal_half_width: float
    goal_depth: float
    goal_area_half_width: float
    goal_area_depth: float
    penalty_area_half_width: float
    penalty_area_depth: float
    penalty_arc_half_width: float
    penalty_arc_depth: float
    centre_circle_radius: float
    free_ball_x: float  # |x| of the free-ball spots
    free_ball_y: float  # |y| of the free-ball spots
    penalty_spot_x: float  # |x| of the penalty spots

    def __hash__(self) -> int:
        # caches key on the pitch many times a frame (the tactics' strike checks): hash
        # the fields once, they never change
        h = self.__dict__.get("_hash")
        if h is None:
            h = hash(tuple(getattr(self, f.name) for f in fields(self)))
            object.__setattr__(self, "_hash", h)
        return h

    @classmethod
    def from_config(cls, cfg: PitchConfig) -> Pitch:
        hl, hw = cfg.width_cm * CM / 2, cfg.height_cm * CM / 2
        return cls(
            half_length=hl,
            half_width=hw,
            wall_thickness=cfg.wall_thickness_cm * CM,
            wall_height=cfg.wall_height_cm * CM,
            corner=cfg.corner_cm * CM,
            goal_half_width=cfg.goal_width_cm * CM / 2,
            goal_depth=cfg.goal_depth_cm * CM,
            goal_area_half_width=cfg.goal_area_width_cm * CM / 2,
            goal_area_depth=cfg.goal_area_depth_cm * CM,
            penalty_area_half_width=cfg.penalty_area_width_cm * CM / 2,
            penalty_area_depth=cfg.penalty_area_depth_cm * CM,
            penalty_arc_half_width=cfg.penalty_arc_width_cm * CM / 2,
            penalty_arc_depth=cfg.penalty_arc_depth_cm * CM,
            centre_circle_radius=cfg.centre_circle_radius_cm * CM,
            free_ball_x=hl - cfg.free_ball_from_goal_line_cm * CM,
            free_ball_y=hw - cfg.free_ball_from_side_cm * CM,
            penalty_spot_x=hl - cfg.penalty_spot_from_goal_line_cm * CM,
        )

    # --- areas -------------------------------------------------------------------------

    @property
    def field(self) -> Rect:
        """The pitch inside the walls, corners included."""
        return Rect(-self.half_length, -self.half_width, self.half_length, self.half_width)

    def goal_box(self, side: int) -> Rect:
        """The inside of the goal behind the line on ``side``."""
        hl, g = self.half_length, self.goal_half_width
        x0, x1 = sorted((side * hl, side * (hl + self.goal_depth)))
        return Rect(x0, -g, x1, g)

    def goal_area(self, side: int) -> Rect:
        hl = self.half_length
        x0, x1 = sorted((side * hl, side * (hl - self.goal_area_depth)))
        return Rect(x0, -self.goal_area_half_width, x1, self.goal_area_half_width)

    def penalty_area(self, side: int) -> Rect:
        """The rectangle of the penalty area (the arc is :meth:`in_penalty_area`'s)."""
        hl = self.half_length
        x0, x1 = sorted((side * hl, side * (hl - self.penalty_area_depth)))
        return Rect(x0, -self.penalty_area_half_width, x1, self.penalty_area_half_width)

    def goal_mouth(self, side: int) -> np.ndarray:
        """(2, 2) end points of the goal line segment between the goal's side walls."""
        x = side * self.half_length
        return np.array([[x, -self.goal_half_width], [x, self.goal_half_width]])

    def in_goal_area(self, xy: np.ndarray, side: int) -> np.ndarray:
        return self.goal_area(side).contains(xy)

    def in_penalty_area(self, xy: np.ndarray, side: int) -> np.ndarray:
        """Inside the penalty rectangle or its arc (a half-ellipse in front of it)."""
        xy = np.asarray(xy, dtype=float)
        inside = self.penalty_area(side).contains(xy)
        if self.penalty_arc_depth > 0 and self.penalty_arc_half_width > 0:
            front = side * (self.half_length - self.penalty_area_depth)
            dx = (front - xy[..., 0]) * side  # >0 in front of the rectangle
            u = dx / self.penalty_arc_depth
            w = xy[..., 1] / self.penalty_arc_half_width
            inside = inside | ((dx >= 0) & (u * u + w * w <= 1.0))
        return inside

    def in_penalty_area_grown(self, xy: np.ndarray, side: int, grow: float) -> np.ndarray:
        """The penalty area as the referee counts robots in it (rectangle, arc, and the
        goal behind them) grown by ``grow`` m: a robot whose centre is outside it has its
        whole body (half-size ``grow``) out of the area."""
        xy = np.asarray(xy, dtype=float)
        u = xy[..., 0] * side  # towards the goal
        y = xy[..., 1]
        front = self.half_length - self.penalty_area_depth
        inside = (u >= front - grow) & (np.abs(y) <= self.penalty_area_half_width + grow)
        if self.penalty_arc_depth > 0 and self.penalty_arc_half_width > 0:
            a = (front - u) / (self.penalty_arc_depth + grow)
            b = y / (self.penalty_arc_half_width + grow)
            inside = inside | ((u <= front) & (a * a + b * b <= 1.0))
        return inside

    def in_goal(self, xy: np.ndarray, side: int, radius: float = 0.0) -> np.ndarray:
        """Whole circles of ``radius`` past the goal line within the mouth (a goal, Law 10)."""
        xy = np.asarray(xy, dtype=float)
        past = xy[..., 0] * side >= self.half_length + radius
        return past & (np.abs(xy[..., 1]) <= self.goal_half_width)

    @property
    def free_ball_spots(self) -> np.ndarray:
        """(4, 2): [-x,+y], [-x,-y], [+x,+y], [+x,-y] (Law 13)."""
        x, y = self.free_ball_x, self.free_ball_y
        return np.array([[-x, y], [-x, -y], [x, y], [x, -y]])

    def penalty_spot(self, side: int) -> np.ndarray:
        """The spot from which a penalty is kicked at the goal on ``side``."""
        return np.array([side * self.penalty_spot_x, 0.0])

    # --- walls -------------------------------------------------------------------------

    def corner_triangles(self) -> list[np.ndarray]:
        """Four (3, 2) counter-clockwise triangles filling the corners."""
        hl, hw, c = self.half_length, self.half_width, self.corner
        tris = []
        for sx in (-1, 1):
            for sy in (-1, 1):
                tri = np.array(
                    [[sx * hl, sy * hw], [sx * (hl - c), sy * hw], [sx * hl, sy * (hw - c)]]
                )
                if sx * sy < 0:  # keep counter-clockwise order after mirroring
                    tri = tri[::-1]
                tris.append(tri)
        return tris if c > 0 else []

    def wall_blocks(self, thickness: float | None = None) -> list[tuple[str, np.ndarray]]:
        """Convex (4, 2) wall blocks outside the field as ``(kind, polygon)``.

        ``kind`` is ``"wall"`` or ``"goal_back"``. ``thickness`` (m) defaults to the real wall;
        the physics asks for thicker blocks so nothing fast can pass through them.
        """
        t = self.wall_thickness if thickness is None else thickness
        hl, hw, g, d = self.half_length, self.half_width, self.goal_half_width, self.goal_depth
        out = hl + d + t
        blocks = [
            ("wall", Rect(-out, hw, out, hw + t)),
            ("wall", Rect(-out, -hw - t, out, -hw)),
        ]
        for s in (-1, 1):
            x0, x1 = sorted((s * hl, s * out))
            blocks.append(("wall", Rect(x0, g, x1, hw)))
            blocks.append(("wall", Rect(x0, -hw, x1, -g)))
            b0, b1 = sorted((s * (hl + d), s * out))
            blocks.append(("goal_back", Rect(b0, -g, b1, g)))
        return [(kind, r.corners) for kind, r in blocks]

    @property
    def outline(self) -> np.ndarray:
        """(16, 2) counter-clockwise boundary of the playable region: the field less its
        corner triangles, plus both goal boxes (read-only)."""
        got = self.__dict__.get("_outline")
        if got is None:  # the pitch is frozen: made once
            got = self._outline_rows()
            got.flags.writeable = False
            self.__dict__["_outline"] = got
        return got

    def _edges(self) -> tuple[np.ndarray, np.ndarray]:
        """The outline's vertices and each one's successor, (16, 2) each (read-only)."""
        got = self.__dict__.get("_edge_ends")
        if got is None:
            a = self.outline
            b = np.roll(a, -1, axis=0)
            b.flags.writeable = False
            got = self.__dict__["_edge_ends"] = (a, b)
        return got

    def _outline_rows(self) -> np.ndarray:
        hl, hw, c = self.half_length, self.half_width, self.corner
        g, d = self.goal_half_width, self.goal_depth
        return np.array(
            [
                [-hl + c, -hw], [hl - c, -hw], [hl, -hw + c], [hl, -g],
                [hl + d, -g], [hl + d, g], [hl, g], [hl, hw - c],
                [hl - c, hw], [-hl + c, hw], [-hl, hw - c], [-hl, g],
                [-hl - d, g], [-hl - d, -g], [-hl, -g], [-hl, -hw + c],
            ]
        )  # fmt: skip

    def wall_distance(self, xy: np.ndarray) -> np.ndarray:
        """Signed distance (m) from (…, 2) points to the nearest wall: > 0 inside the
        playable region, < 0 inside a wall."""
        xy = np.asarray(xy, dtype=float)
        a, b = self._edges()
        if _compiled():
            from mirosot_sim import pitch_kernel

            if xy.shape[-1:] != (2,):
                raise ValueError(f"points must have shape (..., 2), got {xy.shape}")
            out = np.empty(xy.shape[:-1])
            pitch_kernel.wall_distance(
                np.ascontiguousarray(xy.reshape(-1, 2)), a, b, out.reshape(-1)
            )
            return out
        return self._wall_distance_numpy(xy, a, b)

    @staticmethod
    def _wall_distance_numpy(xy: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """:meth:`wall_distance` in numpy (the reference of ``pitch_kernel``)."""
        ab = b - a
        length2 = np.maximum((ab * ab).sum(-1), 1e-18)
        rel = xy[..., None, :] - a  # (…, E, 2)
        t = np.clip((rel * ab).sum(-1) / length2, 0.0, 1.0)
        gap = rel - t[..., None] * ab
        dist = np.sqrt((gap * gap).sum(-1)).min(-1)
        # even-odd rule: count edges a horizontal ray to +x crosses
        y = xy[..., None, 1]
        crosses = (a[:, 1] > y) != (b[:, 1] > y)
        with np.errstate(divide="ignore", invalid="ignore"):
            x_at = a[:, 0] + (y - a[:, 1]) * ab[:, 0] / ab[:, 1]
        inside = (crosses & (xy[..., None, 0] < x_at)).sum(-1) % 2 == 1
        return np.where(inside, dist, -dist)

    def is_inside_playable(self, xy: np.ndarray, margin: float = 0.0) -> np.ndarray:
        """Which (…, 2) points a disc of radius ``margin`` (m) can occupy without entering a
        wall: the field less its corner triangles, or a goal box."""
        return self.wall_distance(xy) >= margin

    def planner_field(self, margin: float) -> dict[str, float]:
        """The planners' field parameters for this pitch (``planners.ClearanceConfig``): a
        robot centre keeps ``margin`` m from the walls."""
        return {
            "field_half_length": self.half_length,
            "field_half_width": self.half_width,
            "field_corner": self.corner,
            "field_margin": margin,
            "field_goal_area_depth": self.goal_area_depth,
            "field_goal_area_half_width": self.goal_area_half_width,
        }
