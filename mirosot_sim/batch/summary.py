"""Per planner and suite: the success rate and the mean of every metric, each with its 95 %
interval (Wilson for shares, normal for means), as rows and as Markdown."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from mirosot_sim.batch.records import TrialRecord
from mirosot_sim.scenarios.stats import mean_ci, wilson

# (column, heading, unit, which trials it is averaged over)
METRICS = (
    ("time_s", "time to target", "s", "successes"),
    ("distance_m", "distance", "m", "all"),
    ("heading_err_deg", "heading error on arrival", "°", "arrivals"),
    ("contacts", "robot contacts", "", "all"),
    ("contact_impulse", "contact impulse", "N·s", "all"),
    ("min_clearance_m", "min clearance", "m", "with other robots"),
    ("max_curvature", "max curvature", "1/m", "all"),
    ("plan_us_mean", "plan time mean", "µs", "all"),
    ("plan_us_p95", "plan time p95", "µs", "all"),
)

Interval = tuple[float, float, float]  # (value, low, high)


@dataclass(frozen=True)
class Row:
    """One suite and planner: trial counts, the success share and each metric's mean."""

    suite: str
    planner: str
    trials: int  # finished without raising
    void: int
    errors: int
    success: Interval
    metrics: dict[str, Interval]


def summarise(records: Sequence[TrialRecord]) -> list[Row]:
    """Rows in the order suites and planners first appear in ``records``."""
    groups: dict[tuple[str, str], list[TrialRecord]] = {}
    for r in records:
        groups.setdefault((r.suite, r.planner), []).append(r)
    rows = []
    for (suite, planner), rs in groups.items():
        ok = [r for r in rs if r.status == "ok"]
        judged = [r for r in ok if r.success is not None]
        hits = [r for r in judged if r.success]
        metrics = {}
        for col, *_, over in METRICS:
            pool = hits if over == "successes" else ok
            metrics[col] = mean_ci([float(getattr(r, col)) for r in pool])
        rows.append(
            Row(
                suite,
                planner,
                len(ok),
                len(ok) - len(judged),
                len(rs) - len(ok),
                wilson(len(hits), len(judged)),
                metrics,
            )
        )
    return rows


def fmt(iv: Interval, digits: int = 2) -> str:
    """``mean [low, high]``, or ``-`` where there is nothing to average."""
    v, lo, hi = iv
    if math.isnan(v):
        return "-"
    return f"{v:.{digits}f} [{lo:.{digits}f}, {hi:.{digits}f}]"


def _digits(col: str) -> int:
    return 0 if col.startswith("plan_us") else 3 if col in ("min_clearance_m",) else 2


def markdown(
    rows: Sequence[Row],
    workers: int,
    backend: str,
    errors: Sequence[TrialRecord],
    league: str = "",
    preset: str = "",
) -> str:
    """The summary.md of a comparison (``league`` and ``preset``: what it played on)."""
    parts = [f"{league} league" if league else "", f"preset {preset}" if preset else ""]
    where = ", ".join(p for p in parts if p)
    out = [
        "# Planner comparison",
        "",
        *([f"{where[0].upper()}{where[1:]}.", ""] if where else []),
        "Each cell: the mean (success: the share) and its 95 % confidence interval "
        "(Wilson score interval for success, normal interval for means). Time to target is "
        "averaged over successful trials, heading error over trials that arrived, clearance "
        "over trials with other robots; void trials (another robot touched the ball first) "
        "are left out of the success rate.",
        "",
        f"Planning times are wall-clock and were measured under parallel load: {workers} "
        f"trial(s) running at once ({backend} backend) on this machine.",
    ]
    for suite in dict.fromkeys(r.suite for r in rows):
        out += ["", f"## Suite `{suite}`", ""]
        head = ["planner", "trials", "void", "errors", "success"]
        head += [f"{h} ({u})" if u else h for _, h, u, _ in METRICS]
        out.append("| " + " | ".join(head) + " |")
        out.append("|" + "---|" * len(head))
        for r in (r for r in rows if r.suite == suite):
            cells = [f"`{r.planner}`", str(r.trials), str(r.void), str(r.errors), fmt(r.success)]
            cells += [fmt(r.metrics[c], _digits(c)) for c, *_ in METRICS]
            out.append("| " + " | ".join(cells) + " |")
    if errors:
        out += ["", "## Trials that raised", ""]
        out += [f"- `{e.suite}` `{e.planner}` seed {e.seed}: {_last_line(e.error)}" for e in errors]
        out += ["", "Full tracebacks are in the results file's `error` column."]
    return "\n".join(out) + "\n"


def _last_line(text: str) -> str:
    lines = [ln for ln in text.strip().splitlines() if ln.strip()]
    return lines[-1] if lines else "?"


def table_rows(rows: Sequence[Row]) -> tuple[list[str], list[list[object]]]:
    """A compact table for the terminal: headers and rows."""
    head = ["suite", "planner", "n", "success [95% CI]", "time s", "contacts", "clear m", "µs/plan"]
    body = []
    for r in rows:
        m = r.metrics
        body.append(
            [
                r.suite,
                r.planner,
                r.trials,
                fmt(r.success),
                fmt(m["time_s"]),
                fmt(m["contacts"]),
                fmt(m["min_clearance_m"], 3),
                fmt(m["plan_us_mean"], 0),
            ]
        )
    return head, body
