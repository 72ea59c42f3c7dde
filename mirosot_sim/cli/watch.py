"""``mirosot watch``: play a replay back in a window."""

from __future__ import annotations

import argparse

from mirosot_sim.cli.replays import describe, positive
from mirosot_sim.replay import load

KEYS_HELP = (
    "keys: space play/pause, left/right seek 5 s, down/up seek 30 s, +/- speed, "
    ",/. one frame back/forward, home/end, q or Esc quit"
)


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "watch",
        help="play a replay back in a window (space, arrows, +/-)",
        description="A pygame window showing the replay as it was played. " + KEYS_HELP + ".",
    )
    p.add_argument("file", help="a replay file (.mrsreplay)")
    p.add_argument("--width", type=int, default=900, help="window width in pixels (default 900)")
    p.add_argument("--speed", type=positive("--speed"), default=1.0, help="start speed")
    p.add_argument("--start", type=float, default=None, help="match second to start at")
    p.add_argument("--max-frames", type=int, default=None, help=argparse.SUPPRESS)  # for tests
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from mirosot_sim.render import Player, Renderer, Window, play

    replay = load(args.file)
    start = replay.start if args.start is None else args.start
    if not replay.start <= start <= replay.end:
        raise ValueError(
            f"--start {start:g} is outside the replay ({replay.start:g} to {replay.end:g} s)"
        )
    renderer = Renderer.for_league(replay.league, width=args.width)
    print(describe(args.file, replay))
    print(KEYS_HELP)
    player = Player(t=start, start=replay.start, end=replay.end, step=replay.dt, speed=args.speed)
    with Window(renderer, title=f"mirosot watch {args.file}") as window:
        player = play(
            window,
            lambda t: replay.frame(replay.row_at(t), progress=False),
            player,
            max_frames=args.max_frames,
        )
    print(f"stopped at {player.t:.2f} s")
    return 0
