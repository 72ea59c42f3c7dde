"""The game is played: strikers reach the ball, goals are scored, nobody stays pinned."""

from __future__ import annotations

import copy

import numpy as np
import pytest

from mirosot_sim.match import Match

SEEDS = range(10)
PINNED_S = 10.0  # no robot may stay pinned longer than this without the referee acting
RESTARTS = {"kickoff", "free_ball", "goal_kick", "penalty_kick", "separation", "half_time"}


def test_from_anywhere_the_striker_reaches_a_loose_ball_within_5_s():
    reached = 0
    rng = np.random.default_rng(99)
    for seed in SEEDS:
        match = Match.from_config("middle", blue="bezier_like", yellow="bezier", seed=seed)
        w = match.world
        match.step()
        x, y = rng.uniform(-0.8, 0.8), rng.uniform(-0.7, 0.7)
        w.place_ball(x, y)
        touch = w.robot.size / 2 + w.ball_radius + 0.01
        for _ in range(int(5.0 / w.control_dt)):
            match.step()
            s = w.state()
            gap = np.hypot(*(s.robots["blue"][:, :2] - s.ball[:2]).T)
            if gap.min() < touch:
                reached += 1
                break
    assert reached >= 9


def test_from_kick_off_the_striker_reaches_the_ball_within_5_s():
    reached = 0
    for seed in SEEDS:
        match = Match.from_config("middle", blue="bezier_like", yellow="bezier", seed=seed)
        w = match.world
        touch = w.robot.size / 2 + w.ball_radius + 0.01
        for _ in range(int(5.0 / w.control_dt)):
            match.step()
            s = w.state()
            gap = np.hypot(*(s.robots["blue"][:, :2] - s.ball[:2]).T)
            if gap.min() < touch or np.hypot(*s.ball[:2]) > 0.05:  # touched or moved it
                reached += 1
                break
    assert reached >= 9


@pytest.fixture(scope="module")
def matches():
    """Ten 2-minute 5-a-side matches, bezier_like against straight, with position traces."""
    out = []
    for seed in SEEDS:
        match = Match.from_config("middle", blue="bezier_like", yellow="straight", seed=seed)
        w = match.world
        trace, effort, restart_frames = [], [], []
        for frame in range(int(120.0 / w.control_dt)):
            events = match.step()
            s = w.state()
            trace.append(s.all_robots()[:, :2].copy())
            cmd = np.concatenate([s.commands["blue"], s.commands["yellow"]])
            effort.append(np.abs(cmd).max(axis=1))
            if any(e.kind in RESTARTS for e in events):
                restart_frames.append(frame)
        out.append(
            (match.result(), np.array(trace), np.array(effort), restart_frames, w.control_dt)
        )
    return out


def test_goals_are_scored(matches):
    goals = sum(r.score["blue"] + r.score["yellow"] for r, *_ in matches)
    print("goals per seed:", [(r.score["blue"], r.score["yellow"]) for r, *_ in matches])
    assert goals > 0
    for result, *_ in matches:
        kinds = [e["kind"] for e in result.events]
        assert kinds.count("goal") == result.score["blue"] + result.score["yellow"]
        assert result.stats["blue"]["goals"] == result.score["blue"]
        assert result.sim_seconds == pytest.approx(120.0)


def test_no_robot_stays_pinned_without_the_referee_acting(matches):
    """Pinned: driven (wheels commanded over 5 rad/s throughout) yet moving under 1 cm in
    10 s. Every such window must hold a referee restart or separation."""
    for result, trace, effort, restarts, dt in matches:
        window = int(PINNED_S / dt)
        restarts = np.array(restarts + [10**9])
        for f in range(window, len(trace), 30):
            moved = np.hypot(*(trace[f] - trace[f - window]).T)
            driven = effort[f - window : f].min(axis=0) > 5.0
            pinned = (moved < 0.01) & driven
            if pinned.any():
                acted = ((restarts > f - window) & (restarts <= f)).any()
                assert acted, (result.seed, f * dt, np.flatnonzero(pinned))


def test_statistics_add_up(matches):
    for result, *_ in matches:
        for team in ("blue", "yellow"):
            st = result.stats[team]
            assert 0.0 <= st["possession"] <= 1.0
            assert st["distance_m"] > 5.0  # everyone plays
            assert st["planner_us_per_replan"] > 0 and st["replans"] == 5 * 7200
        total = result.stats["blue"]["possession"] + result.stats["yellow"]["possession"]
        assert total == pytest.approx(1.0)


def test_the_same_seed_gives_the_same_result_and_event_log():
    a = Match.from_config("small", blue="bezier", yellow="straight", seed=3).run(seconds=20)
    b = Match.from_config("small", blue="bezier", yellow="straight", seed=3).run(seconds=20)
    c = Match.from_config("small", blue="bezier", yellow="straight", seed=4).run(seconds=20)
    assert a.events == b.events and a.score == b.score
    strip = ("planner_us_per_replan",)  # wall-clock figures differ run to run
    for team in ("blue", "yellow"):
        sa = {k: v for k, v in a.stats[team].items() if k not in strip}
        sb = {k: v for k, v in b.stats[team].items() if k not in strip}
        assert sa == sb
    assert a.stats != c.stats  # the seed drives the vision noise


def test_mixed_planners_and_bad_input():
    m = Match.from_config("small", blue="bezier,straight,univector", yellow="apf", seed=0)
    m.run(seconds=1)
    assert m.teams["blue"].planner_names == ["bezier", "straight", "univector"]
    with pytest.raises(ValueError, match=r"unknown planner 'astar'; valid names"):
        Match.from_config("middle", blue="astar")
    with pytest.raises(ValueError, match=r"team yellow: 2 planner names for 5 robots"):
        Match.from_config("middle", yellow="bezier,straight")
    with pytest.raises(ValueError, match=r"seconds must be a finite number >= 0"):
        m.run(seconds=-1)
    with pytest.raises(ValueError, match=r"seed must be a whole number"):
        Match.from_config("middle", seed=-2)


@pytest.mark.parametrize("blue,yellow", [(0, 3), (1, 1), (0, 0), (2, 1)])
def test_uneven_and_empty_teams_play(blue, yellow):
    m = Match.from_config("small", blue_size=blue, yellow_size=yellow, seed=1)
    r = m.run(seconds=3)
    assert r.sim_seconds == pytest.approx(3.0)
    assert r.events[0]["kind"] == "kickoff"
    assert m.world.state().robots["blue"].shape == (blue, 6)
    if blue:
        assert r.stats["blue"]["distance_m"] > 0.0


def test_planning_both_teams_in_one_call_drives_every_robot_as_planning_apart():
    # Teams mixing planners: the Bézier groups of both teams share one planner call, the
    # straight robot plans alone. Every robot must get the wheel set-points it would get
    # if each team planned on its own.
    from mirosot_sim.team import drive, plan_teams

    blue, yellow = "bezier,bezier_like,straight,bezier_like,bezier", "bezier_like"
    match = Match.from_config("middle", blue=blue, yellow=yellow, seed=3)
    for _ in range(90):
        match.step()
    robots, ball = match._observe(match.world.state())
    nb, sides = match.world.team_sizes["blue"], match.referee.sides
    split = {"blue": (robots[:nb], robots[nb:]), "yellow": (robots[nb:], robots[:nb])}
    teams = [match.teams["blue"], match.teams["yellow"]]

    def wheels(joint: bool) -> np.ndarray:
        for t in teams:  # the same role memory for both runs
            t.roles = copy.deepcopy(roles[t.name])
        plans = [t.prepare(*split[t.name], ball, sides[t.name]) for t in teams]
        if joint:
            plan_teams(teams, plans)
        else:
            for t, p in zip(teams, plans, strict=True):
                plan_teams([t], [p])
        return np.concatenate(drive(match.controller, plans, match.world.control_dt))

    roles = {t.name: copy.deepcopy(t.roles) for t in teams}
    joint, apart = wheels(True), wheels(False)
    assert joint.shape == (10, 2) and np.abs(joint).max() > 0
    np.testing.assert_array_equal(joint, apart)
