"""Action types: what the agent's numbers mean for the robots it drives.

``wheels``: a Box in [-1, 1] of shape (2k,), [left, right] per driven robot in order,
scaled to ``max_wheel_speed`` (rad/s) and held for the env step's frames.
``target``: a Box in [-1, 1] of shape (4k,), [x, y, θ, speed] per driven robot: the target
pose in the agent's frame (x × half length, y × half width, θ × π) and the arrival speed
((speed + 1) / 2 × top speed); the robot's own planner and the controller chase it every
frame. Values outside [-1, 1] are clipped; a NaN or infinity raises ``ValueError`` naming
the robot, a wrong shape one saying the shape expected. Nothing is applied before the
whole action has been checked.
"""

from __future__ import annotations

import math

import numpy as np
from gymnasium import spaces

from mirosot_sim.envs.mirror import pose_to_world
from mirosot_sim.match import Command, Match, Overrides, TargetCommand, WheelCommand


class ActionType:
    """Turns an agent's array into the match's commands for ``robots`` [(team, index)]."""

    width = 0  # numbers per robot
    layout = ""

    def __init__(self, match: Match, robots: list[tuple[str, int]]):
        self.match = match
        self.robots = list(robots)
        self.shape = (self.width * len(self.robots),)
        self.space = spaces.Box(-1.0, 1.0, shape=self.shape, dtype=np.float32)
        teams = {t for t, _ in self.robots}
        self._team = teams.pop() if len(teams) == 1 else None  # one team: the fast path
        self._idx = np.array([i for _, i in self.robots], dtype=int)

    def check(self, action) -> np.ndarray:
        """The action as (k, width) floats in [-1, 1]; raises on a wrong shape or NaN."""
        try:
            a = np.asarray(action, dtype=float)
        except (TypeError, ValueError):
            raise ValueError(
                f"action must be an array of shape {self.shape} ({self.layout} per robot), "
                f"got {action!r}"
            ) from None
        if a.shape == self.shape and math.isfinite(float(a.sum())):  # all finite: the fast path
            rows = a.reshape(len(self.robots), self.width)
            return np.minimum(np.maximum(rows, -1.0), 1.0)
        if a.shape != self.shape:
            raise ValueError(
                f"action must have shape {self.shape} ({self.layout} for each of "
                f"{len(self.robots)} robot(s)), got shape {a.shape}"
            )
        rows = a.reshape(len(self.robots), self.width)
        finite = np.isfinite(rows).all(axis=1)
        if not finite.all():
            k = int(np.flatnonzero(~finite)[0])
            team, i = self.robots[k]
            raise ValueError(
                f"action for robot {team} {i} (entries {k * self.width}..."
                f"{(k + 1) * self.width - 1}) must be finite, got {rows[k].tolist()}"
            )
        return np.clip(rows, -1.0, 1.0)

    def commands(self, action, sides: dict[str, int]) -> dict[tuple[str, int], Command]:
        """The match commands ``{(team, index): command}`` for an action (checked first)."""
        raise NotImplementedError

    def overrides(self, action, sides: dict[str, int]) -> Overrides:
        """The validated commands, ready for :meth:`Match.step` (reused over the frames)."""
        return self.match.commands(self.commands(action, sides))


class WheelsAction(ActionType):
    width = 2
    layout = "[left, right]"

    def commands(self, action, sides: dict[str, int]) -> dict[tuple[str, int], Command]:
        rows = (self.check(action) * self.match.world.robot.max_wheel_speed).tolist()
        return {r: WheelCommand(lr[0], lr[1]) for r, lr in zip(self.robots, rows, strict=True)}

    def overrides(self, action, sides: dict[str, int]) -> Overrides:
        """As :meth:`commands`, already validated (a fast path: the rows are checked here)."""
        if self._team is None:
            return self.match.commands(self.commands(action, sides))
        rows = self.check(action) * self.match.world.robot.max_wheel_speed
        return Overrides.of_wheels(self._team, self._idx, rows)


class TargetAction(ActionType):
    width = 4
    layout = "[x, y, theta, speed]"

    def commands(self, action, sides: dict[str, int]) -> dict[tuple[str, int], Command]:
        rows = self.check(action).tolist()
        w = self.match.world
        hl, hw, top = w.pitch.half_length, w.pitch.half_width, w.robot.max_speed
        out = {}
        for (team, i), (x, y, th, v) in zip(self.robots, rows, strict=True):
            wx, wy, wth = pose_to_world(x * hl, y * hw, th * math.pi, sides[team])
            out[(team, i)] = TargetCommand(wx, wy, wth, (v + 1.0) / 2.0 * top)
        return out


ACTIONS: dict[str, type[ActionType]] = {"wheels": WheelsAction, "target": TargetAction}
