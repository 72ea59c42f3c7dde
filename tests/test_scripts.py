"""The scripts run as documented (what they measure is checked elsewhere; no timing here)."""

from __future__ import annotations

import csv
import os
import subprocess
import sys
from pathlib import Path

from mirosot_sim.scenarios import StrikeRunner, strike_scenes

SCRIPTS = Path(__file__).resolve().parents[1] / "scripts"


def run(*args: str) -> str:
    env = dict(os.environ, MPLBACKEND="Agg", SDL_VIDEODRIVER="dummy")
    r = subprocess.run(
        [sys.executable, *args], capture_output=True, text=True, env=env, timeout=600
    )
    assert r.returncode == 0, r.stderr
    return r.stdout


def test_paper_figures_writes_four_pngs_and_the_table(tmp_path):
    out = run(str(SCRIPTS / "paper_figures.py"), "--out", str(tmp_path))
    pngs = sorted(p.name for p in tmp_path.iterdir())
    assert pngs == [
        "fig2_bezier_path.png",
        "fig3_motion_control.png",
        "fig4_bezier_like.png",
        "fig5_bezier_like.png",
    ]
    for name in pngs:
        assert (tmp_path / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    rows = [line.split() for line in out.splitlines() if line.startswith(("fig2/4", "fig5"))]
    assert [(r[0], r[1]) for r in rows] == [
        ("fig2/4", "+0.0"),
        ("fig2/4", "-0.8"),
        ("fig5", "+0.0"),
        ("fig5", "-0.8"),
    ]
    chord = ((800 - 300) ** 2 + (700 - 100) ** 2) ** 0.5
    assert all(float(r[2]) > chord for r in rows)  # a curve is longer than its chord


def test_benchmarks_run(tmp_path):
    out = run(str(SCRIPTS / "bench_physics.py"), "--frames", "60", "--repeat", "1")
    assert "middle" in out and "x bare" in out
    out = run(
        str(SCRIPTS / "bench_match.py"), "--league", "small", "--seconds", "1",
        "--seeds", "1,2", "--preset", "real",
    )  # fmt: skip
    assert "x real time" in out and "bare physics" in out and "mean over 2 matches" in out
    assert "preset real" in out and "per 10 min of play" in out and "opponent contacts" in out
    assert "not-clear paths" in out and "separations" in out
    out = run(
        str(SCRIPTS / "bench_strike.py"), "--trials", "2", "--families", "open",
        "--planners", "bezier", "--workers", "1", "--preset", "real", "--cold",
    )  # fmt: skip
    assert "preset: real" in out and "ok@15°" in out
    out = run(
        str(SCRIPTS / "bench_render.py"), "--seconds", "1", "--frames", "20", "--widths", "200"
    )
    assert "draw()" in out and "bare pitch" in out
    out = run(
        str(SCRIPTS / "bench_video.py"), "--league", "small", "--seconds", "2", "--width", "200"
    )
    assert "drawing alone" in out and "x real time" in out and "bytes a row" in out
    out = run(
        str(SCRIPTS / "bench_env.py"), "--steps", "20", "--vec-steps", "10", "--repeat", "1",
        "--frames", "5",
    )  # fmt: skip
    assert "Match3v3-v0" in out and "async x 2" in out and "x rSoccer" in out
    assert "rendering:" in out and "frames/s" in out
    out = run(str(SCRIPTS / "bench_batch.py"), "--trials", "2", "--planners", "straight")
    assert "trials/s" in out and "vs 1 worker" in out and "DIFFERENT" not in out
    out = run(str(SCRIPTS / "bench_planners.py"), "--repeats", "3")
    assert "kernels:" in out and "bezier_like" in out and "joint call" in out
    if "compiled by numba" in out:  # the numpy reference is timed beside the kernels
        assert "bezier_like numpy" in out and "(numpy:" in out


def test_bench_strike_lists_the_trials_that_failed_and_breaks_them_down(tmp_path):
    """--failures names exactly the trials that failed at 30° (checked against the runner
    itself on the same scenes); --breakdown prints a row per planner over the kinds."""
    failures = tmp_path / "new" / "failed.csv"  # its folder made as needed
    out = run(
        str(SCRIPTS / "bench_strike.py"), "--trials", "4", "--families", "open,wall",
        "--planners", "straight", "--workers", "1", "--breakdown", "--failures", str(failures),
    )  # fmt: skip
    breakdown = out.split("by kind of scene")[1].splitlines()
    header = breakdown[1]
    assert any(k in header for k in ("side wall", "end wall", "corner")), header
    assert "at rest" in header or "rolling" in header
    assert breakdown[2].startswith("straight ")
    rows = list(csv.DictReader(failures.open()))
    runner = StrikeRunner("straight")
    expected = set()
    for family in ("open", "wall"):
        for scene in strike_scenes(4, family):
            r = runner.run(scene)
            if r.outcome != "void" and not r.success(30):
                expected.add((family, scene.seed))
    assert expected  # the straight baseline fails some of any 8 scenes: not a vacuous check
    assert {(r["family"], int(r["seed"])) for r in rows} == expected
    assert all(r["outcome"] in ("off_angle", "timeout", "stalled") for r in rows)
    assert [p.name for p in failures.parent.iterdir()] == ["failed.csv"]  # no temporary left


def test_bench_strike_takes_configurations_and_refuses_bad_ones():
    """A planner with parameters is its own row (two of one planner, two rows); an unknown
    planner or parameter exits 2 with one line, before any trial runs."""
    out = run(
        str(SCRIPTS / "bench_strike.py"), "--trials", "1", "--families", "open",
        "--planners", "straight,straight:margin=0.0", "--workers", "1",
    )  # fmt: skip
    rows = [line.split()[0] for line in out.split("family: open")[1].splitlines()[2:4]]
    assert rows == ["straight", "straight:margin=0.0"]
    for bad, said in (("nope", "unknown planner 'nope'"), ("bezier:margn=1", "'margn'")):
        r = subprocess.run(
            [sys.executable, str(SCRIPTS / "bench_strike.py"), "--planners", bad],
            capture_output=True, text=True, timeout=120,
        )  # fmt: skip
        assert r.returncode == 2 and said in r.stderr, r.stderr
        assert "Traceback" not in r.stderr and len(r.stderr.strip().splitlines()) == 1


def test_draw_strikes_draws_the_trials_it_is_given_and_rejects_bad_input(tmp_path):
    """A PNG of the named trials, one line each on stdout; a bad scene, a missing CSV or a
    bad row exit 2 with one line and write nothing."""
    out_png = tmp_path / "strikes.png"
    script = str(SCRIPTS / "draw_strikes.py")
    out = run(script, "--scenes", "open:0,wall:1", "--planner", "straight", "--out", str(out_png))
    assert out_png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    lines = out.splitlines()
    assert lines[0] == f"2 trials drawn to {out_png}"
    runner = StrikeRunner("straight")
    for line, (family, seed) in zip(lines[1:], (("open", 0), ("wall", 1)), strict=True):
        r = runner.run(strike_scenes(1, family, first_seed=seed)[0])
        assert line.split()[:4] == ["straight", family, str(seed), r.outcome]
    bad_csv = tmp_path / "bad.csv"
    bad_csv.write_text("planner,family,seed\nstraight,open,x\n")
    env = dict(os.environ, MPLBACKEND="Agg", SDL_VIDEODRIVER="dummy")
    for args, needle in (
        (["--scenes", "open:x"], "'open:x' is not family:seed"),
        (["--scenes", "field:3"], "unknown family 'field'"),
        (["--scenes", "open:3", "--planner", "nope"], "unknown planner 'nope'"),
        (["--failures", str(tmp_path / "missing.csv")], "missing.csv"),
        (["--failures", str(bad_csv)], "bad.csv, line 2"),
    ):
        target = tmp_path / "never.png"
        r = subprocess.run(
            [sys.executable, script, *args, "--out", str(target)],
            capture_output=True, text=True, env=env, timeout=120,
        )  # fmt: skip
        assert r.returncode == 2, r.stderr
        assert len(r.stderr.strip().splitlines()) == 1 and needle in r.stderr, r.stderr
        assert not target.exists()


def test_drill_defence_prints_a_row_per_defender_and_refuses_an_unknown_planner():
    out = run(
        str(SCRIPTS / "drill_defence.py"), "--drills", "2", "--defenders", "straight",
        "--workers", "1",
    )  # fmt: skip
    row = next(line for line in out.splitlines() if line.startswith("straight "))
    counts = [int(v) for v in row.split("]")[1].split()]
    assert sum(counts) == 2  # every drill has one outcome
    for args, said in (
        (("--attacker", "nope"), "unknown planner 'nope'"),
        (("--defenders", "bezier_like:margn=0"), "unknown parameter 'margn'"),
    ):
        r = subprocess.run(
            [sys.executable, str(SCRIPTS / "drill_defence.py"), *args],
            capture_output=True, text=True, timeout=120,
        )  # fmt: skip
        assert r.returncode == 2 and said in r.stderr, r.stderr
        assert "Traceback" not in r.stderr and len(r.stderr.strip().splitlines()) == 1
