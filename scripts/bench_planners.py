"""Replans per second per planner, 9 obstacles on the 2.20 x 1.80 m pitch (not a test).

Prints µs per single replan, µs per batched frame of 10 robots (planning + controller),
and ratios against baselines measured in the same run (a bare numpy op, the straight
planner, and for the Bézier planners their numpy reference when the compiled kernels are
on). Goals: single Bézier replan < 100 µs; 10 robots batched < 300 µs per frame.

    python scripts/bench_planners.py [--repeats 300]
"""

from __future__ import annotations

import argparse
import os
import sys
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)  # this checkout's code, not whatever the venv has installed

from planners import WheelSpeedController, accel, get_planner, list_planners, plan_together  # noqa: E402
from planners.scenes import random_scene  # noqa: E402


def scenes(rng, n, robots=10, k=9):
    return [random_scene(rng, robots, k) for _ in range(n)]


def best_of(fn, repeats):
    """Median µs per call over `repeats` calls (the machine is shared and noisy)."""
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return 1e6 * float(np.median(times))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=300)
    ap.add_argument("--profile", metavar="PLANNER", help="pyinstrument one planner and exit")
    args = ap.parse_args()
    rng = np.random.default_rng(0)
    data = scenes(rng, 32)
    ctrl = WheelSpeedController()
    it = iter(range(10**9))

    def pick():
        return data[next(it) % len(data)]

    if args.profile:
        from pyinstrument import Profiler

        p = get_planner(args.profile)
        prof = Profiler(interval=0.0002)
        prof.start()
        for _ in range(2000):
            st, gl, obs = pick()
            p.plan(st[0], gl[0], obs[0])
            paths = p.plan_batch(st, gl, obs)
            ctrl.command_batch(paths, st[:, :3], st[:, 3], np.zeros(10))
        prof.stop()
        print(prof.output_text(unicode=True, color=False))
        return

    print(f"kernels: {accel.describe()}")
    a = np.random.default_rng(1).normal(size=(10, 48, 2))
    bare = best_of(lambda: a @ np.eye(2), args.repeats)
    print(f"baseline: one small numpy matmul = {bare:.2f} µs")
    # The controller alone: one command_batch for 10 robots on 48-sample Bézier paths.
    planned = [(get_planner("bezier_like").plan_batch(st, gl, obs), st) for st, gl, obs in data]
    zeros = np.zeros(10)
    turn = iter(range(10**9))

    def command():
        paths, st = planned[next(turn) % len(planned)]
        ctrl.command_batch(paths, st[:, :3], st[:, 3], zeros, 1 / 60)

    line = f"controller: command_batch, 10 robots x 48 samples = {best_of(command, 3000):.1f} µs"
    if accel.enabled():
        with accel.forced(False):
            line += f" (numpy: {best_of(command, 3000):.1f} µs)"
    print(line)
    rows = []
    for name in list_planners():
        p = get_planner(name)
        reps = args.repeats if name not in ("apf", "univector") else max(args.repeats // 10, 5)

        def single(p=p):
            st, gl, obs = pick()
            p.plan(st[0], gl[0], obs[0])

        def frame(p=p):
            st, gl, obs = pick()
            paths = p.plan_batch(st, gl, obs)
            ctrl.command_batch(paths, st[:, :3], st[:, 3], np.zeros(10), 1 / 60)

        rows.append((name, best_of(single, reps), best_of(frame, reps)))
        if accel.enabled() and name in ("bezier", "bezier_like"):
            # the numpy reference on the same scenes: what compiling buys
            with accel.forced(False):
                rows.append((f"{name} numpy", best_of(single, reps), best_of(frame, reps)))
    # What a match does: both teams (5 bezier_like + 5 bezier) planned, then one controller
    # call for all ten. Planned jointly, the controller reads the joint batch as it is;
    # planned per team, it stacks the two batches first.
    like, classic = get_planner("bezier_like"), get_planner("bezier")

    def joint():
        st, gl, obs = pick()
        parts = plan_together([(like, st[:5], gl[:5], obs[:5]), (classic, st[5:], gl[5:], obs[5:])])
        ctrl.command_batch(parts, st[:, :3], st[:, 3], zeros, 1 / 60)

    def apart():
        st, gl, obs = pick()
        parts = [
            like.plan_batch(st[:5], gl[:5], obs[:5]),
            classic.plan_batch(st[5:], gl[5:], obs[5:]),
        ]
        ctrl.command_batch(parts, st[:, :3], st[:, 3], zeros, 1 / 60)

    t_joint, t_apart = best_of(joint, args.repeats), best_of(apart, args.repeats)
    straight = dict((n, s) for n, s, _ in rows)["straight"]
    print(
        f"{'planner':17s} {'single µs':>10s} {'replans/s':>10s} {'frame10 µs':>11s} "
        f"{'x straight':>10s} {'x numpy op':>10s} {'planning-only x RT':>18s}"
    )
    for name, s_us, f_us in rows:
        # an upper bound: the real-time factor if planning were a match's only cost
        rt = (1e6 / 60) / f_us
        print(
            f"{name:17s} {s_us:10.1f} {1e6 / s_us:10.0f} {f_us:11.1f} "
            f"{s_us / straight:10.2f} {s_us / bare:10.1f} {rt:17.1f}x"
        )
    print(
        f"a match frame, 5 bezier_like + 5 bezier planned + one controller call: planned in "
        f"one joint call {t_joint:.1f} µs, a call per team {t_apart:.1f} µs "
        f"({t_apart / t_joint:.2f}x)"
    )


if __name__ == "__main__":
    main()
