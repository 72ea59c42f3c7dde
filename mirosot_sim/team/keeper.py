"""The goalkeeper's play at its goal line (SI units; plain floats, one robot a frame).

Measured over five full matches (seeds 1-5, 600 s, bezier_like against bezier, before
this module), the keepers scored 16 goals on themselves. 6 were shots that would have gone
in untouched (the ball's roll before the touch crosses the goal line in the mouth). The
other 10 began with the ball at the goal line, beside or behind the keeper: its line
(|x| = half_length - 0.06) left its back face 2.3 cm short of the goal line, less than
the ball's 4.3 cm, so a ball rolling along the goal line met the corner of its body, or
its side while it turned, and was pushed in. In all 10 the keeper had set off in the
1.5 s before to clear that ball, lying by a post, along the line: a strike whose contact
pose the walls held 3 cm short of the ball's x (off the face's centre) and whose 0.2 m
run-in took the keeper back across the mouth, turning as it went; the ball was pushed
along the line into the mouth meanwhile, mostly by an opponent.

So the keeper guards on the goal line itself, as near the end wall as it can turn (its
half-diagonal): a ball rolling along the line meets its face square, and none fits behind
it. A ball beside it at the line is never struck: the keeper stands right by it on its
own side, and pushes a slow one along the line away from that side (no getting round
it, no turning beside it).

Over the same five matches after this module: 28 goals instead of 40, own goals 12
instead of 20, the keeper's 9 instead of 16; of those 9, 5 were shots that would have
gone in untouched (the ball's roll before the touch crosses the goal line in the mouth;
6 of the 16 before), 2 balls at the goal line (10 before) and 2 in front of a keeper
clearing. (Counts vary from match to match: treat them as a few.)
"""

from __future__ import annotations

import math

from mirosot_sim.pitch import Pitch

HALF_PI = math.pi / 2

# m/s through a ball pushed along the goal line: out of the mouth without a run at it
# (the keeper stands beside the ball already; a strike's 1.2 m/s is for a run-up)
PUSH_SPEED = 0.5
# m of straight approach before the push (the keeper is on the line, facing along it)
PUSH_RUN_IN = 0.05
# m between the centres of a keeper standing beside a ball and that ball: its half size
# and the ball's radius (0.059) and 6 mm; within the planners' strike_radius (0.07), so
# that the ball it stands by blocks neither of its faces (a ball within their clearance,
# 0.106 m for the Bézier planners, 0.151 m for the others, blocks the face towards it:
# the keeper turned round on the spot beside it, and its corners swept the ball in)
BESIDE = 0.065
# m: a ball at the goal line this near the keeper's spot at a post (the clearance of a
# planner with a 4.5 cm margin, 0.053 + 0.053 + 0.045; the Bézier planners' 0.106 lies
# within it) blocks its face there, and the keeper turned on the spot: it steps out
# beside the post to stand by such a ball instead
STEP_OUT = 0.151
# m: a ball the keeper pushes along its goal line clears the posts and meets its face by
# this much
PUSH_SPARE = 0.004


def beside(bx: float, side: int, line: float, contact: float) -> bool:
    """Whether a ball at x ``bx`` lies beside a keeper on its line |x| = ``line`` (within
    ``contact``, the keeper's half size and the ball's radius, of it in x): there the ball
    meets the keeper's side, not its front."""
    return bx * side > line - contact


def push_limit(line: float, half_size: float, pitch: Pitch, ball_radius: float) -> float:
    """|x| of the deepest ball a keeper on its line |x| = ``line`` pushes along the goal
    line: one that passes the posts, met by its face (not its corner)."""
    return min(line + half_size, pitch.half_length - ball_radius) - PUSH_SPARE


def guard_y(
    ball: tuple[float, float, float, float],
    keeper_y: float,
    side: int,
    line: float,
    contact: float,
    g: float,
) -> float:
    """y the keeper guards at on its line, within ±``g`` (the posts, less a margin): for
    a ball beside it, right by the ball on the keeper's own side of it (square on the
    ball's line along the goal line: the ball meets its face, whichever way it rolls), out
    beside the post, between the ball and the mouth, for a ball within STEP_OUT of the
    post; for a ball in front, where a ball coming its way crosses the line, or part way
    towards the ball's side."""
    bx, by, vx, vy = ball
    if beside(bx, side, line, contact):
        y = by - math.copysign(BESIDE, by - keeper_y)
        if g < abs(y) < abs(by) < g + STEP_OUT:  # between the ball and the mouth
            return y
    elif vx * side > 0.05:  # coming our way: where it crosses the keeper's line
        y = by + vy * (side * line - bx) / vx
    else:
        y = by * 0.6
    return min(max(y, -g), g)


def push_along_line(
    bx: float, by: float, keeper_y: float, side: int, line: float, contact: float, limit: float
) -> tuple[tuple[float, float, float], float, float]:
    """(pose, arrival speed, run-in) for a keeper at y ``keeper_y`` on its line to play a
    slow ball beside it: pushed along the goal line, away from the keeper's side of it. A
    ball deeper than ``limit`` (|x|) would hit a post on its way out of the mouth, or
    meet the keeper's corner: the keeper stands beside it, on its own side, instead."""
    s = 1.0 if by >= keeper_y else -1.0  # the way the push goes
    if bx * side > limit:
        return (side * line, by - s * BESIDE, HALF_PI), 0.0, 0.0
    return (side * line, by - s * contact, s * HALF_PI), PUSH_SPEED, PUSH_RUN_IN
