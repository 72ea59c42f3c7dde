"""mirosot match --replay / --watch and mirosot watch: record, follow, play back."""

from __future__ import annotations

import json

import pytest

from mirosot_sim.cli import main
from mirosot_sim.render.window import Window
from mirosot_sim.replay import load
from mirosot_sim.replay.verify import verify


def test_match_records_a_replay_that_verifies(tmp_path, capsys):
    path = tmp_path / "m.mrsreplay"
    argv = ["match", "--league", "small", "--seconds", "2", "--seed", "5", "--json"]
    assert main([*argv, "--replay", str(path)]) == 0
    out, err = capsys.readouterr()
    result = json.loads(out)  # stdout stays JSON only
    assert f"replay: {path} (121 rows" in err
    replay = load(path)
    assert len(replay) == 121 and replay.meta["seed"] == 5
    assert replay.meta["result"] == {"score": result["score"], "finished": False}
    assert [e["kind"] for e in replay.events] == [e["kind"] for e in result["events"]]
    assert verify(replay).identical


def test_match_refuses_a_replay_path_it_cannot_write_before_playing(tmp_path, capsys):
    assert main(["match", "--seconds", "1", "--replay", str(tmp_path / "no" / "m.mrsreplay")]) == 2
    err = capsys.readouterr().err
    assert "no such directory" in err and len(err.strip().splitlines()) == 1


def test_match_watch_follows_the_match_in_step_with_the_window(tmp_path, capsys, monkeypatch):
    # the window's clock says each frame took 1/60 s, as on an idle machine (on a loaded
    # one the match rightly plays more frames per window frame to keep to real time)
    monkeypatch.setattr(Window, "tick", lambda self, fps=60.0: 1 / 60)
    path = tmp_path / "w.mrsreplay"
    argv = ["match", "--league", "small", "--watch", "--width", "320", "--max-frames", "12"]
    assert main([*argv, "--replay", str(path)]) == 0
    out = capsys.readouterr().out
    assert out.startswith("small league  blue (bezier_like)")
    replay = load(path)
    # 12 window frames at 60 Hz, each showing the match a frame on: no more was played
    assert 2 <= len(replay) <= 13


def test_watch_plays_a_replay_back_headless(replay_file, capsys):
    _, path = replay_file
    argv = ["watch", str(path), "--width", "320", "--max-frames", "20", "--speed", "4"]
    assert main(argv) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[1].startswith("keys: space play/pause")
    stopped = float(out[-1].split()[2])
    assert 0.0 < stopped <= 3.0  # at 4x, 20 frames of 1/60 s or more moved it on
    assert main(["watch", str(path), "--start", "99"]) == 2
    assert "outside the replay" in capsys.readouterr().err


@pytest.mark.parametrize("command", ["render", "watch", "verify"])
def test_help_explains_the_replay_commands(command, capsys):
    with pytest.raises(SystemExit):
        main([command, "--help"])
    out = capsys.readouterr().out
    assert "replay" in out and "--max-frames" not in out


def test_without_a_display_the_windows_close_at_the_end(replay_file, tmp_path, capsys):
    _, path = replay_file  # 3 s: at 16x it ends after about 12 window frames
    assert main(["watch", str(path), "--width", "200", "--speed", "16"]) == 0
    assert capsys.readouterr().out.splitlines()[-1] == "stopped at 3.00 s"
    argv = ["match", "--league", "small", "--seconds", "0.2", "--watch", "--width", "200"]
    assert main(argv) == 0
    assert "0:00 played" in capsys.readouterr().out
