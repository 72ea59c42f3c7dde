"""Scene helpers for the referee tests (imported by the test modules beside it)."""

from __future__ import annotations

import math

import numpy as np

from mirosot_sim import World
from mirosot_sim.referee import Referee


def park(world: World, team: str, index: int) -> tuple[float, float]:
    """A far-away parking pose for a robot a scene does not use: along the halfway line's
    neighbourhood, spread in y, clear of goals, spots and each other."""
    hw = world.pitch.half_width
    nb = world.team_sizes["blue"]
    k = index if team == "blue" else nb + index
    n = world.n_robots
    y = -hw + 0.15 + (2 * hw - 0.3) * k / max(n - 1, 1)
    x = -0.12 if team == "blue" else 0.12
    world.place_robot(team, index, x, y, math.pi / 2)
    return x, y


def park_all(world: World) -> None:
    for team in ("blue", "yellow"):
        for i in range(world.team_sizes[team]):
            park(world, team, i)


def run(world: World, ref: Referee, seconds: float, before_step=None) -> list:
    """Step ``seconds`` of frames, calling ``before_step(world)`` first each frame and
    ``ref.update()`` after; returns the events."""
    out = []
    for _ in range(int(round(seconds / world.control_dt))):
        if before_step is not None:
            before_step(world)
        world.step(1)
        out += ref.update()
    return out


def robot_xy(world: World) -> np.ndarray:
    return world.state().all_robots()[:, :2]


def assert_clear(world: World, moved: list[int] | None = None) -> None:
    """Every robot inside the playable area and off the ball; robots in ``moved`` (global
    indices, default: all) clear of every other robot's bounding circle."""
    s = world.state()
    xy = s.all_robots()[:, :2]
    rr, br = world.robot.radius, world.ball_radius
    assert world.pitch.is_inside_playable(xy, world.robot.size / 2).all()
    assert world.pitch.is_inside_playable(s.ball[:2], br).all()
    d_ball = np.hypot(*(xy - s.ball[:2]).T)
    assert (d_ball >= rr + br).all(), d_ball
    moved = range(len(xy)) if moved is None else moved
    for i in moved:
        d = np.hypot(*(xy - xy[i]).T)
        d[i] = np.inf
        assert (d >= 2 * rr).all(), (i, d)
