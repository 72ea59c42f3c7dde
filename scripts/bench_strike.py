"""The strike suite for every planner: does the ball leave where it was aimed?

Every trial runs in the physics world: one robot follows the documented strike call
sequence (strike_goal -> planner.plan -> controller.command) every frame among still and
wandering robots (mirosot_sim/scenarios). A trial succeeds when the robot's own first
touch sends the ball within 15 degrees (and 30) of the aim within 6 s; one where another
robot touches the ball first is void. Prints, per planner, the success shares with 95 %
Wilson intervals, the time to the touch, robot contacts per trial, distance driven, wall
time per replan and the count of each failure.

    python scripts/bench_strike.py [--planners bezier_like,univector:margin=0.0]
                                   [--trials 200] [--families open,wall] [--workers 2]
                                   [--preset ideal|real] [--cold] [--breakdown]
                                   [--failures F.csv] [--no-guard]

``--planners``: names, or configurations as the tournament takes them (NAME:KEY=VALUE,
each its own row); an unknown planner or parameter exits 2 before any trial runs.

``--breakdown``: ok@30° per kind of scene (the ball at rest or rolling; at a side wall, an
end wall or in a corner; how many other robots), to see where a planner loses.
``--failures F.csv``: every trial that did not succeed at 30° (planner, family, seed,
outcome, angle), to replay one by its seed.

``--no-guard``: the striker's commands skip the command guard (planners.guard), to
measure what it changes.

``--preset real``: the striker sees through its camera and estimator and drives through
the radio's delay and the torque-limited motors of a robot of its own (README: presets),
which the team has calibrated as a match would have by then (3 s of the calibration
drive before the trial), its camera, estimator and radio already running as a second
of the scene's past left them; ``--cold`` starts the calibration at the trial's first
frame.
"""

from __future__ import annotations

import argparse
import csv
import dataclasses
import io
import math
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)  # run from a checkout without installing

from mirosot_sim.batch.records import write_text_atomic  # noqa: E402
from mirosot_sim.batch.spec import PlannerSpec, parse_planners  # noqa: E402
from mirosot_sim.scenarios import StrikeRunner, strike_scenes  # noqa: E402
from mirosot_sim.scenarios.stats import mean_ci, wilson  # noqa: E402
from mirosot_sim.scenarios.strike import WALL_KINDS  # noqa: E402
from planners import accel, list_planners  # noqa: E402

_RUNNERS: dict[tuple[str, str, bool, bool], StrikeRunner] = {}


def _run(job):
    spec, family, seed, preset, warm, guard = job
    key = (spec.label, preset, warm, guard)
    runner = _RUNNERS.get(key)
    if runner is None:
        off = None if guard else {"horizon": 0.0}
        runner = StrikeRunner(spec.name, spec.kwargs, preset=preset, warm=warm, guard=off)
        _RUNNERS[key] = runner
    scene = strike_scenes(1, family, first_seed=seed)[0]
    # a result is named by its configuration: two of one planner are two rows
    return dataclasses.replace(runner.run(scene), planner=spec.label), _kind(scene)


BALL_KINDS = ("at rest", "rolling", "side wall", "end wall", "corner")
CROWD_KINDS = ("no others", "1-2 others", "3-5 others")


def _kind(scene) -> tuple[str, str]:
    """(the ball's state, how many other robots) of a scene, for --breakdown: rolling as
    the suite draws it (any speed above 0); a wall ball (always at rest) by where it lies."""
    if scene.family == "wall":
        ball = BALL_KINDS[2 + WALL_KINDS.index(scene.wall)]
    else:
        ball = BALL_KINDS[int(scene.ball[2] != 0.0 or scene.ball[3] != 0.0)]
    k = len(scene.others)
    return ball, CROWD_KINDS[0 if k == 0 else (1 if k <= 2 else 2)]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument(
        "--planners",
        default=",".join(list_planners()),
        help="comma-separated names or configurations NAME[:KEY=VALUE...] (default: all)",
    )
    ap.add_argument("--trials", type=int, default=200, help="scenes per family (default 200)")
    ap.add_argument("--families", default="open,wall")
    ap.add_argument("--first-seed", type=int, default=0)
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--preset", default="ideal", help="ideal (default) or real, or a TOML path")
    ap.add_argument(
        "--cold",
        action="store_true",
        help="under a preset that calibrates the robots: start each trial's fit from nothing "
        "(default: the robot is first calibrated as in a match, 3 s of the calibration drive)",
    )
    ap.add_argument(
        "--no-guard",
        action="store_true",
        help="drive without the command guard (planners.guard): the planner and the "
        "controller alone, as before the guard",
    )
    ap.add_argument("--breakdown", action="store_true", help="ok@30° per kind of scene")
    ap.add_argument("--failures", help="write the trials that failed at 30° to this CSV")
    args = ap.parse_args()
    try:
        specs: list[PlannerSpec] = parse_planners(args.planners)
    except ValueError as exc:
        ap.exit(2, f"bench_strike.py: {exc}\n")
    names = [spec.label for spec in specs]
    families = [f.strip() for f in args.families.split(",") if f.strip()]
    jobs = [
        (n, f, s, args.preset, not args.cold, not args.no_guard)
        for n in specs
        for f in families
        for s in range(args.first_seed, args.first_seed + args.trials)
    ]
    print(
        f"preset: {args.preset}; guard: {'off' if args.no_guard else 'on'}; "
        f"kernels: {accel.describe()}; {len(jobs)} trials on "
        f"{args.workers} worker(s)"
    )
    t0 = time.perf_counter()
    results, kinds = [], []
    with ProcessPoolExecutor(max_workers=args.workers) as pool:
        for i, (r, kind) in enumerate(pool.map(_run, jobs, chunksize=8)):
            results.append(r)
            kinds.append(kind)
            if sys.stderr.isatty() and (i % 20 == 0 or i == len(jobs) - 1):
                done = (i + 1) / len(jobs)
                eta = (time.perf_counter() - t0) * (1 - done) / done
                print(f"\r{i + 1}/{len(jobs)} trials, ETA {eta:5.0f} s", end="", file=sys.stderr)
    if sys.stderr.isatty():
        print(file=sys.stderr)
    wall = time.perf_counter() - t0
    w = max(12, *map(len, names))  # the planner column: the longest configuration
    for family in [*families, "all"] if len(families) > 1 else families:
        print(f"\nfamily: {family}")
        print(
            f"{'planner':{w}s} {'ok@15°':>20s} {'ok@30°':>20s} {'touch s':>8s} {'contacts':>8s} "
            f"{'dist m':>7s} {'µs/plan':>8s}  failures (timeout / off angle / stalled), void"
        )
        for name in names:
            rs = [r for r in results if r.planner == name and family in ("all", r.family)]
            valid = [r for r in rs if r.outcome != "void"]
            n = len(valid)
            cells = []
            for deg in (15, 30):
                p, lo, hi = wilson(sum(r.success(deg) for r in valid), n)
                cells.append(f"{p:5.2f} [{lo:4.2f}, {hi:4.2f}]")
            t = mean_ci([r.time_s for r in valid if r.outcome in ("hit", "off_angle")])[0]
            contacts = sum(r.contacts for r in valid) / max(n, 1)
            dist = sum(r.distance_m for r in valid) / max(n, 1)
            us = sum(r.plan_us * r.replans for r in rs) / max(sum(r.replans for r in rs), 1)
            off = sum(1 for r in valid if not r.success(30) and r.outcome in ("hit", "off_angle"))
            fails = [sum(r.outcome == k for r in valid) for k in ("timeout", "stalled")]
            void = len(rs) - n
            print(
                f"{name:{w}s} {cells[0]:>20s} {cells[1]:>20s} {t:8.2f} {contacts:8.3f} "
                f"{dist:7.2f} {us:8.0f}  {fails[0]} / {off} / {fails[1]}, {void}"
            )
    print(
        f"\n{len(jobs)} trials in {wall:.0f} s ({len(jobs) / wall:.1f} trials/s); "
        f"µs per replan measured under {args.workers} parallel worker(s)"
    )
    if args.breakdown:
        _breakdown(names, results, kinds)
    if args.failures:
        _write_failures(args.failures, results)
    if any(math.isnan(r.angle_deg) and r.outcome == "hit" for r in results):
        raise SystemExit("a hit without an angle: the trial runner is broken")


def _breakdown(names, results, kinds) -> None:
    """ok@30° with its Wilson interval per kind of scene (void trials left out)."""
    seen = {k[0] for k in kinds}
    groups = [g for g in BALL_KINDS if g in seen] + list(CROWD_KINDS)
    w = max(12, *map(len, names))
    print(f"\nok@30° by kind of scene (trials)\n{'planner':{w}s}", end="")
    print("".join(f" {g:>22s}" for g in groups))
    for name in names:
        row = f"{name:{w}s}"
        for g in groups:
            sel = [
                r
                for r, k in zip(results, kinds, strict=True)
                if r.planner == name and g in k and r.outcome != "void"
            ]
            if not sel:
                row += f" {'-':>22s}"
                continue
            p, lo, hi = wilson(sum(r.success(30) for r in sel), len(sel))
            row += f" {f'{p:4.2f} [{lo:4.2f}, {hi:4.2f}] ({len(sel)})':>22s}"
        print(row)


def _write_failures(path: str, results) -> None:
    """The trials that failed at 30° as CSV, written atomically (a hit is within 30°: the
    outcomes here are off_angle, timeout and stalled)."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["planner", "family", "seed", "outcome", "angle_deg", "time_s"])
    for r in results:
        if r.outcome != "void" and not r.success(30):
            w.writerow([r.planner, r.family, r.seed, r.outcome, f"{r.angle_deg:.1f}", r.time_s])
    write_text_atomic(path, buf.getvalue())
    print(f"failures written to {path}")


if __name__ == "__main__":
    main()
