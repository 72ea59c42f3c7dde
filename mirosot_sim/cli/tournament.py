"""``mirosot tournament``: planner configurations play each other over many seeds."""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

from mirosot_sim.batch.plots import cross_table_plot
from mirosot_sim.batch.records import GameRecord, ResultStore, write_text_atomic
from mirosot_sim.batch.spec import parse_planners
from mirosot_sim.batch.tournament import (
    cross_table,
    game_jobs,
    markdown,
    pairings,
    standings,
    table_rows,
)
from mirosot_sim.cli.batchrun import add_backend_args, check_backend_args, execute, interrupted_note
from mirosot_sim.cli.table import format_table
from planners import list_planners


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "tournament",
        help="planner configurations play matches against each other: W/D/L, goal difference",
        description="Every pairing plays one game per seed in each colour (blue kicks off at "
        "the -x end, so the colours swap ends too). Writes DIR/results.csv (one row per "
        "game), DIR/summary.md (wins, draws, losses and goal difference per game with 95 %% "
        "intervals) and DIR/cross_table.png; running the same command again skips the "
        "games already played.",
        epilog="planners: "
        + ", ".join(list_planners())
        + "; a configuration is NAME[:KEY=VALUE[:KEY=VALUE]] (parameters belong to the "
        "team), and extra comma-separated values sweep the last parameter: "
        "bezier_like:lam=-0.8,0.3 is two players.",
    )
    p.add_argument("--planners", required=True, help="players, comma-separated")
    p.add_argument(
        "--opponents",
        default=None,
        help="play each of --planners against each of these only (default: round robin "
        "among --planners)",
    )
    p.add_argument("--seeds", type=int, default=20, help="seeds per pairing (default 20)")
    p.add_argument("--first-seed", type=int, default=0, help="first seed (default 0)")
    p.add_argument(
        "--seconds",
        type=float,
        default=300.0,
        help="match seconds per game (default 300, one half)",
    )
    add_backend_args(p, "games")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    check_backend_args(args)
    if args.seeds < 1:
        raise ValueError(f"--seeds must be >= 1, got {args.seeds}")
    if args.first_seed < 0:
        raise ValueError(f"--first-seed must be >= 0, got {args.first_seed}")
    if not (math.isfinite(args.seconds) and args.seconds > 0):
        raise ValueError(f"--seconds must be a finite number > 0, got {args.seconds}")
    players = parse_planners(args.planners)
    opponents = parse_planners(args.opponents) if args.opponents else None
    pairs = pairings(players, opponents)
    if not pairs:
        raise ValueError("no pairings: give at least two configurations (or --opponents)")
    seeds = list(range(args.first_seed, args.first_seed + args.seeds))
    jobs = game_jobs(pairs, seeds, args.seconds, args.league, args.preset)
    out = Path(args.out)
    store = ResultStore(out / "results.csv", GameRecord)
    report, stopped = execute(jobs, store, args, "games")
    records = [store.rows[j.key] for j in jobs if j.key in store.rows]
    rows = standings(pairs, records)
    errors = [r for r in records if r.status != "ok"]
    presets = ", ".join(sorted({r.preset for r in records if r.preset})) or args.preset_name
    text = markdown(rows, seeds, args.seconds, args.league, errors, presets)
    write_text_atomic(out / "summary.md", text)
    labels, table = cross_table(rows)
    cross_table_plot(labels, table, out)
    print(format_table(*table_rows(rows)))
    print(
        f"{report.ran} games played in {report.seconds:.1f} s ({report.skipped} already "
        f"done), {len(errors)} raised; results in {out}/results.csv, summary.md, "
        "cross_table.png"
    )
    if stopped:
        print(interrupted_note(report, store, "games"), file=sys.stderr)
        return 130
    return 0
