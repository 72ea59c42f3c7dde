"""mirosot compare and mirosot tournament: outputs, resume, one-line errors with exit 2."""

from __future__ import annotations

import csv
import re
import tempfile
from pathlib import Path

import pytest

from mirosot_sim.cli import main
from mirosot_sim.match import Match
from mirosot_sim.replay import load
from mirosot_sim.replay.verify import verify
from planners import list_planners

PNG = b"\x89PNG\r\n\x1a\n"
INTERVAL = re.compile(r"\d\.\d+ \[-?\d\.\d+, \d\.\d+\]")


def _rows(path: Path) -> list[dict]:
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def test_compare_writes_results_a_summary_with_intervals_and_plots(tmp_path, capsys):
    args = ["compare", "--planners", "bezier_like:lam=-1,0,straight", "--suite", "strike,pose"]
    args += ["--trials", "2", "--workers", "1", "--out", str(tmp_path)]
    assert main(args) == 0
    rows = _rows(tmp_path / "results.csv")
    assert len(rows) == 2 * 3 * 2
    assert {r["planner"] for r in rows} == {
        "bezier_like:lam=-1.0",
        "bezier_like:lam=0.0",
        "straight",
    }
    summary = (tmp_path / "summary.md").read_text()
    assert "## Suite `strike`" in summary and "## Suite `pose`" in summary
    assert "95 %" in summary and "parallel load: 1 trial(s)" in summary
    table = [ln for ln in summary.splitlines() if ln.startswith("| `straight`")]
    assert len(table) == 2 and all(len(INTERVAL.findall(ln)) >= 5 for ln in table)
    for name in ("time_to_target", "success_rate", "clearance_cdf"):
        assert (tmp_path / f"{name}.png").read_bytes()[:8] == PNG
    assert "bezier_like:lam=-1.0" in capsys.readouterr().out

    capsys.readouterr()
    assert main([*args[:-4], "--trials", "3", "--workers", "1", "--out", str(tmp_path)]) == 0
    err = capsys.readouterr().err
    assert "6 trials to run (12 already done" in err
    assert len(_rows(tmp_path / "results.csv")) == 18


@pytest.mark.parametrize(
    "args, words",
    [
        (["compare", "--planners", "bezier,warp_drive"], list_planners()),
        (["compare", "--planners", "bezier_like:speed=3"], ["lam", "ahead_gain"]),
        (["compare", "--suite", "slalom"], ["strike", "pose", "passage", "wall", "fig4"]),
        (["tournament", "--planners", "apf,telepathy"], list_planners()),
        (["tournament", "--planners", "straight:lam=1"], ["num_points"]),
        (["compare", "--suite", "pose:min_distance=9"], ["no start and target"]),
    ],
)
def test_an_unknown_planner_suite_or_parameter_exits_2_listing_the_valid_ones(
    tmp_path, capsys, args, words
):
    assert main([*args, "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "Traceback" not in err
    assert all(w in err for w in words), err
    assert not (tmp_path / "results.csv").exists()


def test_tournament_plays_both_colours_per_seed_and_writes_the_table(tmp_path, capsys):
    args = ["tournament", "--planners", "bezier_like:lam=-0.8,0.3", "--opponents", "straight"]
    args += ["--seeds", "1", "--seconds", "2", "--league", "small", "--workers", "1"]
    assert main([*args, "--out", str(tmp_path)]) == 0
    rows = _rows(tmp_path / "results.csv")
    pairs = {(r["a"], r["b"], r["a_colour"]) for r in rows}
    assert pairs == {
        (a, "straight", c)
        for a in ("bezier_like:lam=-0.8", "bezier_like:lam=0.3")
        for c in ("blue", "yellow")
    }
    summary = (tmp_path / "summary.md").read_text()
    assert "| bezier_like:lam=0.3 | straight | 2 |" in summary
    assert re.search(r"[+-]\d\.\d\d \[[+-]\d\.\d\d, [+-]\d\.\d\d\]", summary)
    assert (tmp_path / "cross_table.png").read_bytes()[:8] == PNG
    capsys.readouterr()
    assert main([*args, "--out", str(tmp_path)]) == 0  # all played: nothing runs again
    assert "0 games to run (4 already done" in capsys.readouterr().err


def test_a_replay_of_two_configurations_of_one_planner_verifies():
    match = Match.from_config(
        "small", blue="bezier_like:lam=-0.8", yellow="bezier_like:lam=0.3", record=True
    )
    match.run(seconds=1)
    path = Path(tempfile.mkdtemp()) / "m.mrsreplay"
    match.recorder.save(path)
    assert verify(load(path)).identical


def test_ctrl_c_keeps_the_finished_trials_writes_the_summary_and_exits_130(
    tmp_path, capsys, monkeypatch
):
    from mirosot_sim.batch import engine

    real = engine.backends.run

    def interrupted_after_two(jobs, *args):
        for i, rec in enumerate(real(jobs, *args)):
            if i == 2:
                raise KeyboardInterrupt  # as Ctrl-C does, in the loop
            yield rec

    monkeypatch.setattr(engine.backends, "run", interrupted_after_two)
    args = ["compare", "--planners", "straight", "--trials", "5", "--workers", "1"]
    assert main([*args, "--out", str(tmp_path)]) == 130
    assert "interrupted: 2 of 5 trials kept" in capsys.readouterr().err
    assert len(_rows(tmp_path / "results.csv")) == 2
    assert "| `straight` | 2 |" in (tmp_path / "summary.md").read_text()


def test_compare_and_tournament_play_under_the_preset_asked_for_and_record_it(tmp_path, capsys):
    args = ["compare", "--planners", "bezier_like", "--suite", "strike", "--trials", "3"]
    args += ["--workers", "1", "--out", str(tmp_path)]
    assert main(args) == 0
    assert main([*args, "--preset", "real"]) == 0  # the same folder: other trials, not redone
    rows = _rows(tmp_path / "results.csv")
    by = {p: [r for r in rows if r["preset"] == p] for p in ("ideal", "real")}
    assert len(by["ideal"]) == 3 and len(by["real"]) == 3
    # the striker saw through the camera's delay and drove the real motors: other figures
    key = ("time_s", "distance_m", "angle_deg")
    assert [tuple(r[k] for k in key) for r in by["ideal"]] != [
        tuple(r[k] for k in key) for r in by["real"]
    ]
    assert "preset real" in (tmp_path / "summary.md").read_text()

    games = ["tournament", "--planners", "bezier_like", "--opponents", "straight", "--seeds", "1"]
    games += ["--seconds", "1", "--league", "small", "--workers", "1", "--preset", "real"]
    assert main([*games, "--out", str(tmp_path / "cup")]) == 0
    assert {r["preset"] for r in _rows(tmp_path / "cup" / "results.csv")} == {"real"}
    assert "small league, preset real" in (tmp_path / "cup" / "summary.md").read_text()


@pytest.mark.parametrize("command", ["compare", "tournament"])
def test_an_unknown_preset_exits_2_before_anything_runs(tmp_path, capsys, command):
    args = [command, "--planners", "bezier,straight", "--preset", "martian"]
    assert main([*args, "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "Traceback" not in err
    assert "martian" in err and "--preset" in err, err
    assert not (tmp_path / "results.csv").exists()
