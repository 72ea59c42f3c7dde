"""Kick-off formations: where each team's robots stand before play starts (Law 6)."""

from __future__ import annotations

import numpy as np

from mirosot_sim.pitch import Pitch

# (x, y) as fractions of (half_length, half_width) for the team defending -x.
# Robot 0 is the goalkeeper; the rest stand in their own half outside the centre circle.
_SLOTS = np.array(
    [
        [-0.90, 0.00],
        [-0.45, 0.40],
        [-0.45, -0.40],
        [-0.30, 0.05],
        [-0.70, -0.05],
        [-0.25, 0.70],
        [-0.25, -0.70],
        [-0.65, 0.70],
        [-0.65, -0.70],
        [-0.80, 0.40],
        [-0.80, -0.40],
    ]
)


def kickoff_formation(pitch: Pitch, n: int, side: int) -> np.ndarray:
    """(n, 3) poses [x, y, θ] for a team of ``n`` defending the goal on ``side`` (-1 or +1),
    each facing the opponent's goal."""
    if not 0 <= n <= len(_SLOTS):
        raise ValueError(f"team size {n} is outside 0..{len(_SLOTS)}")
    xy = _SLOTS[:n] * [pitch.half_length, pitch.half_width]
    xy = xy * [-side, 1.0]
    theta = np.full(n, 0.0 if side < 0 else np.pi)
    return np.column_stack([xy, theta])
