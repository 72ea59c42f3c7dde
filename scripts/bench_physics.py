"""Benchmark the physics: control frames per second and real-time factor.

For the small (3 a side) and middle (5 a side) leagues, random wheel commands are held
for 0.1–1 s per robot. The baseline, measured in the same run on the same space, is bare
``space.step()`` for the same number of physics substeps with no drive, no batching and no
state reads: the ratio says what the wheel-force drive costs on top of pymunk itself.

    python scripts/bench_physics.py [--frames 6000] [--repeat 3]
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)  # this checkout's code, not whatever the venv has installed

from mirosot_sim import World  # noqa: E402


def commands(world: World, rng: np.random.Generator, frames: int) -> list[np.ndarray]:
    n, m = world.n_robots, world.robot.max_wheel_speed
    cmd, hold, out = np.zeros((n, 2)), np.zeros(n, dtype=int), []
    for _ in range(frames):
        hold -= 1
        due = hold <= 0
        cmd[due] = rng.uniform(-m, m, (int(due.sum()), 2))
        hold[due] = rng.integers(6, 60, int(due.sum()))
        out.append(cmd.copy())
    return out


def time_world(world: World, cmds: list[np.ndarray]) -> float:
    """Seconds to step ``len(cmds)`` frames with set-points and a state read each frame."""
    t0 = time.perf_counter()
    for c in cmds:
        world.set_all_wheel_speeds(c)
        world.step(1)
        world.state()
    return time.perf_counter() - t0


def time_bare(world: World, frames: int) -> float:
    """Seconds for the same number of bare ``space.step`` calls on the same space."""
    step, dt, k = world.space.step, world.dt, world.substeps
    t0 = time.perf_counter()
    for _ in range(frames * k):
        step(dt)
    return time.perf_counter() - t0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--frames", type=int, default=6000, help="control frames per measurement")
    ap.add_argument("--repeat", type=int, default=3, help="measurements per case (median)")
    args = ap.parse_args()
    print(
        f"{'league':8} {'robots':>6} {'hz':>4} {'substeps':>8} {'frames/s':>10} "
        f"{'x real time':>11} {'bare frames/s':>13} {'x bare':>7}"
    )
    for league in ("small", "middle"):
        world = World.from_config(league)
        cmds = commands(world, np.random.default_rng(0), args.frames)
        ours, bare = [], []
        for _ in range(args.repeat):
            world.reset(seed=0)
            ours.append(time_world(world, cmds))
            world.reset(seed=0)
            # the bare loop runs the same space from the same formation, motors engaged
            world.set_all_wheel_speeds(cmds[0])
            world.step(1)
            bare.append(time_bare(world, args.frames))
        fps = args.frames / statistics.median(ours)
        bare_fps = args.frames / statistics.median(bare)
        hz = world.league.physics.control_hz
        print(
            f"{league:8} {world.n_robots:6d} {hz:4.0f} {world.substeps:8d} {fps:10.0f} "
            f"{fps / hz:10.1f}x {bare_fps:13.0f} {fps / bare_fps:6.2f}x"
        )


if __name__ == "__main__":
    main()
