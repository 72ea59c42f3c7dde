"""A team's estimate of the scene from its camera: filters that know the team's commands.

Real teams get poses only, late and noisy, with the odd object missed; they filter them
into positions and velocities and predict those over the latency they know, and for
their own robots they use the commands they sent. Here, at the control rate:

- every robot is tracked as a unicycle (x, y, θ, forward speed v, yaw rate ω), the
  ball as a point (x, y, vx, vy), each by an alpha-beta filter: predict, then correct
  the pose by ``alpha`` × the residual and the rates by ``beta`` × residual / dt;
- for its own robots the team feeds forward the change of speed and yaw rate that its
  commands should cause: it runs the nominal motor model on the set-points it sent,
  each acting the radio's delay after it was sent, so an accelerating or spinning robot
  is tracked without the filter's lag, and a blocked one (the model's speed no longer
  changing) converges to its measured rest;
- a missed detection coasts on the prediction; a jump larger than ``gate_cm`` in a frame
  (a robot put back by the referee) restarts that track at the detection, at rest;
- the estimate of the picture's time is then predicted forward over the camera's
  latency and the radio's delay, to when the commands computed now will act (own robots
  with the speeds the commands already on their way give, the others and the ball at
  constant velocity), so the team plans from where things will be then; the controller
  predicts its robots on over the motor lag.

Several views (one per team) are filtered in one call, each on its own. The arithmetic
runs compiled (``perception_kernel``) where ``planners.accel`` is on; this module's numpy
code is the reference tests hold it to.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from mirosot_sim.compiled import kernels
from mirosot_sim.config import EstimatorConfig
from mirosot_sim.physics.drive import RobotSpec
from planners import accel

TWO_PI = 2 * math.pi


@dataclass(frozen=True)
class DriveModel:
    """What a team knows of its robots: the nominal drive and the radio's delay."""

    wheel_radius: float  # m
    axle_length: float  # m
    motor_time_constant: float  # s
    max_wheel_accel: float  # rad/s²
    radio_delay_frames: int = 0

    @classmethod
    def nominal(cls, spec: RobotSpec, radio_delay_frames: int = 0) -> DriveModel:
        """The nominal robot of ``spec`` (what the team assumes of every robot of it)."""
        return cls(
            spec.wheel_radius,
            spec.axle_length,
            spec.motor_time_constant,
            spec.max_wheel_accel,
            radio_delay_frames,
        )


def _wrap(a: np.ndarray) -> np.ndarray:
    a -= np.round(a / TWO_PI) * TWO_PI
    return a


class Perception:
    """Filters for ``views`` cameras' (views, n_robots + 1, 3) detections (see
    :class:`mirosot_sim.vision.Camera`); :meth:`update` returns (views, n_robots, 6)
    robots [x, y, θ, vx, vy, ω] and (views, 4) balls [x, y, vx, vy], SI units.

    ``own``: (views, n_robots) True for the robots each view's team drives, whose
    commands (:meth:`sent`) are fed forward through ``model`` (None: no robot's).
    """

    def __init__(
        self,
        cfg: EstimatorConfig,
        n_robots: int,
        dt: float,
        latency_frames: int,
        views: int = 2,
        own: np.ndarray | None = None,
        model: DriveModel | None = None,
    ):
        self.n, self.dt, self.views, self.latency = n_robots, dt, views, latency_frames
        self.delay = 0 if model is None else model.radio_delay_frames
        self.gate = cfg.gate_cm / 100.0
        self._a = np.array([cfg.robot_alpha, cfg.robot_alpha, cfg.heading_alpha])
        self._bv, self._bw = cfg.robot_beta / dt, cfg.heading_beta / dt
        self._ab, self._bb = cfg.ball_alpha, cfg.ball_beta / dt
        self.own = np.zeros((views, n_robots), dtype=bool) if own is None else own.copy()
        self.model = model
        if model is not None:
            self._gain = -math.expm1(-dt / model.motor_time_constant)
            self._limit = model.max_wheel_accel * dt
        self.pose = np.zeros((views, n_robots, 3))  # at the picture's time
        self.speed = np.zeros((views, n_robots, 2))  # [v, ω]
        self.ball = np.zeros((views, 4))
        self.live = np.zeros((views, n_robots + 1), dtype=bool)  # tracked since a detection
        self._robots = np.zeros((views, n_robots, 6))
        self._ball_now = np.zeros((views, 4))
        self.compiled = accel.enabled()
        self._flags = np.zeros(6, dtype=np.int64)
        self._flags[3] = model is not None
        self._gains = np.array(
            [self._a[0], self._a[2], self._bv, self._bw, self._ab, self._bb, self.gate, dt]
        )
        self.reset()

    def reset(self) -> None:
        """Forget every track and every command."""
        self.pose[...] = 0.0
        self.speed[...] = 0.0
        self.ball[...] = 0.0
        self.live[...] = False
        self.frames = 0  # updates since the reset: the frame the team is at
        self._pic = -1  # the frame the last picture showed
        # the model runs the radio's delay ahead of the frame: a set-point sent in frame k
        # acts in frame k + delay, so the model's wheel speeds (rad/s) are those at the
        # start of frame k + delay + 1 once it has been sent
        self._wheels = np.zeros((self.n, 2))
        # the model's [v, ω] at the start of each frame from the one before the picture's
        # to delay frames past now (a ring)
        self._hist = np.zeros((self.latency + self.delay + 2, self.n, 2))

    def sent(self, setpoints: np.ndarray) -> None:
        """The (n_robots, 2) [left, right] set-points sent this frame, after this frame's
        :meth:`update` (every team's; each view uses its own robots'): the model's wheels
        advance over the frame they will act in."""
        m = self.model
        if m is None:
            return
        k = self.frames - 1  # the frame just perceived
        at = (k + 1 + self.delay) % len(self._hist)
        if self.compiled:
            pk = kernels("mirosot_sim.team.perception_kernel")

            pk.sent(
                np.asarray(setpoints, dtype=float), self._wheels, self._gain, self._limit,
                m.wheel_radius, m.axle_length, self._hist, at,
            )  # fmt: skip
            return
        w = self._wheels
        w += np.clip((setpoints - w) * self._gain, -self._limit, self._limit)
        r = m.wheel_radius
        h = self._hist[at]
        h[:, 0] = r * (w[:, 0] + w[:, 1]) / 2
        h[:, 1] = r * (w[:, 1] - w[:, 0]) / m.axle_length

    def _model_change(self, frame_a: int, frame_b: int) -> np.ndarray:
        """(views, n, 2) change of the own robots' modelled [v, ω] from frame a to b."""
        if self.model is None or frame_b <= frame_a:
            return np.zeros((self.views, self.n, 2))
        k = len(self._hist)
        d = self._hist[frame_b % k] - self._hist[max(frame_a, 0) % k]
        return np.where(self.own[..., None], d, 0.0)

    def update(self, poses: np.ndarray, seen: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Fold in one frame's detections; the estimate of now (arrays reused per call)."""
        dt, n = self.dt, self.n
        now = self.frames
        pic = max(now - self.latency, 0)  # the frame the picture shows
        if self.compiled:
            return self._update_compiled(poses, seen, now, pic)
        pose, speed, ball = self.pose, self.speed, self.ball
        if pic > self._pic:  # a new picture: predict the tracks to its time (one frame on)
            before = speed.copy()
            speed += self._model_change(pic - 1, pic)
            _advance(pose, before, speed, dt)
            ball[:, :2] += ball[:, 2:] * dt
        self._pic = pic
        # residuals against the prediction
        res = poses[:, :n] - pose
        _wrap(res[..., 2])
        bres = poses[:, n, :2] - ball[:, :2]
        far = np.empty(seen.shape, dtype=bool)
        far[:, :n] = np.hypot(res[..., 0], res[..., 1]) > self.gate
        far[:, n] = np.hypot(bres[:, 0], bres[:, 1]) > self.gate
        fresh = seen & (far | ~self.live)  # (re)start these tracks at the detection
        keep = seen & ~fresh
        k_rob, k_ball = keep[:, :n], keep[:, n]
        c, s = np.cos(pose[..., 2]), np.sin(pose[..., 2])
        along = res[..., 0] * c + res[..., 1] * s
        pose += np.where(k_rob[..., None], res * self._a, 0.0)
        speed[..., 0] += np.where(k_rob, along * self._bv, 0.0)
        speed[..., 1] += np.where(k_rob, res[..., 2] * self._bw, 0.0)
        ball[:, :2] += np.where(k_ball[:, None], bres * self._ab, 0.0)
        ball[:, 2:] += np.where(k_ball[:, None], bres * self._bb, 0.0)
        if fresh.any():
            f_rob, f_ball = fresh[:, :n], fresh[:, n]
            pose[f_rob] = poses[:, :n][f_rob]
            speed[f_rob] = 0.0
            ball[f_ball, :2] = poses[f_ball, n, :2]
            ball[f_ball, 2:] = 0.0
            self.live |= fresh
        _wrap(pose[..., 2])
        # predicted on to now: own robots at the speeds their commands give
        out_pose, out_speed = pose.copy(), speed
        for j in range(pic + 1, now + self.delay + 1):
            step_speed = speed + self._model_change(pic, j)
            _advance(out_pose, out_speed, step_speed, dt)
            out_speed = step_speed
        _wrap(out_pose[..., 2])
        rob = self._robots
        rob[..., :3] = out_pose
        rob[..., 3] = out_speed[..., 0] * np.cos(out_pose[..., 2])
        rob[..., 4] = out_speed[..., 0] * np.sin(out_pose[..., 2])
        rob[..., 5] = out_speed[..., 1]
        bn = self._ball_now
        bn[:, :2] = ball[:, :2] + ball[:, 2:] * (now + self.delay - pic) * dt
        bn[:, 2:] = ball[:, 2:]
        self.frames += 1
        return rob, bn

    def _update_compiled(self, poses, seen, now: int, pic: int):
        pk = kernels("mirosot_sim.team.perception_kernel")

        h = len(self._hist)
        flags = self._flags  # one array refilled: numba's dispatch costs per argument
        flags[0], flags[1], flags[2] = pic > self._pic, max(pic - 1, 0) % h, pic % h
        flags[4], flags[5] = pic + 1, now + self.delay - pic
        pk.update(
            self.pose, self.speed, self.ball, self.live, poses, seen, self._hist,
            self.own, self._gains, flags, self._robots, self._ball_now,
        )  # fmt: skip
        self._pic = pic
        self.frames += 1
        return self._robots, self._ball_now


def _advance(pose: np.ndarray, start: np.ndarray, end: np.ndarray, dt: float) -> None:
    """Move unicycle poses (…, 3) one step, in place, whose speeds (…, 2) [v, ω] change
    from ``start`` to ``end`` over it (the mean speeds: a robot spinning up at 180 rad/s²
    turns 0.025 rad less in a frame than at its final rate)."""
    v = 0.5 * (start[..., 0] + end[..., 0])
    w = 0.5 * (start[..., 1] + end[..., 1])
    mid = pose[..., 2] + 0.5 * w * dt
    pose[..., 0] += v * np.cos(mid) * dt
    pose[..., 1] += v * np.sin(mid) * dt
    pose[..., 2] += w * dt
