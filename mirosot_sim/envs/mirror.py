"""The agent's frame: its team always attacks +x.

A team defending the +x goal (yellow at kick-off, blue after half time) sees the pitch
rotated by 180° about the centre spot: (x, y, θ) → (-x, -y, θ + π), velocities negated, ω
unchanged. A rotation, not a reflection: it keeps handedness, so a robot's left wheel stays
its left wheel and counter-clockwise stays counter-clockwise, and a wheel action needs no
change at all. ``side`` is the goal the agent's team defends now (-1 or +1).
"""

from __future__ import annotations

import math

import numpy as np

from mirosot_sim.state import wrap_angle


def robots_to_agent(robots: np.ndarray, side: int) -> np.ndarray:
    """(n, 6) world rows [x, y, θ, vx, vy, ω] as the team defending ``side`` sees them (a
    new array)."""
    out = np.array(robots, dtype=float)
    if side > 0:
        out[:, [0, 1, 3, 4]] *= -1.0
        out[:, 2] = wrap_angle(out[:, 2] + math.pi)
    return out


def ball_to_agent(ball: np.ndarray, side: int) -> np.ndarray:
    """[x, y, vx, vy] as the team defending ``side`` sees it (a new array)."""
    out = np.array(ball, dtype=float)
    if side > 0:
        out *= -1.0
    return out


def pose_to_world(x: float, y: float, theta: float, side: int) -> tuple[float, float, float]:
    """A pose in the agent's frame back in world coordinates (the rotation is its own
    inverse)."""
    if side > 0:
        return -x, -y, float(wrap_angle(theta + math.pi))
    return x, y, float(wrap_angle(theta))
