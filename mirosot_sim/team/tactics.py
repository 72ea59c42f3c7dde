"""Where each role goes: target poses and arrival speeds (SI units).

``side`` is the goal a team defends (-1 or +1); it attacks towards ``-side``. A team has
a handful of robots, so this is plain float arithmetic: at these sizes numpy's per-call
cost would be most of a frame's budget.
"""

from __future__ import annotations

import math
from functools import cache, lru_cache

import numpy as np

from mirosot_sim.config.schema import GRAVITY
from mirosot_sim.pitch import Pitch
from mirosot_sim.team.keeper import beside, guard_y, push_along_line, push_limit
from mirosot_sim.team.roles import Role
from mirosot_sim.team.striking import FIELD_MARGIN
from planners import StrikeConfig, accel
from planners.field import Field, clamp_point
from planners.strike import strike_pose

SQRT_HALF = math.sqrt(0.5)


def predict_ball(ball, seconds: float, decel: float) -> tuple[float, float]:
    """(x, y) of a freely rolling ball [x, y, vx, vy] after ``seconds`` (walls ignored), m."""
    x, y, vx, vy = (float(v) for v in ball[:4])
    v = math.hypot(vx, vy)
    if v < 1e-9:
        return x, y
    t = min(seconds, v / decel) if decel > 0 else seconds
    travel = (v * t - 0.5 * decel * t * t) / v
    return x + vx * travel, y + vy * travel


def clamp_to_pitch(x: float, y: float, pitch: Pitch, margin: float) -> tuple[float, float]:
    """A point pulled inside the field, corner triangles cut, by ``margin`` m."""
    return clamp_xy(x, y, *clamp_limits(pitch, margin))


def clamp_limits(pitch: Pitch, margin: float) -> tuple[float, float, float]:
    """(|x|, |y|, |x| + |y|) limits of :func:`clamp_to_pitch` (m), for :func:`clamp_xy`."""
    cut = pitch.half_length + pitch.half_width - pitch.corner - margin / SQRT_HALF
    return pitch.half_length - margin, pitch.half_width - margin, cut


def clamp_xy(x: float, y: float, hl: float, hw: float, cut: float) -> tuple[float, float]:
    """:func:`clamp_to_pitch` with its limits worked out (:func:`clamp_limits`)."""
    x, y = min(max(x, -hl), hl), min(max(y, -hw), hw)
    excess = abs(x) + abs(y) - cut
    if excess > 0:
        x -= math.copysign(excess / 2, x)
        y -= math.copysign(excess / 2, y)
    return x, y


def wall_normal(x: float, y: float, pitch: Pitch) -> tuple[float, float, float]:
    """(distance m, inward normal x, y) of the wall nearest to a point on the field."""
    hl, hw = pitch.half_length, pitch.half_width
    best = (hw - abs(y), 0.0, -math.copysign(1.0, y))  # side walls
    if abs(y) > pitch.goal_half_width:  # the end walls beside the goal mouth
        d = hl - abs(x)
        if d < best[0]:
            best = (d, -math.copysign(1.0, x), 0.0)
    if pitch.corner > 0:
        d = (hl + hw - pitch.corner - abs(x) - abs(y)) * SQRT_HALF
        if d < best[0]:
            best = (d, -math.copysign(SQRT_HALF, x), -math.copysign(SQRT_HALF, y))
    return best


def strike_aim(x: float, y: float, attack: int, pitch: Pitch, strike: StrikeConfig):
    """The point to strike a ball at (x, y) towards: a point of the goal mouth when the
    strike fits the pitch, else a metre along :func:`strike_direction`. Compiled
    (``aim_kernel``) where :func:`planners.accel.enabled`."""
    if accel.enabled():
        ap = _aim_params(pitch, strike)
        return _aim_kernel().strike_aim(float(x), float(y), float(attack), ap)
    th, at_goal = _direction(x, y, attack, pitch, strike)
    if at_goal:
        g = 0.6 * pitch.goal_half_width
        return attack * pitch.half_length, min(max(y, -g), g)
    return x + math.cos(th), y + math.sin(th)


@lru_cache(maxsize=8)
def _limits(pitch: Pitch) -> tuple[float, float, float, float, float]:
    return Field(pitch.half_length, pitch.half_width, pitch.corner, FIELD_MARGIN).limits


# A face may meet the ball this far (m) off its centre line and still push it square.
FACE_OFFSET = 0.03


_AIM_PARAMS: dict[tuple[int, int], tuple] = {}


@cache
def _aim_kernel():
    """The compiled aim, imported on first use (it imports numba)."""
    from mirosot_sim.team import aim_kernel

    return aim_kernel


def _aim_params(pitch: Pitch, strike: StrikeConfig):
    """``aim_kernel``'s vector for a pitch and strike, kept by their identities (hashing
    the two frozen dataclasses would cost more than the compiled aim)."""
    key = (id(pitch), id(strike))
    entry = _AIM_PARAMS.get(key)
    if entry is not None and entry[0] is pitch and entry[1] is strike:
        return entry[2]
    ap = _aim_kernel().aim_params(
        pitch, _limits(pitch), strike.contact_distance, strike.run_in, FACE_OFFSET, STEPS
    )
    if len(_AIM_PARAMS) > 64:
        _AIM_PARAMS.clear()
    _AIM_PARAMS[key] = (pitch, strike, ap)  # both kept alive: their ids are not reused
    return ap


def strike_fits(x: float, y: float, th: float, pitch: Pitch, strike: StrikeConfig) -> bool:
    """Whether a robot can strike a ball at (x, y) along th: its contact pose lies on the
    field (or within FACE_OFFSET of it, met off-centre), and so does its whole run-in."""
    limits = _limits(pitch)
    xl, yl, cut = limits[:3]
    room = strike.contact_distance + strike.run_in + FACE_OFFSET
    if abs(x) + room <= xl and abs(y) + room <= yl and abs(x) + abs(y) + 1.5 * room <= cut:
        return True  # far from every wall: any direction fits
    ux, uy = math.cos(th), math.sin(th)
    cx, cy = x - strike.contact_distance * ux, y - strike.contact_distance * uy
    kx, ky = clamp_point(cx, cy, limits)
    if math.hypot(kx - cx, ky - cy) > FACE_OFFSET:
        return False
    ex, ey = kx - strike.run_in * ux, ky - strike.run_in * uy
    return clamp_point(ex, ey, limits) == (ex, ey)


def strike_direction(x: float, y: float, attack: int, pitch: Pitch, strike: StrikeConfig) -> float:
    """Direction (rad) to strike a ball at (x, y) attacking the goal at ``attack`` (±1):
    at the goal mouth where that strike fits the pitch (:func:`strike_fits`), else the
    nearest direction towards it that does, turning to along the nearest wall (towards
    the attacked goal, a robot cannot get behind a ball pinned to the wall)."""
    if accel.enabled():
        ap = _aim_params(pitch, strike)
        return _aim_kernel().direction(float(x), float(y), float(attack), ap)[0]
    return _direction(x, y, attack, pitch, strike)[0]


def _direction(x, y, attack, pitch, strike) -> tuple[float, bool]:
    """(strike_direction, whether it is the one towards the goal mouth)."""
    g = 0.6 * pitch.goal_half_width
    to_goal = math.atan2(min(max(y, -g), g) - y, attack * pitch.half_length - x)
    if strike_fits(x, y, to_goal, pitch, strike):
        return to_goal, True
    _, nx, ny = wall_normal(x, y, pitch)
    ax, ay = -ny, nx  # along the wall, towards the goal
    if ax * math.cos(to_goal) + ay * math.sin(to_goal) < 0:
        ax, ay = -ax, -ay
    along = math.atan2(ay, ax)
    turn = math.remainder(along - to_goal, 2 * math.pi)
    for k in range(1, STEPS + 1):
        th = to_goal + turn * k / STEPS
        if strike_fits(x, y, th, pitch, strike):
            return th, False
    return along, False


STEPS = 12  # directions tried between the goal and the wall


class Tactics:
    """Targets for every role of one team."""

    def __init__(
        self,
        pitch: Pitch,
        robot_radius: float,
        ball_radius: float,
        ball_rolling_resistance: float,
        top_speed: float,
        strike: StrikeConfig | None = None,
        crowd_limit: int = 3,
    ):
        """``crowd_limit``: the most of a team the laws allow in its own penalty area."""
        self.pitch = pitch
        self.crowd_limit = crowd_limit
        self.strike = strike or StrikeConfig()
        self.margin = robot_radius + 0.01
        self.ball_radius = ball_radius
        self.decel = ball_rolling_resistance * GRAVITY
        self.top_speed = top_speed
        self.strike_speed = 0.8 * top_speed  # m/s through the ball
        # |x| the keeper guards on: at the goal line, as near the end wall as a robot can
        # turn (its half-diagonal: nearer, by the posts, it wedges its corner on the wall
        # and stalls); 0.06 m short of it before, and a ball fitted behind it (team.keeper)
        self.keeper_line = pitch.half_length - self.strike.wall_clearance
        half_size = self.strike.contact_distance - ball_radius
        self.keeper_push_limit = push_limit(self.keeper_line, half_size, pitch, ball_radius)
        self.wall_zone = robot_radius + 0.03  # a ball this close to a wall is "on" it
        # worked out once: the pitch is frozen and targets are asked for every frame
        self._clamp_m = clamp_limits(pitch, self.margin)
        self._clamp_field = clamp_limits(pitch, FIELD_MARGIN)
        self._defence_x = (
            pitch.half_length
            - pitch.penalty_area_depth
            - pitch.penalty_arc_depth
            - self.DEFENCE_OUTSIDE
        )

    def targets(self, roles: list[Role], robots, ball, side: int):
        """(n, 3) target poses [x, y, θ], (n,) arrival speeds and (n,) run-in lengths for
        robots (n, ≥5) rows [x, y, θ, vx, vy, ...] and the ball [x, y, vx, vy] (arrays or
        plain sequences). A striker's (and a clearing keeper's) target is the contact
        pose of a strike (``planners.strike``), reached along a run-in."""
        goals, arrive, run_in = self.target_rows(roles, robots, ball, side)
        return np.array(goals).reshape(len(roles), 3), np.array(arrive), np.array(run_in)

    def target_rows(self, roles: list[Role], robots, ball, side: int, striker_aim=None):
        """:meth:`targets` as lists: (x, y, θ) per robot, arrival speeds, run-in lengths
        (for a team that adjusts them before it makes arrays); ``striker_aim`` (x, y): where the
        striker aims instead of :func:`strike_aim` (a penalty kick: ``restarts``)."""
        p, m = self.pitch, self.margin
        attack = -side
        rows = robots.tolist() if hasattr(robots, "tolist") else robots
        ball = (float(ball[0]), float(ball[1]), float(ball[2]), float(ball[3]))
        bx, by = ball[0], ball[1]
        # the members once: an enum's member lookup costs more than comparing with it
        keeper, striker, defender = Role.GOALKEEPER, Role.STRIKER, Role.DEFENDER
        # defenders take their places along the line in the order they stand (by y, the
        # highest first), so that they never cross each other to get there
        backs = [i for i, r in enumerate(roles) if r == defender]
        if len(backs) > 1:
            backs.sort(key=lambda i: -rows[i][1])
        n_def = len(backs)
        front = p.half_length - p.goal_area_depth - m
        goals, arrive, run_in = [], [], []
        for i, role in enumerate(roles):
            if role == keeper:
                pose, speed, length, aim = self._keeper(ball, side, rows[i][1])
                if aim is not None:  # clearing the ball: a strike, from within its area
                    strike, k, v = self._strike(rows[i], ball, aim)
                    if self._in_penalty_area(strike[0], strike[1], side):
                        pose, length, speed = strike, k, v
                goals.append(pose)
                arrive.append(speed)
                run_in.append(length)
                continue
            speed = 0.0
            if role == striker:
                aim = striker_aim
                if aim is None:
                    aim = strike_aim(bx, by, attack, p, self.strike)
                pose, length, speed = self._strike(rows[i], ball, aim)
                x, y, th = pose
                if not (x * side > front and abs(y) < p.goal_area_half_width + m):
                    goals.append(pose)
                    arrive.append(speed)
                    run_in.append(length)
                    continue
                speed = 0.0  # the strike would take it into its own goal area: wait outside
            elif role == defender:
                x, y = self.defence_spot(bx, by, side, n_def, backs.index(i))
                th = math.pi / 2  # along the line: it follows the ball sideways
            else:  # supporter: behind the ball towards its own goal, on the other wing
                wing = -math.copysign(1.0, by) if abs(by) > 0.05 else 1.0
                x, y = bx - attack * 0.35, 0.45 * by + wing * 0.25
                th = 0.0 if attack > 0 else math.pi
                # well in front of the defence line: the defenders and the keeper hold the
                # penalty area (more than three of a team in it is a penalty kick)
                x = side * min(side * x, self.defence_x - self.SUPPORT_GAP)
            x, y = clamp_xy(x, y, *self._clamp_m)
            # field players stay out of their own goal area: two defenders there is a penalty
            if x * side > front and abs(y) < p.goal_area_half_width + m:
                x = side * front
            goals.append((x, y, th))
            arrive.append(speed)
            run_in.append(0.0)
        return goals, arrive, run_in

    # a robot's centre counts as in its penalty area from this far (m) out (the camera's
    # noise): tactics.must_leave
    CROWD_COUNT_GROW = 0.01

    # defenders stand this far (m) outside the penalty area's line, ...
    DEFENCE_OUTSIDE = 0.02
    # ... this far apart along it when there are two
    DEFENCE_SPREAD = 0.2
    # the supporter keeps this far (m) in front of the defence line
    SUPPORT_GAP = 0.15

    @property
    def defence_x(self) -> float:
        """|x| of the defence line: just outside the front of the penalty area and its arc
        (m): one straight line, so that defenders sliding along it never meet."""
        return self._defence_x

    def defence_spot(self, bx: float, by: float, side: int, n_def: int, k: int):
        """(x, y) of defender k of n_def: where the line from the ball to the own goal's
        centre crosses the defence line, never beyond the area's width (beside the posts
        the goal is the keeper's)."""
        p = self.pitch
        gx = side * p.half_length
        line = self.defence_x
        # the ball's line to the goal centre at the defence line (the ball behind the
        # line: the line's end on the ball's side)
        if side * bx < line - 1e-9:
            t = (p.half_length - line) / (p.half_length - side * bx)
            y = t * by
        else:
            y = math.copysign(p.penalty_area_half_width, by)
        reach = p.penalty_area_half_width
        if n_def > 1:  # k 0 on the +y side
            spread = self.DEFENCE_SPREAD
            y = min(max(y, -reach + spread / 2), reach - spread / 2)
            y += spread / 2 if k % 2 == 0 else -spread / 2
        y = min(max(y, -reach), reach)
        return gx - side * (p.half_length - line), y

    def _strike(self, row, ball, aim) -> tuple[tuple[float, float, float], float, float]:
        """The contact pose, run-in and speed to strike ``ball`` towards ``aim``."""
        x, y, th, vx, vy = float(row[0]), float(row[1]), float(row[2]), row[3], row[4]
        v = vx * math.cos(th) + vy * math.sin(th)
        gx, gy, phi, length, speed = strike_pose((x, y, th, v), ball, aim, self.strike)
        # the contact pose of a ball at a wall may lie in it: the nearest place the robot
        # can be (as near the wall as its planner lets it)
        x, y = clamp_xy(gx, gy, *self._clamp_field)
        return (x, y, phi), length, speed

    def _keeper(self, ball: tuple, side: int, keeper_y: float):
        """(pose, arrival speed, run-in, aim) of the keeper (at y ``keeper_y``): its spot on
        its line; when a slow ball lies in its penalty area, the point to clear it towards
        (else None); a slow ball beside it at the goal line is pushed along the line
        instead (see :mod:`mirosot_sim.team.keeper`)."""
        p = self.pitch
        bx, by, vx, vy = ball
        line, contact = self.keeper_line, self.strike.contact_distance
        y = guard_y(ball, keeper_y, side, line, contact, p.goal_half_width - 0.03)
        guard = (side * line, y, math.pi / 2)
        in_box = bx * side > p.half_length - p.penalty_area_depth and abs(by) < (
            p.penalty_area_half_width
        )
        if not (in_box and abs(bx) < p.half_length and math.hypot(vx, vy) < 0.3):
            return guard, 0.0, 0.0, None
        # a ball beside the keeper cannot be got behind (the contact pose would lie in the
        # goal): it is pushed along the line
        if beside(bx, side, line, contact):
            limit = self.keeper_push_limit
            pose, speed, length = push_along_line(bx, by, keeper_y, side, line, contact, limit)
            return pose, speed, length, None
        th = math.atan2(-0.5 * by, -side)  # clear it out, away from the goal
        return guard, 0.0, 0.0, (bx + math.cos(th), by + math.sin(th))

    def _in_penalty_area(self, x: float, y: float, side: int) -> bool:
        """Whether (x, y) lies in the rectangle of the own penalty area (on the pitch)."""
        p = self.pitch
        return p.half_length > x * side > p.half_length - p.penalty_area_depth and abs(y) < (
            p.penalty_area_half_width
        )


def must_leave(
    rows, keep, side: int, pitch: Pitch, limit: int, front: float, half: float
) -> list[bool]:
    """The robots the command guard must not hold where they stand (rows x, y, ...;
    ``keep`` the side of each one's keep-out box, 0 for the keeper): a field robot in its
    own goal area's keep-out box (``front``, ``half`` m), or in its own penalty area while
    more of the team than ``limit`` stand in it. Staying there is a penalty kick, so each
    drives out as its path says, pushing through whoever is in the way if it must."""
    xy = np.array([r[:2] for r in rows], dtype=float).reshape(-1, 2)
    inside = pitch.in_penalty_area_grown(xy, side, Tactics.CROWD_COUNT_GROW).tolist()
    crowded = sum(inside) > limit
    out = []
    for r, k, pen in zip(rows, keep, inside, strict=True):
        field = k != 0
        in_box = field and k * r[0] > front and abs(r[1]) < half
        out.append(bool(in_box or (field and crowded and pen)))
    return out
