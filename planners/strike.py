"""Where to meet the ball so that it leaves along the aim: the contact pose of a strike.

A MiroSot robot is a square with flat faces. A flat face pushing the ball sends it along
the face's normal (robot-ball friction is small), wherever on the face it touches; so the
robot must meet the ball with its face square to the direction the ball is to take, and
not turning. The strike goal is therefore the *contact pose*: the robot's centre
``contact_distance`` (half the robot plus the ball's radius) behind the ball, heading along
the strike direction; the robot reaches it along a straight run-in of ``run_in`` metres at
the strike ``speed`` and drives on through (the controller does that for an arrival speed
above 0).

A rolling ball is met where it will be (its rolling deceleration is known; walls are not
foreseen, replanning every frame takes care of them), and the face is turned against its
sideways motion, which the push does not cancel: after the impact the ball moves at
v_b + (1 + e)(V - v_b·n) n for a face of normal n moving at V (e the restitution, the
robot heavy beside the ball), and n is solved so that this points along the aim.

The call sequence a user and the built-in team both follow, every control frame::

    goal, run_in, speed = strike_goal(start, ball, aim)
    path = planner.plan(start, goal, robots, ball=ball[:2], run_in=run_in, face=last.face)
    left, right = controller.command(path, start[:3], start[3], arrival_speed=speed)

with the ball given apart from the other robots: the approach goes round it like round
any obstacle, and only the end of the run-in may touch it. Plain floats, SI units.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cache

import numpy as np

from . import accel


@dataclass(frozen=True)
class StrikeConfig:
    """A robot and ball pair (defaults: the 7.5 cm MiroSot robot and the golf ball).

    contact_distance: robot half size + ball radius (m); run_in (m) and speed (m/s) of
    the straight last part of the approach; restitution of the robot-ball impact; the
    ball's rolling deceleration (m/s²); approach_speed (m/s) and turn_rate (rad/s) estimate
    when the robot gets there; max_correction (rad) bounds the turn against a rolling
    ball's sideways motion. half_length and half_width (m; 0: no walls) bound where the
    ball's centre can go (the walls less its radius), and it bounces off them with
    wall_restitution. A strike along a side or end wall keeps the robot's centre
    wall_clearance from it (its half-diagonal: it can still turn there; the ball of
    ``ball_radius`` at the wall lies nearer than the contact pose would put the robot),
    meeting the ball up to max_offset off the face's centre. corner (m; 0: none) is the
    legs of the triangles filling the pitch's corners: a ball within corner_reach of a
    corner triangle's face is struck at corner_speed.

    corner_speed 0.45 m/s (1.2 before): a ball pressed into a corner face cannot be met
    square along the face (the robot would stand in the walls), so the robot presses it
    into the face and it squeezes out along it; over 205 corner balls (600 wall scenes) it
    left within 15° of the aim 0.59 of the time for bezier_like instead of 0.46, 0.60
    instead of 0.40 for bezier (0.35-0.6 m/s alike; along a side or end wall and in the
    open the strike speed changes nothing measurable).

    run_in 0.20 m (0.15 before): on the open strike suite (200 scenes) the ball left within
    15° of the aim 0.82 of the time for bezier_like instead of 0.77 (0.10 m: 0.68; 0.25 m:
    0.81), for 0.05 s more to the touch: a longer straight squares the face up.
    """

    contact_distance: float = 0.0375 + 0.02135
    run_in: float = 0.20
    speed: float = 1.2
    restitution: float = 0.28
    ball_decel: float = 0.59
    approach_speed: float = 1.0
    turn_rate: float = 6.0
    max_correction: float = 0.8
    half_length: float = 0.0
    half_width: float = 0.0
    wall_restitution: float = 0.7
    ball_radius: float = 0.02135
    wall_clearance: float = 0.053
    max_offset: float = 0.03
    corner: float = 0.0
    corner_reach: float = 0.01
    corner_speed: float = 0.45

    def __post_init__(self) -> None:
        for key, value in vars(self).items():
            if not (isinstance(value, int | float) and math.isfinite(value) and value >= 0):
                raise ValueError(f"StrikeConfig.{key} must be a finite number >= 0, got {value!r}")


def roll(
    ball, seconds: float, decel: float, hl: float = 0.0, hw: float = 0.0, e: float = 1.0
) -> tuple[float, float, float, float]:
    """A freely rolling ball [x, y, vx, vy] after ``seconds``, bouncing (restitution e)
    off the walls at |x| = hl and |y| = hw when they are given (> 0)."""
    x, y, vx, vy = (float(a) for a in ball[:4])
    speed = math.hypot(vx, vy)
    if speed < 1e-9:
        return x, y, 0.0, 0.0
    t = min(seconds, speed / decel) if decel > 0 else seconds
    travel = speed * t - 0.5 * decel * t * t
    left = max(speed - decel * t, 0.0) / speed
    x, y = x + vx * travel / speed, y + vy * travel / speed
    vx, vy = vx * left, vy * left
    # unfold the path across the walls (the lost speed at each bounce is small beside
    # what replanning corrects every frame; the direction is what matters)
    for lim, k in ((hl, 0), (hw, 1)):
        if lim <= 0.0:
            continue
        p = x if k == 0 else y
        while abs(p) > lim:
            p = math.copysign(2.0 * lim, p) - p
            if k == 0:
                vx = -vx * e
            else:
                vy = -vy * e
        if k == 0:
            x = p
        else:
            y = p
    return x, y, vx, vy


def face_normal(aim: float, vx: float, vy: float, speed: float, e: float, limit: float) -> float:
    """Direction (rad) of the face normal that sends a ball moving at (vx, vy) off along
    ``aim`` when the face moves along its normal at ``speed`` (m/s): the root ψ = φ - aim
    of cross(v + (1 + e)(V - v·n) n, a) = 0, by Newton's method from ψ = 0, within
    ±limit."""
    if vx == 0.0 and vy == 0.0:
        return aim
    ca, sa = math.cos(aim), math.sin(aim)
    va, vt = vx * ca + vy * sa, -vx * sa + vy * ca  # the ball along and across the aim
    k, psi = 1.0 + e, 0.0
    for _ in range(8):
        c, s = math.cos(psi), math.sin(psi)
        vn = va * c + vt * s  # the ball's speed along the face normal
        f = vt + k * (speed - vn) * s  # the ball across the aim after the impact
        df = k * ((speed - vn) * c - (vt * c - va * s) * s)
        if df == 0.0:
            break
        step = f / df
        psi = max(-limit, min(limit, psi - step))
        if abs(step) < 1e-7:
            break
    return aim + psi


# A strike runs along a wall when its face line is within this of the wall's normal
# (cos 25°): only then can the face meet the ball off-centre on the wall's side.
ALONG_WALL = 0.9


def off_wall(cx: float, cy: float, phi: float, cfg: StrikeConfig) -> tuple[float, float]:
    """A contact pose (cx, cy) heading phi moved along its face line, at most
    ``max_offset``, so that the robot's centre keeps ``wall_clearance`` from a side or end
    wall the strike runs along. The ball at a wall is nearer to it than half the robot: a
    robot square behind it would stand in the wall, and one at the planners' field margin
    cannot turn there (measured: 11 of 70 balls at an end wall stalled that way)."""
    if cfg.half_length <= 0.0 or cfg.half_width <= 0.0 or cfg.wall_clearance <= 0.0:
        return cx, cy
    lx, ly = -math.sin(phi), math.cos(phi)  # along the face
    shift = 0.0
    walls = (
        (1.0, 0.0, cfg.half_length),
        (-1.0, 0.0, cfg.half_length),
        (0.0, 1.0, cfg.half_width),
        (0.0, -1.0, cfg.half_width),
    )
    for nx, ny, lim in walls:  # the wall n·p = lim + ball radius
        d = nx * lx + ny * ly
        if abs(d) < ALONG_WALL:
            continue
        over = nx * cx + ny * cy - (lim + cfg.ball_radius - cfg.wall_clearance)
        if over > 0.0:
            shift -= over / d
    shift = max(-cfg.max_offset, min(cfg.max_offset, shift))
    return cx + shift * lx, cy + shift * ly


def at_corner(x: float, y: float, cfg: StrikeConfig) -> bool:
    """Whether a ball centred at (x, y) lies within ``corner_reach`` of a corner
    triangle's face (beside its ``ball_radius``), between the face's ends."""
    if cfg.corner <= 0.0 or cfg.half_length <= 0.0 or cfg.half_width <= 0.0:
        return False
    xw, yw = cfg.half_length + cfg.ball_radius, cfg.half_width + cfg.ball_radius  # walls
    ax, ay = abs(x), abs(y)
    if ax < xw - cfg.corner or ay < yw - cfg.corner:
        return False  # beside a wall, not the corner face
    gap = (xw + yw - cfg.corner - ax - ay) / math.sqrt(2.0)  # centre to the face line
    return gap <= cfg.ball_radius + cfg.corner_reach


def strike_goal(start, ball, aim, cfg: StrikeConfig | None = None):
    """(goal (3,) [x, y, θ], run_in m, speed m/s) for a robot start [x, y, θ, v] to strike
    the ball [x, y, vx, vy] towards the point ``aim`` (x, y)."""
    x, y, phi, run_in, speed = strike_pose(start, ball, aim, cfg)
    return np.array([x, y, phi]), run_in, speed


@cache
def _kernel():
    """The compiled module, imported on first use (it imports numba)."""
    from . import strike_kernel

    return strike_kernel


def strike_pose(start, ball, aim, cfg: StrikeConfig | None = None):
    """:func:`strike_goal` as plain floats: (x, y, θ, run_in, speed); compiled
    (``strike_kernel``) where :func:`planners.accel.enabled`."""
    cfg = cfg or StrikeConfig()
    x0, y0, th = float(start[0]), float(start[1]), float(start[2])
    bx, by, bvx, bvy = float(ball[0]), float(ball[1]), float(ball[2]), float(ball[3])
    ax, ay = float(aim[0]), float(aim[1])
    if accel.enabled():
        sk = _kernel()
        cx, cy, phi, speed = sk.strike_goal(
            x0, y0, th, bx, by, bvx, bvy, ax, ay, sk.strike_params(cfg)
        )
        return cx, cy, phi, cfg.run_in, speed
    c = cfg.contact_distance
    t = 0.0
    rolling = bvx * bvx + bvy * bvy > 1e-6  # a ball slower than 1 mm/s is at rest
    if not rolling:
        bvx = bvy = 0.0
    for _ in range(2 if rolling else 1):  # meet the ball where it will be then
        px, py, vx, vy = roll(
            (bx, by, bvx, bvy),
            t,
            cfg.ball_decel,
            cfg.half_length,
            cfg.half_width,
            cfg.wall_restitution,
        )
        direction = math.atan2(ay - py, ax - px)
        phi = face_normal(direction, vx, vy, cfg.speed, cfg.restitution, cfg.max_correction)
        cx, cy = px - c * math.cos(phi), py - c * math.sin(phi)
        dist = math.hypot(cx - x0, cy - y0) + cfg.run_in
        turn = abs(math.asin(max(-1.0, min(1.0, math.sin(math.atan2(cy - y0, cx - x0) - th)))))
        t = dist / max(cfg.approach_speed, 1e-6) + turn / max(cfg.turn_rate, 1e-6)
    cx, cy = off_wall(cx, cy, phi, cfg)
    speed = cfg.corner_speed if at_corner(px, py, cfg) else cfg.speed
    return cx, cy, phi, cfg.run_in, speed


def strike_goals(
    starts: np.ndarray, balls: np.ndarray, aims: np.ndarray, cfg: StrikeConfig | None = None
):
    """:func:`strike_goal` for B robots: goals (B, 3), run_in (B,), speeds (B,)."""
    B = starts.shape[0]
    goals, run_in, speed = np.empty((B, 3)), np.empty(B), np.empty(B)
    for b in range(B):
        goals[b], run_in[b], speed[b] = strike_goal(starts[b], balls[b], aims[b], cfg)
    return goals, run_in, speed
