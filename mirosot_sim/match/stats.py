"""Per-team match statistics, accumulated frame by frame from world snapshots."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

from mirosot_sim.pitch import Pitch
from mirosot_sim.state import TEAMS, WorldState


@dataclass
class TeamStats:
    """One team's numbers over a match."""

    goals: int = 0
    shots: int = 0  # kicks whose line runs into the opponent's goal mouth
    possession: float = 0.0  # share of the frames in which either team had the ball
    distance_m: float = 0.0  # travelled by all its robots
    collisions: int = 0  # robot-robot contacts begun by or against its robots
    planner_us_per_replan: float = 0.0
    replans: int = 0

    def to_dict(self) -> dict:
        return asdict(self)


class StatsKeeper:
    """Updates :class:`TeamStats` from consecutive snapshots of the same play."""

    def __init__(
        self,
        pitch: Pitch,
        sizes: dict[str, int],
        robot_size: float,
        robot_radius: float,
        ball_radius: float,
    ):
        self.pitch = pitch
        self.teams = {t: TeamStats() for t in TEAMS}
        self._owner = np.array([0] * sizes["blue"] + [1] * sizes["yellow"])
        self.touch = robot_radius + ball_radius + 0.02  # m: "has the ball"
        self.contact = robot_size * 1.05  # centre distance of two touching robots
        self._held = [0, 0]
        n = len(self._owner)
        self._i, self._j = np.triu_indices(n, 1)  # every robot pair once
        oi, oj = self._owner[self._i], self._owner[self._j]
        self._involves = [(oi == k) | (oj == k) for k in (0, 1)]
        self._touching = np.zeros(len(self._i), dtype=bool)

    def update(self, before: WorldState, after: WorldState, sides: dict[str, int]) -> None:
        """Count one frame of play from ``before`` to ``after`` (no restart in between)."""
        a, b = before.all_robots(), after.all_robots()
        if len(b) == 0:
            return
        bx, by = b[:, 0], b[:, 1]
        moved = np.bincount(self._owner, weights=np.hypot(bx - a[:, 0], by - a[:, 1]), minlength=2)
        ball_x, ball_y, vx, vy = after.ball.tolist()
        gap = np.hypot(bx - ball_x, by - ball_y)
        near = int(gap.argmin())
        holder = int(self._owner[near]) if gap[near] < self.touch else -1
        if holder >= 0:
            self._held[holder] += 1
        # robot-robot contacts that begin this frame
        i, j = self._i, self._j
        dx, dy = bx[i] - bx[j], by[i] - by[j]
        touching = dx * dx + dy * dy < self.contact * self.contact
        onsets = touching & ~self._touching
        self._touching = touching
        if onsets.any():
            for k, team in enumerate(TEAMS):
                self.teams[team].collisions += int((onsets & self._involves[k]).sum())
        for k, team in enumerate(TEAMS):
            self.teams[team].distance_m += float(moved[k])
        kicked = math.hypot(vx, vy) - math.hypot(before.ball[2], before.ball[3]) > 0.3
        if kicked and holder >= 0:
            team = TEAMS[holder]
            line = -sides[team] * self.pitch.half_length  # the goal it attacks
            if vx != 0 and (line - ball_x) / vx > 0:
                y_at = ball_y + vy * (line - ball_x) / vx
                if abs(y_at) < self.pitch.goal_half_width:
                    self.teams[team].shots += 1

    def finish(self, goals: dict[str, int], clocks: dict[str, tuple[float, int]]) -> dict:
        """Final per-team statistics as plain dicts."""
        held = sum(self._held)
        for k, team in enumerate(TEAMS):
            s = self.teams[team]
            s.goals = goals[team]
            s.possession = float(self._held[k] / held) if held else 0.0
            us, n = clocks[team]
            s.planner_us_per_replan, s.replans = us, n
        return {t: s.to_dict() for t, s in self.teams.items()}
