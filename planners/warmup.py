"""Compile the kernels before any clock starts."""

from __future__ import annotations

import numpy as np

from . import accel
from .controller import WheelSpeedController
from .registry import get_planner
from .strike import strike_pose


def warm_up() -> None:
    """Compile the kernels now (or load them from numba's on-disk cache), so that no
    timed call pays for it: a fresh install compiles for a few seconds, once."""
    if not accel.enabled():
        return
    start = np.array([[0.0, 0.0, 0.0, 0.5]])
    goal = np.array([[1.0, 0.0, 0.0]])
    obstacles = np.array([[[0.5, 0.02]]])
    for run_in in (0.0, 0.1):
        path = get_planner("bezier").plan_batch(start, goal, obstacles, run_in=run_in)
        WheelSpeedController().command_batch(path, start[:, :3], start[:, 3], np.zeros(1))
        # the field planners' finish and Jolly's candidate choice
        get_planner("jolly_cubic").plan_batch(start, goal, obstacles, run_in=run_in)
    for ball in ((0.5, 0.0, 0.0, 0.0), (0.5, 0.0, 0.3, 0.1)):  # at rest and rolling
        strike_pose((0.0, 0.0, 0.0, 0.0), ball, (1.0, 0.0))
