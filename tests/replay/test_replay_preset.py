"""Replays record the preset they were played under and re-run it bit for bit."""

from __future__ import annotations

from mirosot_sim.match import Match
from mirosot_sim.replay import load
from mirosot_sim.replay.verify import verify


def test_a_real_match_replay_records_its_preset_and_verifies(tmp_path):
    match = Match.from_config("small", seed=5, record=True, preset="real")
    match.run(seconds=2)
    path = tmp_path / "real.mrsreplay"
    match.recorder.save(path)
    replay = load(path)
    assert replay.meta["preset"] == "real"
    assert replay.meta["league"]["preset"]["radio"]["delay_frames"] == 1
    assert replay.league.preset == match.world.league.preset
    assert verify(replay).identical
