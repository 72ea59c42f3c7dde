"""The comparison's and the tournament's figures, drawn with matplotlib (Agg) to PNG."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from mirosot_sim.batch.records import TrialRecord


def _plt():
    import matplotlib

    matplotlib.use("Agg")  # files only: no display needed
    import matplotlib.pyplot as plt

    return plt


def _by_suite(records: Sequence[TrialRecord]) -> dict[str, dict[str, list[TrialRecord]]]:
    out: dict[str, dict[str, list[TrialRecord]]] = {}
    for r in records:
        if r.status == "ok":
            out.setdefault(r.suite, {}).setdefault(r.planner, []).append(r)
    return out


def _save(fig, path: Path) -> Path:
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    _plt().close(fig)
    return path


def compare_plots(records: Sequence[TrialRecord], rows: Sequence, out: Path) -> list[Path]:
    """time_to_target.png (box plots), success_rate.png (with 95 % intervals) and
    clearance_cdf.png, one panel per suite."""
    plt = _plt()
    suites = _by_suite(records)
    if not suites:
        return []
    n = len(suites)
    paths = []
    fig, axes = plt.subplots(1, n, figsize=(max(5.0, 0.9 * _most(suites)) * n, 4), squeeze=False)
    for ax, (suite, groups) in zip(axes[0], suites.items(), strict=True):
        data = [[r.time_s for r in rs if r.success] for rs in groups.values()]
        ax.boxplot([d if d else [np.nan] for d in data], tick_labels=list(groups))
        ax.set_title(f"{suite}: time to target (successes)")
        ax.set_ylabel("s")
        ax.tick_params(axis="x", rotation=30)
    paths.append(_save(fig, out / "time_to_target.png"))

    fig, axes = plt.subplots(1, n, figsize=(max(5.0, 0.9 * _most(suites)) * n, 4), squeeze=False)
    for ax, suite in zip(axes[0], suites, strict=True):
        mine = [r for r in rows if r.suite == suite]
        p = np.array([r.success[0] for r in mine])
        err = np.array([[r.success[0] - r.success[1], r.success[2] - r.success[0]] for r in mine])
        ax.bar(range(len(mine)), p, yerr=err.T, capsize=4, color="tab:blue")
        ax.set_xticks(range(len(mine)), [r.planner for r in mine], rotation=30, ha="right")
        ax.set_ylim(0, 1)
        ax.set_title(f"{suite}: success rate (95 % CI)")
    paths.append(_save(fig, out / "success_rate.png"))

    fig, axes = plt.subplots(1, n, figsize=(5.5 * n, 4), squeeze=False)
    for ax, (suite, groups) in zip(axes[0], suites.items(), strict=True):
        for planner, rs in groups.items():
            c = np.sort([r.min_clearance_m for r in rs if np.isfinite(r.min_clearance_m)])
            if len(c):
                ax.step(c, np.arange(1, len(c) + 1) / len(c), where="post", label=planner)
        ax.axvline(0.0, color="grey", lw=0.8)
        ax.set_xlabel("minimum gap to another robot's body (m; 0 = touching)")
        ax.set_ylabel("share of trials")
        ax.set_title(f"{suite}: clearance CDF")
        ax.legend(fontsize=7)
    paths.append(_save(fig, out / "clearance_cdf.png"))
    return paths


def _most(suites: dict) -> int:
    return max(len(g) for g in suites.values())


def cross_table_plot(labels: Sequence[str], table: np.ndarray, out: Path) -> Path:
    """cross_table.png: mean goal difference per game of each row against each column."""
    plt = _plt()
    k = len(labels)
    fig, ax = plt.subplots(figsize=(2.0 + 1.1 * k, 1.5 + 0.9 * k))
    lim = max(float(np.nanmax(np.abs(table))) if np.isfinite(table).any() else 1.0, 0.5)
    im = ax.imshow(table, cmap="RdBu", vmin=-lim, vmax=lim)
    ax.set_xticks(range(k), labels, rotation=30, ha="right")
    ax.set_yticks(range(k), labels)
    for i in range(k):
        for j in range(k):
            if np.isfinite(table[i, j]):
                dark = abs(table[i, j]) > lim / 2  # white on the deep colours
                colour = "white" if dark else "black"
                ax.text(j, i, f"{table[i, j]:+.2f}", ha="center", va="center", color=colour)
    ax.set_title("goal difference per game (row against column)")
    fig.colorbar(im, ax=ax, shrink=0.8)
    return _save(fig, out / "cross_table.png")
