"""The laws as pure functions of positions: which goal, which area, who is touching what.

Everything here works on numpy arrays in metres and knows nothing of pymunk or the
referee's clocks; ``side`` is -1 for the goal at -x and +1 for the goal at +x.
"""

from __future__ import annotations

import numpy as np

from mirosot_sim.pitch import Pitch

# "touching" (stuck robots): centres closer than this many robot sizes, or a centre closer
# to a wall than this many robot sizes (a robot flat against a wall is 0.5 sizes from it, one
# touching it with a corner 0.71)
TOUCH_ROBOTS = 1.2
TOUCH_WALL = 0.8
# wheels count as commanded above this set-point (rad/s)
COMMANDED = 1.0


def goal_side(pitch: Pitch, ball_xy: np.ndarray, ball_radius: float) -> int:
    """The goal the whole ball is in (Law 10: past the goal line inside the mouth): -1, +1
    or 0 for none."""
    for side in (-1, 1):
        if pitch.in_goal(ball_xy, side, ball_radius):
            return side
    return 0


def ball_goal_area_side(pitch: Pitch, ball_xy: np.ndarray) -> int:
    """The goal area (or the goal behind it) that holds the ball's centre: -1, +1 or 0."""
    x, y = float(ball_xy[0]), float(ball_xy[1])
    side = 1 if x > 0 else -1
    if x * side >= pitch.half_length - pitch.goal_area_depth and abs(y) <= (
        pitch.goal_area_half_width
    ):
        return side
    return 0


def in_own_goal_area(pitch: Pitch, xy: np.ndarray, own_side: np.ndarray) -> np.ndarray:
    """(N,) which robot centres lie in the goal area of the goal each one defends
    (``own_side`` (N,) of ±1), counting the goal behind the area as part of it."""
    u = xy[:, 0] * own_side
    return (u >= pitch.half_length - pitch.goal_area_depth) & (
        np.abs(xy[:, 1]) <= pitch.goal_area_half_width
    )


def free_ball_spot(pitch: Pitch, ball_xy: np.ndarray) -> np.ndarray:
    """The free-ball spot of the quarter the ball is in (Law 13): the nearest one."""
    spots = pitch.free_ball_spots
    d2 = ((spots - np.asarray(ball_xy, dtype=float)[:2]) ** 2).sum(1)
    return spots[int(np.argmin(d2))].copy()


def goal_kick_spot(pitch: Pitch, side: int, ball_y: float) -> np.ndarray:
    """Where the defending team restarts a goal kick: on the front line of its goal area,
    halfway out from the centre line, on the side (+y / -y) the ball was."""
    y = pitch.goal_area_half_width / 2 * (1.0 if ball_y >= 0 else -1.0)
    return np.array([side * (pitch.half_length - pitch.goal_area_depth), y])


def in_penalty_area_grown(pitch: Pitch, xy: np.ndarray, side: int, grow: float) -> np.ndarray:
    """The penalty area (rectangle and arc) grown by ``grow`` m: a robot whose centre is
    outside it has its whole body (half-size ``grow``) out of the area
    (:meth:`Pitch.in_penalty_area_grown`)."""
    return pitch.in_penalty_area_grown(xy, side, grow)


def commanded(cmd: np.ndarray) -> np.ndarray:
    """(N,) robots with a wheel set-point above :data:`COMMANDED` rad/s."""
    return np.abs(cmd).max(axis=1) > COMMANDED


def touching(pitch: Pitch, xy: np.ndarray, size: float) -> tuple[np.ndarray, np.ndarray]:
    """(N,) robots touching another robot, (N,) robots touching a wall (see the constants)."""
    n = xy.shape[0]
    diff = xy[:, None, :] - xy[None, :, :]
    d2 = (diff * diff).sum(-1)
    d2[np.arange(n), np.arange(n)] = np.inf
    robots = (d2 < (TOUCH_ROBOTS * size) ** 2).any(1) if n > 1 else np.zeros(n, bool)
    walls = pitch.wall_distance(xy) < TOUCH_WALL * size
    return robots, walls


def separation_direction(pitch: Pitch, xy: np.ndarray, i: int, size: float) -> np.ndarray:
    """Unit vector to move stuck robot ``i`` along: away from the robots it touches and, if
    it touches a wall (or nothing else decides), towards the centre spot."""
    p = xy[i]
    rel = p - xy
    d = np.hypot(rel[:, 0], rel[:, 1])
    d[i] = np.inf
    near = d < TOUCH_ROBOTS * size
    away = (rel[near] / np.maximum(d[near], 1e-9)[:, None]).sum(0) if near.any() else np.zeros(2)
    centre = -p / max(float(np.hypot(*p)), 1e-9)
    if float(pitch.wall_distance(p)) < TOUCH_WALL * size or not near.any():
        away = away + centre
    norm = float(np.hypot(*away))
    if norm < 1e-9:  # pushed equally from both sides: go towards the centre, or sideways
        away = centre if float(np.hypot(*p)) > 1e-9 else np.array([0.0, 1.0])
        norm = float(np.hypot(*away))
    return away / norm
