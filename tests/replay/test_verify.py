"""verify re-runs a replay's match: identical on an honest replay, the first differing row
and field on a tampered one, and it says first when the replay came from other code."""

from __future__ import annotations

import pytest
from conftest import record

from mirosot_sim.cli import main
from mirosot_sim.replay import Replay, save
from mirosot_sim.replay.recorder import Recorder
from mirosot_sim.replay.verify import CHUNK, verify


def tampered(replay: Replay, name: str, index: tuple, delta) -> Replay:
    arrays = {k: a.copy() for k, a in replay.arrays.items()}
    arrays[name][index] += delta
    return Replay(replay.meta, replay.events, arrays)


def test_an_honest_replay_is_identical(recorded):
    _, replay = recorded
    notes = []
    verdict = verify(replay, notes=notes.extend)
    assert verdict.identical and verdict.rows == len(replay)
    assert verdict.events == len(replay.events) and notes == []


@pytest.mark.parametrize(
    "name,index,delta,field",
    [
        ("robots", (40, 4, 3), 1e-15, "robots yellow 1 vx"),
        ("ball", (17, 1), 2.0**-40, "ball y"),
        ("commands", (99, 0, 1), -1e-9, "commands blue 0 right"),
        ("paths", (150, 2, 5, 0), 1, "paths blue 2 point 5 x"),
        ("roles", (12, 3), 1, "roles yellow 0"),
        ("score", (100, 1), 1, "score yellow"),
    ],
)
def test_a_tampered_replay_is_caught_at_its_first_differing_row_and_field(
    recorded, name, index, delta, field
):
    _, replay = recorded
    verdict = verify(tampered(replay, name, index, delta))
    d = verdict.difference
    assert not verdict.identical and (d.row, d.field) == (index[0], field)
    assert d.t == pytest.approx(index[0] / 60)
    assert verdict.rows == index[0]  # every row before it matched


def test_the_earliest_difference_wins_across_fields_and_events(recorded):
    _, replay = recorded
    later = tampered(replay, "robots", (150, 0, 0), 1e-9)
    earlier = tampered(later, "wheels", (60, 5, 1), 1e-9)
    assert verify(earlier).difference.row == 60
    events = [dict(e) for e in replay.events]
    events[0]["team"] = "yellow"
    d = verify(Replay(later.meta, events, later.arrays)).difference
    assert (d.row, d.field) == (0, "event 0") and d.recorded["team"] == "yellow"


def test_a_replay_longer_than_its_match_says_where_the_rerun_stopped(recorded):
    _, replay = recorded
    short = dict(replay.meta, league={**replay.meta["league"]})
    short["league"]["rules"] = {**short["league"]["rules"], "half_seconds": 1.0, "halves": 1}
    d = verify(Replay(short, replay.events, replay.arrays)).difference
    assert d is not None and d.row <= 61  # the full-time whistle at 1 s


def test_notes_name_other_versions_and_code(recorded):
    _, replay = recorded
    meta = {**replay.meta, "versions": {**replay.meta["versions"], "pymunk": "6.0.0"}}
    other = "numpy" if meta["code"]["physics"] == "compiled" else "compiled"
    meta["code"] = {**meta["code"], "physics": other}
    notes = []
    verify(Replay(meta, replay.events, replay.arrays), notes=notes.extend)
    assert any("pymunk 6.0.0" in n for n in notes)
    assert any("physics" in n and "MIROSOT_NUMPY" in n for n in notes)


def test_a_recording_started_mid_match_verifies():
    match = record(seconds=0.0)
    match.run(seconds=0.4)
    match.recorder = Recorder(match)
    match.run(seconds=CHUNK / 60 + 0.5)  # past one comparison chunk
    replay = match.recorder.replay()
    assert replay.meta["start_frame"] == 24
    assert verify(replay).identical
    assert verify(tampered(replay, "t", (CHUNK + 3,), 1e-12)).difference.row == CHUNK + 3


def test_the_command_exits_0_when_identical_and_1_with_the_first_difference(
    recorded, tmp_path, capsys
):
    _, replay = recorded
    save(replay, tmp_path / "ok.mrsreplay")
    save(tampered(replay, "robots", (30, 2, 0), 1e-12), tmp_path / "bad.mrsreplay")
    assert main(["verify", str(tmp_path / "ok.mrsreplay")]) == 0
    out = capsys.readouterr().out
    assert f"identical: all {len(replay)} rows" in out
    assert main(["verify", str(tmp_path / "bad.mrsreplay")]) == 1
    out = capsys.readouterr().out.splitlines()
    assert out[-2].startswith("differs: row 30 (t = 0.5000 s): robots blue 2 x: replay ")
    assert out[-1] == f"(30 rows and {len(replay.events)} calls matched before it)"
    assert len(out) == 3
