"""Matches: a world, the referee and two teams, played frame by frame."""

from mirosot_sim.match.commands import Command, Overrides, TargetCommand, WheelCommand
from mirosot_sim.match.match import Match
from mirosot_sim.match.result import MatchResult
from mirosot_sim.match.stats import StatsKeeper, TeamStats

__all__ = [
    "Command",
    "Match",
    "MatchResult",
    "Overrides",
    "StatsKeeper",
    "TargetCommand",
    "TeamStats",
    "WheelCommand",
]
