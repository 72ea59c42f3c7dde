"""The strike geometry of this simulator's robot and ball (``planners.strike``)."""

from __future__ import annotations

import math

import numpy as np

from mirosot_sim.config import GRAVITY, LeagueConfig
from mirosot_sim.pitch import Pitch
from planners import StrikeConfig

# A robot centre keeps this far from the walls on its planned paths (m): a 7.5 cm robot
# driving along a wall clears it, one turning beside it grazes it at most.
FIELD_MARGIN = 0.045


def strike_config(league: LeagueConfig, **overrides: float) -> StrikeConfig:
    """Contact distance, restitution and ball deceleration from the league's robot and
    ball; ``overrides`` set any other :class:`~planners.StrikeConfig` field."""
    robot, ball, pitch = league.robot, league.ball, league.pitch
    radius = ball.diameter_mm / 2000.0
    values = dict(
        contact_distance=robot.size_cm / 200.0 + radius,
        # pymunk multiplies the two shapes' elasticities (the ball's is its wall value)
        restitution=robot.elasticity * ball.wall_restitution,
        ball_decel=ball.rolling_resistance * GRAVITY,
        half_length=pitch.width_cm / 200.0 - radius,
        half_width=pitch.height_cm / 200.0 - radius,
        wall_restitution=ball.wall_restitution,
        ball_radius=radius,
        # a robot this far from a wall can turn beside it: its half-diagonal
        wall_clearance=robot.size_cm / 200.0 * math.sqrt(2.0),
        corner=pitch.corner_cm / 100.0,
    )
    values.update(overrides)
    return StrikeConfig(**values)


# An opponent centred this close to the ball (m) contests it, and a striker may push it
# to play the ball (``Planner.plan``'s ``push``: touched only within the planner's
# clearance of the contact pose and not past it, as the ball is). Matches, bezier_like
# against straight, 20 halves each (seeds 0-9, both colours): goal difference -0.10
# [-0.75, +0.55] a game at 0.10 m; -0.85 [-1.55, -0.15] at 0.16 m, -0.60 [-1.24, +0.04]
# at 0.21 m, -0.90 [-1.45, -0.35] at 0; at 0.10 m plus any opponent standing still
# (under 0.1 m/s) within 0.21 m, -0.70 [-1.43, +0.03] (and 33 halves of seeds 0-16, on
# the penalty aim: -1.15 [-1.77, -0.53], 37:75 goals), though on the strike suite that
# rule raised bezier_like's ok@30° from 351 to 358 and 340 to 344 trials of ~393 (seeds
# 0-199, 200-399): a lone striker's gain, a team's loss. (All at the Bézier paths' old
# 4.5 cm margin; with none, the contact pose is within their clearance less often.)
CONTEST = 0.10


def contesting(
    bx: float, by: float, others: list, attack: int, pitch: Pitch, radius: float = CONTEST
) -> list[int]:
    """Indices of the robots ``others`` (rows x, y, ...: plain floats) contesting the ball
    at (bx, by) m: centred within ``radius`` of it, and not in the goal area of the goal
    attacked (``attack`` ±1: its keeper, whom charging there is a foul)."""
    line, half = pitch.half_length - pitch.goal_area_depth, pitch.goal_area_half_width
    near = []
    for j, row in enumerate(others):
        x, y = row[0], row[1]
        # the box first: most robots are far from the ball
        if abs(x - bx) >= radius or abs(y - by) >= radius or not within(x - bx, y - by, radius):
            continue
        if not (attack * x >= line and abs(y) <= half):
            near.append(j)
    return near


def within(dx: float, dy: float, r: float) -> bool:
    """hypot(dx, dy) < r as numpy's hypot decides it: math.hypot may differ from it by an
    ulp, so at the threshold numpy has the last word (the matches play as they did)."""
    d = math.hypot(dx, dy)
    if abs(d - r) > 1e-12:
        return d < r
    return bool(np.hypot(dx, dy) < r)
