"""Defence drills: a seeded goal-mouth scene in open play, both teams playing it out under
the laws for a few seconds. Blue (``defender``) defends its goal at -x against yellow
(``attacker``): the ball in blue's third, two attackers near it and three further up, blue's
keeper on its line and four team mates anywhere in its half. A drill ends at a goal, the
referee's next restart, the ball cleared to the halfway side of ``CLEAR_DEPTH``, or time.

Matches are decided by a few goals a game, so 20 halves measure a team's goal difference
to about ±0.6 goals a game; a thousand drills count the goals one defence concedes against
another's in a few minutes (README "Defence drills").
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import asdict, dataclass

import numpy as np

from mirosot_sim.match import Match
from mirosot_sim.pitch import Pitch
from mirosot_sim.team.tactics import clamp_limits

SECONDS = 8.0  # a drill's length (s)
# the ball starts this far (m) from the goal line defended, ...
BALL_DEPTH = (0.10, 0.65)
# ... at most this far (m) from the side walls, rolling at up to BALL_SPEED m/s towards
# the goal's centre give or take BALL_SPREAD rad
BALL_WALL = 0.2
BALL_SPEED = 0.6
BALL_SPREAD = 0.7
NEAR = (0.12, 0.30)  # the two attackers nearest the ball stand this far from it (m)
GAP = 0.12  # robots' centres at least this far apart (m): 7.5 cm cubes, turned any way
BALL_GAP = 0.08  # robots' centres at least this far from the ball's (m)
# the drill is over once the ball is this far (m) from the defended goal line
CLEAR_DEPTH = 0.9
OUTCOMES = (
    "conceded", "penalty", "goal_kick", "free_ball", "cleared", "held", "scored", "penalty_won"
)  # fmt: skip


@dataclass(frozen=True)
class DefenceScene:
    """Where a drill starts: the ball [x, y, vx, vy] (m, m/s) and each team's robots
    (x, y, θ) (m, rad), blue's keeper first."""

    seed: int
    ball: tuple[float, float, float, float]
    blue: tuple[tuple[float, float, float], ...]
    yellow: tuple[tuple[float, float, float], ...]


@dataclass(frozen=True)
class DefenceResult:
    """One drill: ``outcome`` one of :data:`OUTCOMES` (``conceded``: the attackers scored,
    an own goal included; ``penalty``: the defence conceded a penalty kick; ``goal_kick``,
    ``free_ball``: the referee's restart; ``cleared``: the ball reached ``CLEAR_DEPTH``;
    ``held``: none of these in the drill's time; ``scored``, ``penalty_won``: the defence
    scored, or was awarded a penalty, at the far end); ``time_s``: from the start to the end (s)."""

    seed: int
    defender: str
    attacker: str
    outcome: str
    time_s: float

    def to_dict(self) -> dict:
        return asdict(self)


def defence_scene(seed: int, pitch: Pitch, keeper_x: float, n_blue: int = 5, n_yellow: int = 5):
    """The seeded scene of drill ``seed`` on ``pitch``; ``keeper_x``: |x| of the keeper's
    line (m, the team's ``Tactics.keeper_line``)."""
    rng = np.random.default_rng([seed, 0xDEF])
    hl, hw = pitch.half_length, pitch.half_width
    ga_x = hl - pitch.goal_area_depth - 0.06  # |x| of the goal area's front, and room
    ga_y = pitch.goal_area_half_width + 0.06
    # clear of the walls and the corners by a robot's half-diagonal and a little
    xl, yl, cut = clamp_limits(pitch, 0.07)

    def in_goal_area(x: float, y: float) -> bool:
        return x < -ga_x and abs(y) < ga_y

    while True:
        bx = -hl + rng.uniform(*BALL_DEPTH)
        by = rng.uniform(-(hw - BALL_WALL), hw - BALL_WALL)
        if not in_goal_area(bx, by):
            break
    speed = rng.uniform(0.0, BALL_SPEED)
    heading = math.atan2(-by, -hl - bx) + rng.uniform(-BALL_SPREAD, BALL_SPREAD)
    ball = (bx, by, speed * math.cos(heading), speed * math.sin(heading))
    taken = [(bx, by)]
    teams: dict[str, list[tuple[float, float, float]]] = {"blue": [], "yellow": []}

    def free(x: float, y: float) -> bool:
        if abs(x) > xl or abs(y) > yl or abs(x) + abs(y) > cut:
            return False
        if in_goal_area(x, y):
            return False
        if math.hypot(x - bx, y - by) < BALL_GAP:
            return False
        return all(math.hypot(x - px, y - py) >= GAP for px, py in taken[1:])

    def place(team: str, draw) -> None:
        for _ in range(10_000):
            x, y = draw()
            if free(x, y):
                teams[team].append((x, y, float(rng.uniform(-math.pi, math.pi))))
                taken.append((x, y))
                return
        raise RuntimeError(f"defence drill {seed}: no room for a {team} robot")

    if n_blue:
        ky = min(max(0.5 * by, -pitch.goal_half_width), pitch.goal_half_width)
        teams["blue"].append((-keeper_x, ky, math.pi / 2))
        taken.append((-keeper_x, ky))

    def near_ball():
        r, a = rng.uniform(*NEAR), rng.uniform(-math.pi, math.pi)
        return bx + r * math.cos(a), by + r * math.sin(a)

    def up_field():
        return rng.uniform(-0.9, 0.0), rng.uniform(-hw, hw)

    def own_half():
        return rng.uniform(-hl + 0.15, -0.2), rng.uniform(-hw, hw)

    for k in range(n_yellow):
        place("yellow", near_ball if k < 2 else up_field)
    for _ in range(n_blue - 1):
        place("blue", own_half)
    return DefenceScene(seed, ball, tuple(teams["blue"]), tuple(teams["yellow"]))


def defence_drills(
    defender: str,
    attacker: str,
    seeds: Iterable[int],
    league: str = "middle",
    seconds: float = SECONDS,
    preset: str | None = None,
    defence_size: int | None = None,
) -> list[DefenceResult]:
    """Play the drills ``seeds`` (one match, reset for each: a drill's result does not
    depend on what was played before it); ``preset``: ``ideal``, ``real`` or a preset
    TOML path (None: the league's); ``defence_size``: robots in the defending team (None:
    the league's; fewer leave out its field players, then its keeper)."""
    if not seconds > 0:
        raise ValueError(f"seconds must be > 0, got {seconds!r}")
    match = Match.from_config(
        league, blue=defender, yellow=attacker, seed=0, preset=preset, blue_size=defence_size
    )
    return [_drill(match, defender, attacker, seed, seconds) for seed in seeds]


def defence_drill(defender: str, attacker: str, seed: int, **kwargs) -> DefenceResult:
    """One drill (:func:`defence_drills`)."""
    return defence_drills(defender, attacker, [seed], **kwargs)[0]


def _drill(match: Match, defender: str, attacker: str, seed: int, seconds: float):
    match.reset(seed)
    world = match.world
    keeper_x = match.teams["blue"].tactics.keeper_line
    sizes = world.team_sizes
    scene = defence_scene(seed, world.pitch, keeper_x, sizes["blue"], sizes["yellow"])
    for team in ("blue", "yellow"):
        for i, (x, y, th) in enumerate(getattr(scene, team)):
            world.place_robot(team, i, x, y, th)
    world.place_ball(*scene.ball)
    match.referee.resume_play()
    t0 = world.t
    clear_x = -world.pitch.half_length + CLEAR_DEPTH

    def result(outcome: str) -> DefenceResult:
        return DefenceResult(seed, defender, attacker, outcome, world.t - t0)

    for _ in range(int(round(seconds / world.control_dt))):
        for event in match.step():
            if event.kind == "goal":
                return result("conceded" if event.team == "yellow" else "scored")
            if event.kind == "penalty_kick":
                return result("penalty" if event.team == "yellow" else "penalty_won")
            if event.kind in ("goal_kick", "free_ball"):
                return result(event.kind)
        if world.state().ball[0] > clear_x:
            return result("cleared")
    return result("held")
