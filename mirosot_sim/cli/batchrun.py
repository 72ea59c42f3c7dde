"""What ``mirosot compare`` and ``mirosot tournament`` share: backend options, the progress
bar with its ETA, running the batch and keeping what finished on Ctrl-C."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from mirosot_sim.batch import backends
from mirosot_sim.batch.engine import BatchReport, Interrupted, run_batch
from mirosot_sim.batch.records import ResultStore
from mirosot_sim.cli.progress import COMPILING, Progress, note_if_slow
from mirosot_sim.config import load_league, with_preset


def add_backend_args(p: argparse.ArgumentParser, what: str) -> None:
    p.add_argument("--out", required=True, metavar="DIR", help="folder for results and figures")
    p.add_argument("--league", default="middle", help="league name or TOML path (default middle)")
    p.add_argument(
        "--preset",
        default=None,
        help="ideal or real (or a preset TOML path): vision, radio, motors and robots as "
        "README 'Presets' describes (default: the league's own); every row records it",
    )
    p.add_argument(
        "--workers",
        type=int,
        default=backends.default_workers(),
        help=f"{what} run at once (default: every core, {backends.default_workers()})",
    )
    p.add_argument(
        "--backend",
        choices=backends.BACKENDS,
        default="local",
        help="local: a process pool on this machine (default); ray: a Ray cluster "
        "(pip install 'mirosot-sim[ray]')",
    )
    p.add_argument(
        "--address",
        default=None,
        help="--backend ray: the cluster's address (e.g. 10.0.0.5:6379 or auto); "
        "default: start a local Ray instance",
    )


def check_backend_args(args: argparse.Namespace) -> None:
    """Refuse bad options before any job runs: the league and preset load here."""
    if args.workers < 1:
        raise ValueError(f"--workers must be >= 1, got {args.workers}")
    if args.address and args.backend != "ray":
        raise ValueError("--address is for --backend ray")
    league = load_league(args.league)
    if args.preset is not None:
        league = with_preset(league, args.preset, "--preset")
    args.preset_name = league.preset.name  # what the rows will say they played under


def _clock(seconds: float) -> str:
    s = int(round(seconds))
    return (
        f"{s // 3600}:{s % 3600 // 60:02d}:{s % 60:02d}" if s >= 3600 else f"{s // 60}:{s % 60:02d}"
    )


def execute(
    jobs: Sequence, store: ResultStore, args: argparse.Namespace, unit: str
) -> tuple[BatchReport, bool]:
    """Run the batch with a progress bar; (report, interrupted)."""
    done = len(store.done() & {j.key for j in jobs})
    todo = len(jobs) - done
    print(
        f"{todo} {unit} to run ({done} already done in {store.path}) on {args.workers} "
        f"worker(s), {args.backend} backend",
        file=sys.stderr,
    )
    if todo:
        with note_if_slow(COMPILING):
            backends.warm_up(args.league)
    with Progress(max(todo, 1), unit) as bar:

        def show(n: int, total: int, wall: float) -> None:
            rate = n / wall if wall > 0 else 0.0
            eta = (total - n) / rate if rate > 0 else 0.0
            bar.update(
                n,
                f"{n}/{total} {unit}  {rate:.1f}/s  ETA {_clock(eta)}",
                force=n == total,
            )

        try:
            report = run_batch(jobs, store, args.backend, args.workers, args.address, show)
        except Interrupted as stop:
            return stop.report, True
    return report, False


def interrupted_note(report: BatchReport, store: ResultStore, unit: str) -> str:
    kept = report.skipped + report.ran
    return (
        f"mirosot: interrupted: {kept} of {report.total} {unit} kept in {store.path}; "
        "run the same command again to finish"
    )
