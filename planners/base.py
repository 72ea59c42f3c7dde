"""Planner interface and the configuration every planner shares.

A planning request is a batch of robots: starts (B, 4) [x, y, θ, forward speed v], goals
(B, 3) [x, y, θg], obstacles (B, k, 2), and per robot an optional run-in length (m) and
face hint. Every planner answers with a :class:`~planners.path.PathBatch` of paths that
start at the robot, stay on the field, arrive on the goal heading (a straight run-in of
the requested length ends them) and say which face the robot drives on; the same
clearance rules (:mod:`planners.clearance`) judge all of them.
"""

from __future__ import annotations

import dataclasses
import math
from abc import ABC, abstractmethod
from typing import Any, ClassVar

import numpy as np

from . import _validate
from .field import Field
from .path import Path, PathBatch


@dataclasses.dataclass(frozen=True)
class ClearanceConfig:
    """Parameters every planner shares (metres, radians, m/s).

    Clearance: a path keeps robot_radius + obstacle_radius + margin from every obstacle
    centre (7.5 cm square robots: a 0.053 m bounding circle each).
    Field: the pitch the paths stay on (half length and width, corner triangle legs, the
    margin a robot centre keeps from the walls); field_half_length = 0: unbounded. The
    goal areas (depth, half width; 0: none) grown by keep_out_margin are what a field
    robot keeps out of on its own side (a request's ``keep_out``, :mod:`planners.field`).
    Faces (:mod:`planners.approach`): allow_reverse lets a robot drive on its back face;
    face_hysteresis (rad) and face_speed_cost (rad per m/s) weigh a change of face.
    Strikes: an obstacle centred within strike_radius of a goal is what the robot goes to
    (the ball: no robot can stand that close to a goal pose); run_in_points samples the
    run-in.
    """

    robot_radius: float = 0.053
    obstacle_radius: float = 0.053
    margin: float = 0.045  # m: at 1.5 cm robots shoved in every scrum (README, "Matches")
    field_half_length: float = 0.0
    field_half_width: float = 0.0
    field_corner: float = 0.0
    field_margin: float = 0.045
    field_goal_area_depth: float = 0.0
    field_goal_area_half_width: float = 0.0
    keep_out_margin: float = 0.054  # m: the robot's half-diagonal (53.03 mm), rounded up
    allow_reverse: bool = True
    face_hysteresis: float = 0.3
    face_speed_cost: float = 1.0
    strike_radius: float = 0.07
    run_in_points: int = 8

    @property
    def clearance(self) -> float:
        """Required centre-to-centre distance."""
        return self.robot_radius + self.obstacle_radius + self.margin

    @property
    def field(self) -> Field:
        return Field(
            self.field_half_length, self.field_half_width, self.field_corner, self.field_margin
        )

    def __post_init__(self) -> None:
        for f in dataclasses.fields(self):
            value = getattr(self, f.name)
            if isinstance(value, bool):
                continue
            if isinstance(value, int | float) and not math.isfinite(value):
                raise ValueError(f"{f.name} must be finite, got {value!r}")
            if isinstance(value, int | float) and value < 0 and f.name not in _SIGNED:
                raise ValueError(f"{f.name} must be >= 0, got {value!r}")
        if self.run_in_points < 1:
            raise ValueError(f"run_in_points must be >= 1, got {self.run_in_points}")


# Parameters that may legitimately be negative.
_SIGNED = {"lam"}


def make_config(cls: type, params: dict[str, Any], planner: str):
    """Instantiate a frozen config, refusing unknown keys and badly typed values by name."""
    fields = {f.name: f for f in dataclasses.fields(cls)}
    unknown = sorted(set(params) - set(fields))
    if unknown:
        raise ValueError(
            f"unknown parameter(s) {unknown} for planner {planner!r}; valid: {sorted(fields)}"
        )
    typed = {}
    for key, value in params.items():
        default = fields[key].default
        try:
            if isinstance(default, bool):
                if not isinstance(value, bool | np.bool_):
                    raise TypeError
                typed[key] = bool(value)
            elif isinstance(default, int):
                if isinstance(value, bool) or int(value) != value:
                    raise TypeError
                typed[key] = int(value)
            else:
                typed[key] = float(value)
        except (TypeError, ValueError) as exc:
            kind = type(default).__name__
            raise ValueError(
                f"parameter {key}={value!r} for planner {planner!r} must be {kind}"
            ) from exc
    try:
        return cls(**typed)
    except ValueError as exc:
        raise ValueError(f"planner {planner!r}: {exc}") from None


@dataclasses.dataclass(frozen=True)
class Request:
    """A validated batch: starts (B, 4), goals (B, 3), obstacles (B, k, 2) float64; run_in
    (B,) m >= 0; faces (B,) hints in {-1, 0, +1} (0: none); keep_out (B,) the side (±1)
    of the goal area each robot keeps out of (0: none); touch (B,) int: how many of the
    last obstacles the robot may touch at its goal (the ball it plays, given after the
    robots, and any robot the caller lets it contest the ball with), 0: none."""

    starts: np.ndarray
    goals: np.ndarray
    obstacles: np.ndarray
    run_in: np.ndarray
    faces: np.ndarray
    keep_out: np.ndarray | None = None
    touch: np.ndarray | None = None

    def __post_init__(self) -> None:
        if self.keep_out is None:
            object.__setattr__(self, "keep_out", np.zeros(len(self), dtype=np.intp))
        if self.touch is None:
            object.__setattr__(self, "touch", np.zeros(len(self), dtype=np.intp))

    def __len__(self) -> int:
        return self.starts.shape[0]


def make_request(
    starts,
    goals,
    obstacles=None,
    run_in=None,
    faces=None,
    keep_out=None,
    balls=None,
    push=None,
) -> Request:
    """Validate and normalise a batch (errors name the bad value); ``balls`` (B, 2) or
    (2,): the ball each robot plays, added after its obstacles; ``push`` (B, k) or (k,)
    booleans: the obstacles each robot may push at its goal (moved just before the ball)."""
    s, g = _validate.batch_arrays(starts, goals)
    B = s.shape[0]
    obs = _validate.obstacles(obstacles, batch=B)
    flag = np.zeros(B, dtype=np.intp)
    if push is not None:
        mask = _validate.push_mask(push, B, obs.shape[1], balls is not None)
        order = np.argsort(mask, axis=1, kind="stable")  # the pushed last, in their order
        obs = np.take_along_axis(obs, order[:, :, None], axis=1)
        flag += mask.sum(axis=1)
    if balls is not None:
        obs = np.concatenate([obs, _validate.balls(balls, B)[:, None, :]], axis=1)
        flag += 1
    return Request(
        s,
        g,
        obs,
        _validate.run_in(run_in, B),
        _validate.faces(faces, B),
        _validate.faces(keep_out, B, "keep_out"),
        flag,
    )


class Planner(ABC):
    """plan(start=(x, y, θ, v), goal=(x, y, θg), obstacles=(k, 2), run_in=L, face=hint)."""

    name: ClassVar[str] = ""
    Config: ClassVar[type] = ClearanceConfig

    def __init__(self, **params: Any) -> None:
        self.config = make_config(self.Config, params, self.name)

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.config})"

    @abstractmethod
    def _plan_arrays(self, req: Request) -> PathBatch:
        """Plan a validated request."""

    def joint_key(self) -> tuple | None:
        """Planners returning equal keys can plan together in one call (``_plan_joint``);
        None: this planner plans alone."""
        return None

    @classmethod
    def _plan_joint(cls, parts: list[tuple[Planner, Request]]) -> list[PathBatch]:
        """Plan requests of planners with equal joint keys at once, one batch each."""
        raise NotImplementedError(f"{cls.__name__} does not plan jointly")

    def plan(
        self,
        start,
        goal,
        obstacles=None,
        *,
        ball=None,
        run_in: float = 0.0,
        face: int = 0,
        keep_out: int = 0,
        push=(),
    ) -> Path:
        """One path: start (x, y, θ, v), goal (x, y, θg), obstacles (k, 2) the other
        robots; ball (x, y): the ball the robot plays (an obstacle it may touch at its
        goal), None for none; run_in m of straight approach on the goal heading; face: the
        face driven last (for hysteresis: pass the previous path's ``face``), 0 for none;
        keep_out: the side (±1) of the goal area to keep out of (0: none); push: indices
        of the obstacles contesting the ball that the robot may push to reach its goal
        (needs ``ball``; each is touched only within the clearance of the goal, as the
        ball is: :func:`planners.approach.touchable`)."""
        arrays = _validate.one_robot(start, goal, obstacles, ball, run_in, face, keep_out, push)
        return self._plan_one(*arrays)

    def _plan_one(self, *arrays: np.ndarray) -> Path:
        """The path of one robot's validated arrays (``_validate.one_robot``); a planner
        may plan it without a batch around it."""
        return self._plan_arrays(Request(*arrays))[0]

    def plan_batch(
        self,
        starts,
        goals,
        obstacles=None,
        *,
        balls=None,
        run_in=None,
        faces=None,
        keep_out=None,
        push=None,
    ) -> PathBatch:
        """B paths at once: starts (B, 4), goals (B, 3), obstacles (B, k, 2) or (k, 2),
        balls (B, 2) or (2,) the ball each plays (None: none), run_in (B,) or a scalar,
        faces (B,) hints, keep_out (B,) sides, push (B, k) or (k,) booleans: the
        obstacles each may push at its goal (needs balls; see :meth:`plan`); a PathBatch."""
        return self._plan_arrays(
            make_request(starts, goals, obstacles, run_in, faces, keep_out, balls, push)
        )
