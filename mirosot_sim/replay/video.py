"""A replay to a video: the rows at the video's frame times, drawn and encoded."""

from __future__ import annotations

import math
import os
import time
from collections.abc import Callable
from dataclasses import dataclass, replace
from pathlib import Path

from mirosot_sim.render import Renderer
from mirosot_sim.render.video import PRESET, VideoWriter
from mirosot_sim.replay.replay import Replay


@dataclass(frozen=True)
class VideoStats:
    """How a video was made: frames written, seconds drawing, seconds waiting for the
    encoder (it runs alongside, in ffmpeg), wall seconds in all."""

    path: Path
    frames: int
    match_seconds: float
    draw_seconds: float
    encode_seconds: float
    wall_seconds: float


def video_rows(
    replay: Replay,
    fps: float = 30.0,
    speed: float = 1.0,
    start: float | None = None,
    end: float | None = None,
) -> list[int]:
    """The replay row shown in each video frame: match time advances ``speed`` / ``fps``
    seconds a frame from ``start`` to ``end`` (match seconds; default: all of it)."""
    if not (math.isfinite(fps) and fps > 0):
        raise ValueError(f"fps must be a positive number, got {fps}")
    if not (math.isfinite(speed) and speed > 0):
        raise ValueError(f"speed must be a positive number, got {speed}")
    t0 = replay.start if start is None else start
    t1 = replay.end if end is None else end
    if not replay.start - 1e-9 <= t0 <= replay.end + 1e-9:
        raise ValueError(
            f"start {t0:g} s is outside the replay ({replay.start:g} to {replay.end:g} s)"
        )
    if t1 <= t0:
        raise ValueError(f"end ({t1:g} s) must come after start ({t0:g} s)")
    t1 = min(t1, replay.end)
    step = speed / fps
    n = int(math.floor((t1 - t0) / step + 1e-9)) + 1
    return [replay.row_at(t0 + j * step) for j in range(n)]


def render_video(
    replay: Replay,
    path: str | os.PathLike,
    fps: float = 30.0,
    speed: float = 1.0,
    start: float | None = None,
    end: float | None = None,
    width: int = 640,
    progress: Callable[[int, int], None] | None = None,
    preset: str = PRESET,
) -> VideoStats:
    """Draw ``replay`` (with its plans, score, clock, calls and a progress bar) and encode
    it to ``path`` (.mp4 or .gif, ``preset`` the x264 one); ``progress(done, total)`` is
    told every frame."""
    rows = video_rows(replay, fps, speed, start, end)
    renderer = Renderer.for_league(replay.league, width=width)
    draw = encode = 0.0
    t_start = time.perf_counter()
    last = max(len(rows) - 1, 1)
    with VideoWriter(path, renderer.size, fps=fps, preset=preset) as out:
        for j, row in enumerate(rows):
            t0 = time.perf_counter()
            rgb = renderer.draw(replace(replay.frame(row, progress=False), progress=j / last))
            t1 = time.perf_counter()
            out.write(rgb)
            draw += t1 - t0
            encode += time.perf_counter() - t1
            if progress is not None:
                progress(j + 1, len(rows))
        t0 = time.perf_counter()
    encode += time.perf_counter() - t0  # ffmpeg finishing the file
    wall = time.perf_counter() - t_start
    seconds = float(replay.t[rows[-1]] - replay.t[rows[0]])
    return VideoStats(Path(path), len(rows), seconds, draw, encode, wall)
