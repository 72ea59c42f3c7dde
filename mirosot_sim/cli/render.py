"""``mirosot render``: a replay to an MP4 video or a GIF."""

from __future__ import annotations

import argparse

from mirosot_sim.cli.progress import Progress
from mirosot_sim.cli.replays import clock, describe, megabytes, positive
from mirosot_sim.replay import load


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "render",
        help="render a replay to a video (.mp4) or an animated GIF (.gif)",
        description="Draws every video frame from the replay (planned paths and targets, "
        "roles, score, clock, the referee's calls as captions, a progress bar) and "
        "encodes it with the ffmpeg that imageio-ffmpeg ships: .mp4 is H.264, .gif uses one "
        "palette for the clip (GIF frame times are whole 1/100 s: 10, 20, 25 or 50 fps play "
        "exactly).",
    )
    p.add_argument("file", help="a replay file (.mrsreplay)")
    p.add_argument("-o", "--output", required=True, help="the video to write: NAME.mp4 or NAME.gif")
    p.add_argument(
        "--fps", type=positive("--fps"), default=30.0, help="video frames per second (default 30)"
    )
    p.add_argument(
        "--speed",
        type=positive("--speed"),
        default=1.0,
        help="match seconds per video second (default 1; 2 plays twice as fast)",
    )
    p.add_argument("--start", type=float, default=None, help="match second to start at")
    p.add_argument("--end", type=float, default=None, help="match second to end at")
    p.add_argument("--width", type=int, default=640, help="video width in pixels (default 640)")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from mirosot_sim.replay.video import render_video, video_rows

    if args.fps > 240:
        raise ValueError(f"--fps must be at most 240, got {args.fps:g}")
    replay = load(args.file)
    total = len(video_rows(replay, args.fps, args.speed, args.start, args.end))
    with Progress(total, "render") as bar:
        stats = render_video(
            replay,
            args.output,
            fps=args.fps,
            speed=args.speed,
            start=args.start,
            end=args.end,
            width=args.width,
            progress=lambda done, n: bar.update(done, f"frame {done}/{n}"),
        )
    played = stats.match_seconds
    print(describe(args.file, replay))
    print(
        f"wrote {stats.path}: {stats.frames} frames, {clock(played)} of play at "
        f"{args.speed:g}x, {args.fps:g} fps, {megabytes(stats.path)}, "
        f"in {stats.wall_seconds:.1f} s "
        f"({played / max(stats.wall_seconds, 1e-9):.1f}x real time; drawing "
        f"{stats.draw_seconds:.1f} s, waiting for the encoder {stats.encode_seconds:.1f} s)"
    )
    return 0
