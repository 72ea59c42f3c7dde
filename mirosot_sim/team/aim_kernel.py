"""``tactics.strike_aim`` compiled with numba, line for line.

``tactics`` holds the reference (plain floats) and explains it: a ball near a wall needs
up to a dozen :func:`tactics.strike_fits` checks to find a direction that fits the pitch
(~35 µs of Python, ~1 µs here). Imported only when :func:`planners.accel.enabled`; the
pitch and strike numbers travel as one vector (numba's dispatch costs per argument),
packed by :func:`aim_params`. The clamp is the reference's own ``tactics.clamp_xy``,
compiled.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from mirosot_sim.team import tactics
from planners import accel

# Indices into the vector built by ``aim_params``.
(
    A_HL,
    A_HW,
    A_CORNER,
    A_GOAL_HW,
    A_XL,
    A_YL,
    A_CUT,
    A_CONTACT,
    A_RUN_IN,
    A_FACE_OFFSET,
    A_STEPS,
) = range(11)

SQRT_HALF = math.sqrt(0.5)
TWO_PI = 2.0 * math.pi

_jit = numba.njit(cache=True, nogil=True, error_model="numpy")

# tactics' clamp is compiled into these kernels (see accel.guard_cache)
accel.guard_cache(__file__, tactics.__file__)


def aim_params(pitch, limits: tuple, contact: float, run_in: float, face_offset: float, steps: int):
    """The vector of a pitch (its walls, corners and goal mouth), the field limits
    (x, y, |x| + |y|) of the robots' centres, the strike's contact distance and run-in
    (m), the face offset (m) and the number of directions tried; read-only."""
    out = np.array(
        [
            pitch.half_length,
            pitch.half_width,
            pitch.corner,
            pitch.goal_half_width,
            limits[0],
            limits[1],
            limits[2],
            contact,
            run_in,
            face_offset,
            float(steps),
        ]
    )
    out.flags.writeable = False
    return out


# the reference's own clamp, compiled (its cache follows tactics.py; the kernels here that
# call it follow it through the guard above)
clamp_xy = _jit(tactics.clamp_xy)


@_jit
def _fits(x, y, th, ap):
    xl, yl, cut = ap[A_XL], ap[A_YL], ap[A_CUT]
    contact, run_in, off = ap[A_CONTACT], ap[A_RUN_IN], ap[A_FACE_OFFSET]
    room = contact + run_in + off
    if abs(x) + room <= xl and abs(y) + room <= yl and abs(x) + abs(y) + 1.5 * room <= cut:
        return True
    ux, uy = math.cos(th), math.sin(th)
    cx, cy = x - contact * ux, y - contact * uy
    kx, ky = clamp_xy(cx, cy, xl, yl, cut)
    if math.hypot(kx - cx, ky - cy) > off:
        return False
    ex, ey = kx - run_in * ux, ky - run_in * uy
    fx, fy = clamp_xy(ex, ey, xl, yl, cut)
    return fx == ex and fy == ey


@_jit
def _wall_normal(x, y, ap):
    hl, hw, corner = ap[A_HL], ap[A_HW], ap[A_CORNER]
    best, nx, ny = hw - abs(y), 0.0, -math.copysign(1.0, y)
    if abs(y) > ap[A_GOAL_HW]:
        d = hl - abs(x)
        if d < best:
            best, nx, ny = d, -math.copysign(1.0, x), 0.0
    if corner > 0:
        d = (hl + hw - corner - abs(x) - abs(y)) * SQRT_HALF
        if d < best:
            best, nx, ny = d, -math.copysign(SQRT_HALF, x), -math.copysign(SQRT_HALF, y)
    return nx, ny


@_jit
def direction(x, y, attack, ap):
    """(strike_direction, whether it is the one towards the goal mouth) of ``tactics``."""
    g = 0.6 * ap[A_GOAL_HW]
    to_goal = math.atan2(min(max(y, -g), g) - y, attack * ap[A_HL] - x)
    if _fits(x, y, to_goal, ap):
        return to_goal, True
    nx, ny = _wall_normal(x, y, ap)
    ax, ay = -ny, nx
    if ax * math.cos(to_goal) + ay * math.sin(to_goal) < 0:
        ax, ay = -ax, -ay
    along = math.atan2(ay, ax)
    # math.remainder(a, 2π) (which numba lacks): exact here, |a| < 2π
    a = along - to_goal
    turn = a - np.rint(a / TWO_PI) * TWO_PI
    steps = int(ap[A_STEPS])
    for k in range(1, steps + 1):
        th = to_goal + turn * k / steps
        if _fits(x, y, th, ap):
            return th, False
    return along, False


@_jit
def strike_aim(x, y, attack, ap):
    """(x, y) of ``tactics.strike_aim``."""
    th, at_goal = direction(x, y, attack, ap)
    if at_goal:
        g = 0.6 * ap[A_GOAL_HW]
        return attack * ap[A_HL], min(max(y, -g), g)
    return x + math.cos(th), y + math.sin(th)
