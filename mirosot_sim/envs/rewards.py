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
| ``hit_point`` | + weight × metres the first driven robot came nearer the hitting point |
| ``alignment`` | + weight × change of the first driven robot's heading alignment, near the ball |

The hitting point lies behind the ball, on the line from the attacked goal's centre through
the ball, ``reach`` from the ball's centre (half a robot + the ball's radius + 1.5 cm): a
robot there, facing the goal, is in position to strike. The heading alignment is
|cos(θ − direction ball→goal)| (either face: the robot drives both ways) times closeness,
max(0, 1 − distance to the hitting point / 0.3 m), so that it counts only near the ball.

Distances are measured on the true state (not the noisy one the agent sees). A step in
which the referee restarted play (a kick-off, free ball, goal kick, penalty or separation)
pays no progress, approach, hit point or alignment: teleports are not earned.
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
    "hit_point",
    "alignment",
)
NEAR = 0.3  # m from the hitting point within which the heading's alignment counts
RESTARTS = frozenset(("kickoff", "free_ball", "goal_kick", "penalty_kick", "separation"))


class RewardTracker:
    """Accumulates one agent's reward terms over an env step's frames."""

    def __init__(self, match: Match, team: str, driven: list[int], weights: RewardWeights):
        self.match, self.team, self.driven = match, team, np.array(driven, dtype=int)
        self._driven = [int(i) for i in driven]
        self.other = TEAMS[1 - TEAMS.index(team)]
        self.w = weights
        self.wmax2 = match.world.robot.max_wheel_speed**2
        self.dt = match.world.control_dt
        self.reach = match.world.robot.size / 2 + match.world.ball_radius + 0.015
        # mean of (set-point / max)² over the driven robots' wheels, times a frame's seconds
        self._energy_scale = self.dt / (self.wmax2 * 2 * len(self.driven))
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

    def _potentials(self) -> tuple[float, float, float, float]:
        """(ball to attacked goal, nearest driven robot to ball, first driven robot to the
        hitting point, its heading alignment), m and unitless."""
        s = self.match.world.state()
        gx = -self.match.referee.sides[self.team] * self.match.world.pitch.half_length
        bx, by = s.ball.tolist()[:2]
        rows = s.robots[self.team].tolist()  # plain floats: a team has a handful of robots
        driven = [rows[i] for i in self._driven]
        d = min(math.hypot(r[0] - bx, r[1] - by) for r in driven)
        to_goal = math.hypot(gx - bx, by)
        ux, uy = ((gx - bx) / to_goal, -by / to_goal) if to_goal > 1e-9 else (1.0, 0.0)
        x, y, th = driven[0][:3]
        hit = math.hypot(bx - self.reach * ux - x, by - self.reach * uy - y)
        align = abs(math.cos(th) * ux + math.sin(th) * uy) * max(0.0, 1.0 - hit / NEAR)
        return to_goal, d, hit, align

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
        cmd = self.match.world.state().commands[self.team][self.driven].ravel()
        self._energy += float(cmd @ cmd) * self._energy_scale

    def finish(self) -> tuple[float, dict[str, float]]:
        """The step's reward and its weighted terms; starts the next step."""
        w = self.w
        pot = self._potentials()
        if self._restarted:
            progress = approach = hit = align = 0.0
        else:
            progress = self._pot[0] - pot[0]
            approach = self._pot[1] - pot[1]
            hit = self._pot[2] - pot[2]
            align = pot[3] - self._pot[3]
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
            "hit_point": w.hit_point * hit,
            "alignment": w.alignment * align,
        }
        self._clear()
        return float(sum(terms.values())), terms
