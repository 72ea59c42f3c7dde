"""Penalty kicks as drills: a match is played for a moment, the referee awards blue a
penalty kick (Law 8), and both teams play it out under the laws: blue's striker takes
it, yellow's keeper defends, every other robot waits in the far half (``team.restarts``).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

from mirosot_sim.match import Match

# a drill stops at the referee's next call (goal, goal kick, free ball) or after this (s)
SECONDS = 6.0


@dataclass(frozen=True)
class PenaltyResult:
    """One penalty kick: ``keeper_y`` where the keeper stood on its line when it was
    awarded (m); ``goal_y`` where the ball crossed the goal line (m; nan without a goal);
    ``time_s`` from the award to the goal (nan without one)."""

    seed: int
    taker: str
    keeper: str
    keeper_y: float
    scored: bool
    goal_y: float
    time_s: float

    def to_dict(self) -> dict:
        return asdict(self)


def penalty_kick(
    taker: str,
    keeper: str,
    seed: int,
    league: str = "middle",
    keeper_spread: float = 0.06,
    seconds: float = SECONDS,
    preset: str | None = None,
) -> PenaltyResult:
    """Blue's team (planner ``taker``) takes a penalty at yellow's goal (planner
    ``keeper``): 0.5-2 s of seeded play first (where the others stand), then the award,
    the keeper moved to a seeded y within ``keeper_spread`` m of the goal's centre on its
    line (the referee puts it at the centre); ``preset``: ``ideal``, ``real`` or a preset
    TOML path (None: the league's)."""
    match = Match.from_config(league, blue=taker, yellow=keeper, seed=seed, preset=preset)
    rng = np.random.default_rng([seed, 0x9E4A])
    frames = int(rng.integers(30, 120))
    keeper_y = float(rng.uniform(-keeper_spread, keeper_spread))
    for _ in range(frames):
        match.step()
    match.referee.award_penalty("blue", "drill")
    world = match.world
    kx, _, kth = (float(v) for v in world.state().robots["yellow"][0][:3])
    world.place_robot("yellow", 0, kx, keeper_y, kth)  # the referee's keeper: yellow's first
    t0, frames = world.t, int(round(seconds / world.control_dt))
    for _ in range(frames):
        for event in match.step():
            if event.kind == "goal":
                scored = event.team == "blue"
                return PenaltyResult(
                    seed, taker, keeper, keeper_y, scored, event.y if scored else math.nan,
                    event.t - t0 if scored else math.nan,
                )  # fmt: skip
            if event.kind in ("goal_kick", "free_ball", "penalty_kick", "kickoff"):
                return PenaltyResult(seed, taker, keeper, keeper_y, False, math.nan, math.nan)
    return PenaltyResult(seed, taker, keeper, keeper_y, False, math.nan, math.nan)
