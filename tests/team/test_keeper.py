"""The goalkeeper at its goal line, in the physics: over seeded scenes a lone keeper (the
built-in tactics, bezier_like) never puts the ball into its own goal.

Measured with the keeper before mirosot_sim.team.keeper (main at f2f893f), on the scenes
below: of 40 balls rolling along the goal line into the mouth 3 ended in the keeper's
goal, of 40 balls lying at the goal line 3, of 20 slow balls in its area none; now none.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from mirosot_sim import World
from mirosot_sim.team import Role, Team

SECONDS = 3.0


def along_the_line(rng, side):
    """A ball rolling along the goal line, from beside the mouth into it (0.3-1 m/s)."""
    s = rng.choice([-1.0, 1.0])
    x, y = side * rng.uniform(1.0, 1.075), s * rng.uniform(0.25, 0.5)
    return (x, y, side * rng.normal(0.0, 0.03), -s * rng.uniform(0.3, 1.0))


def lying_at_the_line(rng, side):
    """A ball at rest at the goal line, by the posts or in the mouth."""
    y = rng.uniform(-0.35, 0.35)
    return (side * rng.uniform(1.0, 1.09 if abs(y) < 0.18 else 1.075), y, 0.0, 0.0)


def in_the_area(rng, side):
    """A slow ball in front of the keeper in its penalty area: one it clears."""
    x, y = side * rng.uniform(0.78, 0.99), rng.uniform(-0.38, 0.38)
    return (x, y, *rng.normal(0.0, 0.1, 2))


def own_goals(make, n: int, seed: int = 0) -> tuple[int, int]:
    """(balls that ended in the keeper's own goal, balls it touched) over n scenes."""
    world = World.from_config("middle", blue=1, yellow=1)
    lg, p = world.league, world.pitch
    rng = np.random.default_rng(seed)
    goals = touched = 0
    for k in range(n):
        side = -1 if k % 2 == 0 else 1
        ball = make(rng, side)
        team = Team(
            "blue", 1, p, world.robot, world.ball_radius, lg.ball.rolling_resistance,
            "bezier_like", roles=[Role.GOALKEEPER],
        )  # fmt: skip
        ky = rng.uniform(-0.17, 0.17)
        if abs(ky - ball[1]) < 0.08:  # not on the ball
            ky = ball[1] - math.copysign(0.08, ball[1])
        world.place_robot("yellow", 0, 0.0, 0.8, 0.0)  # parked, out of play
        world.place_robot("blue", 0, side * team.tactics.keeper_line, ky, math.pi / 2)
        world.place_ball(*ball)
        hit = False
        for _ in range(round(SECONDS / world.control_dt)):
            s = world.state()
            wheels = team.act(s.robots["blue"], s.robots["yellow"], s.ball, side, world.control_dt)
            world.set_team_wheel_speeds("blue", wheels)
            world.step(1)
            hit |= 0 in world.contacts.ball_touches()
            if p.in_goal(world.state().ball[:2], side, world.ball_radius):
                goals += 1
                break
        touched += hit
    return goals, touched


@pytest.mark.parametrize(
    "make, n", [(along_the_line, 40), (lying_at_the_line, 40), (in_the_area, 20)]
)
def test_the_keeper_never_puts_the_ball_into_its_own_goal(make, n):
    goals, touched = own_goals(make, n)
    print(make.__name__, "own goals", goals, "of", n, "balls; touched", touched)
    assert touched >= n // 2  # it plays these balls (not a keeper that keeps away)
    assert goals == 0
