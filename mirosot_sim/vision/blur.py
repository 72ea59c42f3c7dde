"""The ideal preset's view: the true state blurred by the league's vision noise.

``blur`` adds Gaussian noise to the robots' and the ball's positions and the robots'
headings, in place, from one (N + 1, 3) draw of standard normals (the ball's in the last
row): the match's teams and the env's agent each see the world so. Compiled (numba) where
it is available, the numpy lines being the reference (a test holds them equal): at a
frame's sizes four numpy slice updates cost ~5 µs, this ~0.3.
"""

from __future__ import annotations

import numpy as np

from mirosot_sim.compiled import available


def blur_numpy(robots: np.ndarray, ball: np.ndarray, noise: np.ndarray, xy: float, th: float):
    """Add ``noise`` (N + 1, 3) scaled by ``xy`` (m) and ``th`` (rad) to (N, ≥3) ``robots``
    [x, y, θ, …] and the ball [x, y, …], in place."""
    robots[:, :2] += noise[:-1, :2] * xy
    robots[:, 2] += noise[:-1, 2] * th
    ball[:2] += noise[-1, :2] * xy


if available():
    import numba

    @numba.njit(cache=True, nogil=True, error_model="numpy")
    def blur(robots, ball, noise, xy, th):
        """:func:`blur_numpy`, compiled."""
        n = robots.shape[0]
        for i in range(n):
            robots[i, 0] += noise[i, 0] * xy
            robots[i, 1] += noise[i, 1] * xy
            robots[i, 2] += noise[i, 2] * th
        ball[0] += noise[n, 0] * xy
        ball[1] += noise[n, 1] * xy

else:
    blur = blur_numpy
