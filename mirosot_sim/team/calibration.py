"""A team's calibration of its own robots' wheels, learnt from its camera as it plays.

No two robots are alike (``[spread]``): a wheel's rim runs at its nominal speed for the
set-point times (1 + ε), ε set by its motor's gain and its tyre's radius. A team that
drives every robot as the nominal one steers each on a bias: with ε 5 % apart between
the wheels a robot at 1.2 m/s turns 0.9 rad/s it was never told to. Real teams measure
their robots and correct the set-points; this team does it online:

- for each own robot, over every window of ``window_frames`` frames between two
  pictures of it, the distance it moved along its heading and the angle it turned,
  against what its nominal motors would have given for the set-points it was sent
  (the estimator's motor model, the radio's delay late), are two equations linear in
  (ε_L, ε_R);
- a recursive least-squares fit accumulates them, forgetting with a time constant of
  ``memory_s``, with a prior of ε = 0 ± ``prior``;
- only windows that say something about the wheels are fitted: the robot seen in every
  picture of the window and near no wall, ball or robot it could be pushing or be pushed
  by; its wheels steady (a robot speeding up or braking moves as its load lets it, not
  as its factor says) and below 90 % of their top speed (where a wheel's own top speed
  rules); and its motion no further from the fit's prediction than any ε within
  ``reject`` would put it (within 4 % of the motion once the fit has a second of windows):
  pushed, blocked or put back by the referee all the same;
- the team sends each wheel its set-point / (1 + ε̂): the robot then runs as the nominal
  one that the planner, the controller and the estimator assume.

The per-robot arithmetic is the two plain functions :func:`fit` and :func:`advance`, the
reference; where ``planners.accel`` is on, ``calibration_kernel`` runs them compiled.
Numbers in SI units (m, rad, s); wheel order [left, right].
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from mirosot_sim.compiled import kernels
from mirosot_sim.config import CalibrationConfig
from mirosot_sim.pitch import Pitch
from mirosot_sim.team.perception import DriveModel
from planners import accel

if TYPE_CHECKING:
    from mirosot_sim.physics import World

TWO_PI = 2.0 * math.pi
SQRT_HALF = math.sqrt(0.5)
MODEL_ERROR = 0.02  # the nominal motor model's error, as a share of the motion it predicts
TOUCH_GAP = 0.01  # m: a robot this near something else may be touching it
TOP_SHARE = 0.9  # a window with a wheel above this share of the top speed is not fitted
STEADY_SHARE = 0.2  # nor one whose wheel speeds change by more than this share of the top
SIDEWAYS = 0.05  # sideways motion beyond this share of the forward (plus noise): pushed
SETTLED_S = 1.0  # s of fitted windows after which the fit is trusted to judge a window
BAND = 0.04  # then a window further than this share of its motion from the fit is left out


class WheelCalibration:
    """The wheel factors of ``n`` robots, each learnt from one camera view.

    ``view``: (n,) the camera view each robot is calibrated from (its team's), or -1 for a
    robot no one calibrates. ``noise``: the camera's (position m, heading rad) standard
    deviations; ``max_wheel_speed``: the nominal wheel's top speed (rad/s); the pitch, the
    robots' side and the ball's radius (m) tell when a robot may be touching something.
    """

    def __init__(
        self,
        cfg: CalibrationConfig,
        n_robots: int,
        dt: float,
        latency_frames: int,
        model: DriveModel,
        view: np.ndarray,
        noise: tuple[float, float],
        max_wheel_speed: float,
        pitch: Pitch,
        robot_size: float,
        ball_radius: float,
    ):
        if cfg.window_frames < 1:
            raise ValueError(f"window_frames must be >= 1, got {cfg.window_frames}")
        self.cfg, self.n, self.dt, self.latency = cfg, n_robots, dt, latency_frames
        self.delay = model.radio_delay_frames
        self.view = np.asarray(view, dtype=np.int64)
        if self.view.shape != (n_robots,):
            raise ValueError(f"view must have one entry per robot ({n_robots}), got {view!r}")
        self._gain = -math.expm1(-dt / model.motor_time_constant)
        self._limit = model.max_wheel_accel * dt
        # [r, axle, dt, σ xy, σ θ, reject, forget, 1 / prior², top, half length, half
        # width, |x| + |y| at the corner faces, and the centre distances within which a
        # robot may touch a robot, the ball, a wall, windows until the fit is settled, the
        # most a wheel's speed may change over a window]: a window's measurements carry
        # the camera's noise at both of its ends
        self._params = np.array(
            [
                model.wheel_radius,
                model.axle_length,
                dt,
                math.sqrt(2.0) * max(noise[0], 1e-4),
                math.sqrt(2.0) * max(noise[1], 1e-3),
                cfg.reject,
                math.exp(-dt / cfg.memory_s),
                1.0 / cfg.prior**2,
                TOP_SHARE * max_wheel_speed,
                pitch.half_length,
                pitch.half_width,
                pitch.half_length + pitch.half_width - pitch.corner,
                robot_size * math.sqrt(2.0) + TOUCH_GAP,  # two robots' corners meet
                robot_size * SQRT_HALF + ball_radius + TOUCH_GAP,
                robot_size * SQRT_HALF + TOUCH_GAP,
                round(SETTLED_S / dt),
                STEADY_SHARE * max_wheel_speed,
            ]
        )
        w = cfg.window_frames
        # the pictures (pose, seen) by the frame they show, and the modelled wheel speeds
        # (rad/s, mean over the frame) by the frame they act in: rings
        self._pics = np.zeros((w + 1, n_robots, 3))
        self._seen = np.zeros((w + 1, n_robots), dtype=bool)  # seen and touching nothing
        self._ring = np.zeros((latency_frames + self.delay + w + 2, n_robots, 2))
        self._none_raw = np.zeros(n_robots, dtype=bool)
        self.compiled = accel.enabled()
        self.reset()

    @classmethod
    def for_world(
        cls, world: World, view: np.ndarray, noise: tuple[float, float], model: DriveModel
    ) -> WheelCalibration:
        """The calibration of ``world``'s robots under its league's preset (its
        ``[calibration]``, its camera's latency, the robot, the pitch and the ball), each
        robot seen by the camera ``view`` gives it (-1: not calibrated); ``noise``: the
        camera's (m, rad)."""
        pre, spec = world.league.preset, world.robot
        return cls(
            pre.calibration, world.n_robots, world.control_dt, pre.vision.latency_frames, model,
            view, noise, spec.max_wheel_speed, world.pitch, spec.size, world.ball_radius,
        )  # fmt: skip

    def reset(self) -> None:
        """Forget everything: new robots."""
        self.info = np.zeros((self.n, 3))  # the fit's information [a, b, c] of [[a b] [b c]]
        self.vec = np.zeros((self.n, 2))
        self.error = np.zeros((self.n, 2))  # ε̂ [left, right]
        self.used = np.zeros(self.n, dtype=np.int64)  # windows fitted, per robot
        self.rejected = np.zeros(self.n, dtype=np.int64)
        self._wheels = np.zeros((self.n, 2))
        self.restart()

    def restart(self) -> None:
        """Forget the motion in flight and keep the fit: the robots were put down elsewhere
        and the camera restarted (the same robots)."""
        self.frames = 0
        self._pics[...] = 0.0
        self._seen[...] = False
        self._ring[...] = 0.0
        self._wheels[...] = 0.0

    @property
    def factors(self) -> np.ndarray:
        """(n, 2) each wheel's estimated 1 + ε (1 where not calibrated)."""
        return 1.0 + self.error

    def observe(self, poses: np.ndarray, seen: np.ndarray) -> None:
        """Fold in this frame's picture: the camera's (views, n + 1, 3) poses and
        (views, n + 1) flags, as :meth:`mirosot_sim.vision.Camera.capture` gives them."""
        k = self.frames
        self.frames += 1
        pic = k - self.latency  # the frame the picture shows
        if pic < 0:
            return
        w = self.cfg.window_frames
        args = (
            poses, seen, self.view, self._pics, self._seen, self._ring, pic - w,
            pic % (w + 1), (pic - w) % (w + 1), pic >= w,
            self.info, self.vec, self.error, self.used, self.rejected, self._params,
        )  # fmt: skip
        self._run(fit, args)

    def send(self, intended: np.ndarray, raw: np.ndarray | None = None) -> np.ndarray:
        """The set-points to send (a new array) for the (n, 2) ones the team means this
        frame, after this frame's :meth:`observe`: each wheel's / (1 + ε̂), except the
        rows where ``raw`` (n,) is True (an outside agent's, sent as given). The nominal
        motors run on what is sent, acting the radio's delay later, so the fit sees the
        wheels' whole factor, not what is left of it after the correction."""
        out = np.empty((self.n, 2))
        raw = self._none_raw if raw is None else raw
        at = (self.frames - 1 + self.delay) % len(self._ring)
        args = (
            np.asarray(intended, dtype=float), raw, self.error, self._wheels, self._ring, at,
            self._gain, self._limit, out,
        )  # fmt: skip
        self._run(advance, args)
        return out

    def _run(self, reference, args: tuple) -> None:
        """``reference`` (:func:`fit` or :func:`advance`) on ``args``, compiled where the
        kernels are on (``calibration_kernel`` compiles these same functions)."""
        if self.compiled:
            reference = getattr(kernels("mirosot_sim.team.calibration_kernel"), reference.__name__)
        reference(*args)


def calibration_drive(t: float) -> tuple[float, float]:
    """[left, right] set-points (rad/s) of a drive that calibrates a robot, at ``t`` s:
    half a second curving one way, half the other, about 0.85 m/s, as a robot plays."""
    return (30.0, 40.0) if t % 1.0 < 0.5 else (40.0, 26.0)


def fit(
    poses, seen, view, pics, pics_seen, ring, first, slot, then, full,
    info, vec, error, used, rejected, params,
):  # fmt: skip
    """Store each calibrated robot's picture in ``slot``; where ``full`` (the picture in
    ``then`` is one window earlier, of frame ``first``), fit the window (see the module).
    Updates ``info``, ``vec``, ``error``, ``used`` and ``rejected`` in place."""
    r, axle, dt, sig_xy, sig_th = params[0], params[1], params[2], params[3], params[4]
    reject, forget, prior, top = params[5], params[6], params[7], params[8]
    hl, hw, cut = params[9], params[10], params[11]
    near_robot, near_ball, near_wall = params[12], params[13], params[14]
    settled, steady = params[15], params[16]
    n = view.shape[0]
    for i in range(n):
        v = view[i]
        if v < 0:
            continue
        x, y = poses[v, i, 0], poses[v, i, 1]
        pics[slot, i, 0] = x
        pics[slot, i, 1] = y
        pics[slot, i, 2] = poses[v, i, 2]
        # near a wall, the ball or another robot, it may be pushing or pushed
        ax, ay = abs(x), abs(y)
        clear = ax < hl - near_wall and ay < hw - near_wall
        clear = clear and (cut - ax - ay) * SQRT_HALF > near_wall
        clear = clear and math.hypot(poses[v, n, 0] - x, poses[v, n, 1] - y) > near_ball
        for j in range(n):
            if j != i and math.hypot(poses[v, j, 0] - x, poses[v, j, 1] - y) < near_robot:
                clear = False
        pics_seen[slot, i] = seen[v, i] and clear
        if not full:
            continue
        clean = True  # seen, and near nothing it could touch, in every picture of the window
        for k in range(pics_seen.shape[0]):
            clean = clean and pics_seen[k, i]
        if not clean:
            continue
        ul = 0.0  # rad each wheel of the nominal robot turned over the window
        ur = 0.0
        peak = 0.0
        lo_l, hi_l, lo_r, hi_r = math.inf, -math.inf, math.inf, -math.inf
        for k in range(pics.shape[0] - 1):  # the window's frames
            j = (first + k) % ring.shape[0]
            wl, wr = ring[j, i, 0], ring[j, i, 1]
            ul += wl * dt
            ur += wr * dt
            peak = max(peak, abs(wl), abs(wr))
            lo_l, hi_l, lo_r, hi_r = min(lo_l, wl), max(hi_l, wl), min(lo_r, wr), max(hi_r, wr)
        if peak > top:
            continue  # a wheel near its limit runs at its own top speed, not at its factor
        if max(hi_l - lo_l, hi_r - lo_r) > steady:
            continue  # speeding up or braking, the load (not the factor) sets the motion
        x0, y0, t0 = pics[then, i, 0], pics[then, i, 1], pics[then, i, 2]
        dx, dy = pics[slot, i, 0] - x0, pics[slot, i, 1] - y0
        turned = pics[slot, i, 2] - t0
        turned -= round(turned / TWO_PI) * TWO_PI
        mid = t0 + 0.5 * turned
        chord = dx * math.cos(mid) + dy * math.sin(mid)
        side = -dx * math.sin(mid) + dy * math.cos(mid)
        half = 0.5 * turned
        arc = chord * half / math.sin(half) if abs(half) > 1e-9 else chord
        # the measured motion minus the nominal robot's is A @ ε
        a00, a01 = 0.5 * r * ul, 0.5 * r * ur
        a10, a11 = -r * ul / axle, r * ur / axle
        go, spin = a00 + a01, a10 + a11  # the nominal robot's way (m) and turn (rad)
        s0 = sig_xy + MODEL_ERROR * abs(go)
        s1 = sig_th + MODEL_ERROR * abs(spin)
        e0, e1 = arc - go, turned - spin
        # how far the window may be from the fit's prediction: any ε within the bound at
        # first, then within BAND of the motion once the fit has seen a second of it
        band = reject if used[i] < settled else BAND
        f0 = e0 - a00 * error[i, 0] - a01 * error[i, 1]
        f1 = e1 - a10 * error[i, 0] - a11 * error[i, 1]
        if (
            abs(f0) > band * (abs(a00) + abs(a01)) + 4.0 * s0
            or abs(f1) > band * (abs(a10) + abs(a11)) + 4.0 * s1
            or abs(side) > 4.0 * sig_xy + SIDEWAYS * abs(go)
        ):
            rejected[i] += 1  # pushed, pushing, blocked or put down elsewhere
            continue
        a00, a01, e0 = a00 / s0, a01 / s0, e0 / s0
        a10, a11, e1 = a10 / s1, a11 / s1, e1 / s1
        info[i, 0] = forget * info[i, 0] + a00 * a00 + a10 * a10
        info[i, 1] = forget * info[i, 1] + a00 * a01 + a10 * a11
        info[i, 2] = forget * info[i, 2] + a01 * a01 + a11 * a11
        vec[i, 0] = forget * vec[i, 0] + a00 * e0 + a10 * e1
        vec[i, 1] = forget * vec[i, 1] + a01 * e0 + a11 * e1
        p, q, s = info[i, 0] + prior, info[i, 1], info[i, 2] + prior
        det = p * s - q * q  # > 0: the prior makes the matrix positive definite
        el = (s * vec[i, 0] - q * vec[i, 1]) / det
        er = (p * vec[i, 1] - q * vec[i, 0]) / det
        error[i, 0] = min(max(el, -reject), reject)
        error[i, 1] = min(max(er, -reject), reject)
        used[i] += 1


def advance(intended, raw, error, wheels, ring, at, gain, limit, out):
    """Each robot's set-points to send into ``out`` (see :meth:`WheelCalibration.send`),
    and its nominal motors one frame on under them, their mean speed into ``ring[at]``."""
    for i in range(intended.shape[0]):
        for k in range(2):
            c = intended[i, k] if raw[i] else intended[i, k] / (1.0 + error[i, k])
            out[i, k] = c
            before = wheels[i, k]
            step = (c - before) * gain
            step = min(max(step, -limit), limit)
            wheels[i, k] = before + step
            ring[at, i, k] = before + 0.5 * step
