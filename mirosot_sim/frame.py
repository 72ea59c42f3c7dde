"""What a viewer draws at one instant: a world state plus the teams' plans and the referee.

A :class:`Frame` is built from a live match (:meth:`Frame.from_match`), from an env or from
a replay, and drawn by :mod:`mirosot_sim.render`; it holds only numpy arrays and strings.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from mirosot_sim.state import TEAMS, WorldState

# what the renderer prints for each kind of referee call (kind -> caption)
CALL_TEXT = {
    "kickoff": "KICK-OFF",
    "goal": "GOAL",
    "half_time": "HALF TIME",
    "full_time": "FULL TIME",
    "free_ball": "FREE BALL",
    "goal_kick": "GOAL KICK",
    "penalty_kick": "PENALTY KICK",
    "separation": "SEPARATION",
}


def call_text(event: dict[str, Any]) -> str:
    """A referee call as a caption: "GOAL blue", "FREE BALL", "SEPARATION yellow 2"."""
    text = CALL_TEXT.get(event["kind"], str(event["kind"]).upper())
    team = event.get("team")
    if team:
        text = f"{text} {team}"
    if event["kind"] == "separation":  # which robot: the detail starts "robot k to ..."
        words = str(event.get("detail", "")).split()
        if len(words) >= 2 and words[0] == "robot":
            text = f"{text} {words[1]}"
    return text


def latest_call(events: list[dict[str, Any]]) -> tuple[str, float]:
    """The caption of the last instant with calls in ``events`` (in order; several calls at
    one instant, such as a goal and the kick-off after it, joined by " · ") and its time."""
    if not events:
        return "", -math.inf
    t = events[-1]["t"]
    same = [e for e in events[-8:] if e["t"] == t]
    return " · ".join(call_text(e) for e in same), t


def _empty() -> dict[str, Any]:
    return {}


@dataclass(frozen=True)
class Frame:
    """One drawable instant.

    ``state``: the world; per team: ``roles`` (role names, e.g. ``"striker"``),
    ``targets`` (n, 3) target poses [x, y, θ] (m, rad; NaN rows: none) and ``paths`` (each
    robot's planned path, (m, 2) points in m); ``call``: the latest referee call's caption
    and ``call_age`` the seconds since it was made; ``half``: the half being played;
    ``progress``: where this frame lies in a replay (0..1), drawn as a bar when given;
    ``note``: a short status text (e.g. "paused", "2x").
    A team without a plan (none yet, or its robots driven by an agent) has no entries.
    """

    state: WorldState
    roles: dict[str, tuple[str, ...]] = field(default_factory=_empty)
    targets: dict[str, np.ndarray] = field(default_factory=_empty)
    paths: dict[str, tuple[np.ndarray, ...]] = field(default_factory=_empty)
    call: str = ""
    call_age: float = math.inf
    half: int = 1
    progress: float | None = None
    note: str = ""

    @classmethod
    def from_match(cls, match: Any, **extra: Any) -> Frame:
        """The frame a live :class:`~mirosot_sim.match.Match` shows now: its world's state,
        each team's last plan and the referee's latest call (``extra``: other fields)."""
        state = match.world.state()
        roles, targets, paths = {}, {}, {}
        for team in TEAMS:
            plan = match.teams[team].last
            n = state.team_size(team)
            if plan is None or len(plan.roles) != n:
                continue
            roles[team] = tuple(r.name.lower() for r in plan.roles)
            targets[team] = np.asarray(plan.goals, dtype=float)
            paths[team] = tuple(plan.paths)
        call, at = latest_call([e.to_dict() for e in match.referee.events[-8:]])
        return cls(
            state=state,
            roles=roles,
            targets=targets,
            paths=paths,
            call=call,
            call_age=state.t - at,
            half=match.referee.half,
            **extra,
        )
