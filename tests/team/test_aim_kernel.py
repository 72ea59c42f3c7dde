"""The compiled strike aim (``aim_kernel``) is the tactics' reference arithmetic."""

from __future__ import annotations

import math

import numpy as np
import pytest

from mirosot_sim.config import load_league
from mirosot_sim.pitch import Pitch
from mirosot_sim.team.tactics import strike_aim, strike_direction, strike_fits
from planners import StrikeConfig, accel

needs_kernels = pytest.mark.skipif(
    not accel.available(), reason="compiled kernels are off (MIROSOT_NUMPY=1 or no numba)"
)


@needs_kernels
@pytest.mark.parametrize("league", ["small", "middle"])
def test_compiled_aim_is_the_reference_to_rounding(league):
    pitch = Pitch.from_config(load_league(league).pitch)
    cfg = StrikeConfig()
    rng = np.random.default_rng(5)
    hl, hw = pitch.half_length, pitch.half_width
    worst, along = 0.0, 0
    for k in range(4000):
        x, y = rng.uniform(-hl + 0.02, hl - 0.02), rng.uniform(-hw + 0.02, hw - 0.02)
        if k % 2:  # near the walls and corners, where the aim turns along them
            x = math.copysign(hl - rng.uniform(0.02, 0.3), x)
            y = math.copysign(hw - rng.uniform(0.02, 0.3), y) if k % 4 == 1 else y
        attack = 1 if k % 3 else -1
        with accel.forced(False):
            ref = strike_aim(x, y, attack, pitch, cfg), strike_direction(x, y, attack, pitch, cfg)
        with accel.forced(True):
            fast = strike_aim(x, y, attack, pitch, cfg), strike_direction(x, y, attack, pitch, cfg)
        worst = max(worst, math.hypot(ref[0][0] - fast[0][0], ref[0][1] - fast[0][1]))
        worst = max(worst, abs(ref[1] - fast[1]))
        g = 0.6 * pitch.goal_half_width
        along += not strike_fits(
            x, y, math.atan2(min(max(y, -g), g) - y, attack * hl - x), pitch, cfg
        )
    assert worst < 1e-12
    assert along > 500  # the search along the walls was exercised
