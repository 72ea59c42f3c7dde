"""A team's estimate of the scene from its camera: alpha-beta filters, predicted forward.

Real teams get poses only, late and noisy, with the odd object missed; they filter them
into positions and velocities and predict those over the latency they know. Each object
(every robot's x, y and θ, the ball's x and y) has an alpha-beta filter at the control
rate: predict at constant velocity, then correct by ``alpha`` × the residual and the
velocity by ``beta`` × residual / dt. A missed detection coasts on the prediction; a jump
larger than ``gate_cm`` in a frame (a robot put back by the referee) restarts that track
at the detection, at rest. The estimate of the picture's time is then predicted
``latency`` frames forward at constant velocity, so the team plans from where things are
now (the controller predicts its own robots on over the radio delay and motor lag).
Several views (one per team) are filtered in one call, each on its own.
"""

from __future__ import annotations

import math

import numpy as np

from mirosot_sim.config import EstimatorConfig


class Perception:
    """Filters for ``views`` cameras' (views, n_robots + 1, 3) detections (see
    :class:`mirosot_sim.vision.Camera`); :meth:`update` returns (views, n_robots, 6)
    robots [x, y, θ, vx, vy, ω] and (views, 4) balls [x, y, vx, vy], SI units."""

    def __init__(
        self,
        cfg: EstimatorConfig,
        n_robots: int,
        dt: float,
        latency_frames: int,
        views: int = 2,
    ):
        self.n, self.dt, self.views = n_robots, dt, views
        self.ahead = latency_frames * dt  # s: from the picture's time to now
        self.gate = cfg.gate_cm / 100.0
        alpha = np.tile([cfg.robot_alpha, cfg.robot_alpha, cfg.heading_alpha], (n_robots + 1, 1))
        beta = np.tile([cfg.robot_beta, cfg.robot_beta, cfg.heading_beta], (n_robots + 1, 1))
        alpha[-1] = [cfg.ball_alpha, cfg.ball_alpha, 0.0]
        beta[-1] = [cfg.ball_beta, cfg.ball_beta, 0.0]
        self._alpha, self._beta_dt = alpha, beta / dt
        shape = (views, n_robots + 1, 3)
        self.pos, self.vel = np.zeros(shape), np.zeros(shape)
        self.live = np.zeros(shape[:2], dtype=bool)  # tracks that have had a detection
        self._robots = np.zeros((views, n_robots, 6))
        self._ball = np.zeros((views, 4))

    def reset(self) -> None:
        """Forget every track."""
        self.pos[...] = 0.0
        self.vel[...] = 0.0
        self.live[...] = False

    def update(self, poses: np.ndarray, seen: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Fold in one frame's detections; the estimate of now (arrays reused per call)."""
        pos, vel = self.pos, self.vel
        pos += vel * self.dt  # predict
        res = poses - pos
        th = res[..., 2]
        th -= np.round(th / (2 * math.pi)) * (2 * math.pi)  # heading residual in (-π, π]
        far = np.hypot(res[..., 0], res[..., 1]) > self.gate
        fresh = seen & (far | ~self.live)  # (re)start these tracks at the detection
        keep = seen & ~fresh
        pos += np.where(keep[..., None], res * self._alpha, 0.0)
        vel += np.where(keep[..., None], res * self._beta_dt, 0.0)
        if fresh.any():
            pos[fresh] = poses[fresh]
            vel[fresh] = 0.0
            self.live |= fresh
        now = pos + vel * self.ahead
        rob, ball = self._robots, self._ball
        rob[..., :3] = now[:, :-1]
        rob[..., 3:] = vel[:, :-1]
        t = rob[..., 2]
        t -= np.round(t / (2 * math.pi)) * (2 * math.pi)
        ball[:, :2] = now[:, -1, :2]
        ball[:, 2:] = vel[:, -1, :2]
        pos[..., 2] -= np.round(pos[..., 2] / (2 * math.pi)) * (2 * math.pi)
        return rob, ball
