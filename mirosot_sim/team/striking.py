"""The strike geometry of this simulator's robot and ball (``planners.strike``)."""

from __future__ import annotations

import math

from mirosot_sim.config import GRAVITY, LeagueConfig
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
