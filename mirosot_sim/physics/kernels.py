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


@_jit
def loaded_substep(snap, cols, params, wheel, command, per_wheel, out):
    """``drive.loaded_substep`` compiled: advance the motors one step and fill the write
    buffer ``out`` (bodies, stride) with every body's own state and each floor body where
    its contact point will be, turned to the robot's end-of-substep heading and moving at
    the rim speed along it. ``cols``: snap columns of position, angle, angular velocity and
    velocity, then out columns of position, angle and velocity; ``params``: [dt, half
    axle, gain, limit]; ``per_wheel``: (3, n, 2) radius, motor gain, top speed (packed:
    numba's dispatch costs per argument, eight calls a frame)."""
    cp, ca, co, cv, wp, wa, wv = cols[0], cols[1], cols[2], cols[3], cols[4], cols[5], cols[6]
    dt, half_axle, gain, limit = params[0], params[1], params[2], params[3]
    n = wheel.shape[0]
    for b in range(1 + n):
        out[b, wp] = snap[b, cp]
        out[b, wp + 1] = snap[b, cp + 1]
        out[b, wa] = snap[b, ca]
        out[b, wv] = snap[b, cv]
        out[b, wv + 1] = snap[b, cv + 1]
    for i in range(n):
        r = 1 + i
        th, om = snap[r, ca], snap[r, co]
        heading = th + om * dt
        c, s = math.cos(heading), math.sin(heading)
        for w in range(2):
            side = 1.0 - 2.0 * w  # left wheel at +y in the robot frame
            x = wheel[i, w]
            top = per_wheel[2, i, w]
            target = min(max(command[i, w] * per_wheel[1, i, w], -top), top)
            x += min(max((target - x) * gain, -limit), limit)
            wheel[i, w] = x
            rim = x * per_wheel[0, i, w]
            f = 1 + n + 2 * i + w
            # pymunk moves every body before it solves: start the floor one step's travel
            # short of where the contact point will be, so that the two meet there
            out[f, wp] = snap[r, cp] + snap[r, cv] * dt - side * half_axle * s - rim * c * dt
            out[f, wp + 1] = (
                snap[r, cp + 1] + snap[r, cv + 1] * dt + side * half_axle * c - rim * s * dt
            )
            out[f, wa] = heading
            out[f, wv] = rim * c
            out[f, wv + 1] = rim * s


@_jit
def rolling_wheels(snap, cp, ca, co, cv, half_axle, wheel, radius, rolls, reading):
    """``drive.rolling_wheels`` compiled: each wheel's real speed."""
    n = wheel.shape[0]
    for i in range(n):
        r = 1 + i
        th, om = snap[r, ca], snap[r, co]
        v = snap[r, cv] * math.cos(th) + snap[r, cv + 1] * math.sin(th)
        for w in range(2):
            if rolls[i, w]:
                side = 1.0 - 2.0 * w
                reading[i, w] = (v - side * om * half_axle) / radius[i, w]
            else:
                reading[i, w] = wheel[i, w]


@_jit
def snapshot(snap, ball_cols, robot_cols, n, ball, robots):
    """Fill ``ball`` (4,) [x, y, vx, vy] and ``robots`` (n, 6) [x, y, θ, vx, vy, ω] from the
    last read ``snap``, θ wrapped to (-π, π] as ``state.wrap_angle`` wraps it."""
    for c in range(4):
        ball[c] = snap[0, ball_cols[c]]
    two_pi = 2.0 * math.pi
    for i in range(n):
        for c in range(6):
            robots[i, c] = snap[1 + i, robot_cols[c]]
        robots[i, 2] = math.pi - (math.pi - robots[i, 2]) % two_pi


@_jit
def clip_commands(speeds, top, out):
    """``out`` (n, 2) = ``speeds`` clipped to ±``top`` rad/s; False (``out`` untouched) if
    any set-point is not finite."""
    n = speeds.shape[0]
    for i in range(n):
        for w in range(2):
            if not math.isfinite(speeds[i, w]):
                return False
    for i in range(n):
        for w in range(2):
            out[i, w] = min(max(speeds[i, w], -top), top)
    return True
