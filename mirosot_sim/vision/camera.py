"""The overhead camera of each team, at the control rate.

Every control frame each camera takes a picture of the true scene: every robot's
[x, y, θ] and the ball's [x, y] with Gaussian noise (the league's ``[match]`` vision
noise), each object missed at the preset's dropout rate. A picture reaches the team's
software ``latency_frames`` frames after it was taken (exposure, transfer and image
processing). The camera measures poses only: velocities are the team's to estimate
(``mirosot_sim.team.perception``). Several cameras (one per team) are drawn in one call:
their noise and dropouts are independent. The picture is put together compiled (numba)
where it is available, from the same draws as the numpy lines (a test holds them equal):
a capture costs ~11 µs in a match so, ~27 with the numpy lines.
"""

from __future__ import annotations

import numpy as np

from mirosot_sim.compiled import available
from mirosot_sim.config import VisionConfig


def picture_numpy(poses, seen, robots, ball, noise, sigma, draws, rates, noisy, drops):
    """Fill one picture, (views, n + 1, 3) ``poses`` and (views, n + 1) ``seen``, in place:
    every view the true robots [x, y, θ] and ball [x, y], plus ``noise`` (standard normals,
    same shape) × ``sigma`` (n + 1, 3) where ``noisy``; detected where ``draws`` (uniform
    in [0, 1), shaped as ``seen``) ≥ the object's miss rate, where ``drops``."""
    poses[:, :-1] = robots[:, :3]
    poses[:, -1, :2] = ball[:2]
    poses[:, -1, 2] = 0.0
    if noisy:
        poses += noise * sigma
    if drops:
        np.greater_equal(draws, rates, out=seen)


if available():
    import numba

    @numba.njit(cache=True, nogil=True, error_model="numpy")
    def picture(poses, seen, robots, ball, noise, sigma, draws, rates, noisy, drops):
        """:func:`picture_numpy`, compiled."""
        views, m = poses.shape[0], poses.shape[1]
        for v in range(views):
            for i in range(m):
                for c in range(3):
                    if i < m - 1:
                        x = robots[i, c]
                    else:
                        x = ball[c] if c < 2 else 0.0
                    if noisy:
                        x += noise[v, i, c] * sigma[i, c]
                    poses[v, i, c] = x
                if drops:
                    seen[v, i] = draws[v, i] >= rates[i]

else:
    picture = picture_numpy


class Camera:
    """``views`` independent cameras on ``n_robots`` robots (blue first) and the ball.

    :meth:`capture` returns (views, n_robots + 1, 3) poses [x, y, θ] (m, rad; the ball's
    row last, its θ 0) and (views, n_robots + 1) flags, True where the object was
    detected, of the picture taken ``latency_frames`` frames ago (the first picture until
    there is one that old). The arrays are valid until the next capture.
    """

    def __init__(
        self,
        n_robots: int,
        vision: VisionConfig,
        noise_xy: float,
        noise_theta: float,
        rng: np.random.Generator,
        views: int = 2,
    ):
        self.n, self.views, self.rng = n_robots, views, rng
        self.latency = vision.latency_frames
        sigma = np.tile([noise_xy, noise_xy, noise_theta], (n_robots + 1, 1))
        sigma[-1, 2] = 0.0  # the ball has no heading
        self._sigma, self._noisy = sigma, bool(sigma.any())
        rates = np.full(n_robots + 1, vision.robot_dropout)
        rates[-1] = vision.ball_dropout
        self._rates = rates
        self._drops = bool(rates.any())
        slots = self.latency + 1  # a ring of the pictures still on their way
        self._poses = np.zeros((slots, views, n_robots + 1, 3))
        self._seen = np.ones((slots, views, n_robots + 1), dtype=bool)
        # this frame's draws, drawn into once a frame (the same numbers as fresh arrays)
        self._noise = np.zeros((views, n_robots + 1, 3))
        self._draws = np.zeros((views, n_robots + 1))
        self.taken = 0  # pictures taken since the last reset
        # compiled (or loaded from numba's cache) now, on scratch arrays of the capture's
        # types, so that no timed frame pays for it
        picture(
            np.zeros_like(self._poses[0]), np.ones_like(self._seen[0]),
            np.zeros((n_robots, 6)), np.zeros(4), self._noise, self._sigma, self._draws,
            self._rates, self._noisy, self._drops,
        )  # fmt: skip

    def reset(self, rng: np.random.Generator) -> None:
        """No pictures on their way; draw noise from ``rng`` from now on."""
        self.rng, self.taken = rng, 0
        self._seen[...] = True

    def capture(self, robots: np.ndarray, ball: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Take a picture of the true (N, ≥3) robots [x, y, θ, ...] and ball [x, y, ...];
        return the one that reaches the team now (see the class)."""
        slots = self.latency + 1
        at = self.taken % slots
        if self._noisy:
            self.rng.standard_normal(out=self._noise)
        if self._drops:
            self.rng.random(out=self._draws)
        picture(
            self._poses[at], self._seen[at], robots, ball, self._noise, self._sigma,
            self._draws, self._rates, self._noisy, self._drops,
        )  # fmt: skip
        self.taken += 1
        if self.taken <= self.latency:
            return self._poses[0], self._seen[0]  # nothing that old yet: the first picture
        old = self.taken % slots  # the slot written latency frames ago
        return self._poses[old], self._seen[old]
