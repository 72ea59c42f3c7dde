"""Planner interface and config handling shared by every planner."""

from __future__ import annotations

import dataclasses
import math
from abc import ABC, abstractmethod
from typing import Any, ClassVar

import numpy as np

from . import _validate
from .path import Path, PathBatch


@dataclasses.dataclass(frozen=True)
class ClearanceConfig:
    """Clearance parameters common to all planners (metres by default).

    A path is clear when every obstacle centre stays at least
    robot_radius + obstacle_radius + margin from it (7.5 cm square robots: 0.053 m each).
    """

    robot_radius: float = 0.053
    obstacle_radius: float = 0.053
    margin: float = 0.015

    @property
    def clearance(self) -> float:
        """Required centre-to-centre distance."""
        return self.robot_radius + self.obstacle_radius + self.margin

    def __post_init__(self) -> None:
        for f in dataclasses.fields(self):
            value = getattr(self, f.name)
            if isinstance(value, bool):
                continue
            if isinstance(value, int | float) and not math.isfinite(value):
                raise ValueError(f"{f.name} must be finite, got {value!r}")
            if isinstance(value, int | float) and value < 0 and f.name not in _SIGNED:
                raise ValueError(f"{f.name} must be >= 0, got {value!r}")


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
    return cls(**typed)


class Planner(ABC):
    """plan(start=(x, y, theta, v), goal=(x, y, theta), obstacles=(k, 2)) -> Path."""

    name: ClassVar[str] = ""
    Config: ClassVar[type] = ClearanceConfig

    def __init__(self, **params: Any) -> None:
        self.config = make_config(self.Config, params, self.name)

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.config})"

    @abstractmethod
    def _plan_arrays(self, starts: np.ndarray, goals: np.ndarray, obs: np.ndarray) -> PathBatch:
        """Plan validated arrays: starts (B, 4), goals (B, 3), obstacles (B, k, 2)."""

    def joint_key(self) -> tuple | None:
        """Planners returning equal keys can plan together in one call (``_plan_joint``);
        None: this planner plans alone."""
        return None

    @classmethod
    def _plan_joint(cls, parts: list) -> list[PathBatch]:
        """Plan (planner, starts, goals, obstacles) requests with equal joint keys at once."""
        raise NotImplementedError(f"{cls.__name__} does not plan jointly")

    def plan(self, start, goal, obstacles=None) -> Path:
        """Plan one path: start (x, y, theta, v), goal (x, y, theta), obstacles (k, 2)."""
        s, g = _validate.start_goal(start, goal)
        obs = _validate.obstacles(obstacles)
        return self._plan_arrays(np.array([s]), np.array([g]), obs[None])[0]

    def plan_batch(self, starts, goals, obstacles=None) -> PathBatch:
        """Plan B paths in one vectorised pass: starts (B, 4), goals (B, 3), obstacles
        (B, k, 2) or (k, 2); a PathBatch (a sequence of Path)."""
        s, g = _validate.batch_arrays(starts, goals)
        obs = _validate.obstacles(obstacles, batch=s.shape[0])
        return self._plan_arrays(s, g, obs)
