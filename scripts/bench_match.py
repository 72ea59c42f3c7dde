"""Benchmark a full headless match: all robots replanning at 60 Hz.

Plays a whole match (default: the middle league, 5 a side, 2 x 5 min) and prints the
wall time, the real-time factor and where the time went. The baseline, measured in the
same run, is the bare physics: the same world stepped for the same number of frames with
wheel commands held fixed (no planning, no referee), so the ratio says what the game
logic costs on top of the physics.

    python scripts/bench_match.py [--league middle] [--blue bezier_like] [--yellow bezier]
                                  [--seconds 600] [--seed 1] [--preset ideal|real]

The baseline's physics runs under the same preset (``real``: the torque drive and the
robots' spread).
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from mirosot_sim.config import load_league, with_preset
from mirosot_sim.match import Match
from mirosot_sim.physics import World
from planners import accel


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--league", default="middle")
    ap.add_argument("--blue", default="bezier_like")
    ap.add_argument("--yellow", default="bezier")
    ap.add_argument("--seconds", type=float, default=None, help="default: full time")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--preset", default=None, help="ideal or real (default: the league's)")
    args = ap.parse_args()

    league = load_league(args.league)
    if args.preset is not None:
        league = with_preset(league, args.preset)
    match = Match.from_config(league, blue=args.blue, yellow=args.yellow, seed=args.seed)
    t0 = time.perf_counter()
    result = match.run(seconds=args.seconds)
    wall = time.perf_counter() - t0
    frames = match.world.frame

    world = World(league)
    world.reset(seed=args.seed)
    world.set_all_wheel_speeds(np.tile([[30.0, 35.0]], (world.n_robots, 1)))
    t1 = time.perf_counter()
    for _ in range(frames):
        world.step(1)
        world.state()
    physics = time.perf_counter() - t1

    plan_us = {t: s["planner_us_per_replan"] for t, s in result.stats.items()}
    replans = sum(s["replans"] for s in result.stats.values())
    plan_s = sum(s["planner_us_per_replan"] * s["replans"] for s in result.stats.values()) / 1e6
    print(
        f"match: {result.league} {match.world.n_robots} robots, preset {result.preset}, blue "
        f"{args.blue} vs yellow {args.yellow}, seed {args.seed}, score "
        f"{result.score['blue']}-{result.score['yellow']}"
    )
    print(
        f"  {result.sim_seconds:7.1f} s of play in {wall:6.2f} s wall: "
        f"{result.sim_seconds / wall:6.1f}x real time ({frames} frames, "
        f"{1e6 * wall / frames:6.0f} µs/frame)"
    )
    print(
        f"  bare physics, same frames: {physics:6.2f} s ({frames / physics / 60:6.1f}x real time);"
        f" match / physics = {wall / physics:5.2f}x the cost"
    )
    print(
        f"  planning: {plan_s:6.2f} s ({100 * plan_s / wall:4.1f} % of the match), "
        f"{replans} replans, µs per replan: blue {plan_us['blue']:.0f}, "
        f"yellow {plan_us['yellow']:.0f}"
    )
    print(f"  referee calls: {len(result.events)}")
    print(f"  kernels: {accel.describe()}")


if __name__ == "__main__":
    main()
