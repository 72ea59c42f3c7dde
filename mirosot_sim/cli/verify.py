"""``mirosot verify``: play a replay's match again and compare every frame."""

from __future__ import annotations

import argparse
import sys

from mirosot_sim.cli.progress import COMPILING, Progress, note_if_slow
from mirosot_sim.cli.replays import describe
from mirosot_sim.replay import load


class CannotVerify(Exception):
    """The replay cannot be re-run here (one line, exit status 2)."""


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "verify",
        help="re-run a replay's match and check that every frame comes out identical",
        description="Plays the match again from the replay's metadata (league, team sizes, "
        "seed, planners and their parameters; for an env episode its env, reset seed and "
        "actions) and compares every row bit for bit, and the referee's calls. Exit status "
        "0: identical; 1: they differ (the first row and field are printed); 2: the file "
        "is not a readable replay, or its match cannot be re-run here. Where the replay was "
        "made with other versions, compiled or numpy code, or another platform, it says so "
        "first: those can play a different match from the same seed.",
    )
    p.add_argument("file", help="a replay file (.mrsreplay)")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from mirosot_sim.replay.verify import CannotRerun, rerun, verify

    replay = load(args.file)
    print(f"verify {describe(args.file, replay)}")

    def notes(lines: list[str]) -> None:
        for line in lines:
            print(f"note: {line}")
        if lines:
            print("note: so a re-run here may play a different match from the same seed")
        sys.stdout.flush()

    try:
        with note_if_slow(COMPILING):  # building the match compiles the kernels, once
            again = rerun(replay)
    except CannotRerun as exc:
        raise CannotVerify(f"cannot verify {args.file}: {exc}") from None
    with Progress(len(replay), "verify") as bar:
        verdict = verify(
            replay,
            progress=lambda rows: bar.update(rows, f"row {rows}"),
            notes=notes,
            run=again,
        )
    if verdict.identical:
        print(
            f"identical: all {verdict.rows} rows and {verdict.events} referee calls match "
            "the re-run"
        )
        return 0
    print(f"differs: {verdict.difference}")
    print(f"({verdict.rows} rows and {verdict.events} calls matched before it)")
    return 1
