"""The game state the teams are told: each restart from the referee's placement until the
ball is played (``restart_distance_cm`` from its spot, or ``restart_seconds``), then play."""

from __future__ import annotations

import math

import pytest
from referee_helpers import park_all, run
from test_referee_penalty import crowd

from mirosot_sim.referee import GameState
from mirosot_sim.state import PHASES

CM = 0.01


def test_the_kick_off_is_the_game_state_until_the_ball_has_moved_the_restart_distance(match):
    world, ref = match()
    rules = world.league.rules
    assert ref.game == GameState("kickoff", "blue", (0.0, 0.0), 0.0)
    assert ref.game.takes("blue") and not ref.game.takes("yellow")
    park_all(world)
    world.place_ball(0.0, 0.0, 0.5, 0.0)  # played: rolling away from the spot
    moved_at = None
    while ref.game.phase == "kickoff":
        world.step(1)
        ref.update()
        if moved_at is None and world.state().ball[0] >= rules.restart_distance_cm * CM:
            moved_at = world.t
        assert world.t < 1.0
    # play from the first frame the ball is the restart distance from the spot
    assert ref.game == GameState("play", None, None, moved_at)
    assert not ref.game.restart and not ref.game.takes("blue")


def test_a_restart_left_alone_is_play_after_the_restart_time(match):
    world, ref = match(restart_seconds=1.5)
    dt = world.control_dt
    park_all(world)
    run(world, ref, 1.5 - dt)
    assert ref.game.phase == "kickoff"
    run(world, ref, dt)
    assert ref.game == GameState("play", since=90 * dt)  # 1.5 s: the 90th frame


def test_every_restart_sets_its_phase_team_and_spot(match):
    world, ref = match(
        stalemate_seconds=1.0, crowding_seconds=0.2, restart_seconds=30.0, half_seconds=60.0
    )
    p = world.pitch
    park_all(world)
    world.place_ball(0.3, -0.3)
    (e,) = [e for e in run(world, ref, 1.2) if e.kind == "free_ball"]
    assert ref.game == GameState("free_ball", None, (e.x, e.y), e.t)
    # a penalty: blue crowds its goal area
    park_all(world)
    crowd(world, "blue", -1)
    (e,) = run(world, ref, 0.4)
    assert ref.game == GameState("penalty_kick", "yellow", tuple(p.penalty_spot(-1)), e.t)
    # a goal kick: the ball held in yellow's goal area
    park_all(world)
    world.place_ball(p.half_length - 0.05, 0.1)
    (e,) = run(world, ref, 1.2)
    assert e.kind == "goal_kick"
    assert ref.game == GameState("goal_kick", "yellow", (e.x, e.y), e.t)
    # a goal: the team that conceded kicks off
    world.place_ball(p.half_length - 0.02, 0.0, 1.0, 0.0)
    events = run(world, ref, 0.5)
    assert [x.kind for x in events] == ["goal", "kickoff"]
    assert ref.game == GameState("kickoff", "yellow", (0.0, 0.0), events[0].t)


def test_a_separation_is_no_restart_and_half_time_is_the_other_teams_kick_off(match):
    world, ref = match(half_seconds=6.0, stalemate_seconds=60.0, restart_seconds=0.5)
    park_all(world)
    run(world, ref, 1.0)
    play = ref.game
    assert play == GameState("play", since=0.5)
    hw = world.pitch.half_width
    world.place_robot("blue", 0, -0.3, hw - 0.1, math.pi / 2)  # drives into the wall

    def push(w):
        w.set_wheel_speeds("blue", 0, 30.0, 30.0)

    events = run(world, ref, 4.0, push)
    assert events and {e.kind for e in events} == {"separation"}
    assert ref.game is play  # play goes on
    events = run(world, ref, 1.2, push)  # to 6.2 s: in the kick-off still
    assert [e.kind for e in events if e.kind != "separation"] == ["half_time", "kickoff"]
    assert ref.game == GameState("kickoff", "yellow", (0.0, 0.0), 6.0)


def test_game_states_are_checked_and_frozen():
    assert PHASES == ("kickoff", "free_ball", "penalty_kick", "goal_kick", "play")
    g = GameState("goal_kick", "blue", (-1.0, 0.1), 3.0)
    with pytest.raises(AttributeError):
        g.phase = "play"  # type: ignore[misc]
    with pytest.raises(ValueError, match="unknown game phase 'corner'"):
        GameState("corner", "blue", (0.0, 0.0), 0.0)
    with pytest.raises(ValueError, match="a free_ball game state has no team"):
        GameState("free_ball", "blue", (0.0, 0.0), 0.0)
    with pytest.raises(ValueError, match="a penalty_kick game state has a team"):
        GameState("penalty_kick", None, (0.0, 0.0), 0.0)
    with pytest.raises(ValueError, match="a play game state has no spot"):
        GameState("play", None, (0.0, 0.0), 0.0)
    with pytest.raises(ValueError, match="'red'"):
        GameState("kickoff", "red", (0.0, 0.0), 0.0)


def test_resume_play_is_play_from_now_with_the_laws_clocks_restarted(match):
    """A drill's placement: play at once (not the kick-off), and a ball held still is a
    free ball ``stalemate_seconds`` after the resumption, not counted from before it."""
    world, ref = match(stalemate_seconds=1.0, restart_seconds=30.0)
    park_all(world)
    world.place_ball(0.3, -0.3)
    run(world, ref, 0.8)  # the ball has lain still 0.8 s (the kick-off not yet played)
    ref.resume_play()
    assert ref.game == GameState("play", since=world.t)
    resumed = world.t
    assert run(world, ref, 0.9) == []  # 1.7 s still in all, 0.9 s since the resumption
    (e,) = run(world, ref, 0.2)
    assert e.kind == "free_ball" and e.t == pytest.approx(resumed + 1.0, abs=world.control_dt)
