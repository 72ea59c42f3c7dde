"""Roles and who plays them: the goalkeeper stays robot 0, the striker is whoever can reach
the ball soonest (with hysteresis), the rest defend or support by position."""

from __future__ import annotations

from enum import IntEnum

import numpy as np


class Role(IntEnum):
    GOALKEEPER = 0
    STRIKER = 1
    SUPPORTER = 2
    DEFENDER = 3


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
    xy: np.ndarray,
    theta: np.ndarray,
    ball: np.ndarray,
    attack: float,
    top_speed: float,
    turn_rate: float,
) -> np.ndarray:
    """Rough seconds for each robot (n, 2) to reach the ball from behind it.

    Distance at top speed, plus the turn towards the ball (either face, the robot is
    symmetric), plus a detour when the robot stands on the wrong side of the ball.
    """
    dx, dy = ball[0] - xy[:, 0], ball[1] - xy[:, 1]
    dist = np.hypot(dx, dy)
    bearing = np.arctan2(dy, dx) - theta
    turn = np.abs(np.arcsin(np.abs(np.sin(bearing)))) / turn_rate
    wrong_side = np.maximum(0.0, (xy[:, 0] - ball[0]) * attack)  # m beyond the ball
    return (dist + 1.5 * wrong_side) / top_speed + turn


class RoleKeeper:
    """Assigns roles every frame; a role changes hands only for a clear gain."""

    def __init__(self, n: int, striker_margin_s: float = 0.3, swap_margin_m: float = 0.15):
        self.roles = layout(n)
        self.n = n
        self.striker_margin_s = striker_margin_s
        self.swap_margin_m = swap_margin_m
        self.striker: int | None = 1 if n >= 2 else (0 if n == 1 else None)

    def assign(self, cost_s: np.ndarray, depth: np.ndarray) -> list[Role]:
        """Roles for this frame.

        ``cost_s`` (n,) seconds to the ball; ``depth`` (n,) metres from the own goal line
        (smaller = deeper). Field players other than the striker: the deepest defend.
        """
        n = self.n
        if n <= 1:
            return list(self.roles)
        field = np.arange(1, n)
        best = int(field[np.argmin(cost_s[field])])
        cur = self.striker
        if cur is None or cost_s[best] < cost_s[cur] - self.striker_margin_s:
            self.striker = cur = best
        others = [int(i) for i in field if i != cur]
        wanted = layout(n)[2:]
        n_def = sum(r == Role.DEFENDER for r in wanted)
        # keep current defenders unless someone else is clearly deeper
        prev_def = [i for i in others if self.roles[i] == Role.DEFENDER]
        order = sorted(
            others, key=lambda i: depth[i] - (self.swap_margin_m if i in prev_def else 0)
        )
        defenders = set(order[:n_def])
        roles = [Role.GOALKEEPER] + [Role.SUPPORTER] * (n - 1)
        roles[cur] = Role.STRIKER
        for i in defenders:
            roles[i] = Role.DEFENDER
        self.roles = roles
        return roles
