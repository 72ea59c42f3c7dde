"""Defence drills for every defending planner against one attacker: how often does the
defence concede from a seeded goal-mouth scene? (mirosot_sim/scenarios/defence.py)

Each drill places the ball in the defending team's third (at rest or rolling towards its
goal), two attackers near it, three further up, the keeper on its line and four defenders
anywhere in its half, then both teams play it out under the laws for 8 s (or to a goal,
the referee's next restart, or the ball cleared). Prints per defender the share of drills
conceded (a goal, own goals included, or a penalty kick) with its 95 % Wilson interval and
the count of every outcome; a thousand drills resolve what 20 halves cannot.

    python scripts/drill_defence.py [--defenders bezier_like,straight] [--attacker straight]
                                    [--drills 1000] [--first-seed 0] [--workers 2]
                                    [--preset ideal|real]

A defender or the attacker may be a configuration as the tournament takes it
(``bezier_like:margin=0.045``), each defender its own row.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from collections import Counter
from concurrent.futures import ProcessPoolExecutor

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)  # run from a checkout without installing

from mirosot_sim.batch.spec import PlannerSpec, parse_planners  # noqa: E402
from mirosot_sim.scenarios.defence import OUTCOMES, SECONDS, defence_drills  # noqa: E402
from mirosot_sim.scenarios.stats import wilson  # noqa: E402

CHUNK = 25  # drills per job: one match built per job


def _run(job):
    defender, attacker, seeds, preset = job
    return defence_drills(defender, attacker, seeds, preset=preset)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument(
        "--defenders",
        default="bezier_like,straight",
        help="comma-separated names or configurations NAME[:KEY=VALUE...]",
    )
    ap.add_argument("--attacker", default="straight")
    ap.add_argument("--drills", type=int, default=1000, help="drills per defender (default 1000)")
    ap.add_argument("--first-seed", type=int, default=0)
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--preset", default=None, help="ideal or real, or a TOML path")
    args = ap.parse_args()
    try:  # configurations as the tournament takes them: NAME[:KEY=VALUE...]
        names = [spec.label for spec in parse_planners(args.defenders)]
        attacker = PlannerSpec.parse(args.attacker).label
    except ValueError as exc:
        ap.exit(2, f"drill_defence.py: {exc}\n")
    if args.drills < 1 or args.workers < 1:
        ap.exit(2, "drill_defence.py: --drills and --workers must be at least 1\n")
    seeds = range(args.first_seed, args.first_seed + args.drills)
    chunks = [list(seeds[i : i + CHUNK]) for i in range(0, len(seeds), CHUNK)]
    jobs = [(d, attacker, c, args.preset) for d in names for c in chunks]
    print(f"{len(names) * args.drills} drills against {attacker} on {args.workers} worker(s)")
    t0 = time.perf_counter()
    results = []
    with ProcessPoolExecutor(max_workers=args.workers) as pool:
        for i, rs in enumerate(pool.map(_run, jobs)):
            results.extend(rs)
            if sys.stderr.isatty():
                done = (i + 1) / len(jobs)
                eta = (time.perf_counter() - t0) * (1 - done) / done
                print(f"\r{len(results)} drills, ETA {eta:5.0f} s", end="", file=sys.stderr)
    if sys.stderr.isatty():
        print(file=sys.stderr)
    heads = " ".join(f"{k:>11s}" for k in OUTCOMES)
    w = max(12, *map(len, names))  # the defender column: the longest configuration
    print(f"\n{'defender':{w}s} {'lost (goal or pen.)':>22s}  {heads}")
    for name in names:
        rs = [r for r in results if r.defender == name]
        c = Counter(r.outcome for r in rs)
        p, lo, hi = wilson(c["conceded"] + c["penalty"], len(rs))
        cells = " ".join(f"{c[k]:11d}" for k in OUTCOMES)
        print(f"{name:{w}s} {p:7.3f} [{lo:5.3f}, {hi:5.3f}]  {cells}")
    wall = time.perf_counter() - t0
    span = f"seeds {seeds.start}-{seeds.stop - 1}"
    print(f"\n{len(results)} drills of up to {SECONDS:g} s in {wall:.0f} s, {span}")


if __name__ == "__main__":
    main()
