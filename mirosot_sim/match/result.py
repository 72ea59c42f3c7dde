"""What a match returns: score, events, statistics, timings."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any


@dataclass(frozen=True)
class MatchResult:
    """A finished (or stopped) match, JSON-ready through :meth:`to_dict`."""

    league: str
    seed: int
    planners: dict[str, str]
    score: dict[str, int]
    events: list[dict[str, Any]]
    stats: dict[str, dict[str, Any]]
    sim_seconds: float
    wall_seconds: float
    finished: bool
    preset: str = "ideal"  # the league's preset (README "Vision, radio and presets")
    extra: dict[str, Any] = field(default_factory=dict)

    @property
    def real_time_factor(self) -> float:
        """Match seconds per wall second (0 when nothing was played)."""
        return self.sim_seconds / self.wall_seconds if self.wall_seconds > 0 else 0.0

    def to_dict(self) -> dict[str, Any]:
        out = asdict(self)
        out["real_time_factor"] = self.real_time_factor
        return out
