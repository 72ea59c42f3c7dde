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
    the window is closed (or ``max_frames`` window frames, for tests). Without a display
    nobody can close it: it ends with the recording."""
    shown = 0
    while not player.quit and (max_frames is None or shown < max_frames):
        for key in window.show(_shown(frame_at(player.t), player)):
            player = press(player, key)
        if window.headless and player.t >= player.end:
            break
        player = advance(player, window.tick(fps))
        shown += 1
    return player


def follow(
    window: Window,
    match: Any,
    until: float | None = None,
    fps: float = 60.0,
    max_frames: int | None = None,
) -> Player:
    """Play ``match`` (a :class:`~mirosot_sim.match.Match`) in step with the window: at
    real time by default, paused or faster with the keys, for ``until`` more match seconds
    (default: to full time). Returns when the window is closed (or after ``max_frames``
    window frames, for tests; without a display, when the match ends); the match stops
    where it got to."""
    t0 = match.world.t
    stop = math.inf if until is None else t0 + until
    player = Player(t=t0, start=t0, end=math.inf, step=match.world.control_dt, live=True)
    shown = 0
    while not player.quit and (max_frames is None or shown < max_frames):
        # play the frames the clock has reached
        while not match.finished and match.world.t + 1e-9 < min(player.t, stop):
            match.step()
        if match.finished or match.world.t + 1e-9 >= stop:
            player = extend(player, match.world.t)
        for key in window.show(_shown(Frame.from_match(match), player)):
            player = press(player, key)
        if window.headless and player.t >= player.end:
            break
        player = advance(player, window.tick(fps))
        shown += 1
    return player
