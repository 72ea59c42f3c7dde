"""The world-state snapshot every consumer reads: numpy arrays, no pymunk objects."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

TEAMS = ("blue", "yellow")

# columns of WorldState.robots[team]
X, Y, THETA, VX, VY, OMEGA = range(6)


def wrap_angle(a: np.ndarray | float) -> np.ndarray | float:
    """Wrap radians to (-π, π]."""
    w = np.pi - np.mod(np.pi - np.asarray(a, dtype=float), 2 * np.pi)
    return float(w) if np.ndim(w) == 0 else w


@dataclass(frozen=True)
class WorldState:
    """One instant of the match (SI units; arrays are read-only).

    ``ball``: (4,) [x, y, vx, vy]; ``robots[team]``: (n, 6) [x, y, θ, vx, vy, ω];
    ``wheels[team]``: (n, 2) [left, right] actual wheel speeds (rad/s);
    ``commands[team]``: (n, 2) [left, right] wheel set-points (rad/s).
    """

    t: float
    frame: int
    ball: np.ndarray
    robots: dict[str, np.ndarray]
    wheels: dict[str, np.ndarray]
    commands: dict[str, np.ndarray]
    score: dict[str, int] = field(default_factory=lambda: {t: 0 for t in TEAMS})

    def __post_init__(self) -> None:
        arrays = [self.ball, *self.robots.values(), *self.wheels.values()]
        for a in [*arrays, *self.commands.values()]:
            a.flags.writeable = False

    @classmethod
    def of_read_only(cls, t, frame, ball, robots, wheels, commands, score) -> WorldState:
        """A snapshot of arrays that are already read-only (the world's own, made every
        frame): the same object, without the dataclass's per-field set-up."""
        out = cls.__new__(cls)
        out.__dict__.update(
            t=t, frame=frame, ball=ball, robots=robots, wheels=wheels, commands=commands,
            score=score,
        )  # fmt: skip
        return out

    def team_size(self, team: str) -> int:
        return self.robots[team].shape[0]

    def all_robots(self) -> np.ndarray:
        """(n_blue + n_yellow, 6), blue first (read-only: made once per snapshot, which
        the observers, the statistics and the referee all read every frame)."""
        out = self.__dict__.get("_all")
        if out is None:
            out = np.concatenate([self.robots[t] for t in TEAMS])
            out.flags.writeable = False
            object.__setattr__(self, "_all", out)
        return out


def robot_corners(robots: np.ndarray, size: float) -> np.ndarray:
    """(n, 4, 2) corners of square robots of side ``size`` (m) from (n, ≥3) [x, y, θ] rows."""
    h = size / 2
    local = np.array([[h, h], [-h, h], [-h, -h], [h, -h]])
    c, s = np.cos(robots[:, THETA]), np.sin(robots[:, THETA])
    rot = np.stack([np.stack([c, -s], -1), np.stack([s, c], -1)], -2)  # (n, 2, 2)
    return robots[:, None, :2] + np.einsum("nij,kj->nki", rot, local)


# the phases of the game a team is told of: a restart, from the referee's placement until the
# ball is played (see GameState), or open play
PHASES = ("kickoff", "free_ball", "penalty_kick", "goal_kick", "play")
RESTARTS = PHASES[:-1]


@dataclass(frozen=True)
class GameState:
    """Where the game stands, as the referee tells the teams.

    ``phase``: one of :data:`PHASES`; ``team``: the team taking the restart (``None`` for a
    free ball, which both contest, and in play); ``spot``: the restart spot (x, y) m where
    the referee put the ball (``None`` in play); ``since``: the world time (s) the phase
    began. A restart lasts until the ball is ``restart_distance_cm`` from its spot or for
    ``restart_seconds`` at most (the league's ``[rules]``); then it is ``"play"``.
    """

    phase: str
    team: str | None = None
    spot: tuple[float, float] | None = None
    since: float = 0.0

    def __post_init__(self) -> None:
        if self.phase not in PHASES:
            raise ValueError(f"unknown game phase {self.phase!r}; phases are {', '.join(PHASES)}")
        if self.team not in (None, *TEAMS):
            raise ValueError(f"game state team must be 'blue', 'yellow' or None, got {self.team!r}")
        contested = self.phase in ("free_ball", "play")
        if contested != (self.team is None):
            raise ValueError(
                f"a {self.phase} game state has {'no' if contested else 'a'} team, got "
                f"{self.team!r}"
            )
        if (self.phase == "play") != (self.spot is None):
            raise ValueError(
                f"a {self.phase} game state has {'no' if self.phase == 'play' else 'a'} spot"
            )
        if self.spot is not None:  # plain floats, whatever numpy scalars came in
            object.__setattr__(self, "spot", (float(self.spot[0]), float(self.spot[1])))
        object.__setattr__(self, "since", float(self.since))

    @property
    def restart(self) -> bool:
        """True during a kick-off, free ball, penalty kick or goal kick."""
        return self.phase != "play"

    def takes(self, team: str) -> bool:
        """True when ``team`` takes the current restart."""
        return self.restart and self.team == team
