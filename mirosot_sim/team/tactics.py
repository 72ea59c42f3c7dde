"""Where each role goes: target poses and arrival speeds (SI units).

``side`` is the goal a team defends (-1 or +1); it attacks towards ``-side``. A team has
a handful of robots, so this is plain float arithmetic: at these sizes numpy's per-call
cost would be most of a frame's budget.
"""

from __future__ import annotations

import math

import numpy as np

from mirosot_sim.config.schema import GRAVITY
from mirosot_sim.pitch import Pitch
from mirosot_sim.team.roles import Role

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
    hl, hw = pitch.half_length - margin, pitch.half_width - margin
    x, y = min(max(x, -hl), hl), min(max(y, -hw), hw)
    excess = (
        abs(x) + abs(y) - (pitch.half_length + pitch.half_width - pitch.corner - margin / SQRT_HALF)
    )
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


class Tactics:
    """Targets for every role of one team."""

    def __init__(
        self,
        pitch: Pitch,
        robot_radius: float,
        ball_radius: float,
        ball_rolling_resistance: float,
        top_speed: float,
    ):
        self.pitch = pitch
        self.margin = robot_radius + 0.01
        self.ball_radius = ball_radius
        self.decel = ball_rolling_resistance * GRAVITY
        self.top_speed = top_speed
        self.strike_speed = 0.8 * top_speed  # m/s through the ball
        self.keeper_line = pitch.half_length - 0.06  # |x| the keeper guards on
        self.wall_zone = robot_radius + 0.03  # a ball this close to a wall is "on" it

    def targets(self, roles: list[Role], robots, ball, side: int) -> tuple[np.ndarray, np.ndarray]:
        """(n, 3) target poses [x, y, θ] and (n,) arrival speeds for robots (n, ≥2) rows
        and the ball [x, y, vx, vy] (arrays or plain sequences)."""
        p, m = self.pitch, self.margin
        attack = -side
        rows = robots.tolist() if hasattr(robots, "tolist") else robots
        ball = tuple(float(v) for v in ball[:4])
        bx, by = ball[0], ball[1]
        gx = side * p.half_length  # own goal centre (gx, 0)
        n_def = sum(r == Role.DEFENDER for r in roles)
        k_def = 0
        front = p.half_length - p.goal_area_depth - m
        goals, arrive = [], []
        for i, role in enumerate(roles):
            if role == Role.GOALKEEPER:
                pose, speed = self._keeper(ball, side)
                goals.append(pose)
                arrive.append(speed)
                continue
            speed = 0.0
            if role == Role.STRIKER:
                rx, ry = rows[i][0], rows[i][1]
                dist = math.hypot(rx - bx, ry - by)
                x, y = predict_ball(ball, min(dist / self.top_speed, 1.0), self.decel)
                x, y = clamp_to_pitch(x, y, p, self.ball_radius)
                th = self._hit_angle(x, y, attack)
                speed = self.strike_speed
            elif role == Role.DEFENDER:
                spread = 0.0 if n_def == 1 else (0.14 if k_def % 2 == 0 else -0.14)
                k_def += 1
                ux, uy = bx - gx, by
                d = math.hypot(ux, uy)
                ux, uy = (ux / d, uy / d) if d > 1e-9 else (float(attack), 0.0)
                reach = min(max(0.45 * d, 0.32), 0.6)
                x, y = gx + ux * reach - uy * spread, ux * spread + uy * reach
                th = math.atan2(uy, ux)
            else:  # supporter: behind the ball towards its own goal, on the other wing
                wing = -math.copysign(1.0, by) if abs(by) > 0.05 else 1.0
                x, y = bx - attack * 0.35, 0.45 * by + wing * 0.25
                th = 0.0 if attack > 0 else math.pi
            x, y = clamp_to_pitch(x, y, p, m)
            # field players stay out of their own goal area: two defenders there is a penalty
            if x * side > front and abs(y) < p.goal_area_half_width + m:
                x = side * front
            goals.append((x, y, th))
            arrive.append(speed)
        return np.array(goals).reshape(len(roles), 3), np.array(arrive)

    def _hit_angle(self, x: float, y: float, attack: int) -> float:
        """Direction to strike the ball: at the goal mouth, or along a wall the ball lies on
        (a robot cannot get behind a ball pinned to the wall), easing it off the wall."""
        p = self.pitch
        g = 0.6 * p.goal_half_width
        sx, sy = attack * p.half_length - x, min(max(y, -g), g) - y
        norm = max(math.hypot(sx, sy), 1e-9)
        sx, sy = sx / norm, sy / norm
        d, nx, ny = wall_normal(x, y, p)
        if d > self.wall_zone:
            return math.atan2(sy, sx)
        ax, ay = -ny, nx  # along the wall, towards the goal
        if ax * sx + ay * sy < 0:
            ax, ay = -ax, -ay
        hx, hy = ax + 0.35 * nx, ay + 0.35 * ny
        if sx * nx + sy * ny > 0:  # the goal lies off the wall: go for it
            hx, hy = hx + sx, hy + sy
        return math.atan2(hy, hx)

    def _keeper(self, ball: tuple, side: int) -> tuple[tuple[float, float, float], float]:
        p = self.pitch
        bx, by, vx, vy = ball
        g = p.goal_half_width - 0.03
        line = side * self.keeper_line
        if vx * side > 0.05:  # coming our way: where it crosses the keeper's line
            y = by + vy * max((line - bx) / vx, 0.0)
        else:
            y = by * 0.6
        y = min(max(y, -g), g)
        in_box = bx * side > p.half_length - p.penalty_area_depth and abs(by) < (
            p.penalty_area_half_width
        )
        if in_box and abs(bx) < p.half_length and math.hypot(vx, vy) < 0.3:  # clear it out
            return (bx, by, math.atan2(-0.5 * by, -side)), self.strike_speed
        return (line, y, math.pi / 2), 0.0
