"""Matches: a world, the referee and two teams, played frame by frame."""

from mirosot_sim.match.match import Match
from mirosot_sim.match.result import MatchResult
from mirosot_sim.match.stats import StatsKeeper, TeamStats

__all__ = ["Match", "MatchResult", "StatsKeeper", "TeamStats"]
