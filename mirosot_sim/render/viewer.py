"""Window loops: play a recording back, or follow a match as it is simulated."""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from typing import Any

from mirosot_sim.frame import Frame
from mirosot_sim.render.player import Player, advance, extend, press
from mirosot_sim.render.window import Window


def _shown(frame: Frame, player: Player) -> Frame:
    return dataclasses.replace(frame, note=player.status, progress=player.progress)


def play(
    window: Window,
    frame_at: Callable[[float], Frame],
    player: Player,
    fps: float = 60.0,
    max_frames: int | None = None,
) -> Player:
    """Show ``frame_at(t)`` as ``player`` moves on with the keys and the wall clock, until
    the window is closed (or ``max_frames`` window frames, for tests)."""
    shown = 0
    while not player.quit and (max_frames is None or shown < max_frames):
        for key in window.show(_shown(frame_at(player.t), player)):
            player = press(player, key)
        player = advance(player, window.tick(fps))
        shown += 1
    return player


def follow(window: Window, match: Any, fps: float = 60.0, max_frames: int | None = None) -> Player:
    """Play ``match`` (a :class:`~mirosot_sim.match.Match`) in step with the window: at
    real time by default, paused or faster with the keys. Returns when the window is
    closed (or after ``max_frames`` window frames); the match stops where it got to."""
    dt = match.world.control_dt
    t0 = match.world.t
    player = Player(t=t0, start=t0, end=math.inf, step=dt, live=True)
    shown = 0
    while not player.quit and (max_frames is None or shown < max_frames):
        # play the frames the clock has reached (one step at least when due)
        while not match.finished and match.world.t + 1e-9 < player.t:
            match.step()
        if match.finished:
            player = extend(player, match.world.t)
        for key in window.show(_shown(Frame.from_match(match), player)):
            player = press(player, key)
        player = advance(player, window.tick(fps))
        shown += 1
    return player
