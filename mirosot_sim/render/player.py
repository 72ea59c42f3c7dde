"""Playback controls as a pure state machine: keys and wall time in, a new state out.

Key names are the window's (:mod:`mirosot_sim.render.window`): ``space`` play/pause,
``left``/``right`` seek 5 s, ``down``/``up`` seek 30 s, ``+``/``-`` speed, ``,``/``.`` one
frame back/forward (paused), ``home``/``end``, ``quit``. A live match cannot seek.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

SPEEDS = (0.125, 0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0)
SEEK = {"left": -5.0, "right": 5.0, "down": -30.0, "up": 30.0}  # s


@dataclass(frozen=True)
class Player:
    """Where playback stands: ``t`` match seconds shown, within [``start``, ``end``];
    ``step`` s per frame (one control frame); ``live``: following a match being played
    (``end`` is how far it has got), so there is nothing ahead to seek to."""

    t: float
    start: float
    end: float
    step: float = 1 / 60
    playing: bool = True
    speed: float = 1.0
    live: bool = False
    quit: bool = False

    @property
    def status(self) -> str:
        """A short note for the screen: "paused", "2x", "paused 0.5x"."""
        parts = [] if self.playing else ["paused"]
        if self.speed != 1.0:
            parts.append(f"{self.speed:g}x")
        return " ".join(parts)

    @property
    def progress(self) -> float | None:
        """Where ``t`` lies in [start, end] (None when the end is not known)."""
        span = self.end - self.start
        if self.live or not math.isfinite(span):
            return None
        return 1.0 if span <= 0 else (self.t - self.start) / span

    def _at(self, t: float, **kw) -> Player:
        return replace(self, t=min(max(t, self.start), self.end), **kw)


def press(p: Player, key: str) -> Player:
    """The state after ``key``; unknown keys change nothing."""
    if key == "quit":
        return replace(p, quit=True)
    if key == "space":
        if not p.playing and p.t >= p.end and not p.live:  # play again from the start
            return p._at(p.start, playing=True)
        return replace(p, playing=not p.playing)
    if key in ("+", "-"):
        i = min(range(len(SPEEDS)), key=lambda k: abs(SPEEDS[k] - p.speed))
        i = min(i + 1, len(SPEEDS) - 1) if key == "+" else max(i - 1, 0)
        return replace(p, speed=SPEEDS[i])
    if p.live:
        return p
    if key in SEEK:
        return p._at(p.t + SEEK[key])
    if key in (",", "."):
        return p._at(p.t + (p.step if key == "." else -p.step), playing=False)
    if key == "home":
        return p._at(p.start)
    if key == "end":
        return p._at(p.end, playing=False)
    return p


def advance(p: Player, wall_seconds: float) -> Player:
    """The state ``wall_seconds`` later: playing moves ``t`` on at ``speed``; reaching the
    end of a replay pauses there (a live match's end moves on: see :func:`extend`)."""
    if not p.playing or wall_seconds <= 0:
        return p
    t = p.t + wall_seconds * p.speed
    if t >= p.end:
        return replace(p, t=p.end, playing=p.live)
    return replace(p, t=t)


def extend(p: Player, end: float) -> Player:
    """A live match has been played up to ``end``."""
    return replace(p, end=end, t=min(p.t, end))
