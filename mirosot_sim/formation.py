"""Kick-off formations: where each team's robots stand before play starts (Law 6)."""

from __future__ import annotations

import numpy as np

from mirosot_sim.config.schema import Slots
from mirosot_sim.pitch import Pitch


def formation_poses(pitch: Pitch, slots: Slots, n: int, side: int) -> np.ndarray:
    """(n, 3) poses [x, y, θ] from config slots for a team defending the goal on ``side``
    (-1 or +1), each robot facing the opponent's goal."""
    if n > len(slots):
        raise ValueError(f"a formation of {len(slots)} slots cannot place {n} robots")
    xy = np.array(slots[:n], dtype=float).reshape(n, 2) * [pitch.half_length, pitch.half_width]
    xy[:, 0] *= -side
    theta = np.full(n, 0.0 if side < 0 else np.pi)
    return np.column_stack([xy, theta])
