"""The per-substep arithmetic of the drive, compiled with numba (when ``planners.accel`` is on).

Each physics substep needs the floor bodies' velocities from the robots' current
headings: a handful of numpy calls on ten-element arrays, eight times a frame, cost more
than pymunk's own step. Here they are one compiled call. The numpy code in
``World._substeps`` and ``drive.motor_frame`` stays the reference (tests compare them).
"""

from __future__ import annotations

import math

import numba

_jit = numba.njit(cache=True, nogil=True, error_model="numpy")


@_jit
def motor_rims(wheel, command, gain, limit, radius, rims):
    """Rim speeds (steps, n, 2) m/s after each motor step of a frame (``drive.motor_step``
    repeated); ``wheel`` (n, 2) rad/s is advanced in place to the frame's end."""
    steps, n = rims.shape[0], rims.shape[1]
    for i in range(n):
        for w in range(2):
            x, c = wheel[i, w], command[i, w]
            for j in range(steps):
                step = min(max((c - x) * gain, -limit), limit)
                x += step
                rims[j, i, w] = x * radius
            wheel[i, w] = x


@_jit
def substep_velocities(snap, col_angle, col_omega, col_vel, dt, rims, vel):
    """Fill the write buffer vel (bodies, 2): the ball's and robots' own velocities from the
    last read snap, and each wheel's floor body moving at its rim speed along the heading
    the robot ends the substep with (rims (n, 2) m/s)."""
    n = rims.shape[0]
    for b in range(1 + n):
        vel[b, 0] = snap[b, col_vel]
        vel[b, 1] = snap[b, col_vel + 1]
    for i in range(n):
        heading = snap[1 + i, col_omega] * dt + snap[1 + i, col_angle]
        c, s = math.cos(heading), math.sin(heading)
        for w in range(2):
            vel[1 + n + 2 * i + w, 0] = rims[i, w] * c
            vel[1 + n + 2 * i + w, 1] = rims[i, w] * s
