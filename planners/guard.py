"""Command guard: a robot's wheel set-points changed where they would drive its body into
another robot's within the next fraction of a second.

A path keeps the robots' bounding circles apart, but a robot is a square: turning on the
spot beside another robot (to a path's heading, or to its other face) sweeps its corners
through 5.3 cm, and most of the robot contacts left in the strike suite were such turns
at low speed within a few millimetres of another robot (README: "The command guard"). The guard
looks ``horizon`` s ahead: it integrates the robot's motion from its measured speed and
yaw rate towards the commanded ones at the motors' acceleration, the others moving on at
their measured velocities, and measures the gap between the squares (separating axes).
A command that keeps a gap of ``gap`` m, or leaves no smaller a gap than braking would,
passes unchanged; else the first that does of: the turn halved, quartered, no turn (while
it drives on); then backing off straight along its axis at ``back_speed`` (whichever way
opens the gap more) so that it can turn afterwards; else braking.

This module is the reference, one robot at a time in plain floats; ``guard_kernel`` is the
same arithmetic compiled, and tests hold the two to each other.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from . import accel


@dataclasses.dataclass(frozen=True)
class GuardConfig:
    """SI units: s, m, m/s, m/s². ``horizon`` 0 turns the guard off."""

    horizon: float = 0.12
    steps: int = 6
    gap: float = 0.004
    back_speed: float = 0.35
    body_size: float = 0.075
    wheel_radius: float = 0.025
    axle_length: float = 0.066
    max_accel: float = 6.0

    def __post_init__(self) -> None:
        for f in dataclasses.fields(self):
            value = getattr(self, f.name)
            if f.name == "steps":
                if not isinstance(value, int) or value < 1:
                    raise ValueError(f"guard steps must be an integer >= 1, got {value!r}")
                continue
            if f.name in ("horizon", "gap") and math.isfinite(value) and value >= 0:
                continue
            if not math.isfinite(value) or value <= 0:
                raise ValueError(f"guard {f.name} must be a finite value > 0, got {value!r}")

    @property
    def on(self) -> bool:
        return self.horizon > 0.0

    @classmethod
    def of(cls, **params) -> GuardConfig:
        """The config of ``params``, an unknown key named."""
        names = {f.name for f in dataclasses.fields(cls)}
        unknown = sorted(set(params) - names)
        if unknown:
            raise ValueError(f"unknown guard parameter(s) {unknown}; valid: {sorted(names)}")
        return cls(**params)

    @classmethod
    def for_robot(cls, robot, **overrides) -> GuardConfig:
        """The guard of a robot spec (``mirosot_sim.physics.drive.RobotSpec``) with
        ``overrides`` of its other parameters."""
        spec = dict(
            body_size=robot.size,
            wheel_radius=robot.wheel_radius,
            axle_length=robot.axle_length,
            max_accel=robot.max_accel,
        )
        return cls.of(**{**spec, **overrides})

    def vector(self) -> np.ndarray:
        """The compiled guard's parameter vector (``guard_kernel``), read-only."""
        v = np.array(
            [
                self.horizon,
                float(self.steps),
                self.gap,
                self.back_speed,
                0.5 * self.body_size,
                self.wheel_radius,
                self.axle_length,
                self.max_accel,
            ]
        )
        v.setflags(write=False)
        return v


def gap(ax: float, ay: float, at: float, bx: float, by: float, bt: float, half: float) -> float:
    """Separation (m) of two squares of half side ``half`` at (x, y, θ): the largest gap
    along their four face normals (> 0: apart by at least that; < 0: overlapping)."""
    return _gap(bx - ax, by - ay, math.cos(at), math.sin(at), math.cos(bt), math.sin(bt), half)


def _gap(dx: float, dy: float, ca: float, sa: float, cb: float, sb: float, half: float):
    """:func:`gap` of squares whose centres are (dx, dy) apart, headings given by their
    cosines and sines. Both squares reach half (1 + |cos Δ| + |sin Δ|) along any of
    the four normals (Δ the angle between them), so only the centres' offset differs."""
    reach = half * (1.0 + abs(ca * cb + sa * sb) + abs(sa * cb - ca * sb))
    along = max(
        abs(dx * ca + dy * sa),
        abs(dy * ca - dx * sa),
        abs(dx * cb + dy * sb),
        abs(dy * cb - dx * sb),
    )
    return along - reach


def closest(
    cfg: GuardConfig, me, v0: float, w0: float, v: float, w: float, bodies, box=None
) -> float:
    """The smallest gap (m) to ``bodies`` (rows x, y, cos θ, sin θ, vx, vy) over the
    horizon, the robot at ``me`` (x, y, θ) moving at v0 m/s, w0 rad/s and commanded v, w;
    -inf if its centre enters ``box`` (side, front, half width: a keep-out box) on the way."""
    h = cfg.horizon / cfg.steps
    half, axle = 0.5 * cfg.body_size, cfg.axle_length
    x, y, th = float(me[0]), float(me[1]), float(me[2])
    # each wheel's rim speed runs to its set-point at the motors' acceleration
    left, right = v0 - 0.5 * axle * w0, v0 + 0.5 * axle * w0
    left_to, right_to = v - 0.5 * axle * w, v + 0.5 * axle * w
    dv = cfg.max_accel * h
    out = math.inf
    for k in range(1, cfg.steps + 1):
        left += min(max(left_to - left, -dv), dv)
        right += min(max(right_to - right, -dv), dv)
        u, turn = 0.5 * (left + right), (right - left) / axle
        mid = th + 0.5 * turn * h
        x, y, th = x + u * h * math.cos(mid), y + u * h * math.sin(mid), th + turn * h
        t = k * h
        if box is not None and box[0] * x > box[1] and abs(y) < box[2]:
            return -math.inf
        ca, sa = math.cos(th), math.sin(th)
        for bx, by, cb, sb, bvx, bvy in bodies:
            out = min(out, _gap(bx + bvx * t - x, by + bvy * t - y, ca, sa, cb, sb, half))
    return out


def guard_one(
    cfg: GuardConfig, me, v0: float, w0: float, v: float, w: float, bodies, keep_out=None
):
    """(v, w) to command instead of the commanded v m/s, w rad/s, for a robot at ``me``
    (x, y, θ) moving at v0, w0, among ``bodies`` (rows x, y, θ, vx, vy). ``keep_out``
    (side, front, half width; planners.field.keep_out_box): a box the guard never drives
    the robot's centre into instead of the command (none when it is inside already)."""
    if not cfg.on:
        return v, w
    x, y = float(me[0]), float(me[1])
    # a body farther than the two squares' half-diagonals and the gap plus what either
    # centre can move in the horizon cannot come within the gap
    moves = cfg.horizon * max(abs(v0), abs(v), cfg.back_speed)
    reach = 2.0 * math.sqrt(2.0) * 0.5 * cfg.body_size + cfg.gap + moves
    near = []
    for b in bodies:
        bvx, bvy = float(b[3]), float(b[4])
        if math.hypot(b[0] - x, b[1] - y) < reach + cfg.horizon * math.hypot(bvx, bvy):
            th = float(b[2])
            near.append((float(b[0]), float(b[1]), math.cos(th), math.sin(th), bvx, bvy))
    if not near:
        return v, w
    box = keep_out
    if box is not None and (box[0] == 0.0 or (box[0] * x > box[1] and abs(y) < box[2])):
        box = None
    brake = math.nan  # the gap braking leaves, looked at only when needed
    tries = [(v, w), (v, 0.5 * w), (v, 0.25 * w)]
    if abs(v) > 0.05:  # driving on straight is a way forward; standing still is not
        tries.append((v, 0.0))
    tries += [(0.5 * v, 0.5 * w), (0.25 * v, 0.25 * w)]  # the way it meant, slower
    for i, (vc, wc) in enumerate(tries):
        # the command itself is the controller's to answer for; what replaces it keeps out
        g = closest(cfg, me, v0, w0, vc, wc, near, None if i == 0 else box)
        if g >= cfg.gap:
            return vc, wc
        if math.isnan(brake):
            brake = closest(cfg, me, v0, w0, 0.0, 0.0, near)
        if g >= brake - 1e-4:
            return vc, wc
    ahead = closest(cfg, me, v0, w0, cfg.back_speed, 0.0, near, box)
    behind = closest(cfg, me, v0, w0, -cfg.back_speed, 0.0, near, box)
    if max(ahead, behind) < cfg.gap and max(ahead, behind) < brake - 1e-4:
        return 0.0, 0.0
    if abs(ahead - behind) < 1e-4:  # alike (a robot beside): away from the nearest
        b = min(near, key=lambda b: math.hypot(b[0] - x, b[1] - y))
        th = float(me[2])
        ahead = -((b[0] - x) * math.cos(th) + (b[1] - y) * math.sin(th))
        behind = -ahead
    return (cfg.back_speed, 0.0) if ahead >= behind else (-cfg.back_speed, 0.0)


def guard_wheels(cfg: GuardConfig, wheels, me, bodies, keep_out=None) -> tuple[float, float]:
    """[left, right] rad/s for a robot whose row ``me`` is x, y, θ, vx, vy, ω and whose
    commanded set-points are ``wheels`` [left, right] rad/s, among ``bodies`` (rows x, y,
    θ, vx, vy, ...): the commanded ones unless the guard changes them (``keep_out``: as
    :func:`guard_one`'s)."""
    r, axle = cfg.wheel_radius, cfg.axle_length
    left, right = float(wheels[0]), float(wheels[1])
    v, w = 0.5 * r * (left + right), r * (right - left) / axle
    th = float(me[2])
    v0 = float(me[3]) * math.cos(th) + float(me[4]) * math.sin(th)
    vg, wg = guard_one(cfg, me, v0, float(me[5]), v, w, bodies, keep_out)
    if vg == v and wg == w:
        return left, right
    return (vg - 0.5 * axle * wg) / r, (vg + 0.5 * axle * wg) / r


class CommandGuard:
    """The guard for one robot at a time: ``command(wheels, me, bodies)`` compiled where
    numba is (``guard_kernel``), else :func:`guard_wheels`. Parameters as
    :class:`GuardConfig`."""

    def __init__(self, **params: float) -> None:
        self.config = GuardConfig.of(**params)
        self._vector = self.config.vector()

    @classmethod
    def for_robot(cls, robot, **overrides: float) -> CommandGuard:
        """The guard of a robot spec (size, wheels, motors) with ``overrides``."""
        return cls(**dataclasses.asdict(GuardConfig.for_robot(robot, **overrides)))

    def command(self, wheels, me, bodies, keep_out=None) -> tuple[float, float]:
        """[left, right] rad/s: the set-points ``wheels`` of a robot whose row ``me`` is x,
        y, θ, vx, vy, ω (m, rad, m/s, rad/s), guarded against ``bodies`` (rows x, y, θ, vx,
        vy: the other robots it must not touch); ``keep_out``: (side, front, half width)
        of a keep-out box (``planners.field.keep_out_box``) or None."""
        rows = np.asarray(bodies, dtype=np.float64)
        mine = np.asarray(me, dtype=np.float64)
        if mine.shape != (6,):
            raise ValueError(f"me must be x, y, θ, vx, vy, ω (6 values), got shape {mine.shape}")
        if rows.size and (rows.ndim != 2 or rows.shape[1] < 5):
            raise ValueError(f"bodies must be rows of x, y, θ, vx, vy, got shape {rows.shape}")
        if not self.config.on or not rows.size:
            return float(wheels[0]), float(wheels[1])
        if accel.enabled():
            from .guard_kernel import guard_row

            out = np.array([wheels[0], wheels[1]], dtype=np.float64)
            box = np.array(keep_out if keep_out is not None else (0.0, 0.0, 0.0), dtype=float)
            skip = np.zeros(rows.shape[0], dtype=np.bool_)
            guard_row(self._vector, out, mine, rows, skip, box)
            return float(out[0]), float(out[1])
        return guard_wheels(self.config, wheels, mine.tolist(), rows.tolist(), keep_out)
