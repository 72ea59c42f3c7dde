"""Playback keys as a pure state machine (no window needed)."""

from __future__ import annotations

import math

import pytest

from mirosot_sim.render.player import SPEEDS, Player, advance, extend, press


def at(t=10.0, **kw) -> Player:
    return Player(t=t, start=0.0, end=100.0, step=0.5, **kw)


def test_space_pauses_and_plays():
    p = press(at(), "space")
    assert not p.playing and p.status == "paused"
    assert advance(p, 3.0).t == 10.0  # paused: the wall clock does not move it
    assert press(p, "space").playing


def test_arrows_seek_and_stop_at_the_ends():
    assert press(at(), "right").t == 15.0
    assert press(at(), "left").t == 5.0
    assert press(at(), "up").t == 40.0
    assert press(at(2.0), "left").t == 0.0
    assert press(at(90.0), "up").t == 100.0
    assert press(at(), "home").t == 0.0
    end = press(at(), "end")
    assert end.t == 100.0 and not end.playing


def test_speed_steps_through_the_table_and_sets_the_pace():
    p = at()
    for want in (2.0, 4.0):
        p = press(p, "+")
        assert p.speed == want
    assert advance(p, 0.5).t == pytest.approx(12.0)
    assert p.status == "4x"
    for _ in range(20):
        p = press(p, "-")
    assert p.speed == SPEEDS[0]
    for _ in range(20):
        p = press(p, "+")
    assert p.speed == SPEEDS[-1]


def test_single_frames_pause():
    p = press(at(), ".")
    assert p.t == 10.5 and not p.playing
    assert press(p, ",").t == 10.0


def test_the_end_pauses_and_space_plays_again_from_the_start():
    p = advance(at(99.0), 5.0)
    assert p.t == 100.0 and not p.playing and p.progress == 1.0
    assert press(p, "space").t == 0.0 and press(p, "space").playing


def test_quit_and_unknown_keys():
    assert press(at(), "quit").quit
    assert press(at(), "f") == at()


def test_a_live_match_cannot_seek_but_can_pause_and_speed_up():
    p = Player(t=1.0, start=0.0, end=math.inf, live=True)
    assert press(p, "right") == p and press(p, "home") == p and press(p, ".") == p
    assert not press(p, "space").playing and press(p, "+").speed == 2.0
    assert advance(p, 0.5).t == 1.5 and p.progress is None
    done = extend(advance(p, 0.5), 1.2)  # the match ended at 1.2 s
    assert done.t == 1.2 and done.end == 1.2
