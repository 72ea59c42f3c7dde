"""Benchmark the match envs: env steps per second and the real-time factor.

``MiroSot/Match3v3-v0`` and ``MiroSot/Match5v5-v0`` in ``wheels`` mode with random actions
(the built-in team plays the other side), a single env and ``gymnasium.make_vec(...,
vectorization_mode="async")`` with 2 workers; then ``rgb_array`` frames per second at
640 px wide. The baseline, measured in the same run, is the bare physics: the env's world
stepped for the same frames with random wheel set-points, no planning, referee or env.

Reference, measured on these machines: rSoccer's 3-a-side ``VSS-v0`` about 360 steps/s (9x
real time at its 40 Hz), a 5-a-side rSoccer env about 210 steps/s (5.2x). Goals: 90x and
52x real time (10x rSoccer's), 300 rendered frames per second.

    python scripts/bench_env.py [--steps 3000] [--vec-steps 3000] [--frames 600]
"""

from __future__ import annotations

import argparse
import time

import gymnasium as gym
import numpy as np

import mirosot_sim  # noqa: F401  (registers the ids)
from planners import accel

RSOCCER = {"MiroSot/Match3v3-v0": (360, 9.0), "MiroSot/Match5v5-v0": (210, 5.2)}
GOAL_RTF = {"MiroSot/Match3v3-v0": 90.0, "MiroSot/Match5v5-v0": 52.0}


def time_single(env_id: str, steps: int) -> tuple[float, float, float]:
    """(steps/s, sim seconds per wall second, bare-physics sim seconds per wall second)."""
    env = gym.make(env_id)
    env.action_space.seed(0)
    actions = [env.action_space.sample() for _ in range(steps)]
    env.reset(seed=0)
    u = env.unwrapped
    t0 = time.perf_counter()
    sim0 = u.match.world.t
    played = 0.0
    for a in actions:
        _, _, term, trunc, _ = env.step(a)
        if term or trunc:
            played += u.match.world.t - sim0
            env.reset()
            sim0 = u.match.world.t
    wall = time.perf_counter() - t0
    played += u.match.world.t - sim0
    # the same world, bare: random set-points held for each env step's frames
    world = u.match.world
    world.reset(seed=0)
    frames = round(played / world.control_dt)
    skip = u.config.frame_skip
    m = world.robot.max_wheel_speed
    rng = np.random.default_rng(0)
    cmds = rng.uniform(-m, m, (frames // skip + 1, world.n_robots, 2))
    t1 = time.perf_counter()
    for k in range(frames):
        if k % skip == 0:
            world.set_all_wheel_speeds(cmds[k // skip])
        world.step(1)
        world.state()
    bare = time.perf_counter() - t1
    env.close()
    return steps / wall, played / wall, frames * world.control_dt / bare


def time_vec(env_id: str, steps: int, workers: int = 2) -> tuple[float, float]:
    """(env steps/s over all workers, sim seconds per wall second over all workers)."""
    probe = gym.make(env_id).unwrapped  # the frame skip and control rate of the id
    skip, hz = probe.config.frame_skip, 1.0 / probe.match.world.control_dt
    envs = gym.make_vec(env_id, num_envs=workers, vectorization_mode="async")
    try:
        envs.action_space.seed(0)
        envs.reset(seed=0)
        envs.step(envs.action_space.sample())  # the workers are up and warm
        t0 = time.perf_counter()
        for _ in range(steps):
            envs.step(envs.action_space.sample())
        wall = time.perf_counter() - t0
    finally:
        envs.close()
    total = steps * workers
    return total / wall, total * skip / hz / wall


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
    ap.add_argument("--steps", type=int, default=3000, help="env steps, single env")
    ap.add_argument("--vec-steps", type=int, default=3000, help="vector steps, 2 async workers")
    ap.add_argument("--frames", type=int, default=600, help="rendered frames")
    args = ap.parse_args()
    print(f"kernels: {accel.describe()}")
    print(
        f"{'env':22} {'mode':12} {'steps/s':>9} {'x real time':>11} {'goal':>6} "
        f"{'x rSoccer':>9} {'bare physics':>12} {'env/physics':>11}"
    )
    for env_id in ("MiroSot/Match3v3-v0", "MiroSot/Match5v5-v0"):
        sps, rtf, bare = time_single(env_id, args.steps)
        ref_sps, ref_rtf = RSOCCER[env_id]
        print(
            f"{env_id:22} {'single':12} {sps:9.0f} {rtf:10.1f}x {GOAL_RTF[env_id]:5.0f}x "
            f"{rtf / ref_rtf:8.1f}x {bare:11.1f}x {rtf / bare:10.2f}x"
        )
        vsps, vrtf = time_vec(env_id, args.vec_steps)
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
