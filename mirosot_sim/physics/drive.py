"""Wheel-force differential drive: robot constants and the per-substep motor model.

Each wheel is a speed-controlled motor (first-order loop with a torque limit). Its rim
speed drives the velocity of a kinematic "floor" body pinned to the wheel's contact
point by a pivot joint whose ``max_force`` is the tyre's friction limit μ·m·g/2. The
solver then applies traction and side grip at the contact point, together, inside one
friction circle: the nonholonomic constraint (paper eq. 12) holds until the robot is
pushed harder than the floor can hold, and then it skids.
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
