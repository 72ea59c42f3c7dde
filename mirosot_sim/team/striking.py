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
# clearance of the contact pose and not past it, as the ball is). Matches (bezier_like
# against straight, 20 halves): at 0.10 m goal difference -0.10 [-0.75, +0.55] a game;
# at 0.16 m -0.85 [-1.55, -0.15], at 0.21 m -0.60 [-1.24, +0.04], at 0 -0.90.
CONTEST = 0.10
# One standing still (below STILL m/s) within this of the ball contests it too: it will
# not move off by itself, and waiting for it stalls a striker for good. 0.21 m: the
# clearance, 0.151 m, plus the contact pose's 0.059 m behind the ball (every robot that
# can stand within the clearance of the contact pose).
STILL_CONTEST = 0.21
STILL = 0.1


def contesting(
    bx: float,
    by: float,
    others: list,
    attack: int,
    pitch: Pitch,
    radius: float = CONTEST,
    still_radius: float = STILL_CONTEST,
) -> list[int]:
    """Indices of the robots ``others`` (rows x, y, θ, vx, vy, ...: plain floats)
    contesting the ball at (bx, by) m: centred within ``radius`` of it, or within
    ``still_radius`` and slower than STILL, and not in the goal area of the goal attacked
    (``attack`` ±1: its keeper, whom charging there is a foul)."""
    line, half = pitch.half_length - pitch.goal_area_depth, pitch.goal_area_half_width
    reach = max(radius, still_radius)
    near = []
    for j, row in enumerate(others):
        x, y = row[0], row[1]
        # the box first: most robots are far from the ball
        dx, dy = x - bx, y - by
        if abs(dx) >= reach or abs(dy) >= reach:
            continue
        slow = row[3] * row[3] + row[4] * row[4] < STILL * STILL
        if not (within(dx, dy, radius) or (slow and within(dx, dy, still_radius))):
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
