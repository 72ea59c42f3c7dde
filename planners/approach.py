"""How a robot sets off and arrives: the face it drives on and where its run-in starts.

Shared by every planner (so all of them are compared on the same terms) and repeated, line
for line, by the compiled Bézier kernel. Plain floats, one robot at a time: a reader learns
the rules here. SI units.

Faces: a MiroSot robot is symmetric, so it may drive on either face. ``face`` +1 drives
along the heading θ, -1 along θ + π. The choice weighs the turn each face needs towards
the way it must go (rad), the braking a reversal costs while moving (``face_speed_cost``
rad per m/s) and, for hysteresis, ``face_hysteresis`` rad against leaving the face the
caller says it drove on last (``hint``, 0: none). A face pointing into an obstacle the
robot already touches is refused, so a robot pinned nose-first backs away.

Run-in: a goal with ``run_in`` L > 0 is approached at E = goal - L·(cos θg, sin θg), and
the last L is a straight line along θg (the controller tracks a line precisely, so the
robot arrives on the goal heading); where the field ends sooner behind the goal, the
run-in is that much shorter. A robot already in the run-in's funnel (behind the goal,
within ``run_in`` of it, near the line) is not sent back: its approach is a straight
segment onto the line ``RUN_IN_GAP`` ahead of it (``direct``), and the controller turns
it along the line before it drives on.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from .field import clamp_point, keep_out_box, leave_box, with_plane

TWO_PI = 2.0 * math.pi
# Below this forward speed (m/s) a robot counts as at rest: its face is free.
MOVING_SPEED = 0.05
# Within about this distance (m) of E, the goal heading rather than the direction to E
# decides which face leads.
WAY_BLEND = 0.05
# An obstacle within the clearance and within this angle of a face's direction blocks it.
BLOCKED_CONE = math.radians(85.0)
# A robot in the run-in's funnel joins the line this far ahead of itself (m) ...
RUN_IN_GAP = 0.05
# ... the funnel: at most this far beside the line (m), and at most this share of its
# distance to the goal; a robot already driving up the line (faster than FUNNEL_SPEED
# m/s along it) stays in a wider funnel (hysteresis without memory). A robot in it but
# turned across the line turns on the spot first (the controller does, on a strike):
# sending it round again would cost more.
FUNNEL_WIDTH, FUNNEL_SLOPE, FUNNEL_SLOPE_IN, FUNNEL_SPEED = 0.04, 0.3, 0.8, 0.1


def wrap(a: float) -> float:
    """An angle (rad) wrapped to [-π, π] (the compiled kernel repeats this arithmetic)."""
    return a - TWO_PI * round(a / TWO_PI)


def room_behind(gx: float, gy: float, gth: float, limits: tuple[float, float, float]) -> float:
    """How far (m) the field extends behind (gx, gy) against the heading gth."""
    ux, uy = -math.cos(gth), -math.sin(gth)
    room = math.inf
    xl, yl, cut, a, b, c = limits
    d = a * ux + b * uy
    if d > 1e-12:
        room = (c - a * gx - b * gy) / d
    for lim, p, d in ((xl, gx, ux), (yl, gy, uy)):
        if d > 1e-12:
            room = min(room, (lim - p) / d)
        elif d < -1e-12:
            room = min(room, (-lim - p) / d)
    for sx in (-1.0, 1.0):  # the four corner cuts sx·x + sy·y <= cut
        for sy in (-1.0, 1.0):
            d = sx * ux + sy * uy
            if d > 1e-12:
                room = min(room, (cut - sx * gx - sy * gy) / d)
    return max(room, 0.0)


def free_behind(
    gx: float,
    gy: float,
    gth: float,
    length: float,
    obstacles: np.ndarray,
    clearance: float,
    struck: np.ndarray | None = None,
) -> float:
    """How much of a run-in of ``length`` m behind (gx, gy) keeps ``clearance`` from every
    obstacle but those it may touch at its goal (``struck``, see :func:`touchable`; the
    run-in is shortened, not bent)."""
    ux, uy = math.cos(gth), math.sin(gth)
    for j in range(obstacles.shape[0]):
        if struck is not None and struck[j]:
            continue
        rx, ry = obstacles[j, 0] - gx, obstacles[j, 1] - gy
        back = -(rx * ux + ry * uy)  # how far behind the goal it stands
        lat = rx * uy - ry * ux
        if abs(lat) >= clearance:
            continue
        half = math.sqrt(clearance * clearance - lat * lat)
        if back - half > 0.0:  # the line enters its disc there; the goal itself is free
            length = min(length, back - half)
    return length


def run_in_end(
    x0: float,
    y0: float,
    theta: float,
    v: float,
    gx: float,
    gy: float,
    gth: float,
    run_in: float,
    limits: tuple = (math.inf, math.inf, math.inf, 0.0, 0.0, math.inf),
    obstacles: np.ndarray | None = None,
    clearance: float = 0.0,
    struck: np.ndarray | None = None,
) -> tuple[float, float, float, bool]:
    """(E x, E y, run-in length used, direct) for a robot at (x0, y0) heading θ moving at
    v m/s; direct: the robot is in the funnel and approaches E in a straight segment. The
    run-in ends where the field or an obstacle's clearance begins behind the goal."""
    if run_in <= 0.0:
        return gx, gy, 0.0, False
    run_in = min(run_in, room_behind(gx, gy, gth, limits))
    if obstacles is not None:
        run_in = free_behind(gx, gy, gth, run_in, obstacles, clearance, struck)
    ux, uy = math.cos(gth), math.sin(gth)
    rx, ry = x0 - gx, y0 - gy
    behind = -(rx * ux + ry * uy)  # > 0: behind the goal
    lat = abs(rx * uy - ry * ux)
    slope = FUNNEL_SLOPE_IN if v * math.cos(theta - gth) > FUNNEL_SPEED else FUNNEL_SLOPE
    funnel = 0.0 < behind <= run_in + RUN_IN_GAP and lat <= min(FUNNEL_WIDTH, slope * behind)
    if funnel:
        length = max(behind - RUN_IN_GAP, 0.0)
        return gx - length * ux, gy - length * uy, length, True
    return gx - run_in * ux, gy - run_in * uy, run_in, False


def choose_face(
    theta: float,
    v: float,
    x0: float,
    y0: float,
    ex: float,
    ey: float,
    gth: float,
    hint: int,
    obstacles: np.ndarray,
    clearance: float,
    hysteresis: float,
    speed_cost: float,
    allow_reverse: bool,
    struck: np.ndarray | None = None,
) -> int:
    """+1 or -1: the face to drive on from (x0, y0) heading θ at forward speed v (m/s)
    towards E = (ex, ey) (goal heading gth when E is where the robot stands). What it may
    touch at its goal (``struck``, see :func:`touchable`) blocks no face."""
    if not allow_reverse:
        return 1
    # the way to go: towards E, turning to the goal heading as E comes near (the direction
    # to a point the robot nearly stands on says nothing)
    dx = ex - x0 + WAY_BLEND * math.cos(gth)
    dy = ey - y0 + WAY_BLEND * math.sin(gth)
    way = math.atan2(dy, dx)
    best, best_cost = 1, math.inf
    for face in (1, -1):
        heading = theta if face > 0 else theta + math.pi
        turn = abs(wrap(heading - way))
        cost = turn
        if abs(v) > MOVING_SPEED and face * v < 0.0:
            cost += speed_cost * abs(v)
        if hint != 0 and face != hint:
            cost += hysteresis
        c, s = math.cos(heading), math.sin(heading)
        for j in range(obstacles.shape[0]):
            if struck is not None and struck[j]:
                continue
            ox, oy = obstacles[j, 0] - x0, obstacles[j, 1] - y0
            d = math.hypot(ox, oy)
            if 1e-9 < d < clearance and (ox * c + oy * s) > d * math.cos(BLOCKED_CONE):
                cost += 2.0 * math.pi  # it would push into what it touches
                break
        if cost < best_cost:
            best, best_cost = face, cost
    return best


# A robot that must turn round a keep-out box's corner is sent to a point this far (m)
# inside the corner's region on both lines (more than the controller's arrival tolerance,
# so it enters the region before it could stop short of it).
CORNER_STEP = 0.04


def robot_field(cfg, x0, y0, gx, gy, gth, run_in, keep):
    """(goal x, goal y, goal heading, run-in, limits, box): a robot's goal moved onto the
    field and out of its keep-out box, the limits its path keeps and the box itself.

    The path keeps to one of the three half-planes round the box (in front, beside at
    +y, beside at -y; see :mod:`planners.field`) that holds both the robot and its goal.
    Where none does, the robot heads first for the corner between the box's front and the
    side it must reach (or leave): that corner's point is its goal for now, facing the
    real goal, without a run-in. A robot in the box leaves it by the front.
    """
    limits = cfg.field.limits
    box = keep_out_box(cfg, keep)
    gx, gy = leave_box(*clamp_point(gx, gy, limits), box)
    side, front, half = box
    if side == 0.0:
        return gx, gy, gth, run_in, limits, box
    planes = (
        with_plane(limits, side, 0.0, front),  # in front
        with_plane(limits, 0.0, -1.0, -half),  # beside, +y
        with_plane(limits, 0.0, 1.0, -half),  # beside, -y
    )
    at = (side * x0 <= front, y0 >= half, y0 <= -half)
    to = (side * gx <= front, gy >= half, gy <= -half)
    if not any(at):  # in the box
        gx, gy = clamp_point(gx, gy, planes[0])
        return gx, gy, gth, run_in, planes[0], box
    for k in range(3):
        if at[k] and to[k]:
            return gx, gy, gth, run_in, planes[k], box
    if at[0]:  # in front: round the corner on the goal's side
        sy, plane = (1.0 if to[1] else -1.0), planes[0]
    else:  # beside: round the corner on its own side
        sy, plane = (1.0 if at[1] else -1.0), planes[1 if at[1] else 2]
    wx, wy = side * (front - CORNER_STEP), sy * (half + CORNER_STEP)
    return wx, wy, math.atan2(gy - wy, gx - wx), 0.0, plane, box


class Prepared(NamedTuple):
    """What :func:`prepare` decides per robot, (B, ...) each."""

    goals: np.ndarray  # (B, 3) the goals kept on the field and out of the keep-out box
    ends: np.ndarray  # (B, 3) approach ends E [x, y, θg]
    lengths: np.ndarray  # (B,) run-in lengths used (m)
    faces: np.ndarray  # (B,) ±1
    direct: np.ndarray  # (B,) in the run-in's funnel: straight onto the line
    fields: list  # B (limits, box) pairs
    struck: list  # B (k,) masks: what each may touch at its goal (:func:`touchable`)


def touchable(obstacles: np.ndarray, gx: float, gy: float, touch: int, radius: float, reach: float):
    """(k,) which obstacles a robot may touch at its goal (gx, gy), of the last ``touch``:
    the ball it plays (the last) if centred within ``radius`` of the goal, and the robots
    contesting it (before the ball) if within ``reach`` (what it pushes to get there)."""
    k = obstacles.shape[0]
    out = np.zeros(k, dtype=bool)
    for j in range(max(k - touch, 0), k):
        r = radius if j == k - 1 else reach
        out[j] = math.hypot(obstacles[j, 0] - gx, obstacles[j, 1] - gy) < r
    return out


def prepare(req, cfg) -> Prepared:
    """The field planners' front end, robot by robot: goals, approach ends, run-ins,
    faces and fields of a validated request."""
    starts, goals, obstacles, run_in, hints = (
        req.starts,
        req.goals,
        req.obstacles,
        req.run_in,
        req.faces,
    )
    keep_out, touch = req.keep_out, req.touch
    B = starts.shape[0]
    struck = []
    ends, lengths, faces = np.empty((B, 3)), np.empty(B), np.empty(B, dtype=np.intp)
    direct = np.zeros(B, dtype=bool)
    kept = np.array(goals, dtype=np.float64)
    allow = bool(getattr(cfg, "allow_reverse", True))
    fields = []
    for b in range(B):
        x0, y0, th, v = (float(a) for a in starts[b])
        keep = 0 if keep_out is None else int(keep_out[b])
        gx, gy, gth, length, limits, box = robot_field(
            cfg, x0, y0, *(float(a) for a in goals[b]), float(run_in[b]), keep
        )
        fields.append((limits, box))
        kept[b] = gx, gy, gth
        struck.append(
            touchable(obstacles[b], gx, gy, int(touch[b]), cfg.strike_radius, cfg.clearance)
        )
        ex, ey, lengths[b], direct[b] = run_in_end(
            x0,
            y0,
            th,
            v,
            gx,
            gy,
            gth,
            length,
            limits,
            obstacles[b],
            cfg.clearance,
            struck[b],
        )
        ends[b] = ex, ey, gth
        faces[b] = choose_face(
            th,
            v,
            x0,
            y0,
            ex,
            ey,
            gth,
            int(hints[b]),
            obstacles[b],
            cfg.clearance,
            cfg.face_hysteresis,
            cfg.face_speed_cost,
            allow,
            struck[b],
        )
    return Prepared(kept, ends, lengths, faces, direct, fields, struck)
