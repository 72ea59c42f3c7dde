"""Where robots wait during a restart, until the referee's ball is in play (SI units).

The referee places the robots for a kick-off, penalty kick, goal kick or free ball; until
the ball is played a team keeps the places the laws give it, as a real team's software
does, instead of running straight back into the ball or the penalty area it was moved out
of. Only the robots that take the restart (the taking team's striker, each team's striker
at a free ball) and the defending keeper play on. Plain float arithmetic: a handful of
robots a frame.
"""

from __future__ import annotations

import math

import numpy as np

from mirosot_sim.pitch import Pitch
from mirosot_sim.state import GameState
from mirosot_sim.team.roles import Role


def hold(
    game: GameState | None,
    team: str,
    side: int,
    roles: list[Role],
    goals: np.ndarray | list,
    arrive: np.ndarray | list,
    run_in: np.ndarray | list,
    pitch: Pitch,
    radius: float,
    free_ball_distance: float,
    robots: list | None = None,
) -> np.ndarray:
    """Move the targets of the robots that must wait out of the places the restart
    forbids them (in place on ``goals``, ``arrive``, ``run_in``: arrays, or lists with a
    (x, y, θ) row per robot); (n,) bool of those held.

    ``side``: the goal ``team`` defends; ``radius``: the robot's half-diagonal (m), the
    margin it keeps from a forbidden region; ``free_ball_distance``: Law 13's distance (m)
    of the robots from a free ball's spot; ``robots``: the team's rows (x, y, θ, ...),
    for the robots held back at a penalty kick, which wait straight back from where they
    stand (None: at their targets' y and heading)."""
    n = len(roles)
    held = np.zeros(n, dtype=bool)
    if game is None or not game.restart:
        return held
    ours = game.takes(team)
    sx, sy = game.spot
    m = radius
    for i, role in enumerate(roles):
        if role == Role.GOALKEEPER and game.phase != "kickoff":
            continue  # the keeper defends its goal at every restart
        if role == Role.STRIKER and (ours or game.phase == "free_ball"):
            continue  # the taker plays the ball
        x, y, th = (float(v) for v in goals[i])
        if game.phase == "kickoff":
            # every robot in its own half; the defending team out of the centre circle
            x = side * max(side * x, m)
            if not ours:
                x, y = _out_of_disc(x, y, 0.0, 0.0, pitch.centre_circle_radius + m, side)
        elif game.phase == "penalty_kick":
            # everyone but the taker and the keeper in the other half, waiting a little
            # back from its line (a robot sliding along the line itself strays over it)
            goal = 1 if sx > 0 else -1
            x = goal * min(goal * x, -m - PENALTY_WAIT_GAP)
            if robots is not None and x != float(goals[i][0]):
                y, th = float(robots[i][1]), float(robots[i][2])
        elif game.phase == "goal_kick":
            if not ours:  # the attackers out of the penalty area they were moved from
                goal = 1 if sx > 0 else -1
                front = pitch.half_length - pitch.penalty_area_depth - m
                if goal * x > front and abs(y) < pitch.penalty_area_half_width + m:
                    x = goal * front
        else:  # free ball: everyone else keeps Law 13's distance from the spot
            x, y = _out_of_disc(x, y, sx, sy, free_ball_distance + m, side)
        if (x, y, th) != tuple(float(v) for v in goals[i]):
            goals[i] = (x, y, th)
            arrive[i] = 0.0
            run_in[i] = 0.0
            held[i] = True
    return held


# m farther from the halfway line than their half-diagonal that the robots waiting out a
# penalty kick keep (their paths along it bulge a few cm while they turn)
PENALTY_WAIT_GAP = 0.1

# m between a penalty's aim and the post nearer it: the ball (21 mm) passes 14 mm inside
# the post, within the few degrees a Bezier striker holds from the spot (README: penalty)
PENALTY_POST_GAP = 0.035


def penalty_aim(others: list, attack: int, pitch: Pitch) -> tuple[float, float]:
    """(x, y) m a penalty kick at the goal on ``attack`` (±1) is aimed at: PENALTY_POST_GAP
    inside the post on the side away from the robot of ``others`` (rows x, y, ...: plain
    floats; at least one) nearest that goal's centre, its keeper (+y when it stands at 0).
    Play's aim, along the ball's line to the goal's centre, is from the spot the keeper's
    middle, and the keeper saved those kicks (README "Penalty kicks")."""
    gx = attack * pitch.half_length
    near, best = 0, math.inf
    for j, row in enumerate(others):
        d = math.hypot(row[0] - gx, row[1])
        if d < best:
            near, best = j, d
    y = pitch.goal_half_width - PENALTY_POST_GAP
    return gx, -y if others[near][1] > 0.0 else y


def _out_of_disc(x: float, y: float, cx: float, cy: float, r: float, side: int):
    """(x, y) pushed radially out of the disc of radius ``r`` round (cx, cy); a point at the
    centre goes towards the goal on ``side``."""
    dx, dy = x - cx, y - cy
    d = math.hypot(dx, dy)
    if d >= r:
        return x, y
    if d < 1e-9:
        dx, dy, d = float(side), 0.0, 1.0
    return cx + dx * r / d, cy + dy * r / d
