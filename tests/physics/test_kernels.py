"""The compiled substep arithmetic (physics.kernels) does what the numpy reference does."""

from __future__ import annotations

import numpy as np

from mirosot_sim import World
from mirosot_sim.physics.drive import motor_frame, motor_gain
from mirosot_sim.state import TEAMS


def test_compiled_motors_follow_the_closed_form_motor_model():
    w = World.from_config("middle")
    gain, limit = motor_gain(w.robot, w.dt)
    rng = np.random.default_rng(5)
    from mirosot_sim.physics import kernels

    for _ in range(50):
        wheel = rng.uniform(-80, 80, (10, 2))
        cmd = rng.uniform(-80, 80, (10, 2))
        cmd[0] = wheel[0]  # already there
        cmd[1] = wheel[1] + 1e-3  # inside the linear range from the start
        want = motor_frame(wheel, cmd, gain, limit, 8) * w.robot.wheel_radius
        rims, after = np.empty((8, 10, 2)), wheel.copy()
        kernels.motor_rims(after, cmd, gain, limit, w.robot.wheel_radius, rims)
        np.testing.assert_allclose(rims, want, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(after, want[-1] / w.robot.wheel_radius, rtol=1e-12)


def _drive(compiled: bool, frames: int) -> np.ndarray:
    w = World.from_config("middle")
    w.compiled = compiled
    w.reset(seed=0)
    rng = np.random.default_rng(0)
    out = []
    for f in range(frames):
        if f % 20 == 0:
            w.set_all_wheel_speeds(rng.uniform(-80, 80, (w.n_robots, 2)))
        w.step(1)
        s = w.state()
        out.append(
            np.concatenate([s.all_robots().ravel(), s.ball, *(s.wheels[t].ravel() for t in TEAMS)])
        )
    return np.array(out)


def test_compiled_and_numpy_substeps_move_the_robots_alike():
    # Rounding differs (sin and cos are not the same code), so the two drift apart once
    # contacts amplify it; over the first second they agree to far below a micrometre.
    fast, ref = _drive(True, 60), _drive(False, 60)
    assert np.abs(fast - ref).max() < 1e-9
    assert np.abs(fast[-1] - fast[0]).max() > 0.1  # the robots did move
