"""Go-to-pose suites: one robot must reach a target pose (position and heading) at rest.

Two generators, scene by seeded scene (same seed, same scene, anywhere):

- ``pose``: start and target anywhere on the pitch at least ``min_distance`` apart, any
  headings, the robot at rest or moving at up to ``max_robot_speed`` (either way);
  ``min_others`` .. ``max_others`` other robots, about half of them near the straight line
  from start to target, each wandering (random wheel commands) with probability
  ``wander_share``, else standing still.
- ``passage``: a wall of ``wall_robots`` still robots either side of a gap
  ``min_gap`` .. ``max_gap`` wide (face to face) lies across the way from start to target;
  the way through the gap is straight, the way round the wall is long. The whole figure is
  turned to a random direction and placed anywhere it fits.

The ball lies at rest out of the way (an obstacle like the robots). SI units.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from mirosot_sim.pitch import Pitch
from mirosot_sim.scenarios.strike import _free

GENERATORS = ("pose", "passage")
TRIES = 1000  # draws before a scene that cannot fit (parameters too big) is refused


@dataclass(frozen=True)
class PoseSuite:
    """How ``pose`` scenes are drawn and judged (m, m/s, s, degrees)."""

    min_others: int = 0
    max_others: int = 5
    wander_share: float = 0.5  # chance that each other robot wanders
    near_line: float = 0.15
    min_distance: float = 0.5
    max_robot_speed: float = 1.0
    wander_speed: float = 0.3
    wander_period: tuple[float, float] = (0.5, 1.5)
    position_tolerance: float = 0.03
    heading_tolerance_deg: float = 10.0
    seconds: float = 6.0


@dataclass(frozen=True)
class PassageSuite:
    """How ``passage`` scenes are drawn and judged (m, s, degrees)."""

    min_gap: float = 0.09  # face-to-face width of the passage
    max_gap: float = 0.20
    wall_robots: int = 2  # on each side of the gap (a league's team has at most 5)
    wall_spacing: float = 0.09  # centre to centre along a side (1.5 cm between faces)
    approach: tuple[float, float] = (0.35, 0.6)  # start to the wall
    beyond: tuple[float, float] = (0.25, 0.45)  # wall to the target
    max_robot_speed: float = 0.5
    position_tolerance: float = 0.03
    heading_tolerance_deg: float = 10.0
    seconds: float = 6.0
    # shared with the pose runner: the wall never wanders
    wander_speed: float = 0.0
    wander_period: tuple[float, float] = (1.0, 1.0)

    def __post_init__(self) -> None:
        if not 1 <= self.wall_robots <= 2:
            raise ValueError(
                f"wall_robots must be 1 or 2 (5 robots a team), got {self.wall_robots}"
            )


@dataclass(frozen=True)
class PoseScene:
    """One trial: the robot's start [x, y, θ, forward speed], the target [x, y, θ], the
    ball [x, y], the other robots [x, y, θ] and whether each wanders."""

    suite: str
    seed: int
    robot: tuple[float, float, float, float]
    target: tuple[float, float, float]
    ball: tuple[float, float]
    others: tuple[tuple[float, float, float], ...]
    wander: tuple[bool, ...]


def _clear_r(robot_size: float) -> float:
    return robot_size * math.sqrt(0.5) + 0.01  # a robot's bounding circle and a gap


def _start_speed(rng, top: float) -> float:
    speed = rng.uniform(0.0, top) if rng.random() < 0.5 else 0.0
    return float(speed * (1.0 if rng.random() < 0.7 else -1.0))


def pose_scene(seed: int, pitch: Pitch, suite: PoseSuite, robot_size: float = 0.075) -> PoseScene:
    """Scene ``seed`` of the ``pose`` generator."""
    rng = np.random.default_rng([seed, 11])
    hl, hw = pitch.half_length, pitch.half_width
    clear = _clear_r(robot_size)
    for _ in range(TRIES):
        a = _free(rng, [], (-hl, -hw), (hl, hw), 0.0, pitch, clear)
        b = _free(rng, [a], (-hl, -hw), (hl, hw), suite.min_distance, pitch, clear + 0.02)
        if a is not None and b is not None:
            break
    else:
        raise ValueError(f"pose scene {seed}: no start and target {suite.min_distance} m apart fit")
    n = int(rng.integers(suite.min_others, suite.max_others + 1))
    taken = [a, b]
    others, wander = [], []
    u = (b - a) / np.linalg.norm(b - a)
    for i in range(n):
        if i % 2 == 0:  # near the direct line, clear of both ends
            c = a + rng.uniform(0.25, 0.75) * (b - a)
            c = c + np.array([-u[1], u[0]]) * rng.uniform(-suite.near_line, suite.near_line)
            lo, hi = c - 0.04, c + 0.04
        else:
            lo, hi = (-hl, -hw), (hl, hw)
        p = _free(rng, taken, lo, hi, 2 * clear, pitch, clear)
        if p is None:
            continue
        taken.append(p)
        others.append((float(p[0]), float(p[1]), float(rng.uniform(-math.pi, math.pi))))
        wander.append(bool(rng.random() < suite.wander_share))
    ball = _ball(rng, taken, pitch)
    heading = float(rng.uniform(-math.pi, math.pi))
    robot = (float(a[0]), float(a[1]), heading, _start_speed(rng, suite.max_robot_speed))
    return PoseScene(
        "pose",
        seed,
        robot,
        (float(b[0]), float(b[1]), float(rng.uniform(-math.pi, math.pi))),
        ball,
        tuple(others),
        tuple(wander),
    )


def passage_scene(
    seed: int, pitch: Pitch, suite: PassageSuite, robot_size: float = 0.075
) -> PoseScene:
    """Scene ``seed`` of the ``passage`` generator."""
    rng = np.random.default_rng([seed, 13])
    hl, hw = pitch.half_length, pitch.half_width
    clear = _clear_r(robot_size)
    for _ in range(TRIES):
        gap = rng.uniform(suite.min_gap, suite.max_gap)
        ang = rng.uniform(-math.pi, math.pi)
        u = np.array([math.cos(ang), math.sin(ang)])  # across the wall, start to target
        v = np.array([-u[1], u[0]])  # along the wall
        centre = rng.uniform((-hl + 0.3, -hw + 0.3), (hl - 0.3, hw - 0.3))
        half = (gap + robot_size) / 2  # gap centre to the first wall robot's centre
        wall = [
            centre + side * v * (half + k * suite.wall_spacing)
            for side in (-1, 1)
            for k in range(suite.wall_robots)
        ]
        start = centre - u * rng.uniform(*suite.approach) + v * rng.uniform(-0.05, 0.05)
        target = centre + u * rng.uniform(*suite.beyond) + v * rng.uniform(-0.05, 0.05)
        inside = all(pitch.wall_distance(p) >= clear for p in (*wall, start, target))
        if inside:
            break
    else:
        raise ValueError(f"passage scene {seed}: the wall and the way do not fit the pitch")
    heading = ang + rng.uniform(-0.5, 0.5)
    goal_heading = ang + rng.uniform(-0.5, 0.5)
    others = tuple((float(p[0]), float(p[1]), float(ang)) for p in wall)
    ball = _ball(rng, [start, target, *wall], pitch)
    speed = float(rng.uniform(0.0, suite.max_robot_speed))
    return PoseScene(
        "passage",
        seed,
        (float(start[0]), float(start[1]), float(math.remainder(heading, 2 * math.pi)), speed),
        (float(target[0]), float(target[1]), float(math.remainder(goal_heading, 2 * math.pi))),
        ball,
        others,
        (False,) * len(others),
    )


def _ball(rng, taken: list, pitch: Pitch) -> tuple[float, float]:
    """The ball at rest somewhere at least 0.3 m from everything placed."""
    hl, hw = pitch.half_length, pitch.half_width
    for _ in range(TRIES):
        p = _free(rng, taken, (-hl, -hw), (hl, hw), 0.3, pitch, 0.1)
        if p is not None:
            return float(p[0]), float(p[1])
    raise ValueError("no room for the ball 0.3 m from every robot and the target")
