"""The ideal view's noise (``vision.blur``), compiled, is its numpy reference to the bit,
and moves only positions and headings."""

from __future__ import annotations

import numpy as np

from mirosot_sim.vision.blur import blur, blur_numpy


def test_the_compiled_blur_is_the_numpy_one():
    rng = np.random.default_rng(3)
    for n in (1, 6, 10):
        robots, ball = rng.normal(size=(n, 6)), rng.normal(size=4)
        noise = rng.standard_normal((n + 1, 3))
        a, b = (robots.copy(), ball.copy()), (robots.copy(), ball.copy())
        blur(*a, noise, 0.002, 0.01)
        blur_numpy(*b, noise, 0.002, 0.01)
        np.testing.assert_array_equal(a[0], b[0])
        np.testing.assert_array_equal(a[1], b[1])
        np.testing.assert_array_equal(a[0][:, 3:], robots[:, 3:])  # velocities untouched
        np.testing.assert_array_equal(a[1][2:], ball[2:])
        assert np.all(a[0][:, :3] != robots[:, :3]) and np.all(a[1][:2] != ball[:2])
