"""``mirosot match``: a headless match with a progress bar and a summary table."""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections import Counter
from pathlib import Path

from mirosot_sim.cli.progress import COMPILING, Progress, note_if_slow
from mirosot_sim.cli.replays import clock, megabytes
from mirosot_sim.cli.table import format_table
from mirosot_sim.match import Match, MatchResult
from mirosot_sim.state import TEAMS
from planners import list_planners


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "match",
        help="play a headless match and print the score, events and team statistics",
        description="Two teams under the referee; every robot replans with its planner every "
        "control frame (60 Hz). Planners: " + ", ".join(list_planners()) + " (one per team, "
        "or a comma list with one per robot).",
    )
    p.add_argument("--league", default="middle", help="league name or TOML path (default middle)")
    p.add_argument(
        "--blue",
        default="bezier_like",
        help="blue's planner (default bezier_like), with parameters of its own if wanted: "
        "bezier_like:lam=-0.8",
    )
    p.add_argument("--yellow", default="bezier", help="yellow's planner (default bezier)")
    p.add_argument(
        "--seconds",
        type=float,
        default=None,
        help="match seconds to play (default: to full time, 2 x 5 min)",
    )
    p.add_argument("--seed", type=int, default=0, help="random seed (vision noise), default 0")
    p.add_argument(
        "--preset",
        default=None,
        help="ideal or real (or a preset TOML path): vision, radio, motors and robots as "
        "real teams get them (default: the league's, ideal)",
    )
    p.add_argument(
        "--json",
        action="store_true",
        help="print only the result, as JSON, to stdout (progress goes to stderr)",
    )
    p.add_argument(
        "--replay",
        metavar="FILE",
        default=None,
        help="record the match to a replay file (e.g. match.mrsreplay) for 'mirosot render', "
        "'watch' and 'verify'",
    )
    p.add_argument(
        "--watch",
        action="store_true",
        help="follow the match in a window as it is played (real time; space pauses, +/- "
        "speed, q quits and ends the match there)",
    )
    p.add_argument("--width", type=int, default=900, help="--watch window width (default 900)")
    p.add_argument("--max-frames", type=int, default=None, help=argparse.SUPPRESS)  # for tests
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    if args.seconds is not None and not (math.isfinite(args.seconds) and args.seconds >= 0):
        raise ValueError(f"--seconds must be a finite number >= 0, got {args.seconds}")
    if args.seed < 0:
        raise ValueError(f"--seed must be >= 0, got {args.seed}")
    if args.replay is not None:
        check_writable(args.replay)
    with note_if_slow(COMPILING):
        match = Match.from_config(
            args.league,
            blue=args.blue,
            yellow=args.yellow,
            seed=args.seed,
            record=args.replay is not None,
            preset=args.preset,
            preset_source="--preset",
        )
    try:
        result = watch(match, args) if args.watch else play(match, args.seconds)
    finally:  # an interrupted match still leaves its replay so far
        if args.replay is not None:
            outcome = {"score": match.referee.score, "finished": match.finished}
            replay = match.recorder.save(args.replay, result=outcome)
            print(
                f"replay: {args.replay} ({len(replay)} rows, {megabytes(args.replay)})",
                file=sys.stderr,
            )
    if args.json:
        print(json.dumps(result.to_dict(), indent=2, allow_nan=False))
    else:
        print(summary(result))
    return 0


def check_writable(path: str) -> None:
    """Fail before playing, not after, when the replay cannot be written."""
    parent = Path(path).resolve().parent
    if not parent.is_dir():
        raise FileNotFoundError(f"--replay {path}: no such directory {parent}")
    if Path(path).is_dir():
        raise ValueError(f"--replay {path} is a directory")


def play(match: Match, seconds: float | None) -> MatchResult:
    """The match headless, with a progress bar."""
    rules = match.world.league.rules
    total = rules.half_seconds * rules.halves if seconds is None else seconds
    total = min(total, rules.half_seconds * rules.halves)
    with Progress(total, "match") as bar:

        def show(sim: float, wall: float) -> None:
            score = match.referee.score
            bar.update(
                sim,
                f"{clock(sim)}  blue {score['blue']}-{score['yellow']} yellow  "
                f"{sim / max(wall, 1e-9):5.1f}x real time",
            )

        return match.run(seconds=seconds, progress=show)


def watch(match: Match, args: argparse.Namespace) -> MatchResult:
    """The match in a window, in step with it; closing the window ends the match there."""
    from mirosot_sim.render import Renderer, Window, follow

    renderer = Renderer.for_league(match.world.league, width=args.width)
    with Window(renderer, title="mirosot match") as window:
        follow(window, match, until=args.seconds, max_frames=args.max_frames)
    return match.result()


def speed(result: MatchResult) -> str:
    return f"{result.real_time_factor:.1f}x" if result.wall_seconds > 0 else "-"


def planner_label(result: MatchResult, team: str) -> str:
    """The team's planner(s) and any parameters of its own: ``bezier_like:lam=-0.8``."""
    params = result.extra.get("team_params", {}).get(team, {})
    return result.planners[team] + "".join(f":{k}={v}" for k, v in params.items())


def summary(result: MatchResult) -> str:
    """The score line, a per-team table and the referee's calls."""
    s = result.score
    head = (
        f"{result.league} league  blue ({planner_label(result, 'blue')}) {s['blue']} - "
        f"{s['yellow']} yellow ({planner_label(result, 'yellow')})  "
        f"{clock(result.sim_seconds)} played in {result.wall_seconds:.1f} s "
        f"({speed(result)} real time), seed {result.seed}, preset {result.preset}"
    )
    rows = []
    for t in TEAMS:
        st = result.stats[t]
        rows.append(
            [
                t,
                planner_label(result, t),
                st["goals"],
                st["shots"],
                f"{100 * st['possession']:.0f}%",
                st["distance_m"],
                st["collisions"],
                st["planner_us_per_replan"],
            ]
        )
    table = format_table(
        [
            "team",
            "planner",
            "goals",
            "shots",
            "possession",
            "distance m",
            "collisions",
            "plan µs/replan",
        ],
        rows,
    )
    kinds = Counter(e["kind"] for e in result.events)
    calls = "referee: " + (", ".join(f"{k} {n}" for k, n in sorted(kinds.items())) or "no calls")
    return "\n".join([head, table, calls])
