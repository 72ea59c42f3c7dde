"""The compiled substep loop (``physics.ccall``: chipmunk called from numba) is the Python
loop, bit for bit: states, wheel readings and the contact log with its substep times."""

from __future__ import annotations

import numpy as np
import pytest

from mirosot_sim.config import load_league, with_preset
from mirosot_sim.physics import World


def _play(preset: str, compiled_loop: bool) -> tuple[np.ndarray, list]:
    league = load_league("middle")
    world = World(with_preset(league, preset) if preset else league)
    world.reset(seed=0)
    if not world.compiled:
        pytest.skip("compiled kernels are off (MIROSOT_NUMPY=1 or no numba)")
    assert world._handles is not None  # pymunk's handles are there: the loop is compiled
    if not compiled_loop:
        world._handles = None
    rng = np.random.default_rng(2)
    m = world.robot.max_wheel_speed
    rows, log = [], []
    for f in range(600):  # 10 s of random wheels: robots meet and push, the ball is struck
        if f % 20 == 0:
            world.set_all_wheel_speeds(rng.uniform(-m, m, (world.n_robots, 2)))
        world.step(1)
        s = world.state()
        rows.append(np.concatenate([s.all_robots().ravel(), s.ball, *s.wheels.values()], None))
        c = world.contacts
        log.append((c.begins, c.ends, sorted(c.impulse.items()), sorted(c.touching)))
    return np.array(rows), log


@pytest.mark.parametrize("preset", [None, "real"])
def test_the_compiled_substep_loop_is_the_python_loop(preset):
    fast_rows, fast_log = _play(preset, True)
    slow_rows, slow_log = _play(preset, False)
    np.testing.assert_array_equal(fast_rows, slow_rows)
    assert fast_log == slow_log
    begins = [b for frame in fast_log for b in frame[0]]
    assert len(begins) > 10  # contacts were made, at substep times within their frames
    assert all(isinstance(t, float) for *_, t in begins)
