"""Recording a match, writing it, reading it back: what the replay holds is what was played."""

from __future__ import annotations

import json
import zipfile

import numpy as np
import pytest
from conftest import record

from mirosot_sim.match import Match
from mirosot_sim.render import Renderer
from mirosot_sim.replay import FIELDS, VERSION, load, save
from mirosot_sim.replay.replay import PATH_POINTS
from mirosot_sim.state import TEAMS


def bits_equal(a: np.ndarray, b: np.ndarray) -> bool:
    return a.shape == b.shape and a.dtype == b.dtype and a.tobytes() == b.tobytes()


def test_the_replay_holds_every_frame_as_the_world_was():
    match = Match.from_config("small", seed=2, record=True)
    live = [match.world.state()]
    for _ in range(90):
        match.step()
        live.append(match.world.state())
    replay = match.recorder.replay()
    assert len(replay) == 91 and replay.meta["start_frame"] == 0
    for k in (0, 1, 45, 90):
        s, r = live[k], replay.state(k)
        assert (r.t, r.frame, r.score) == (s.t, s.frame, s.score)
        assert bits_equal(r.ball, s.ball)
        for team in TEAMS:
            for field in ("robots", "wheels", "commands"):
                assert bits_equal(getattr(r, field)[team], getattr(s, field)[team])


def test_each_row_holds_the_plan_made_from_it(recorded):
    match, replay = recorded
    rows = len(replay)
    roles = replay.arrays["roles"]
    assert (roles[:-1] >= 0).all() and (roles[-1] == -1).all()  # the last plan is not made yet
    last = match.teams["blue"].last  # made from the next-to-last row
    frame = replay.frame(rows - 2)
    assert frame.roles["blue"] == tuple(r.name.lower() for r in last.roles)
    assert np.abs(frame.targets["blue"] - last.goals).max() <= 0.5e-4 + 1e-6  # rounded
    for got, path in zip(frame.paths["blue"], last.paths, strict=True):
        assert got.shape == (PATH_POINTS, 2)
        assert np.abs(got[0] - path[0]).max() <= 0.5e-3 + 1e-6  # starts where it started
        assert np.abs(got[-1] - path[-1]).max() <= 0.5e-3 + 1e-6  # and ends where it ended
    assert replay.frame(rows - 1).paths == {}  # no plan: nothing drawn


def test_a_file_reads_back_identical_and_renders_the_same_frames(replay_file):
    replay, path = replay_file
    back = load(path)
    assert back.meta == replay.meta and back.events == replay.events
    assert set(back.arrays) == set(FIELDS)
    for name in FIELDS:
        assert bits_equal(back.arrays[name], replay.arrays[name]), name
    r = Renderer.for_league(back.league, width=320)
    for k in (0, len(back) // 2, len(back) - 1):
        assert np.array_equal(r.draw(back.frame(k)), r.draw(replay.frame(k)))


def test_the_header_is_versioned_json_and_the_arrays_load_without_pickle(replay_file):
    replay, path = replay_file
    with zipfile.ZipFile(path) as zf:
        names = zf.namelist()
        header = json.loads(zf.read("replay.json"))
        assert names[0] == "replay.json" and set(names[1:]) == {f"{n}.npy" for n in FIELDS}
        with zf.open("robots.npy") as fh:
            planes = np.load(fh, allow_pickle=False)
    assert header["format"] == "mirosot-replay" and header["version"] == VERSION
    assert planes.dtype == np.uint8 and planes.shape == (8, 6 * 6, len(replay))
    m = header
    assert m["league"]["name"] == "small" and m["league"]["pitch"]["width_cm"] == 150.0
    assert m["seed"] == 4 and m["planners"] == {"blue": "bezier_like", "yellow": "bezier"}
    assert set(m["planner_params"]) == {"bezier_like", "bezier", "controller", "guard"}
    assert {"mirosot-sim", "numpy", "pymunk", "numba", "python"} <= set(m["versions"])
    assert m["code"]["planners"] in ("compiled", "numpy") and m["platform"]["machine"]
    assert m["events"][0] == {**replay.events[0], "row": 0}


def test_the_same_match_makes_the_same_bytes(tmp_path):
    paths = [tmp_path / "a.mrsreplay", tmp_path / "b.mrsreplay"]
    for path in paths:
        record(seconds=1.0).recorder.save(path)
    assert paths[0].read_bytes() == paths[1].read_bytes()


def test_calls_and_halves_reach_the_frames(tmp_path, recorded):
    _, replay = recorded
    events = [
        {"t": 0.0, "kind": "kickoff", "team": "blue", "x": 0.0, "y": 0.0, "detail": "", "row": 0},
        {"t": 1.0, "kind": "goal", "team": "yellow", "x": 0.8, "y": 0.0, "detail": "", "row": 60},
        {"t": 1.0, "kind": "kickoff", "team": "blue", "x": 0.0, "y": 0.0, "detail": "", "row": 60},
        {"t": 2.0, "kind": "half_time", "team": None, "x": 0, "y": 0, "detail": "", "row": 120},
    ]
    staged = type(replay)(replay.meta, events, dict(replay.arrays))
    assert staged.frame(59).call == "KICK-OFF blue" and staged.frame(59).half == 1
    f = staged.frame(90)
    assert f.call == "GOAL yellow · KICK-OFF blue" and f.call_age == pytest.approx(0.5)
    assert staged.frame(130).half == 2 and staged.frame(130).call == "HALF TIME"
    save(staged, tmp_path / "s.mrsreplay")
    assert load(tmp_path / "s.mrsreplay").frame(90).call == f.call


def test_a_recorder_attached_later_starts_there():
    from mirosot_sim.replay.recorder import Recorder

    match = Match.from_config("small", seed=1)
    match.run(seconds=0.5)
    match.recorder = Recorder(match)
    match.run(seconds=0.5)
    replay = match.recorder.replay()
    assert replay.meta["start_frame"] == 30 and len(replay) == 31
    assert replay.arrays["frame"][0] == 30 and replay.state(30).t == pytest.approx(1.0)
    assert replay.events == []  # the kick-off was before the recording


def test_a_team_of_none_records():
    match = record("small", seconds=0.5, yellow_size=0)
    replay = match.recorder.replay()
    assert replay.arrays["robots"].shape == (31, 3, 6)
    assert "yellow" not in replay.frame(3).roles and replay.frame(3).roles["blue"]


def test_a_10_minute_5_a_side_replay_stays_under_30_mb(tmp_path):
    """Extrapolated from the bytes each row of a short 5-a-side match adds, after the
    quiet first seconds of the kick-off."""
    match = Match.from_config("middle", seed=1, record=True)
    match.run(seconds=6.0)
    early = match.recorder.save(tmp_path / "a.mrsreplay")
    early_bytes = (tmp_path / "a.mrsreplay").stat().st_size
    match.run(seconds=6.0)
    later = match.recorder.save(tmp_path / "b.mrsreplay")
    per_row = ((tmp_path / "b.mrsreplay").stat().st_size - early_bytes) / (len(later) - len(early))
    ten_minutes = 10 * 60 * 60 + 1
    print(f"{per_row:.0f} bytes a row: {(early_bytes + per_row * ten_minutes) / 1e6:.1f} MB")
    assert per_row > 100 and early_bytes + per_row * ten_minutes < 30e6


def test_the_readme_lists_every_array_as_stored():
    from pathlib import Path

    from mirosot_sim.replay import ACTION_FIELDS

    readme = (Path(__file__).resolve().parents[2] / "README.md").read_text()
    for name, f in {**FIELDS, **ACTION_FIELDS}.items():
        lead = "S" if name in ACTION_FIELDS else "F"
        shape = ", ".join([lead, *map(str, f.shape)])
        row = f"| `{name}` | {np.dtype(f.dtype).name} | ({shape}) | {f.codec} | {f.doc} |"
        assert row in readme, row
    assert f"### The replay format (version {VERSION})" in readme
