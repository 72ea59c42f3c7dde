"""The referee's calls: one frozen record per call, in the order they were made."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

# every kind of call the referee makes, in the README's order
KINDS = (
    "kickoff",
    "goal",
    "half_time",
    "full_time",
    "free_ball",
    "goal_kick",
    "penalty_kick",
    "separation",
)


@dataclass(frozen=True)
class Event:
    """One referee call.

    ``t``: world time (s); ``kind``: one of :data:`KINDS`; ``team``: the team the call is
    for (the scorer of a goal, the team taking a kick-off, goal kick or penalty, the team of
    a separated robot; ``None`` for a free ball and for half and full time); ``x``, ``y``:
    where (m): the ball for a goal, the restart spot for a restart, the robot where it was
    stuck for a separation; ``detail``: free text (which robot, the score, ...).
    """

    t: float
    kind: str
    team: str | None
    x: float
    y: float
    detail: str = ""

    def __post_init__(self) -> None:
        for key in ("t", "x", "y"):  # plain floats, whatever numpy scalar came in
            object.__setattr__(self, key, float(getattr(self, key)))
        if self.kind not in KINDS:
            raise ValueError(f"unknown event kind {self.kind!r}; kinds are {', '.join(KINDS)}")
        if self.team not in (None, "blue", "yellow"):
            raise ValueError(f"event team must be 'blue', 'yellow' or None, got {self.team!r}")

    def to_dict(self) -> dict:
        """Plain JSON-ready values."""
        return dataclasses.asdict(self)
