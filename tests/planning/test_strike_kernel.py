"""The compiled contact pose (``strike_kernel``) is the reference's arithmetic."""

from __future__ import annotations

import math

import numpy as np
import pytest

from planners import StrikeConfig, accel, strike
from planners.strike import strike_pose

needs_kernels = pytest.mark.skipif(
    not accel.available(), reason="compiled kernels are off (MIROSOT_NUMPY=1 or no numba)"
)

# the middle league's strike numbers: walls, corner triangles, the golf ball
PITCH = StrikeConfig(half_length=1.07865, half_width=0.87865, corner=0.07)


def _cases(rng, n):
    """Starts anywhere, balls anywhere on the pitch (half at a wall or in a corner),
    at rest or rolling up to 1.5 m/s (some towards the walls), aims anywhere."""
    for k in range(n):
        start = (*rng.uniform((-1.05, -0.85, -4.0, -1.0), (1.05, 0.85, 4.0, 1.0)),)
        x, y = rng.uniform(-1.06, 1.06), rng.uniform(-0.86, 0.86)
        if k % 2:  # against a side or end wall, or in a corner
            x = math.copysign(1.06 - rng.uniform(0, 0.08), x) if k % 4 == 1 else x
            y = math.copysign(0.86 - rng.uniform(0, 0.08), y)
        v = rng.uniform(-1.5, 1.5, 2) if k % 3 else (0.0, 0.0)
        aim = rng.uniform((-1.2, -1.0), (1.2, 1.0))
        yield start, (x, y, *v), aim


@needs_kernels
@pytest.mark.parametrize("cfg", [StrikeConfig(), PITCH], ids=["open", "pitch"])
def test_compiled_contact_pose_is_the_reference_to_rounding(cfg):
    rng = np.random.default_rng(3)
    worst, corner_speed = 0.0, 0
    for start, ball, aim in _cases(rng, 4000):
        with accel.forced(False):
            ref = strike_pose(start, ball, aim, cfg)
        with accel.forced(True):
            fast = strike_pose(start, ball, aim, cfg)
        assert ref[3:] == fast[3:], (start, ball, aim)  # run-in and strike speed exactly
        worst = max(worst, abs(math.remainder(ref[2] - fast[2], 2 * math.pi)))
        worst = max(worst, math.hypot(ref[0] - fast[0], ref[1] - fast[1]))
        corner_speed += ref[4] == cfg.corner_speed
    assert worst < 1e-12
    if cfg.corner > 0:  # the corner branch was exercised
        assert corner_speed > 0


@needs_kernels
def test_the_kernel_packs_every_config_field_and_reads_a_new_config():
    from planners import strike_kernel as sk

    assert set(sk.FIELDS) == set(vars(StrikeConfig()))
    assert sk.ALONG_WALL == strike.ALONG_WALL
    slow = StrikeConfig(speed=0.5)
    with accel.forced(True):
        assert strike_pose((0, 0, 0, 0), (0.3, 0.0, 0.0, 0.0), (1.0, 0.0), slow)[4] == 0.5
        assert strike_pose((0, 0, 0, 0), (0.3, 0.0, 0.0, 0.0), (1.0, 0.0))[4] == 1.2


def test_strike_goal_is_the_pose_as_an_array():
    start, ball, aim = (-0.4, 0.1, 0.3, 0.2), (0.2, -0.1, 0.3, 0.4), (1.1, 0.0)
    goal, run_in, speed = strike.strike_goal(start, ball, aim, PITCH)
    x, y, th, k, v = strike_pose(start, ball, aim, PITCH)
    assert goal.tolist() == [x, y, th] and (run_in, speed) == (k, v)
