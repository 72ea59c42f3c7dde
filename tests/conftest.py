"""Shared fixtures and helpers for the test suite."""

from __future__ import annotations

import os

import numpy as np
import pytest

os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
os.environ.setdefault("SDL_AUDIODRIVER", "dummy")


def forward_speed(row: np.ndarray) -> float:
    """Speed along the heading (m/s) of a robot state row [x, y, θ, vx, vy, ω]."""
    return float(row[3] * np.cos(row[2]) + row[4] * np.sin(row[2]))


def side_slip(row: np.ndarray) -> float:
    """|ẋ sin θ − ẏ cos θ| (m/s), paper eq. 12."""
    return float(abs(row[3] * np.sin(row[2]) - row[4] * np.cos(row[2])))


@pytest.fixture
def solo():
    """A middle-league world with a single blue robot and no opponents."""
    from mirosot_sim import World

    return World.from_config("middle", blue=1, yellow=0)
