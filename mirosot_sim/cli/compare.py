"""``mirosot compare``: planner configurations on scenario suites, in parallel."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from mirosot_sim.batch.jobs import trial_jobs
from mirosot_sim.batch.plots import compare_plots
from mirosot_sim.batch.records import ResultStore, TrialRecord, write_text_atomic
from mirosot_sim.batch.spec import expand, parse_grid, parse_planners, parse_value
from mirosot_sim.batch.summary import markdown, summarise, table_rows
from mirosot_sim.cli.batchrun import add_backend_args, check_backend_args, execute, interrupted_note
from mirosot_sim.cli.table import format_table
from mirosot_sim.scenarios.suites import Suite, available_suites, load_suite
from planners import list_planners

DEFAULT_PLANNERS = "bezier,bezier_like,jolly_cubic,apf,univector,straight"


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "compare",
        help="compare planners on scenario suites in the physics (success, time, contacts...)",
        description="Every trial plays one seeded scene in the physics world through the "
        "planner and the project's controller. Writes DIR/results.csv (one row per trial), "
        "DIR/summary.md (per planner: success rate and every metric's mean with 95 %% "
        "intervals) and PNG figures; running the same command again skips the trials "
        "already done.",
        epilog="planners: "
        + ", ".join(list_planners())
        + "; a configuration is NAME[:KEY=VALUE[:KEY=VALUE]], and extra comma-separated "
        "values sweep the last parameter: bezier_like:lam=-1,-0.8,-0.5,0. suites: "
        + ", ".join(available_suites())
        + " (configs/scenarios/NAME.toml), with parameters the same way: pose:max_others=2.",
    )
    p.add_argument(
        "--planners",
        default=DEFAULT_PLANNERS,
        help=f"planner configurations, comma-separated (default {DEFAULT_PLANNERS})",
    )
    p.add_argument("--suite", default="strike", help="suite(s), comma-separated (default strike)")
    p.add_argument("--trials", type=int, default=200, help="seeded scenes per suite (default 200)")
    p.add_argument("--first-seed", type=int, default=0, help="seed of the first scene (default 0)")
    add_backend_args(p, "trials")
    p.set_defaults(run=run)


def parse_suites(text: str) -> list[Suite]:
    """``strike,pose:max_others=2`` → suites (sweeps expand as for planners)."""
    grid = parse_grid(text, available_suites(), "suite")
    out = []
    for name, params in expand(grid, lambda _n, _k, v: parse_value(v)):
        out.append(load_suite(name, dict(params)))
    return out


def run(args: argparse.Namespace) -> int:
    check_backend_args(args)
    if args.trials < 1:
        raise ValueError(f"--trials must be >= 1, got {args.trials}")
    if args.first_seed < 0:
        raise ValueError(f"--first-seed must be >= 0, got {args.first_seed}")
    specs = parse_planners(args.planners)
    suites = parse_suites(args.suite)
    for suite in suites:  # parameters no scene fits: refuse now, not once per trial
        suite.scene(args.first_seed)
    seeds = range(args.first_seed, args.first_seed + args.trials)
    jobs = trial_jobs(suites, specs, seeds, args.league, args.preset)
    out = Path(args.out)
    store = ResultStore(out / "results.csv", TrialRecord)
    report, stopped = execute(jobs, store, args, "trials")
    records = [store.rows[j.key] for j in jobs if j.key in store.rows]
    rows = summarise(records)
    errors = [r for r in records if r.status != "ok"]
    workers = sorted({r.workers for r in records})
    backend = ", ".join(sorted({r.backend for r in records}))
    presets = ", ".join(sorted({r.preset for r in records if r.preset})) or args.preset_name
    text = markdown(rows, _join(workers), backend, errors, args.league, presets)
    write_text_atomic(out / "summary.md", text)
    if records:
        compare_plots(records, rows, out)
    print(format_table(*table_rows(rows)))
    print(
        f"{report.ran} trials run in {report.seconds:.1f} s ({report.skipped} already done), "
        f"{len(errors)} raised; planning times measured with {_join(workers)} trial(s) "
        f"running at once; results in {out}/results.csv, summary.md and PNGs",
    )
    if stopped:
        print(interrupted_note(report, store, "trials"), file=sys.stderr)
        return 130
    return 0


def _join(values: list) -> str:
    return "/".join(str(v) for v in values) if values else "0"
