"""The strike suite: one robot must strike the ball towards an aim, among other robots.

Two families, each seeded scene by seeded scene (same seed, same scene, anywhere):

- ``open``: the robot starts anywhere in its own half (blue, attacking +x) at any heading,
  at rest or moving at up to ``max_robot_speed``; the ball lies at rest or rolls at up to
  ``max_ball_speed`` anywhere more than ``wall_gap`` from a wall or a goal line (the
  robots' field ends at the goal line: a ball nearer the line in front of a goal is a
  goal-mouth scramble, not a strike); 0 to ``max_others``
  other robots stand still or wander under random wheel commands, about half of them near
  the straight line from the robot to the ball. The aim is the centre of the goal at +x.
- ``wall``: the ball at rest against a side or end wall, or in a corner; the aim is what
  the team's tactics choose for such a ball (``strike_direction``): towards the +x goal
  where a strike fits the pitch, else the nearest direction that does, along the wall.

Numbers in SI units; the pitch is the league's (middle by default).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from mirosot_sim.pitch import Pitch
from mirosot_sim.team.tactics import strike_direction
from planners import StrikeConfig

FAMILIES = ("open", "wall")
WALL_KINDS = ("side", "end", "corner")  # where a wall-family ball lies


@dataclass(frozen=True)
class StrikeSuite:
    """How the scenes are drawn (m, m/s)."""

    max_robot_speed: float = 1.0
    max_ball_speed: float = 1.0
    wall_gap: float = 0.10
    max_others: int = 5
    near_line: float = 0.15  # lateral offset of the others placed near the direct line
    wander_speed: float = 0.3  # top wheel rim speed of a wandering robot's commands
    wander_period: tuple[float, float] = (0.5, 1.5)  # s between its new commands
    seconds: float = 6.0  # a trial's time limit


@dataclass(frozen=True)
class StrikeScene:
    """One trial: the striker's start [x, y, θ, forward speed], the ball [x, y, vx, vy],
    the aim point, and the other robots [x, y, θ] with whether each wanders; ``wall``:
    where a wall-family ball lies ("side", "end" or "corner"; "" in the open family)."""

    family: str
    seed: int
    robot: tuple[float, float, float, float]
    ball: tuple[float, float, float, float]
    aim: tuple[float, float]
    others: tuple[tuple[float, float, float], ...]
    wander: tuple[bool, ...]
    wall: str = ""


def _free(rng, pts: list, lo, hi, gap: float, pitch: Pitch, margin: float, tries: int = 200):
    """A uniform point in [lo, hi] at least ``gap`` from ``pts`` and ``margin`` inside."""
    for _ in range(tries):
        p = rng.uniform(lo, hi)
        if pitch.wall_distance(p) < margin:
            continue
        if all(math.hypot(p[0] - q[0], p[1] - q[1]) >= gap for q in pts):
            return p
    return None


def _scene(
    family: str,
    seed: int,
    pitch: Pitch,
    suite: StrikeSuite,
    robot_size: float,
    ball_radius: float,
    strike: StrikeConfig | None = None,
) -> StrikeScene:
    rng = np.random.default_rng([seed, FAMILIES.index(family)])
    hl, hw = pitch.half_length, pitch.half_width
    clear_r = robot_size * math.sqrt(0.5) + 0.01  # a robot's bounding circle and a gap
    if family == "open":
        while True:
            gap = suite.wall_gap + ball_radius
            ball = _free(rng, [], (-hl + gap, -hw), (hl - gap, hw), 0.0, pitch, gap)
            robot = _free(rng, [ball], (-hl, -hw), (0.0, hw), 0.25, pitch, clear_r)
            if robot is not None:
                break
        bspeed = rng.uniform(0.0, suite.max_ball_speed) if rng.random() < 0.5 else 0.0
        bdir = rng.uniform(-math.pi, math.pi)
        ball_state = (*ball, bspeed * math.cos(bdir), bspeed * math.sin(bdir))
        aim = (hl, 0.0)
        wall = ""
    else:
        kind = rng.integers(3)  # side wall, end wall, corner
        wall = WALL_KINDS[kind]
        if kind == 0:
            x, y = (
                rng.uniform(-hl + 0.2, hl - 0.2),
                math.copysign(hw - ball_radius - 0.002, rng.uniform(-1, 1)),
            )
        elif kind == 1:
            x = math.copysign(hl - ball_radius - 0.002, rng.uniform(-1, 1))
            y = math.copysign(
                rng.uniform(pitch.goal_half_width + 0.05, hw - 0.15), rng.uniform(-1, 1)
            )
        else:  # against a corner triangle's face
            sx, sy = math.copysign(1.0, rng.uniform(-1, 1)), math.copysign(1.0, rng.uniform(-1, 1))
            along = rng.uniform(-0.02, 0.02)
            off = pitch.corner / 2 + (ball_radius + 0.002) * math.sqrt(0.5)
            x = sx * (hl - off + along * math.sqrt(0.5))
            y = sy * (hw - off - along * math.sqrt(0.5))
        ball = np.array([x, y])
        while True:
            robot = _free(rng, [ball], (-hl, -hw), (hl, hw), 0.3, pitch, clear_r)
            if robot is not None:
                break
        ball_state = (float(x), float(y), 0.0, 0.0)
        th = strike_direction(float(x), float(y), 1, pitch, strike or StrikeConfig())
        aim = (float(x) + math.cos(th), float(y) + math.sin(th))
    speed = rng.uniform(0.0, suite.max_robot_speed) if rng.random() < 0.5 else 0.0
    speed *= 1.0 if rng.random() < 0.7 else -1.0
    robot_state = (
        float(robot[0]),
        float(robot[1]),
        float(rng.uniform(-math.pi, math.pi)),
        float(speed),
    )
    n = int(rng.integers(0, suite.max_others + 1))
    others, wander = [], []
    taken = [np.array(robot_state[:2]), np.array(ball_state[:2])]
    a, b = taken
    for i in range(n):
        if i % 2 == 0:  # near the direct line from the robot to the ball
            t = rng.uniform(0.25, 0.85)
            c = a + t * (b - a)
            u = (b - a) / max(np.linalg.norm(b - a), 1e-9)
            c = c + np.array([-u[1], u[0]]) * rng.uniform(-suite.near_line, suite.near_line)
            lo, hi = c - 0.04, c + 0.04
        else:
            lo, hi = (-hl, -hw), (hl, hw)
        p = _free(rng, taken, lo, hi, 2 * clear_r, pitch, clear_r)
        if p is None:
            continue
        taken.append(p)
        others.append((float(p[0]), float(p[1]), float(rng.uniform(-math.pi, math.pi))))
        wander.append(bool(rng.random() < 0.5))
    return StrikeScene(
        family,
        seed,
        robot_state,
        tuple(float(v) for v in ball_state),
        (float(aim[0]), float(aim[1])),
        tuple(others),
        tuple(wander),
        wall,
    )


def strike_scenes(
    n: int,
    family: str = "open",
    first_seed: int = 0,
    pitch: Pitch | None = None,
    suite: StrikeSuite | None = None,
    robot_size: float = 0.075,
    ball_radius: float = 0.02135,
) -> list[StrikeScene]:
    """Scenes ``first_seed`` .. ``first_seed + n - 1`` of a family."""
    if family not in FAMILIES:
        raise ValueError(f"unknown strike family {family!r}; families: {', '.join(FAMILIES)}")
    if pitch is None:
        from mirosot_sim.config import load_league

        pitch = Pitch.from_config(load_league("middle").pitch)
    suite = suite or StrikeSuite()
    return [
        _scene(family, s, pitch, suite, robot_size, ball_radius)
        for s in range(first_seed, first_seed + n)
    ]
