"""Whole-match properties: quiet ordinary play, reproducible logs, placements that fit."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from referee_helpers import assert_clear

from mirosot_sim import World
from mirosot_sim.referee import KINDS, Event, Placer, Referee
from mirosot_sim.state import TEAMS


def circling(world: World, rng: np.random.Generator) -> np.ndarray:
    """Set-points that keep every robot driving small circles (each its own size and
    sense): moving, commanded, nobody pinned."""
    n = world.n_robots
    base = rng.uniform(8.0, 14.0, n)
    turn = rng.uniform(4.0, 7.0, n) * rng.choice([-1.0, 1.0], n)
    return np.column_stack([base - turn, base + turn])


def test_nothing_is_called_in_five_seconds_of_ordinary_play(match):
    world, ref = match()
    rng = np.random.default_rng(3)
    world.set_all_wheel_speeds(circling(world, rng))
    world.place_ball(0.0, 0.0, 0.3, 1.2)  # kicked off towards a side wall
    for _ in range(int(round(5.0 / world.control_dt))):
        world.step(1)
        assert ref.update() == [], world.t
    assert [e.kind for e in ref.events] == ["kickoff"]
    s = world.state()
    assert np.hypot(*s.ball[2:]) > 0 or s.ball[1] != 0.0  # the ball did move


def scripted_match(league_path: str) -> list[dict]:
    """A short match with random commands and the ball shot about: several kinds of call."""
    world = World.from_config(league_path)
    ref = Referee(world)
    ref.start()
    rng = np.random.default_rng(7)
    m = world.robot.max_wheel_speed
    cmd = rng.uniform(-m / 2, m / 2, (world.n_robots, 2))
    while not ref.finished:
        if world.frame % 30 == 0:
            cmd = np.clip(cmd + rng.normal(0, 8, cmd.shape), -m, m)
        if world.frame % 150 == 0:
            bx, by = world.state().ball[:2]
            world.place_ball(bx, by, *rng.uniform(-2.5, 2.5, 2))
        world.set_all_wheel_speeds(cmd)
        world.step(1)
        ref.update()
    return [e.to_dict() for e in ref.events]


def test_two_identical_runs_give_identical_event_logs(league):
    path = league(half_seconds=6.0, stalemate_seconds=2.0, stuck_seconds=1.0)
    a, b = scripted_match(path), scripted_match(path)
    assert a == b
    kinds = {e["kind"] for e in a}
    assert {"kickoff", "half_time", "full_time"} <= kinds
    assert len(kinds) >= 4  # something happened in play, too
    json.dumps(a)  # the log is plain JSON


def test_event_records_are_frozen_and_checked():
    e = Event(1.5, "goal", "blue", np.float64(1.2), 0.0, "blue 1 - 0 yellow")
    assert e.to_dict() == {
        "t": 1.5, "kind": "goal", "team": "blue", "x": 1.2, "y": 0.0,
        "detail": "blue 1 - 0 yellow",
    }  # fmt: skip
    assert type(e.x) is float
    with pytest.raises(AttributeError):
        e.t = 2.0  # type: ignore[misc]
    with pytest.raises(ValueError, match="kind"):
        Event(0.0, "offside", None, 0.0, 0.0)
    with pytest.raises(ValueError, match="team"):
        Event(0.0, "goal", "red", 0.0, 0.0)
    assert set(KINDS) == {
        "kickoff", "goal", "half_time", "full_time",
        "free_ball", "goal_kick", "penalty_kick", "separation",
    }  # fmt: skip


@pytest.mark.parametrize("league_name", ["middle", "small"])
@pytest.mark.parametrize("seed", range(6))
def test_every_restart_places_everyone_clear_on_random_crowded_scenes(league_name, seed):
    """Robots strewn at random (some on the restart spots), then each restart: nobody
    overlaps, everyone inside, whatever was in the way."""
    world = World.from_config(league_name)
    ref = Referee(world)
    ref.start()
    rng = np.random.default_rng(seed)
    pitch = world.pitch
    hl, hw = pitch.half_length, pitch.half_width
    spots = np.concatenate(
        [pitch.free_ball_spots, [pitch.penalty_spot(-1), pitch.penalty_spot(1), [0.0, 0.0]]]
    )

    def strew() -> None:  # clear of each other (bounding circles), as no restart owes that
        taken = []
        for team in TEAMS:
            for i in range(world.team_sizes[team]):
                while True:
                    if rng.random() < 0.3:
                        xy = spots[rng.integers(len(spots))] + rng.normal(0, 0.05, 2)
                    else:
                        xy = rng.uniform([-hl, -hw], [hl, hw])
                    if pitch.is_inside_playable(xy, world.robot.size / 2) and all(
                        np.hypot(*(xy - q)) >= 2 * world.robot.radius for q in taken
                    ):
                        break
                taken.append(xy)
                world.place_robot(team, i, *xy, rng.uniform(-math.pi, math.pi))

    for restart in ("_free_ball", "_goal_kick", "_penalty", "_kickoff"):
        strew()
        bx, by = rng.uniform([-hl / 2, -hw / 2], [hl / 2, hw / 2])
        d = world.league.rules.free_ball_robot_distance_cm / 100
        if restart == "_free_ball":
            (e,) = ref._free_ball(world.t, bx, by)
            xy = world.state().all_robots()[:, :2]
            assert (np.hypot(*(xy - [e.x, e.y]).T) >= d - 1e-9).all()
        elif restart == "_goal_kick":
            side = int(rng.choice([-1, 1]))
            ref._goal_kick(side, world.t, by)
            attackers = world.state().robots["blue" if side > 0 else "yellow"][:, :2]
            assert not pitch.in_penalty_area(attackers, side).any()
        elif restart == "_penalty":
            ref._penalty("yellow", -1, world.t, "a test")
            s = world.state()
            keeper, taker = s.robots["blue"][0], s.robots["yellow"]
            assert np.allclose(keeper[:2], [-hl, 0.0])
            behind = np.isclose(taker[:, 1], 0.0) & (taker[:, 0] > pitch.penalty_spot(-1)[0])
            assert np.count_nonzero(taker[:, 0] < 0) == 1 and behind.any()
            assert (s.robots["blue"][1:, 0] > 0).all()
        else:
            ref._kickoff("yellow", world.t)
        assert_clear(world)


def test_the_placer_finds_the_nearest_free_spot():
    world = World.from_config("middle")
    p = Placer(world.pitch, world.robot.radius, world.ball_radius, wall_margin=0.06, gap=0.005)
    target = np.array([0.0, 0.0])
    assert np.array_equal(p.free_spot(target, np.empty((0, 2)), np.empty(0)), target)
    obstacle = np.array([[0.0, 0.0]])
    got = p.free_spot(target, obstacle, np.array([0.1]))
    assert 0.1 <= np.hypot(*got) <= 0.1 + 0.011  # to the search step
    # a target in a wall comes back inside with the margin
    got = p.free_spot(np.array([0.0, world.pitch.half_width]), np.empty((0, 2)), np.empty(0))
    assert world.pitch.wall_distance(got) >= 0.06
