"""Tournaments: every pairing of planner configurations over N seeds, each seed played in
both colours (blue kicks off and starts at the -x end, so swapping colours also swaps
ends; a game longer than a half swaps ends again at half time).

Results per pairing, from the first configuration's side: wins, draws and losses (shares
with 95 % Wilson intervals) and the goal difference per game (mean, 95 % normal interval).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from mirosot_sim.batch.jobs import GameJob
from mirosot_sim.batch.records import GameRecord
from mirosot_sim.batch.spec import PlannerSpec
from mirosot_sim.scenarios.stats import mean_ci, wilson

COLOURS = ("blue", "yellow")


def pairings(
    players: Sequence[PlannerSpec], opponents: Sequence[PlannerSpec] | None = None
) -> list[tuple[PlannerSpec, PlannerSpec]]:
    """Every two of ``players`` once (round robin), or each player against each of
    ``opponents``."""
    if opponents:
        return [(a, b) for a in players for b in opponents if a != b]
    return [(a, b) for i, a in enumerate(players) for b in players[i + 1 :]]


def game_jobs(
    pairs: Sequence[tuple[PlannerSpec, PlannerSpec]],
    seeds: Sequence[int],
    seconds: float,
    league: str = "middle",
    preset: str | None = None,
) -> list[GameJob]:
    """Per pairing and seed, one game in each colour, under ``preset`` (None: the
    league's)."""
    return [
        GameJob(a, b, seed, colour, seconds, league, preset)
        for a, b in pairs
        for seed in seeds
        for colour in COLOURS
    ]


@dataclass(frozen=True)
class PairingRow:
    """One pairing from ``a``'s side: games, W/D/L (share, low, high), goal difference
    per game (mean, low, high), goals for and against."""

    a: str
    b: str
    games: int
    wins: int
    draws: int
    losses: int
    win: tuple[float, float, float]
    draw: tuple[float, float, float]
    loss: tuple[float, float, float]
    goal_diff: tuple[float, float, float]
    goals_for: int
    goals_against: int
    errors: int


def standings(
    pairs: Sequence[tuple[PlannerSpec, PlannerSpec]], records: Sequence[GameRecord]
) -> list[PairingRow]:
    rows = []
    for a, b in pairs:
        mine = [r for r in records if r.a == a.label and r.b == b.label]
        ok = [r for r in mine if r.status == "ok"]
        gd = [r.a_goals - r.b_goals for r in ok]
        w, d, lo = (sum(g > 0 for g in gd), sum(g == 0 for g in gd), sum(g < 0 for g in gd))
        n = len(ok)
        rows.append(
            PairingRow(
                a.label,
                b.label,
                n,
                w,
                d,
                lo,
                wilson(w, n),
                wilson(d, n),
                wilson(lo, n),
                mean_ci(gd),
                sum(r.a_goals for r in ok),
                sum(r.b_goals for r in ok),
                len(mine) - n,
            )
        )
    return rows


def cross_table(rows: Sequence[PairingRow]) -> tuple[list[str], np.ndarray]:
    """Labels and the (k, k) mean goal difference of row against column (nan: not met)."""
    labels = list(dict.fromkeys([x for r in rows for x in (r.a, r.b)]))
    idx = {lab: i for i, lab in enumerate(labels)}
    table = np.full((len(labels), len(labels)), np.nan)
    for r in rows:
        if r.games:
            table[idx[r.a], idx[r.b]] = r.goal_diff[0]
            table[idx[r.b], idx[r.a]] = -r.goal_diff[0]
    return labels, table


def _share(iv: tuple[float, float, float]) -> str:
    p, lo, hi = iv
    return "-" if p != p else f"{p:.2f} [{lo:.2f}, {hi:.2f}]"


def _mean(iv: tuple[float, float, float]) -> str:
    m, lo, hi = iv
    return "-" if m != m else f"{m:+.2f} [{lo:+.2f}, {hi:+.2f}]"


def table_rows(rows: Sequence[PairingRow]) -> tuple[list[str], list[list[object]]]:
    head = ["A", "B", "games", "W-D-L", "win", "draw", "loss", "goal diff/game", "goals"]
    body = [
        [
            r.a,
            r.b,
            r.games,
            f"{r.wins}-{r.draws}-{r.losses}",
            _share(r.win),
            _share(r.draw),
            _share(r.loss),
            _mean(r.goal_diff),
            f"{r.goals_for}:{r.goals_against}",
        ]
        for r in rows
    ]
    return head, body


def markdown(
    rows: Sequence[PairingRow],
    seeds: Sequence[int],
    seconds: float,
    league: str,
    errors: Sequence[GameRecord],
    preset: str = "",
) -> str:
    """The summary.md of a tournament (``preset``: what the games played under)."""
    seed_text = f"{seeds[0]}–{seeds[-1]}" if seeds else "none"
    where = f", preset {preset}" if preset else ""
    out = [
        "# Tournament",
        "",
        f"{league} league{where}; each pairing played over seeds {seed_text}, every seed in "
        "both "
        f"colours (and so at both ends), games of {seconds:g} s. Figures from A's side: "
        "shares of wins, draws and losses with 95 % Wilson intervals; goal difference per "
        "game with a 95 % normal interval.",
        "",
    ]
    head, body = table_rows(rows)
    out.append("| " + " | ".join(head) + " |")
    out.append("|" + "---|" * len(head))
    out += ["| " + " | ".join(str(c) for c in row) + " |" for row in body]
    if errors:
        out += ["", "## Games that raised", ""]
        out += [f"- {e.a} vs {e.b} seed {e.seed} ({e.a_colour})" for e in errors]
        out += ["", "Full tracebacks are in the results file's `error` column."]
    return "\n".join(out) + "\n"
