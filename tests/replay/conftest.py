"""Fixtures for the replay tests: short recorded matches, kept per module."""

from __future__ import annotations

import pytest

from mirosot_sim.match import Match


def record(league: str = "small", seconds: float = 3.0, seed: int = 4, **kw) -> Match:
    """A match recorded from kick-off for ``seconds``."""
    match = Match.from_config(league, seed=seed, record=True, **kw)
    match.run(seconds=seconds)
    return match


@pytest.fixture(scope="module")
def recorded():
    """A 3-second small-league match recorded, and its replay saved."""
    match = record()
    return match, match.recorder.replay()


@pytest.fixture
def replay_file(recorded, tmp_path):
    match, replay = recorded
    return match.recorder.save(tmp_path / "match.mrsreplay"), tmp_path / "match.mrsreplay"
