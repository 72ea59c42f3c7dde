"""The paper's Fig. 4 scene on the pitch, as a strike: the robot goes to the ball past two
obstacles and strikes it towards the +x goal.

Paper units (robot (300, 100), virtual point (200, 400) ahead of its velocity, obstacles
(400, 600) and (600, 500), ball (800, 700)) are scaled by ``scale`` m per unit about the
scene's centre (500, 400), which lands on the centre spot. Seed 0 is the scene itself, the
robot moving at ``speed`` towards the virtual point; every other seed moves each
position by up to ``jitter`` m, turns the start heading by up to ``heading_jitter_deg``
and draws the start speed from [0, ``speed``].
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from mirosot_sim.pitch import Pitch
from mirosot_sim.scenarios.strike import StrikeScene

ROBOT, VIRTUAL, BALL = (300.0, 100.0), (200.0, 400.0), (800.0, 700.0)
OBSTACLES = ((400.0, 600.0), (600.0, 500.0))
CENTRE = (500.0, 400.0)


@dataclass(frozen=True)
class Fig4Suite:
    """How Fig. 4 scenes are drawn (m per paper unit, m, degrees, m/s, s)."""

    scale: float = 0.002
    jitter: float = 0.05
    heading_jitter_deg: float = 15.0
    speed: float = 0.5
    seconds: float = 6.0
    wander_speed: float = 0.0  # the obstacles stand still
    wander_period: tuple[float, float] = (1.0, 1.0)


def _on_pitch(p: tuple[float, float], scale: float) -> np.ndarray:
    return np.array([(p[0] - CENTRE[0]) * scale, (p[1] - CENTRE[1]) * scale])


def fig4_scene(seed: int, pitch: Pitch, suite: Fig4Suite) -> StrikeScene:
    """Scene ``seed`` (0: the paper's own)."""
    rng = np.random.default_rng([seed, 4])
    pts = [_on_pitch(p, suite.scale) for p in (ROBOT, VIRTUAL, BALL, *OBSTACLES)]
    robot, virtual, ball, *obstacles = pts
    heading = math.atan2(virtual[1] - robot[1], virtual[0] - robot[0])
    speed = suite.speed
    if seed != 0:
        robot, ball, *obstacles = (
            p + rng.uniform(-suite.jitter, suite.jitter, 2) for p in (robot, ball, *obstacles)
        )
        heading += math.radians(rng.uniform(-suite.heading_jitter_deg, suite.heading_jitter_deg))
        speed = float(rng.uniform(0.0, suite.speed))
    return StrikeScene(
        "fig4",
        seed,
        (float(robot[0]), float(robot[1]), float(math.remainder(heading, 2 * math.pi)), speed),
        (float(ball[0]), float(ball[1]), 0.0, 0.0),
        (pitch.half_length, 0.0),
        tuple((float(p[0]), float(p[1]), 0.0) for p in obstacles),
        (False,) * len(obstacles),
    )
