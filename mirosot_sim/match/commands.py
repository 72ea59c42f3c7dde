"""What an outside controller (an agent, a test, a script) can tell a match's robots to do.

``Match.step(actions)`` takes a mapping ``{(team, index): command}``: a robot not in it is
played by its built-in team. A :class:`WheelCommand` replaces the team's wheel set-points
for that robot; a :class:`TargetCommand` replaces the target pose and arrival speed the
team's tactics chose, *before* planning, so the robot's own planner and the controller
reach it.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from mirosot_sim.pitch import Pitch
from mirosot_sim.state import TEAMS
from mirosot_sim.team.tactics import clamp_to_pitch


@dataclass(frozen=True)
class WheelCommand:
    """Wheel set-points for one frame, rad/s; clipped to ±max_wheel_speed by the world."""

    left: float
    right: float


@dataclass(frozen=True)
class TargetCommand:
    """A target pose (m, m, rad) and an arrival speed (m/s, ≥ 0) for the robot's planner.

    The point is pulled inside the field (a robot's radius from the walls) and the speed
    clipped to [0, top speed]: a planner cannot aim through a wall.
    """

    x: float
    y: float
    theta: float
    speed: float = 0.0


Command = WheelCommand | TargetCommand


@dataclass(frozen=True)
class Overrides:
    """Validated commands, per team: robot indices (k,) and values, ready to apply."""

    wheels: dict[str, tuple[np.ndarray, np.ndarray]]  # (k,), (k, 2) [left, right] rad/s
    targets: dict[str, tuple[np.ndarray, np.ndarray]]  # (k,), (k, 4) [x, y, θ, speed]

    @classmethod
    def of_wheels(cls, team: str, indices: np.ndarray, speeds: np.ndarray) -> Overrides:
        """Wheel set-points (k, 2) [left, right] rad/s for robots ``indices`` of ``team``
        that the caller has already checked (finite; the world clips them to its maximum)."""
        return cls(
            wheels={team: (np.asarray(indices, dtype=int), np.asarray(speeds, float))}, targets={}
        )

    def merged(self, other: Overrides) -> Overrides:
        """Both sets of commands; a robot commanded by both is refused (``ValueError``)."""
        out: list[dict[str, tuple[np.ndarray, np.ndarray]]] = []
        for mine, theirs in ((self.wheels, other.wheels), (self.targets, other.targets)):
            d = dict(mine)
            for team, (idx, vals) in theirs.items():
                if team in d:
                    d[team] = (
                        np.concatenate([d[team][0], idx]),
                        np.concatenate([d[team][1], vals]),
                    )
                else:
                    d[team] = (idx, vals)
            out.append(d)
        for team in TEAMS:
            idx = [got[team][0] for got in out if team in got]
            every = np.concatenate(idx) if idx else np.zeros(0, dtype=int)
            if len(np.unique(every)) != len(every):
                twice = sorted({int(i) for i in every if (every == i).sum() > 1})
                raise ValueError(f"robots {team} {twice} are given two commands at once")
        return Overrides(wheels=out[0], targets=out[1])

    def drives_all(self, team: str, n: int) -> bool:
        """True when every robot of the team (of ``n``) has a wheel command: nothing of the
        built-in team's is needed then, and its planning can be skipped."""
        got = self.wheels.get(team)
        return n > 0 and got is not None and len(got[0]) == n


def _finite(key: tuple[str, int], names: tuple[str, ...], values: tuple) -> list[float]:
    out = []
    for name, v in zip(names, values, strict=True):
        if isinstance(v, bool) or not isinstance(v, numbers.Real) or not math.isfinite(v):
            raise ValueError(f"robot {key[0]} {key[1]}: {name} must be a finite number, got {v!r}")
        out.append(float(v))
    return out


def validate(
    actions: Mapping[tuple[str, int], Command],
    sizes: dict[str, int],
    pitch: Pitch,
    margin: float,
    top_speed: float,
) -> Overrides:
    """Check every command before any is applied (a bad one changes nothing) and group
    them per team; raises ``ValueError`` naming the robot. Targets are pulled ``margin`` m
    inside the field and their speeds clipped to [0, ``top_speed``]."""
    wheels: dict[str, tuple[list[int], list[list[float]]]] = {}
    targets: dict[str, tuple[list[int], list[list[float]]]] = {}
    for key, cmd in actions.items():
        if not (isinstance(key, tuple) and len(key) == 2 and key[0] in TEAMS):
            raise ValueError(f"action keys are (team, index) with team in {TEAMS}, got {key!r}")
        team, i = key
        n = sizes[team]
        if isinstance(i, bool) or not isinstance(i, numbers.Integral) or not 0 <= i < n:
            raise ValueError(f"no robot {team} {i!r}: {team} has robots 0..{n - 1}")
        if isinstance(cmd, WheelCommand):
            vals = _finite(key, ("left", "right"), (cmd.left, cmd.right))
            idx, rows = wheels.setdefault(team, ([], []))
        elif isinstance(cmd, TargetCommand):
            vals = _finite(key, ("x", "y", "theta", "speed"), (cmd.x, cmd.y, cmd.theta, cmd.speed))
            vals[0], vals[1] = clamp_to_pitch(vals[0], vals[1], pitch, margin)
            vals[3] = min(max(vals[3], 0.0), top_speed)
            idx, rows = targets.setdefault(team, ([], []))
        else:
            raise ValueError(
                f"robot {team} {i}: a command is a WheelCommand or a TargetCommand, got {cmd!r}"
            )
        idx.append(int(i))
        rows.append(vals)

    def pack(d: dict, width: int) -> dict[str, tuple[np.ndarray, np.ndarray]]:
        return {
            t: (np.array(idx, dtype=int), np.array(rows, dtype=float).reshape(-1, width))
            for t, (idx, rows) in d.items()
        }

    return Overrides(wheels=pack(wheels, 2), targets=pack(targets, 4))
