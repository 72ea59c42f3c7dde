"""Reward terms, each weighted by :class:`~mirosot_sim.envs.config.RewardWeights` and
returned one by one in ``info["reward_terms"]`` (the reward is their sum).

| term | per env step |
|---|---|
| ``goal_for`` | + weight × goals the agent's team scored |
| ``goal_against`` | − weight × goals it conceded |
| ``ball_progress`` | + weight × metres the ball came nearer the attacked goal's centre |
| ``approach`` | + weight × metres the driven robot nearest the ball came nearer it |
| ``energy`` | − weight × mean over driven robots of (set-point / max)², times the step's seconds |
| ``contacts`` | − weight × robot-robot contacts begun by or against the agent's team's robots |
| ``penalty_conceded`` | − weight × penalty kicks given against the agent's team |
| ``success`` | + weight when a drill is done (GoToBall: at the ball with the hitting angle) |
| ``alignment`` | + weight × change of cos(robot→ball, ball→goal), first driven robot |

Distances are measured on the true state (not the noisy one the agent sees). A step in
which the referee restarted play (a kick-off, free ball, goal kick, penalty or separation)
pays no progress, approach or alignment: teleports are not earned.
"""

from __future__ import annotations

import math

import numpy as np

from mirosot_sim.envs.config import RewardWeights
from mirosot_sim.match import Match
from mirosot_sim.state import TEAMS

TERMS = (
    "goal_for",
    "goal_against",
    "ball_progress",
    "approach",
    "energy",
    "contacts",
    "penalty_conceded",
    "success",
    "alignment",
)
RESTARTS = frozenset(("kickoff", "free_ball", "goal_kick", "penalty_kick", "separation"))


class RewardTracker:
    """Accumulates one agent's reward terms over an env step's frames."""

    def __init__(self, match: Match, team: str, driven: list[int], weights: RewardWeights):
        self.match, self.team, self.driven = match, team, np.array(driven, dtype=int)
        self.other = TEAMS[1 - TEAMS.index(team)]
        self.w = weights
        self.wmax2 = match.world.robot.max_wheel_speed**2
        self.dt = match.world.control_dt
        self.reset()

    def reset(self) -> None:
        """Start an episode (after the match was reset and placed)."""
        self._pot = self._potentials()
        self._collisions = self.match.stats.teams[self.team].collisions
        self._clear()

    def _clear(self) -> None:
        self._goals_for = self._goals_against = self._penalties = 0
        self._restarted = False
        self._energy = 0.0
        self.success = False

    def _potentials(self) -> tuple[float, float, float]:
        """(ball to attacked goal, nearest driven robot to ball, alignment cosine)."""
        s = self.match.world.state()
        gx = -self.match.referee.sides[self.team] * self.match.world.pitch.half_length
        bx, by = float(s.ball[0]), float(s.ball[1])
        r = s.robots[self.team][self.driven]
        d = np.hypot(r[:, 0] - bx, r[:, 1] - by)
        ux, uy = bx - float(r[0, 0]), by - float(r[0, 1])
        vx, vy = gx - bx, -by
        norm = math.hypot(ux, uy) * math.hypot(vx, vy)
        align = (ux * vx + uy * vy) / norm if norm > 1e-12 else 0.0
        return math.hypot(gx - bx, by), float(d.min()), align

    def frame(self, events) -> None:
        """Count one played frame: its referee events and the driven robots' set-points."""
        for e in events:
            if e.kind == "goal":
                if e.team == self.team:
                    self._goals_for += 1
                else:
                    self._goals_against += 1
            elif e.kind == "penalty_kick" and e.team == self.other:
                self._penalties += 1
            if e.kind in RESTARTS or e.kind == "half_time":
                self._restarted = True
        cmd = self.match.world.state().commands[self.team][self.driven]
        self._energy += float(np.mean(cmd * cmd)) / self.wmax2 * self.dt

    def finish(self) -> tuple[float, dict[str, float]]:
        """The step's reward and its weighted terms; starts the next step."""
        w = self.w
        pot = self._potentials()
        if self._restarted:
            progress = approach = align = 0.0
        else:
            progress = self._pot[0] - pot[0]
            approach = self._pot[1] - pot[1]
            align = pot[2] - self._pot[2]
        self._pot = pot
        collisions = self.match.stats.teams[self.team].collisions
        contacts, self._collisions = collisions - self._collisions, collisions
        terms = {
            "goal_for": w.goal_for * self._goals_for,
            "goal_against": -w.goal_against * self._goals_against,
            "ball_progress": w.ball_progress * progress,
            "approach": w.approach * approach,
            "energy": -w.energy * self._energy,
            "contacts": -w.contacts * contacts,
            "penalty_conceded": -w.penalty_conceded * self._penalties,
            "success": w.success * float(self.success),
            "alignment": w.alignment * align,
        }
        self._clear()
        return float(sum(terms.values())), terms
