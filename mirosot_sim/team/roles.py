"""Roles and who plays them: the goalkeeper stays robot 0, the striker is whoever can reach
the ball soonest (with hysteresis), the rest defend or support by position."""

from __future__ import annotations

import math
from enum import IntEnum


class Role(IntEnum):
    GOALKEEPER = 0
    STRIKER = 1
    SUPPORTER = 2
    DEFENDER = 3


# the members once: an enum's member lookup costs more than comparing with it (every frame)
_KEEPER, _STRIKER, _SUPPORTER, _DEFENDER = (
    Role.GOALKEEPER,
    Role.STRIKER,
    Role.SUPPORTER,
    Role.DEFENDER,
)


def layout(n: int) -> list[Role]:
    """The roles of a team of ``n``: robot 0 keeps goal, then a striker, then defenders and
    supporters in turn (5 a side: keeper, striker, defender, supporter, defender)."""
    if n == 0:
        return []
    if n == 1:
        return [Role.STRIKER]
    rest = [Role.DEFENDER if i % 2 == 0 else Role.SUPPORTER for i in range(n - 2)]
    return [Role.GOALKEEPER, Role.STRIKER, *rest]


def time_to_ball(
    robots: list[list[float]],
    ball: tuple[float, ...],
    attack: float,
    top_speed: float,
    turn_rate: float,
) -> list[float]:
    """Rough seconds for each robot ([x, y, θ, …] rows) to reach the ball from behind it.

    Distance at top speed, plus the turn towards the ball (either face, the robot is
    symmetric), plus a detour when the robot stands on the wrong side of the ball. Plain
    floats: a team has a handful of robots.
    """
    bx, by = ball[0], ball[1]
    out = []
    for row in robots:
        x, y, th = row[0], row[1], row[2]
        dx, dy = bx - x, by - y
        turn = abs(math.asin(abs(math.sin(math.atan2(dy, dx) - th)))) / turn_rate
        wrong_side = max(0.0, (x - bx) * attack)  # m beyond the ball
        out.append((math.hypot(dx, dy) + 1.5 * wrong_side) / top_speed + turn)
    return out


class RoleKeeper:
    """Assigns roles every frame; a role changes hands only for a clear gain."""

    def __init__(
        self,
        n: int,
        striker_margin_s: float = 0.3,
        swap_margin_m: float = 0.15,
        fixed: list[Role] | None = None,
    ):
        if fixed is not None and len(fixed) != n:
            raise ValueError(f"{len(fixed)} fixed roles for a team of {n}")
        self.fixed = None if fixed is None else list(fixed)  # never reassigned (a drill)
        self.roles = layout(n) if fixed is None else list(fixed)
        self.n = n
        self.striker_margin_s = striker_margin_s
        self.swap_margin_m = swap_margin_m
        self.striker: int | None = 1 if n >= 2 else (0 if n == 1 else None)

    def assign(self, cost_s, depth) -> list[Role]:
        """Roles for this frame.

        ``cost_s`` (n,) seconds to the ball; ``depth`` (n,) metres from the own goal line
        (smaller = deeper). Field players other than the striker: the deepest defend.
        """
        n = self.n
        if n <= 1 or self.fixed is not None:
            return list(self.roles)
        cost = [float(c) for c in cost_s]
        best = min(range(1, n), key=cost.__getitem__)
        cur = self.striker
        if cur is None or cost[best] < cost[cur] - self.striker_margin_s:
            self.striker = cur = best
        others = [i for i in range(1, n) if i != cur]
        n_def = (n - 1) // 2  # layout(): defenders and supporters alternate after the striker
        # keep current defenders unless someone else is clearly deeper
        old, defender, margin = self.roles, _DEFENDER, self.swap_margin_m
        order = sorted(
            others, key=lambda i: float(depth[i]) - (margin if old[i] == defender else 0)
        )
        roles = [_KEEPER] + [_SUPPORTER] * (n - 1)
        roles[cur] = _STRIKER
        for i in order[:n_def]:
            roles[i] = defender
        self.roles = roles
        return roles
