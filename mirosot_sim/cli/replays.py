"""Shared bits of the commands that read or write replays: clocks, sizes, descriptions."""

from __future__ import annotations

import argparse
import math
import os

from mirosot_sim.replay import Replay


def clock(seconds: float) -> str:
    m, s = divmod(int(seconds), 60)
    return f"{m}:{s:02d}"


def positive(name: str):
    """An argparse type: a finite number > 0."""

    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be a number, got {text!r}") from None
        if not (math.isfinite(value) and value > 0):
            raise argparse.ArgumentTypeError(f"{name} must be a finite number > 0, got {text}")
        return value

    return parse


def describe(path: str | os.PathLike, replay: Replay) -> str:
    """One line: what the replay holds."""
    m = replay.meta
    sizes = replay.team_sizes
    what = f"{m['league']['name']} league {sizes['blue']} v {sizes['yellow']}"
    if m.get("source") == "env":
        who = f"env {m.get('env', {}).get('id')} episode"
    else:
        who = f"blue {m['planners']['blue']} v yellow {m['planners']['yellow']}"
    return (
        f"{path}: {len(replay)} rows ({clock(replay.start)}-{clock(replay.end)}), {what}, "
        f"{who}, seed {m.get('seed')}"
    )


def megabytes(path: str | os.PathLike) -> str:
    return f"{os.path.getsize(path) / 1e6:.1f} MB"
