"""Benchmark the match envs: env steps per second and the real-time factor.

``MiroSot/Match3v3-v0`` and ``MiroSot/Match5v5-v0`` in ``wheels`` mode with random actions
(the built-in team plays the other side), a single env and ``gymnasium.make_vec(...,
vectorization_mode="async")`` with 2 workers; then ``rgb_array`` frames per second at
640 px wide. The baseline, measured in the same run, is the bare physics: the env's world
stepped for the same frames with random wheel set-points, no planning, referee or env.

Reference, measured on these machines: rSoccer's 3-a-side ``VSS-v0`` about 360 steps/s (9x
real time at its 40 Hz), a 5-a-side rSoccer env about 210 steps/s (5.2x). Goals: 90x and
52x real time (10x rSoccer's), 300 rendered frames per second.

Each figure is the fastest of ``--repeat`` runs (the machines are shared).

    python scripts/bench_env.py [--steps 2000] [--vec-steps 2000] [--repeat 3] [--frames 600]
"""

from __future__ import annotations

import argparse
import os
import sys
import time

import gymnasium as gym
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)  # this checkout's code, not whatever the venv has installed

import mirosot_sim  # noqa: E402, F401  (registers the ids)
from planners import accel  # noqa: E402

RSOCCER = {"MiroSot/Match3v3-v0": (360, 9.0), "MiroSot/Match5v5-v0": (210, 5.2)}
GOAL_RTF = {"MiroSot/Match3v3-v0": 90.0, "MiroSot/Match5v5-v0": 52.0}


def time_single(env_id: str, steps: int, repeat: int) -> tuple[float, float, float]:
    """(steps/s, sim seconds per wall second, bare-physics sim seconds per wall second), each
    the fastest of ``repeat`` runs: on a shared machine the fastest is the least disturbed."""
    env = gym.make(env_id)
    u = env.unwrapped
    env.action_space.seed(0)
    actions = [env.action_space.sample() for _ in range(steps)]
    walls, played = [], 0.0
    for _ in range(repeat):
        env.reset(seed=0)
        t0 = time.perf_counter()
        for a in actions:  # shorter than an episode: no reset inside the timing
            env.step(a)
        walls.append(time.perf_counter() - t0)
        played = u.match.world.t
    # the same world, bare: random set-points held for each env step's frames
    world = u.match.world
    frames = round(played / world.control_dt)
    skip = u.config.frame_skip
    m = world.robot.max_wheel_speed
    cmds = np.random.default_rng(0).uniform(-m, m, (frames // skip + 1, world.n_robots, 2))
    bare = []
    for _ in range(repeat):
        world.reset(seed=0)
        t1 = time.perf_counter()
        for k in range(frames):
            if k % skip == 0:
                world.set_all_wheel_speeds(cmds[k // skip])
            world.step(1)
            world.state()
        bare.append(time.perf_counter() - t1)
    env.close()
    return steps / min(walls), played / min(walls), played / min(bare)


def time_vec(env_id: str, steps: int, repeat: int, workers: int = 2) -> tuple[float, float]:
    """(env steps/s over all workers, sim seconds per wall second over all workers), the
    fastest of ``repeat`` runs."""
    probe = gym.make(env_id).unwrapped  # the frame skip and control rate of the id
    skip, hz = probe.config.frame_skip, 1.0 / probe.match.world.control_dt
    envs = gym.make_vec(env_id, num_envs=workers, vectorization_mode="async")
    walls = []
    try:
        envs.action_space.seed(0)
        for _ in range(repeat):
            envs.reset(seed=0)
            envs.step(envs.action_space.sample())  # the workers are up and warm
            t0 = time.perf_counter()
            for _ in range(steps):
                envs.step(envs.action_space.sample())
            walls.append(time.perf_counter() - t0)
    finally:
        envs.close()
    total = steps * workers
    return total / min(walls), total * skip / hz / min(walls)


def time_render(frames: int, width: int = 640) -> tuple[float, tuple[int, ...]]:
    """(rgb_array frames per second at ``width`` px, the frame's shape): a 5-a-side match
    stepped between frames, only the ``render()`` calls timed."""
    env = gym.make("MiroSot/Match5v5-v0", render_mode="rgb_array", render_width=width)
    env.action_space.seed(0)
    env.reset(seed=0)
    img = env.render()  # the pitch is drawn once, on the first frame
    spent = 0.0
    for _ in range(frames):
        env.step(env.action_space.sample())
        t0 = time.perf_counter()
        img = env.render()
        spent += time.perf_counter() - t0
    env.close()
    return frames / spent, img.shape


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--steps", type=int, default=2000, help="env steps, single env")
    ap.add_argument("--vec-steps", type=int, default=2000, help="vector steps, 2 async workers")
    ap.add_argument("--repeat", type=int, default=3, help="runs per figure (the fastest)")
    ap.add_argument("--frames", type=int, default=600, help="rendered frames")
    args = ap.parse_args()
    print(f"kernels: {accel.describe()}")
    print(
        f"{'env':22} {'mode':12} {'steps/s':>9} {'x real time':>11} {'goal':>6} "
        f"{'x rSoccer':>9} {'bare physics':>12} {'env/physics':>11}"
    )
    for env_id in ("MiroSot/Match3v3-v0", "MiroSot/Match5v5-v0"):
        sps, rtf, bare = time_single(env_id, args.steps, args.repeat)
        ref_sps, ref_rtf = RSOCCER[env_id]
        print(
            f"{env_id:22} {'single':12} {sps:9.0f} {rtf:10.1f}x {GOAL_RTF[env_id]:5.0f}x "
            f"{rtf / ref_rtf:8.1f}x {bare:11.1f}x {rtf / bare:10.2f}x"
        )
        vsps, vrtf = time_vec(env_id, args.vec_steps, args.repeat)
        print(
            f"{env_id:22} {'async x 2':12} {vsps:9.0f} {vrtf:10.1f}x {GOAL_RTF[env_id]:5.0f}x "
            f"{vrtf / ref_rtf:8.1f}x {'':>12} {'':>11}"
        )
    fps, shape = time_render(args.frames)
    print(
        f"rendering: Match5v5-v0 rgb_array {shape[1]} x {shape[0]} px: {fps:.0f} frames/s "
        f"(goal 300: {fps / 300:.1f}x)"
    )


if __name__ == "__main__":
    main()
