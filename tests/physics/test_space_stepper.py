"""The substeps' direct chipmunk step is ``Space.step``, bit for bit, and steps aside
whenever pymunk has work of its own to do around a step."""

from __future__ import annotations

import numpy as np
import pymunk

from mirosot_sim.physics import World
from mirosot_sim.physics.batch import SpaceStepper


def _play(fast: bool) -> np.ndarray:
    world = World.from_config("middle")
    world.reset(seed=0)
    if not fast:
        world._stepper.step = None  # pymunk's Space.step every substep
    rng = np.random.default_rng(1)
    m = world.robot.max_wheel_speed
    rows = []
    for _ in range(600):  # 10 s of random wheels: robots meet, the ball is struck
        world.set_all_wheel_speeds(rng.uniform(-m, m, (world.n_robots, 2)))
        world.step(1)
        s = world.state()
        rows.append(np.concatenate([s.all_robots().ravel(), s.ball]))
    return np.array(rows)


def test_the_direct_step_is_space_step_bit_for_bit():
    fast = World.from_config("middle")._stepper
    assert fast.step is not None  # the handles are there: the direct step is what runs
    np.testing.assert_array_equal(_play(True), _play(False))


def test_pending_work_goes_through_space_step_and_deferred_work_is_done():
    space = pymunk.Space()
    body = pymunk.Body(1.0, 1.0)
    space.add(body, pymunk.Circle(body, 0.1))
    stepper = SpaceStepper(space)
    with stepper as step:  # a new body to check: pymunk's own step
        assert step == space.step
        step(0.01)
    calls = []
    space.add_post_step_callback(lambda s, key: calls.append(s), "key")
    with stepper as step:  # a post-step callback waits: pymunk's own step
        assert step == space.step
        step(0.01)
    assert calls == [space]
    extra = pymunk.Body(1.0, 1.0)
    with stepper as step:  # nothing pending: straight to chipmunk, the space locked
        assert step != space.step and space._locked
        space.add(extra)  # deferred, as in a collision callback during a step
        assert extra not in space.bodies
        step(0.01)
    assert not space._locked and extra in space.bodies
