"""Observation types: ``vector`` (float32, normalised) and ``dict`` (the same numbers, split).

Everything is in the agent's frame (:mod:`mirosot_sim.envs.mirror`: its team attacks +x).
With L the half length, W the half width, V = 2 × the robots' top speed (4 m/s), Ω the
fastest turn (2 × top speed / axle length) and ω_max the wheels' top speed, the vector is

- ball (4): x / L, y / W, vx / V, vy / V
- each driven robot (9), in action order: x / L, y / W, cos θ, sin θ, vx / V, vy / V,
  ω / Ω, left wheel / ω_max, right wheel / ω_max (actual wheel speeds)
- each other robot of the agent's team (7), by index: x / L, y / W, cos θ, sin θ, vx / V,
  vy / V, ω / Ω
- each opponent (7), by index: the same

Ego-centric (``ego=True``), relative to the first driven robot R: that robot's own block
keeps x / L, y / W, cos θ, sin θ, but its velocity is in its own frame (forward, leftward)
/ V; for the ball and every other robot, the position relative to R in R's frame / D (D is
the pitch's diagonal, goals included), the heading relative to R's (cos, sin) and the
velocity in R's frame / V; and two more numbers close the vector: the attacked goal's
centre in R's frame / D. Velocities, turn and wheel rates are clipped to [-1, 1]; positions
never leave their bounds (the playable area, goals included).
"""

from __future__ import annotations

import math

import numpy as np
from gymnasium import spaces

from mirosot_sim.envs.mirror import ball_to_agent, robots_to_agent
from mirosot_sim.physics import World
from mirosot_sim.state import TEAMS

BALL, DRIVEN, OTHER, GOAL = 4, 9, 7, 2


class Observer:
    """Builds one agent's observation from what the cameras report."""

    def __init__(self, world: World, team: str, driven: list[int], ego: bool, kind: str = "vector"):
        sizes = world.team_sizes
        other = TEAMS[1 - TEAMS.index(team)]
        off = {"blue": 0, "yellow": sizes["blue"]}
        mates = [i for i in range(sizes[team]) if i not in driven]
        self.k, self.m, self.p = len(driven), len(mates), sizes[other]
        # rows of the blue-first robot array, in observation order
        self.order = np.array(
            [off[team] + i for i in driven]
            + [off[team] + i for i in mates]
            + [off[other] + i for i in range(self.p)],
            dtype=int,
        )
        self.driven_rows = self.order[: self.k]
        self.ego, self.kind = ego, kind
        p, spec = world.pitch, world.robot
        self.L, self.W = p.half_length, p.half_width
        self.V = 2.0 * spec.max_speed
        self.Omega = 2.0 * spec.max_speed / spec.axle_length
        self.wmax = spec.max_wheel_speed
        self.D = math.hypot(2 * (p.half_length + p.goal_depth), 2 * p.half_width)
        xmax = (p.half_length + p.goal_depth) / p.half_length
        n = self.k + self.m + self.p
        self.size = BALL + DRIVEN * self.k + OTHER * (n - self.k) + (GOAL if ego else 0)
        lo, hi = -np.ones(self.size), np.ones(self.size)
        # absolute x may reach into the goals; everything relative is within ±1 of D
        absolute_x = [] if ego else [0]
        starts = [BALL + DRIVEN * j for j in range(self.k)]
        starts += [BALL + DRIVEN * self.k + OTHER * j for j in range(n - self.k)]
        if ego:
            absolute_x.append(starts[0])  # the reference robot's own position stays absolute
        else:
            absolute_x += starts
        lo[absolute_x], hi[absolute_x] = -xmax, xmax
        self.low, self.high = lo, hi
        self.parts = [("ball", (BALL,)), ("controlled", (self.k, DRIVEN))]
        if self.m:
            self.parts.append(("teammates", (self.m, OTHER)))
        if self.p:
            self.parts.append(("opponents", (self.p, OTHER)))
        if ego:
            self.parts.append(("goal", (GOAL,)))
        self.vector_space = spaces.Box(
            lo.astype(np.float32), hi.astype(np.float32), dtype=np.float32
        )
        if kind == "vector":
            self.space: spaces.Space = self.vector_space
        else:
            boxes, o = {}, 0
            for key, shape in self.parts:
                size = int(np.prod(shape))
                boxes[key] = spaces.Box(
                    lo[o : o + size].reshape(shape).astype(np.float32),
                    hi[o : o + size].reshape(shape).astype(np.float32),
                    dtype=np.float32,
                )
                o += size
            self.space = spaces.Dict(boxes)

        # the absolute vector's fast path: every linear entry at once, as a matrix applied
        # to [ball (4), robot rows (6 N, blue first), wheels (2 N)]; cos θ and sin θ apart
        N = len(self.order)
        at = np.array(
            [BALL + DRIVEN * j if j < self.k else BALL + DRIVEN * self.k + OTHER * (j - self.k)
             for j in range(n)], dtype=int
        )  # fmt: skip
        self._at_cos, self._at_sin = at + 2, at + 3
        self._theta_cols = 4 + 6 * self.order + 2
        self._linear = {}
        for side in (-1, 1):
            turn = 1.0 if side < 0 else -1.0  # the 180° turn negates x, y, vx, vy; ω is kept
            m = np.zeros((self.size, 4 + 8 * N))
            for c, scale in enumerate((1 / self.L, 1 / self.W, 1 / self.V, 1 / self.V)):
                m[c, c] = turn * scale
            for j, row in enumerate(self.order):
                for dst, src, scale in (
                    (0, 0, turn / self.L),
                    (1, 1, turn / self.W),
                    (4, 3, turn / self.V),
                    (5, 4, turn / self.V),
                    (6, 5, 1 / self.Omega),
                ):
                    m[at[j] + dst, 4 + 6 * row + src] = scale
                if j < self.k:
                    for w in (0, 1):
                        m[at[j] + 7 + w, 4 + 6 * N + 2 * row + w] = 1 / self.wmax
            self._linear[side] = m

    def vector(
        self, robots: np.ndarray, ball: np.ndarray, wheels: np.ndarray, side: int
    ) -> np.ndarray:
        """The float32 vector from (N, 6) blue-first robot rows, the ball [x, y, vx, vy] and
        (N, 2) wheel speeds [left, right] (world frame), for a team defending ``side``."""
        if self.ego:
            return self.vector_reference(robots, ball, wheels, side)
        side = 1 if side > 0 else -1
        flat = np.concatenate((ball, robots.ravel(), wheels.ravel()))
        out = self._linear[side] @ flat
        theta = flat[self._theta_cols]
        sign = -float(side)
        out[self._at_cos] = np.cos(theta) * sign
        out[self._at_sin] = np.sin(theta) * sign
        np.clip(out, self.low, self.high, out=out)
        return out.astype(np.float32)

    def vector_reference(
        self, robots: np.ndarray, ball: np.ndarray, wheels: np.ndarray, side: int
    ) -> np.ndarray:
        """:meth:`vector` written out plainly (the ego-centric vector, and the reference the
        absolute vector's fast path is tested against)."""
        r = robots_to_agent(robots[self.order], side)
        b = ball_to_agent(ball, side)
        k = self.k
        th = r[:, 2]
        c, s = np.cos(th), np.sin(th)
        if not self.ego:
            ball_f = [b[0] / self.L, b[1] / self.W, b[2] / self.V, b[3] / self.V]
            feats = np.column_stack(
                (r[:, 0] / self.L, r[:, 1] / self.W, c, s, r[:, 3] / self.V, r[:, 4] / self.V,
                 r[:, 5] / self.Omega)
            )  # fmt: skip
            goal = None
        else:
            x0, y0, c0, s0 = r[0, 0], r[0, 1], c[0], s[0]

            def rel(x, y):  # a point in R's frame / D
                dx, dy = x - x0, y - y0
                return (c0 * dx + s0 * dy) / self.D, (-s0 * dx + c0 * dy) / self.D

            def vel(vx, vy):  # a velocity in R's frame / V
                return (c0 * vx + s0 * vy) / self.V, (-s0 * vx + c0 * vy) / self.V

            bx, by = rel(b[0], b[1])
            bvx, bvy = vel(b[2], b[3])
            ball_f = [bx, by, bvx, bvy]
            px, py = rel(r[:, 0], r[:, 1])
            vx, vy = vel(r[:, 3], r[:, 4])
            rc, rs = c * c0 + s * s0, s * c0 - c * s0  # cos, sin of θ - θ_R
            px[0], py[0], rc[0], rs[0] = x0 / self.L, y0 / self.W, c0, s0
            feats = np.column_stack((px, py, rc, rs, vx, vy, r[:, 5] / self.Omega))
            goal = rel(self.L, 0.0)
        w = wheels[self.driven_rows] / self.wmax
        driven = np.column_stack((feats[:k], w))
        parts = [np.asarray(ball_f), driven.ravel(), feats[k:].ravel()]
        if goal is not None:
            parts.append(np.asarray(goal))
        out = np.concatenate(parts)
        np.clip(out, self.low, self.high, out=out)
        return out.astype(np.float32)

    def observe(self, robots, ball, wheels, side: int):
        """The observation of the configured kind (see :meth:`vector`)."""
        v = self.vector(robots, ball, wheels, side)
        if self.kind == "vector":
            return v
        return self.split(v)

    def split(self, v: np.ndarray) -> dict[str, np.ndarray]:
        """The ``dict`` observation: the vector cut into its named parts."""
        out, o = {}, 0
        for key, shape in self.parts:
            size = int(np.prod(shape))
            out[key] = v[o : o + size].reshape(shape)
            o += size
        return out
