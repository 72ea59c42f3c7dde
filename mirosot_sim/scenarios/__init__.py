"""Seeded scenario suites run in the physics world: every trial drives a real robot."""

from mirosot_sim.scenarios.defence import DefenceResult, DefenceScene, defence_drills
from mirosot_sim.scenarios.penalty import PenaltyResult, penalty_kick
from mirosot_sim.scenarios.strike import StrikeScene, StrikeSuite, strike_scenes
from mirosot_sim.scenarios.trial import StrikeResult, StrikeRunner

__all__ = [
    "DefenceResult",
    "DefenceScene",
    "PenaltyResult",
    "StrikeResult",
    "StrikeRunner",
    "StrikeScene",
    "StrikeSuite",
    "defence_drills",
    "penalty_kick",
    "strike_scenes",
]
