"""The mirosot command: output, JSON, exit codes, one-line errors."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

EXE = Path(sys.executable).with_name("mirosot")


def mirosot(*args: str) -> subprocess.CompletedProcess:
    env = dict(os.environ, SDL_VIDEODRIVER="dummy")
    return subprocess.run([str(EXE), *args], capture_output=True, text=True, env=env, timeout=300)


def test_the_console_script_is_installed():
    assert EXE.exists(), EXE


def test_match_json_is_the_only_stdout():
    r = mirosot("match", "--league", "small", "--seconds", "3", "--seed", "2", "--json")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert set(out["score"]) == {"blue", "yellow"}
    assert out["sim_seconds"] == pytest.approx(3.0)
    assert out["wall_seconds"] > 0
    assert out["events"][0]["kind"] == "kickoff"
    assert out["planners"] == {"blue": "bezier_like", "yellow": "bezier"}
    assert {
        "goals",
        "shots",
        "possession",
        "distance_m",
        "collisions",
        "planner_us_per_replan",
    } <= set(out["stats"]["blue"])


def test_match_prints_a_summary_table():
    r = mirosot("match", "--league", "small", "--seconds", "2", "--blue", "straight")
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert lines[0].startswith("small league  blue (straight)")
    assert lines[1].split()[:3] == ["team", "planner", "goals"]
    assert lines[-1].startswith("referee: ")


@pytest.mark.parametrize(
    "args,needle",
    [
        (["match", "--blue", "astar"], "unknown planner 'astar'"),
        (["match", "--league", "huge"], "unknown league 'huge'"),
        (["match", "--seconds", "-5"], "--seconds must be a finite number >= 0"),
        (["match", "--seconds", "nan"], "--seconds must be a finite number >= 0"),
        (["match", "--seed", "x"], "invalid int value: 'x'"),
        (["match", "--seed", "-1"], "--seed must be >= 0"),
        (["match", "--preset", "nice"], "--preset: key 'preset' must be one of ideal, real"),
        (["match", "--colour", "red"], "unrecognized arguments: --colour red"),
        (["scene", "--seconds", "inf"], "--seconds must be between 0 and 86400"),
        (["kick"], "invalid choice: 'kick'"),
    ],
)
def test_bad_input_exits_2_with_one_line(args, needle):
    r = mirosot(*args)
    assert r.returncode == 2
    assert r.stdout == ""
    assert len(r.stderr.strip().splitlines()) == 1, r.stderr
    assert needle in r.stderr
    assert "Traceback" not in r.stderr


def test_a_bad_config_file_is_named(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("team_size = 99\n")
    r = mirosot("match", "--league", str(bad))
    assert r.returncode == 2
    assert str(bad) in r.stderr and "team_size" in r.stderr


def test_help_explains_each_command():
    r = mirosot("--help")
    assert r.returncode == 0 and "match" in r.stdout and "scene" in r.stdout
    assert "MIROSOT_NUMPY=1" in r.stdout  # the switch to the numpy reference is documented
    r = mirosot("match", "--help")
    assert r.returncode == 0
    for word in ("--league", "--blue", "--yellow", "--seconds", "--seed", "--json", "univector"):
        assert word in r.stdout


def test_a_slow_start_says_why_on_stderr():
    import io
    import time

    from mirosot_sim.cli.progress import note_if_slow

    slow, quick = io.StringIO(), io.StringIO()
    with note_if_slow("compiling", after=0.05, stream=slow):
        time.sleep(0.5)
    with note_if_slow("compiling", after=30.0, stream=quick):
        pass
    time.sleep(0.1)  # a cancelled note must stay silent
    assert slow.getvalue() == "compiling\n" and quick.getvalue() == ""
