"""Differential-drive wheel kinematics (paper eq. 5-11). Units: m, s, rad.

Wheel order is [left, right] here as everywhere in this package and the simulator (the
paper's eq. 9-10 write (ω_R, ω_L)). All functions broadcast over numpy arrays.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

__all__ = ["body_velocity", "unicycle_step", "wheel_speeds", "wrap_angle"]


def wheel_speeds(v: ArrayLike, omega: ArrayLike, r: float, L: float) -> tuple:
    """Eq. 10: body speed v (m/s) and yaw rate ω (rad/s) -> wheel speeds (ω_L, ω_R) in rad/s.

    r is the wheel radius (m) and L the distance between the wheels (m).
    """
    v = np.asarray(v, dtype=np.float64)
    omega = np.asarray(omega, dtype=np.float64)
    half = 0.5 * L * omega
    return (v - half) / r, (v + half) / r


def body_velocity(omega_l: ArrayLike, omega_r: ArrayLike, r: float, L: float) -> tuple:
    """Eq. 7-8: wheel speeds (ω_L, ω_R) in rad/s -> (v in m/s, ω in rad/s)."""
    omega_l = np.asarray(omega_l, dtype=np.float64)
    omega_r = np.asarray(omega_r, dtype=np.float64)
    return r * (omega_r + omega_l) / 2.0, r * (omega_r - omega_l) / L


def wrap_angle(a: ArrayLike) -> np.ndarray:
    """Wrap angles (rad) to (-π, π]."""
    a = np.asarray(a, dtype=np.float64)
    w = np.mod(a + np.pi, 2.0 * np.pi) - np.pi  # in [-π, π)
    return np.where(w == -np.pi, np.pi, w)


def unicycle_step(pose: ArrayLike, v: ArrayLike, omega: ArrayLike, dt: float) -> np.ndarray:
    """Integrate eq. 11 exactly over dt for constant (v, ω); pose is (..., 3) = (x, y, θ).

    Exact arc integration (not Euler) so test simulations do not drift at large ω dt.
    """
    pose = np.asarray(pose, dtype=np.float64)
    v = np.asarray(v, dtype=np.float64)
    omega = np.asarray(omega, dtype=np.float64)
    x, y, th = pose[..., 0], pose[..., 1], pose[..., 2]
    dth = omega * dt
    small = np.abs(dth) < 1e-9
    # sin(θ+dθ) - sin θ over ω, and its limit v dt cos θ as ω -> 0
    safe_w = np.where(small, 1.0, omega)
    dx = np.where(small, v * dt * np.cos(th), v * (np.sin(th + dth) - np.sin(th)) / safe_w)
    dy = np.where(small, v * dt * np.sin(th), -v * (np.cos(th + dth) - np.cos(th)) / safe_w)
    return np.stack([x + dx, y + dy, wrap_angle(th + dth)], axis=-1)
