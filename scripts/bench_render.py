"""Benchmark the pygame renderer: frames drawn per second, to a Surface and to an array.

Plays a few seconds of a match, keeps a frame (world state, plans, referee call) every
half second, then draws them round and round. The baseline, measured in the same run, is
the cheapest possible frame: copying the pre-drawn pitch onto the canvas and reading the
pixels out, so the ratio says what drawing the robots, plans and scoreboard costs.

    python scripts/bench_render.py [--league middle] [--widths 640 1100] [--frames 3000]
"""

from __future__ import annotations

import argparse
import os
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)  # this checkout's code, not whatever the venv has installed

from mirosot_sim.frame import Frame  # noqa: E402
from mirosot_sim.match import Match  # noqa: E402
from mirosot_sim.render import Renderer  # noqa: E402
from mirosot_sim.render.renderer import rgb_array  # noqa: E402


def rate(draw, frames: list, n: int) -> float:
    """Frames per second of ``draw`` over ``n`` calls cycling through ``frames``."""
    t0 = time.perf_counter()
    for i in range(n):
        draw(frames[i % len(frames)])
    return n / (time.perf_counter() - t0)


def bare_frame(r: Renderer):
    """The cheapest frame: the pre-drawn pitch copied onto a canvas and read out."""
    canvas = r.background.copy()

    def draw(_frame) -> None:
        canvas.blit(r.background, (0, 0))
        rgb_array(canvas)

    return draw


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--league", default="middle")
    ap.add_argument("--widths", type=int, nargs="+", default=[640, 1100])
    ap.add_argument("--frames", type=int, default=3000, help="frames drawn per measurement")
    ap.add_argument("--seconds", type=float, default=10.0, help="match seconds to sample")
    args = ap.parse_args()

    match = Match.from_config(args.league, seed=1)
    frames = []
    while match.world.t < args.seconds and not match.finished:
        match.step()
        if match.world.frame % 30 == 0:
            frames.append(Frame.from_match(match, progress=match.world.t / args.seconds))
    n = args.frames
    print(
        f"render: {args.league} league, {match.world.n_robots} robots, {len(frames)} match "
        f"frames drawn {n} times each way"
    )
    for width in args.widths:
        r = Renderer.for_league(match.world.league, width=width)
        for f in frames:  # warm the text cache, as a running video or window would be
            r.draw(f)

        surface = rate(r.surface, frames, n)
        array = rate(r.draw, frames, n)
        base = rate(bare_frame(r), frames, n)
        print(
            f"  {r.width:5d} x {r.height:4d} px: draw() {array:7.0f} frames/s, surface() "
            f"{surface:7.0f} frames/s; bare pitch + read-out {base:7.0f} frames/s "
            f"(draw costs {base / array:4.1f}x the bare frame)"
        )


if __name__ == "__main__":
    main()
