"""``strike.strike_goal`` compiled with numba, line for line.

``strike`` holds the reference (plain floats) and explains each step; this is the same
arithmetic in one compiled call (~1 µs instead of 6-20 µs of Python), imported only when
:func:`planners.accel.enabled`. The config travels as one float vector (numba's dispatch
costs per argument): :func:`strike_params` packs it. The face-normal solve is the
reference's own function, compiled.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from . import accel, strike

# Indices into the vector built by ``strike_params`` (StrikeConfig's fields by name).
FIELDS = (
    "contact_distance",
    "run_in",
    "speed",
    "restitution",
    "ball_decel",
    "approach_speed",
    "turn_rate",
    "max_correction",
    "half_length",
    "half_width",
    "wall_restitution",
    "ball_radius",
    "wall_clearance",
    "max_offset",
    "corner",
    "corner_reach",
    "corner_speed",
)
(
    C_CONTACT,
    C_RUN_IN,
    C_SPEED,
    C_REST,
    C_DECEL,
    C_APPROACH,
    C_TURN,
    C_MAX_CORR,
    C_HL,
    C_HW,
    C_WALL_E,
    C_BALL_R,
    C_WALL_CLEAR,
    C_MAX_OFFSET,
    C_CORNER,
    C_CORNER_REACH,
    C_CORNER_SPEED,
) = range(len(FIELDS))

ALONG_WALL = strike.ALONG_WALL

_jit = numba.njit(cache=True, nogil=True, error_model="numpy")

# strike.py's constant and Newton solve are compiled into these kernels (accel.guard_cache)
accel.guard_cache(__file__, strike.__file__)


_PACKED: dict[int, tuple[object, np.ndarray]] = {}


def strike_params(cfg) -> np.ndarray:
    """The float vector of a StrikeConfig, read-only; kept by the config's identity (a
    frozen dataclass of 17 floats costs a microsecond to hash, as much as the strike)."""
    entry = _PACKED.get(id(cfg))
    if entry is not None and entry[0] is cfg:
        return entry[1]
    out = np.array([float(getattr(cfg, name)) for name in FIELDS])
    out.flags.writeable = False
    if len(_PACKED) > 64:  # configs made in a loop: keep the cache small
        _PACKED.clear()
    _PACKED[id(cfg)] = (cfg, out)  # the config kept alive: its id is not reused
    return out


@_jit
def _roll(x, y, vx, vy, seconds, decel, hl, hw, e):
    speed = math.hypot(vx, vy)
    if speed < 1e-9:
        return x, y, 0.0, 0.0
    t = min(seconds, speed / decel) if decel > 0 else seconds
    travel = speed * t - 0.5 * decel * t * t
    left = max(speed - decel * t, 0.0) / speed
    x, y = x + vx * travel / speed, y + vy * travel / speed
    vx, vy = vx * left, vy * left
    if hl > 0.0:
        while abs(x) > hl:
            x = math.copysign(2.0 * hl, x) - x
            vx = -vx * e
    if hw > 0.0:
        while abs(y) > hw:
            y = math.copysign(2.0 * hw, y) - y
            vy = -vy * e
    return x, y, vx, vy


# the reference's own Newton solve, compiled (its cache follows strike.py)
_face_normal = _jit(strike.face_normal)


@_jit
def _off_wall(cx, cy, phi, cp):
    hl, hw, clear = cp[C_HL], cp[C_HW], cp[C_WALL_CLEAR]
    if hl <= 0.0 or hw <= 0.0 or clear <= 0.0:
        return cx, cy
    lx, ly = -math.sin(phi), math.cos(phi)
    shift = 0.0
    # the walls n·p = lim + ball radius: +x, -x, +y, -y, as the reference's order
    for w in range(4):
        nx = 1.0 if w == 0 else (-1.0 if w == 1 else 0.0)
        ny = 0.0 if w < 2 else (1.0 if w == 2 else -1.0)
        lim = hl if w < 2 else hw
        d = nx * lx + ny * ly
        if abs(d) < ALONG_WALL:
            continue
        over = nx * cx + ny * cy - (lim + cp[C_BALL_R] - clear)
        if over > 0.0:
            shift -= over / d
    shift = max(-cp[C_MAX_OFFSET], min(cp[C_MAX_OFFSET], shift))
    return cx + shift * lx, cy + shift * ly


@_jit
def _at_corner(x, y, cp):
    corner, hl, hw = cp[C_CORNER], cp[C_HL], cp[C_HW]
    if corner <= 0.0 or hl <= 0.0 or hw <= 0.0:
        return False
    xw, yw = hl + cp[C_BALL_R], hw + cp[C_BALL_R]
    ax, ay = abs(x), abs(y)
    if ax < xw - corner or ay < yw - corner:
        return False
    gap = (xw + yw - corner - ax - ay) / math.sqrt(2.0)
    return gap <= cp[C_BALL_R] + cp[C_CORNER_REACH]


@_jit
def strike_goal(x0, y0, th, bx, by, bvx, bvy, ax, ay, cp):
    """(x, y, θ, speed) of ``strike.strike_goal`` (the run-in is cp[C_RUN_IN])."""
    c = cp[C_CONTACT]
    t = 0.0
    rolling = bvx * bvx + bvy * bvy > 1e-6
    if not rolling:
        bvx = bvy = 0.0
    px = py = phi = cx = cy = 0.0
    for _ in range(2 if rolling else 1):
        px, py, vx, vy = _roll(bx, by, bvx, bvy, t, cp[C_DECEL], cp[C_HL], cp[C_HW], cp[C_WALL_E])
        direction = math.atan2(ay - py, ax - px)
        phi = _face_normal(direction, vx, vy, cp[C_SPEED], cp[C_REST], cp[C_MAX_CORR])
        cx, cy = px - c * math.cos(phi), py - c * math.sin(phi)
        dist = math.hypot(cx - x0, cy - y0) + cp[C_RUN_IN]
        turn = abs(math.asin(max(-1.0, min(1.0, math.sin(math.atan2(cy - y0, cx - x0) - th)))))
        t = dist / max(cp[C_APPROACH], 1e-6) + turn / max(cp[C_TURN], 1e-6)
    cx, cy = _off_wall(cx, cy, phi, cp)
    speed = cp[C_CORNER_SPEED] if _at_corner(px, py, cp) else cp[C_SPEED]
    return cx, cy, phi, speed
