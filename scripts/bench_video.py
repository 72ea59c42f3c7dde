"""Benchmark rendering a replay to video: a 10-minute 5-a-side match, 30 fps, 1100 px wide.

Plays and records the match (or reads ``--replay FILE``), then makes the video twice:
once drawing every frame without encoding (the drawing's own cost), once drawing and
encoding to H.264 through ffmpeg, which encodes in its own process while the next frames
are drawn. The time is split into drawing and what encoding adds on top; the ratio is
match seconds per wall second (the goal: at least 5x real time). The CPU seconds of both
processes say what it costs whatever else the machine is doing.

    python scripts/bench_video.py [--league middle] [--seconds 600] [--fps 30]
                                  [--width 1100] [--seed 1] [--replay FILE] [--out FILE]
"""

from __future__ import annotations

import argparse
import os
import resource
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)  # this checkout's code, not whatever the venv has installed

from mirosot_sim.match import Match  # noqa: E402
from mirosot_sim.render import Renderer  # noqa: E402
from mirosot_sim.render.video import PRESET  # noqa: E402
from mirosot_sim.replay import load  # noqa: E402
from mirosot_sim.replay.video import render_video, video_rows  # noqa: E402


def cpu() -> tuple[float, float]:
    """CPU seconds used so far by this process and by its finished children (ffmpeg)."""
    me, kids = (
        resource.getrusage(resource.RUSAGE_SELF),
        resource.getrusage(resource.RUSAGE_CHILDREN),
    )
    return me.ru_utime + me.ru_stime, kids.ru_utime + kids.ru_stime


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--league", default="middle")
    ap.add_argument("--seconds", type=float, default=None, help="default: full time")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--fps", type=float, default=30.0)
    ap.add_argument("--width", type=int, default=1100)
    ap.add_argument("--replay", default=None, help="render this replay instead of playing one")
    ap.add_argument("--out", default=None, help="keep the video here (default: a temp file)")
    ap.add_argument("--preset", default=PRESET, help=f"x264 preset (default {PRESET})")
    args = ap.parse_args()

    with tempfile.TemporaryDirectory() as tmp:
        if args.replay is None:
            match = Match.from_config(args.league, seed=args.seed, record=True)
            t0 = time.perf_counter()
            match.run(seconds=args.seconds)
            played = time.perf_counter() - t0
            path = Path(tmp) / "bench.mrsreplay"
            t0 = time.perf_counter()
            match.recorder.save(path)
            saved = time.perf_counter() - t0
            replay = load(path)
            print(
                f"replay: {replay.meta['league']['name']} league, {match.world.n_robots} robots, "
                f"{replay.end - replay.start:.0f} s played and recorded in {played:.1f} s, "
                f"written in {saved:.1f} s: {len(replay)} rows, "
                f"{os.path.getsize(path) / 1e6:.1f} MB ({os.path.getsize(path) / len(replay):.0f}"
                " bytes a row)"
            )
        else:
            replay = load(args.replay)
        seconds = replay.end - replay.start
        rows = video_rows(replay, fps=args.fps)
        renderer = Renderer.for_league(replay.league, width=args.width)

        t0 = time.perf_counter()
        last = max(len(rows) - 1, 1)
        for j, row in enumerate(rows):
            renderer.draw(replace(replay.frame(row, progress=False), progress=j / last))
        draw_only = time.perf_counter() - t0

        out = Path(args.out) if args.out else Path(tmp) / "bench.mp4"
        before = cpu()
        stats = render_video(replay, out, fps=args.fps, width=args.width, preset=args.preset)
        ours, ffmpeg = (b - a for a, b in zip(before, cpu(), strict=True))
        size = os.path.getsize(out) / 1e6

    w, h = renderer.size
    n = len(rows)
    print(
        f"video: {n} frames ({seconds:.0f} s of play at {args.fps:g} fps), {w} x {h} px, "
        f"H.264 ({args.preset}) {size:.1f} MB"
    )
    print(f"  drawing alone:       {draw_only:7.1f} s  ({n / draw_only:6.0f} frames/s)")
    print(
        f"  drawing + encoding:  {stats.wall_seconds:7.1f} s  ({n / stats.wall_seconds:6.0f} "
        f"frames/s): drawing {stats.draw_seconds:.1f} s, waiting for the encoder "
        f"{stats.encode_seconds:.1f} s"
    )
    print(f"  encoding adds {stats.wall_seconds - draw_only:.1f} s over drawing alone")
    print(
        f"  CPU: this process {ours:.1f} s, ffmpeg {ffmpeg:.1f} s "
        f"({(ours + ffmpeg) / stats.wall_seconds:.2f} cores busy on average; "
        f"{(ours + ffmpeg) * 1000 / n:.1f} ms of CPU a frame)"
    )
    print(
        f"  {seconds / stats.wall_seconds:.1f}x real time "
        f"({seconds:.0f} s of play in {stats.wall_seconds:.1f} s; goal: 5x)"
    )


if __name__ == "__main__":
    main()
