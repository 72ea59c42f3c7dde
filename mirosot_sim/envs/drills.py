"""Drills: reach the ball with a hitting angle (GoToBall), score past a keeper (Shoot)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from mirosot_sim.envs.core import MiroSotEnv
from mirosot_sim.envs.mirror import pose_to_world
from mirosot_sim.match import TargetCommand, WheelCommand
from mirosot_sim.team import Role

_GAP = 0.02  # m between placed bodies


class _Placer:
    """Random free spots on the pitch for a drill's set-up (the env's seeded generator)."""

    def __init__(self, env: MiroSotEnv):
        self.env = env
        w = env.match.world
        self.pitch, self.robot_r, self.ball_r = w.pitch, w.robot.radius, w.ball_radius
        self.taken: list[tuple[float, float, float]] = []  # x, y, radius

    def free(self, x: float, y: float, r: float) -> bool:
        if not self.pitch.is_inside_playable(np.array([x, y]), r + _GAP):
            return False
        return all(math.hypot(x - a, y - b) > r + c + _GAP for a, b, c in self.taken)

    def spot(self, r: float, x_range=None, y_range=None, near=None) -> tuple[float, float]:
        """A free point for a body of radius ``r`` (agent frame ranges, m), else raises."""
        rng, p = self.env.np_random, self.pitch
        xr = x_range or (-p.half_length, p.half_length)
        yr = y_range or (-p.half_width, p.half_width)
        for _ in range(1000):
            if near is None:
                x, y = rng.uniform(*xr), rng.uniform(*yr)
            else:
                (cx, cy), (d0, d1) = near
                a, d = rng.uniform(-math.pi, math.pi), rng.uniform(d0, d1)
                x, y = cx + d * math.cos(a), cy + d * math.sin(a)
            if self.free(x, y, r):
                self.taken.append((x, y, r))
                return x, y
        raise RuntimeError("no free spot on the pitch for the drill's set-up")


class GoToBallEnv(MiroSotEnv):
    """One robot must reach the ball with a hitting angle towards the opponent's goal,
    among ``opponents`` robots that stand still (or wander, ``wander=True``).

    Success: the robot's centre within half its size + the ball's radius + 1.5 cm of the
    ball's centre, the direction robot → ball within ``hit_angle_deg`` of ball → goal centre,
    and the robot facing along it (either face: it drives both ways) within the same angle.
    """

    @classmethod
    def default_config(cls) -> dict[str, Any]:
        return {
            "league": "middle",
            "team_size": 1,
            "opponents": 3,
            "frame_skip": 4,
            "episode_seconds": 8.0,
            "terminate_on_goal": True,
            "ego": True,
            "reward": {
                "goal_for": 0.0,
                "goal_against": 0.0,
                "hit_point": 5.0,
                "alignment": 2.0,
                "success": 10.0,
                "energy": 0.1,
                "contacts": 0.5,
            },
        }

    def __init__(self, render_mode: str | None = None, **overrides: Any):
        super().__init__(render_mode, **overrides)
        w = self.match.world
        self._reach = w.robot.size / 2 + w.ball_radius + 0.015
        self._cos_hit = math.cos(math.radians(self.config.hit_angle_deg))
        self._sin_hit = math.sin(math.radians(self.config.hit_angle_deg))
        self._waypoints: dict[int, tuple[float, float, float]] = {}

    def _place(self) -> None:
        w, side = self.match.world, self.sides[self.team]
        placer = _Placer(self)
        p = w.pitch
        bx, by = placer.spot(w.ball_radius + 0.1, (-p.half_length + 0.15, p.half_length - 0.15))
        wb = pose_to_world(bx, by, 0.0, side)
        w.place_ball(wb[0], wb[1])
        rng = self.np_random
        for i in range(w.team_sizes[self.team]):
            x, y = placer.spot(w.robot.radius, near=((bx, by), (0.3, 1.2)) if i == 0 else None)
            w.place_robot(self.team, i, *pose_to_world(x, y, rng.uniform(-math.pi, math.pi), side))
        for i in range(w.team_sizes[self.other]):
            x, y = placer.spot(w.robot.radius)
            w.place_robot(self.other, i, *pose_to_world(x, y, rng.uniform(-math.pi, math.pi), side))
        self._waypoints = {}

    def _others(self):
        n = self.match.world.team_sizes[self.other]
        if not self.config.wander:
            return {(self.other, i): WheelCommand(0.0, 0.0) for i in range(n)}
        s = self.match.world.state()
        out = {}
        for i in range(n):
            x, y = s.robots[self.other][i, :2]
            goal = self._waypoints.get(i)
            if goal is None or math.hypot(goal[0] - x, goal[1] - y) < 0.1:
                p, rng = self.match.world.pitch, self.np_random
                goal = (
                    rng.uniform(-0.8, 0.8) * p.half_length,
                    rng.uniform(-0.8, 0.8) * p.half_width,
                    rng.uniform(-math.pi, math.pi),
                )
                self._waypoints[i] = goal
            out[(self.other, i)] = TargetCommand(*goal, 0.0)
        return out

    def _done(self) -> bool:
        s = self.match.world.state()
        x, y, th = (float(v) for v in s.robots[self.team][self.driven[0], :3])
        bx, by = float(s.ball[0]), float(s.ball[1])
        dx, dy = bx - x, by - y
        d = math.hypot(dx, dy)
        if d > self._reach or d < 1e-9:
            return False
        gx = -self.sides[self.team] * self.match.world.pitch.half_length
        ux, uy = gx - bx, -by
        g = math.hypot(ux, uy)
        if (dx * ux + dy * uy) / (d * g) < self._cos_hit:
            return False
        return abs(math.sin(th) * dx - math.cos(th) * dy) / d <= self._sin_hit


class ShootEnv(MiroSotEnv):
    """One robot must score past the built-in goalkeeper; the ball starts in the attacking
    half with the robot 0.25–0.6 m from it."""

    @classmethod
    def default_config(cls) -> dict[str, Any]:
        return {
            "league": "middle",
            "team_size": 1,
            "opponents": 1,
            "frame_skip": 4,
            "episode_seconds": 10.0,
            "terminate_on_goal": True,
            "ego": True,
            "reward": {
                "goal_for": 10.0,
                "goal_against": 10.0,
                "ball_progress": 2.0,
                "approach": 1.0,
                "energy": 0.1,
                "contacts": 0.2,
            },
        }

    def _roles(self, other: str):
        return {other: [Role.GOALKEEPER] * (self.config.opponents or 1)}

    def _place(self) -> None:
        w, side = self.match.world, self.sides[self.team]
        p, rng = w.pitch, self.np_random
        placer = _Placer(self)
        keeper_x = p.half_length - 0.06
        for i in range(w.team_sizes[self.other]):
            y = (i - (w.team_sizes[self.other] - 1) / 2) * 2.5 * w.robot.size
            placer.taken.append((keeper_x, y, w.robot.radius))
            w.place_robot(self.other, i, *pose_to_world(keeper_x, y, math.pi / 2, side))
        bx, by = placer.spot(
            w.ball_radius + 0.05,
            (0.2 * p.half_length, 0.7 * p.half_length),
            (-0.6 * p.half_width, 0.6 * p.half_width),
        )
        w.place_ball(*pose_to_world(bx, by, 0.0, side)[:2])
        for i in range(w.team_sizes[self.team]):
            x, y = placer.spot(w.robot.radius, near=((bx, by), (0.25, 0.6)))
            w.place_robot(self.team, i, *pose_to_world(x, y, rng.uniform(-math.pi, math.pi), side))

    def _scored(self, events) -> bool:
        return any(e.kind == "goal" and e.team == self.team for e in events)
