"""Measures of a robot state row [x, y, θ, vx, vy, ω] shared by the physics tests."""

from __future__ import annotations

import numpy as np


def forward_speed(row: np.ndarray) -> float:
    """Speed along the heading (m/s)."""
    return float(row[3] * np.cos(row[2]) + row[4] * np.sin(row[2]))


def side_slip(row: np.ndarray) -> float:
    """|ẋ sin θ − ẏ cos θ| (m/s), paper eq. 12."""
    return float(abs(row[3] * np.sin(row[2]) - row[4] * np.cos(row[2])))
