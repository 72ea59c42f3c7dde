"""Random planning scenes on the middle-league pitch, for benchmarks and tests."""

from __future__ import annotations

import numpy as np

PITCH_LO = np.array([-1.1, -0.9])  # m, corners of the 220 x 180 cm field
PITCH_HI = np.array([1.1, 0.9])
# the same pitch as the planners' field parameters (m): corner triangles 7 cm, and with
# the goal areas, 15 cm deep and 50 cm wide
MIDDLE_FIELD = dict(field_half_length=1.1, field_half_width=0.9, field_corner=0.07)
MIDDLE_AREAS = {**MIDDLE_FIELD, "field_goal_area_depth": 0.15, "field_goal_area_half_width": 0.25}


def random_scene(
    rng: np.random.Generator, robots: int = 10, k: int = 9
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(starts (B, 4), goals (B, 3), obstacles (B, k, 2)): uniform positions on the pitch,
    any heading, forward speeds in [-1, 2] m/s."""
    lo, hi = PITCH_LO, PITCH_HI
    obs = rng.uniform(lo, hi, size=(robots, k, 2))
    starts = np.c_[
        rng.uniform(lo, hi, (robots, 2)),
        rng.uniform(-np.pi, np.pi, robots),
        rng.uniform(-1, 2, robots),
    ]
    goals = np.c_[rng.uniform(lo, hi, (robots, 2)), rng.uniform(-np.pi, np.pi, robots)]
    return starts, goals, obs
