"""Wheel-force differential drive: robot constants and the per-substep motor model.

Each wheel is a speed-controlled motor (first-order loop with a torque limit). Its rim
speed drives the velocity of a kinematic "floor" body at the wheel's contact point.

``grip`` model (the ideal preset): a pivot joint whose ``max_force`` is the tyre's
friction limit μ·m·g/2 pins the contact point to the floor, so the solver applies
traction and side grip together inside one friction circle: the nonholonomic constraint
(paper eq. 12) holds until the robot is pushed harder than the floor can hold, and then
it skids. The wheel's speed follows its set-point whatever the load.

``torque`` model (the real preset): one-dimensional velocity constraints (pin joints whose
anchors on a floor body lie 1 m from the point they hold, along or across the heading):
per wheel, traction capped at the smaller of the motor's force (torque / wheel radius)
and the friction limit; per robot, side grip at the axle's centre capped at both tyres'
friction limits (the wheels share one axle, so a side force at either contact point has
no lever arm: one constraint there is the two wheels' side grip). The motor model is
then the speed loop's reference: the wheel follows it with at most its motor's force, so
a loaded wheel lags it and a robot held still by its set-point resists a push with up to
its motors' force (a speed loop with integral action does the same). Where the motor is
the weaker (a rubber tyre on wood) the tyre rolls without slipping, so the wheel's real
speed, the one ``WorldState.wheels`` reports, is its contact point's speed along the
heading over its radius: a blocked robot's wheels stall (read ~0) while it pushes with
its motors' force. A wheel stronger than its tyre spins at the model's speed, as in the
grip model. The two limits form a box rather than a circle: a wheel at its motor limit
while skidding sideways can pass the friction circle by up to
√(1 + (F_motor / F_grip)²) - 1 (21 % for this robot).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from mirosot_sim.config.schema import GRAVITY, RobotConfig

CM = 0.01


@dataclass(frozen=True)
class RobotSpec:
    """A robot's constants in SI units (m, kg, rad/s)."""

    mass: float
    size: float  # side of the square body
    wheel_radius: float
    axle_length: float  # distance between the two wheel contact points
    max_wheel_speed: float  # rad/s; set-points are clipped to ±this
    motor_time_constant: float  # s
    max_wheel_accel: float  # rad/s², unloaded torque limit
    wheel_friction: float  # μ of each tyre on the floor
    rolling_resistance: float  # deceleration = c·g
    elasticity: float
    contact_friction: float

    @classmethod
    def from_config(cls, cfg: RobotConfig) -> RobotSpec:
        return cls(
            mass=cfg.mass_kg,
            size=cfg.size_cm * CM,
            wheel_radius=cfg.wheel_radius_cm * CM,
            axle_length=cfg.axle_length_cm * CM,
            max_wheel_speed=cfg.max_wheel_speed_rad_s,
            motor_time_constant=cfg.motor_time_constant_s,
            max_wheel_accel=cfg.max_wheel_accel_rad_s2,
            wheel_friction=cfg.wheel_friction,
            rolling_resistance=cfg.rolling_resistance,
            elasticity=cfg.elasticity,
            contact_friction=cfg.contact_friction,
        )

    @property
    def max_speed(self) -> float:
        """Top forward speed, m/s."""
        return self.max_wheel_speed * self.wheel_radius

    @property
    def radius(self) -> float:
        """Bounding-circle radius of the square body, m."""
        return self.size * math.sqrt(0.5)

    @property
    def grip_force(self) -> float:
        """Friction limit of one wheel, N (the weight is shared by the two wheels)."""
        return self.wheel_friction * self.mass * GRAVITY / 2

    @property
    def motor_force(self) -> float:
        """Largest traction force of one motor at the nominal wheel radius, N: the torque
        that gives each wheel's half of the robot ``max_wheel_accel`` at the rim, over the
        radius (m/2 · α · r; 1.65 N for the shipped robot, 3.3 N for both wheels)."""
        return self.mass / 2 * self.max_wheel_accel * self.wheel_radius

    @property
    def max_accel(self) -> float:
        """Straight-line acceleration limit, m/s²: the motors' or the floor's, whichever is less."""
        return min(self.max_wheel_accel * self.wheel_radius, self.wheel_friction * GRAVITY)


def motor_gain(spec: RobotSpec, dt: float) -> tuple[float, float]:
    """(gain, limit) of :func:`motor_step` for a step of ``dt`` s."""
    return -math.expm1(-dt / spec.motor_time_constant), spec.max_wheel_accel * dt


def motor_step(wheel: np.ndarray, command: np.ndarray, gain: float, limit: float) -> None:
    """Advance wheel speeds (N, 2) rad/s towards ``command`` by one step, in place.

    The exact first-order response over the step (``gain`` from :func:`motor_gain`),
    rate-limited to ``limit`` rad/s per step by the motor's torque.
    """
    step = command - wheel
    step *= gain
    np.clip(step, -limit, limit, out=step)
    wheel += step


def motor_frame(
    wheel: np.ndarray, command: np.ndarray, gain: float, limit: float, steps: int
) -> np.ndarray:
    """Wheel speeds after each of ``steps`` motor steps, (steps, N, 2): :func:`motor_step`
    repeated, in closed form.

    With e the error to the command: while gain·|e| > limit the torque limit takes limit
    off |e| per step; after that |e| shrinks by the factor (1 - gain) per step. The set-point
    is fixed within a control frame, so the whole frame is one vectorised evaluation.
    """
    err = command - wheel
    size = np.abs(err)
    knee = limit / gain  # below this error the loop is linear
    saturated = np.maximum(np.ceil((size - knee) / limit), 0.0)  # steps at the torque limit
    j = np.arange(1.0, steps + 1.0).reshape(steps, 1, 1)
    ramp = size - j * limit
    decay = (size - saturated * limit) * (1.0 - gain) ** np.maximum(j - saturated, 0.0)
    left = np.where(j <= saturated, ramp, decay)
    return command - np.copysign(left, err)


@dataclass(frozen=True)
class WheelSet:
    """Every wheel's own numbers, (n, 2) [left, right] arrays: rim radius (m), motor gain
    (achieved / commanded speed), top speed (rad/s), traction limit (N) and whether the
    tyre rolls without slipping (its motor is weaker than its grip)."""

    radius: np.ndarray
    gain: np.ndarray
    top: np.ndarray
    traction: np.ndarray
    rolls: np.ndarray


def wheel_set(
    spec: RobotSpec,
    n: int,
    torque: bool,
    spread: tuple[float, float, float] = (0.0, 0.0, 0.0),
    seed: int | None = 0,
) -> WheelSet:
    """The wheels of ``n`` robots: nominal × (1 + u), u uniform in ±spread per wheel
    (``spread``: wheel radius, motor gain, top speed, as fractions), drawn from ``seed``.

    The motor torque is the nominal robot's (:attr:`RobotSpec.motor_force` × nominal
    radius), so a larger wheel runs faster and pushes less hard. ``torque``: traction is
    the smaller of motor force and grip (else grip alone).
    """
    rng = np.random.default_rng([0 if seed is None else seed, 0x5E1D])
    u = rng.uniform(-1.0, 1.0, (3, n, 2)) * np.asarray(spread, dtype=float)[:, None, None]
    radius = spec.wheel_radius * (1.0 + u[0])
    gain = 1.0 + u[1]
    top = spec.max_wheel_speed * (1.0 + u[2])
    torque_nm = spec.motor_force * spec.wheel_radius
    motor = torque_nm / radius
    traction = np.minimum(motor, spec.grip_force) if torque else np.full((n, 2), spec.grip_force)
    rolls = (motor <= spec.grip_force) if torque else np.zeros((n, 2), dtype=bool)
    return WheelSet(radius=radius, gain=gain, top=top, traction=traction, rolls=rolls)


def loaded_substep(
    snap: np.ndarray,
    cols: tuple[int, int, int, int],
    out_cols: tuple[int, int, int],
    dt: float,
    half_axle: float,
    wheel: np.ndarray,
    command: np.ndarray,
    gain: float,
    limit: float,
    wheels: WheelSet,
    out: np.ndarray,
) -> None:
    """One substep of the torque / spread drive, the numpy reference of
    ``kernels.loaded_substep``: advance every motor one step (set-point × gain, clipped to
    its top speed) and fill the write buffer ``out`` (bodies, stride): every body's own
    position, angle and velocity, each floor body at its wheel's contact point, turned to
    the heading the robot ends the substep with and moving at the rim speed along it.
    """
    cp, ca, co, cv = cols
    wp, wa, wv = out_cols
    n = wheel.shape[0]
    out[:, wp : wp + 2] = snap[:, cp : cp + 2]
    out[:, wa] = snap[:, ca]
    out[:, wv : wv + 2] = snap[:, cv : cv + 2]
    rob = snap[1 : 1 + n]
    th, om = rob[:, ca], rob[:, co]
    side = np.array([1.0, -1.0])  # left wheel at +y in the robot frame
    target = np.clip(command * wheels.gain, -wheels.top, wheels.top)
    wheel += np.clip((target - wheel) * gain, -limit, limit)
    rim = wheel * wheels.radius
    heading = th + om * dt
    c, s = np.cos(heading), np.sin(heading)
    floors = out[1 + n : 1 + 3 * n].reshape(n, 2, -1)
    # pymunk moves every body before it solves: start each floor one step's travel short
    # of where its contact point will be, so that the two meet there (the pins' directions
    # run from the floor's anchors to the contact points)
    end_x, end_y = rob[:, cp] + rob[:, cv] * dt, rob[:, cp + 1] + rob[:, cv + 1] * dt
    floors[:, :, wp] = end_x[:, None] - side * half_axle * s[:, None] - rim * c[:, None] * dt
    floors[:, :, wp + 1] = end_y[:, None] + side * half_axle * c[:, None] - rim * s[:, None] * dt
    floors[:, :, wa] = heading[:, None]
    floors[:, :, wv] = rim * c[:, None]
    floors[:, :, wv + 1] = rim * s[:, None]


def rolling_wheels(
    snap: np.ndarray,
    cols: tuple[int, int, int, int],
    half_axle: float,
    wheel: np.ndarray,
    wheels: WheelSet,
    reading: np.ndarray,
) -> None:
    """Each wheel's real speed (rad/s) into ``reading``: a rolling wheel's is its contact
    point's speed along the heading over its radius, a spinning one's its motor's
    (``wheel``); the numpy reference of ``kernels.rolling_wheels``."""
    cp, ca, co, cv = cols
    n = wheel.shape[0]
    rob = snap[1 : 1 + n]
    th, om = rob[:, ca], rob[:, co]
    v = rob[:, cv] * np.cos(th) + rob[:, cv + 1] * np.sin(th)
    side = np.array([1.0, -1.0])
    contact = (v[:, None] - side * om[:, None] * half_axle) / wheels.radius
    np.copyto(reading, np.where(wheels.rolls, contact, wheel))
