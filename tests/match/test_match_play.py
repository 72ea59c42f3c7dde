"""The game is played: strikers reach the ball, goals are scored, nobody stays pinned."""

from __future__ import annotations

import copy
import multiprocessing as mp
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from types import SimpleNamespace

import numpy as np
import pytest

from mirosot_sim.match import Match
from mirosot_sim.referee import laws
from mirosot_sim.team.roles import Role

SEEDS = range(10)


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


@dataclass
class Played:
    """A played match: its world's facts, its result and its per-frame traces, taken
    after each step (the referee's placements included): robot centres (F, N, 2), the
    ball (F, 2), the largest wheel set-point of each robot (F, N) and each team's roles
    (F, N) as planned for the step."""

    world: SimpleNamespace  # the facts of the match's world the tests read
    result: object
    robots: np.ndarray
    ball: np.ndarray
    effort: np.ndarray
    roles: np.ndarray


def _play(seed: int) -> Played:
    """One 2-minute 5-a-side match, bezier_like against straight, with traces; the world
    kept as the facts the tests read of it (a forked worker sends back no live world)."""
    match = Match.from_config("middle", blue="bezier_like", yellow="straight", seed=seed)
    w = match.world
    robots, ball, effort, roles = [], [], [], []
    for _ in range(int(120.0 / w.control_dt)):
        match.step()
        s = w.state()
        robots.append(s.all_robots()[:, :2].copy())
        ball.append(s.ball[:2].copy())
        cmd = np.concatenate([s.commands["blue"], s.commands["yellow"]])
        effort.append(np.abs(cmd).max(axis=1))
        roles.append([int(r) for t in ("blue", "yellow") for r in match.teams[t].last.roles])
    world = SimpleNamespace(
        league=w.league,
        control_dt=w.control_dt,
        team_sizes=dict(w.team_sizes),
        robot=w.robot,
        pitch=w.pitch,
        ball_radius=w.ball_radius,
    )
    return Played(
        world,
        match.result(),
        np.array(robots),
        np.array(ball),
        np.array(effort),
        np.array(roles),
    )


@pytest.fixture(scope="module")
def matches():
    """Ten 2-minute 5-a-side matches, bezier_like against straight, with traces: two at a
    time (each depends on its seed alone, so the order of the workers changes nothing)."""
    with ProcessPoolExecutor(max_workers=2, mp_context=mp.get_context("fork")) as pool:
        return list(pool.map(_play, SEEDS))


def test_goals_are_scored(matches):
    results = [m.result for m in matches]
    goals = sum(r.score["blue"] + r.score["yellow"] for r in results)
    print("goals per seed:", [(r.score["blue"], r.score["yellow"]) for r in results])
    assert goals > 0
    for result in results:
        kinds = [e["kind"] for e in result.events]
        assert kinds.count("goal") == result.score["blue"] + result.score["yellow"]
        assert result.stats["blue"]["goals"] == result.score["blue"]
        assert result.sim_seconds == pytest.approx(120.0)


def test_no_robot_stays_pinned_longer_than_the_free_ball_time(matches):
    """Pinned: driven (a wheel set-point over 5 rad/s in every frame) yet moving under the
    stuck radius. The referee frees a pinned robot by a separation within the stuck time,
    or, in a scrum at a held ball, by the free ball that comes within the stalemate time of
    its being pinned; a robot it places has its motors stopped, so it is not driven in that
    frame. No excuse for a restart elsewhere."""
    for m in matches:
        rules, dt = m.world.league.rules, m.world.control_dt
        window = int(round((rules.stalemate_seconds + 0.5) / dt))
        radius = rules.stuck_radius_cm / 100
        trace, effort = m.robots, m.effort
        for f in range(window, len(trace), 15):
            moved = np.hypot(*(trace[f] - trace[f - window]).T)
            driven = effort[f - window : f + 1].min(axis=0) > 5.0
            pinned = np.flatnonzero((moved < radius) & driven)
            assert not pinned.size, (m.result.seed, f * dt, pinned)


def test_statistics_are_what_the_match_did(matches):
    """Each figure against the traces, the referee's log or the configured robot."""
    for m in matches:
        result, w = m.result, m.world
        seconds, dt = result.sim_seconds, w.control_dt
        nb = w.team_sizes["blue"]
        kinds = [(e["kind"], e["team"]) for e in result.events]
        for k, team in enumerate(("blue", "yellow")):
            st, other = result.stats[team], ("yellow", "blue")[k]
            n = w.team_sizes[team]
            rows = slice(0, nb) if team == "blue" else slice(nb, None)
            # every robot planned one path a frame, and each was counted once
            assert st["replans"] == st["paths"] == n * round(seconds / dt)
            assert 0 <= st["paths_not_clear"] <= st["paths"]
            assert st["not_clear_share"] == st["paths_not_clear"] / st["paths"]
            # the distance is the robots' traced paths, the referee's placements left out (small
            # ones within a percent; the first frame's move comes before the first trace); no
            # robot outruns its wheels
            top = n * w.robot.max_speed * seconds
            steps = np.hypot(*np.diff(m.robots[:, rows], axis=0).T)
            driven = float(steps[steps < 1.5 * w.robot.max_speed * dt].sum())
            first = n * w.robot.max_speed * dt
            assert 0.99 * driven <= st["distance_m"] <= 1.001 * driven + first
            assert st["distance_m"] < top
            # the referee's calls, per team
            assert st["penalties_conceded"] == kinds.count(("penalty_kick", other))
            assert st["separations"] == kinds.count(("separation", team))
            assert st["goal_kicks_awarded"] == kinds.count(("goal_kick", team))
            assert st["goal_kicks_conceded"] == kinds.count(("goal_kick", other))
            assert 0 <= st["own_goals_keeper"] <= st["own_goals"] <= result.score[other]
            # field robots' time in their own goal area, from the traces (the stats count
            # each frame before the referee's placements, the traces after: restarts apart)
            base = -1 if team == "blue" else 1  # the goal it defends in the first half
            t = (np.arange(len(m.robots)) + 1) * dt
            own = np.where(t < w.league.rules.half_seconds - 1e-9, base, -base)
            xy = m.robots[:, rows]
            area = laws.in_own_goal_area(w.pitch, xy.reshape(-1, 2), np.repeat(own, n)).reshape(
                xy.shape[:2]
            )
            field = m.roles[:, rows] != int(Role.GOALKEEPER)
            expect = np.count_nonzero(area & field) * dt
            restarts = sum(1 for kind, _ in kinds if kind != "separation")
            assert abs(st["own_goal_area_s"] - expect) <= restarts * n * dt + 1e-9
        # the free balls are shared out by the half they were called in
        free = sum(result.stats[t]["free_balls"] for t in ("blue", "yellow"))
        assert free == kinds.count(("free_ball", None))
        # possession from the traces: the team of the robot nearest the ball, when it is
        # within reach (again the stats' frames are before placements: restarts apart)
        reach = w.robot.radius + w.ball_radius + 0.02
        gap = np.hypot(*(m.robots - m.ball[:, None, :]).transpose(2, 0, 1))
        near = gap.argmin(axis=1)
        held = gap.min(axis=1) < reach
        blue = np.count_nonzero(held & (near < nb)) / max(np.count_nonzero(held), 1)
        assert result.stats["blue"]["possession"] == pytest.approx(blue, abs=0.02)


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
