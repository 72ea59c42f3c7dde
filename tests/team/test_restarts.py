"""Teams wait where the laws put them while a restart is taken, in the physics."""

from __future__ import annotations

import numpy as np

from mirosot_sim.config import load_league
from mirosot_sim.match import Match
from mirosot_sim.match.commands import WheelCommand
from mirosot_sim.pitch import Pitch
from mirosot_sim.state import GameState
from mirosot_sim.team.restarts import PENALTY_WAIT_GAP, hold
from mirosot_sim.team.roles import Role

ROLES = [Role.GOALKEEPER, Role.STRIKER, Role.DEFENDER, Role.SUPPORTER, Role.DEFENDER]


def targets(*xy):
    goals = np.array([(x, y, 0.0) for x, y in xy])
    return goals, np.full(len(xy), 1.0), np.full(len(xy), 0.05)


def test_at_a_penalty_only_the_taker_and_the_keeper_may_go_into_that_half():
    pitch = Pitch.from_config(load_league("middle").pitch)
    spot = pitch.penalty_spot(1)
    game = GameState("penalty_kick", "blue", (float(spot[0]), float(spot[1])), 0.0)
    for team, side in (("blue", -1), ("yellow", 1)):
        goals, arrive, run_in = targets((0.9, 0.0), (0.6, 0.1), (0.4, -0.2), (-0.3, 0), (0.2, 0))
        before = goals.copy()
        held = hold(game, team, side, ROLES, goals, arrive, run_in, pitch, 0.053, 0.25)
        # the keepers defend their goals; blue's striker takes the kick
        free = [0, 1] if team == "blue" else [0]
        for i in range(5):
            if i in free or before[i, 0] <= -0.053:
                np.testing.assert_array_equal(goals[i], before[i])
                assert not held[i]
            else:
                assert goals[i, 0] <= -0.053 and goals[i, 1] == before[i, 1]
                assert held[i] and arrive[i] == 0.0 and run_in[i] == 0.0


def test_at_a_penalty_the_held_robots_wait_straight_back_from_where_they_stand():
    """Held back, a robot waits PENALTY_WAIT_GAP behind its margin from the halfway line, at
    its own y and heading (not sliding along the line to its target's y); a robot whose
    target is already far enough back keeps it."""
    pitch = Pitch.from_config(load_league("middle").pitch)
    spot = pitch.penalty_spot(1)
    game = GameState("penalty_kick", "yellow", (float(spot[0]), float(spot[1])), 0.0)
    goals, arrive, run_in = targets((0.9, 0.0), (0.6, 0.1), (0.05, -0.2), (-0.4, 0.3), (0.2, 0))
    before = goals.copy()
    rows = [
        (0.9, 0.0, 0.0),
        (0.3, -0.35, 1.0),
        (0.06, 0.12, -2.0),
        (-0.5, 0.2, 0.5),
        (0.1, 0.4, 3.0),
    ]
    held = hold(game, "blue", -1, ROLES, goals, arrive, run_in, pitch, 0.053, 0.25, rows)
    np.testing.assert_array_equal(goals[0], before[0])  # the keeper
    np.testing.assert_array_equal(goals[3], before[3])  # far enough back already
    assert not held[0] and not held[3]
    for i in (1, 2, 4):
        assert held[i] and arrive[i] == 0.0 and run_in[i] == 0.0
        assert goals[i, 0] == -0.053 - PENALTY_WAIT_GAP
        assert (goals[i, 1], goals[i, 2]) == rows[i][1:], i


def test_in_play_nothing_is_held():
    pitch = Pitch.from_config(load_league("middle").pitch)
    goals, arrive, run_in = targets(*[(0.1 * i, 0.0) for i in range(5)])
    before = goals.copy()
    for game in (None, GameState("play", since=0.0)):
        held = hold(game, "blue", -1, ROLES, goals, arrive, run_in, pitch, 0.053, 0.25)
        assert not held.any()
        np.testing.assert_array_equal(goals, before)


def robots_during(match, phase, frames, actions=None):
    """Robot centres (F, N, 2) and the game of each frame while the game is ``phase``."""
    out, games = [], []
    for _ in range(frames):
        match.step(actions)
        if match.game.phase != phase:
            continue
        out.append(match.world.state().all_robots()[:, :2].copy())
        games.append(match.game)
    return np.array(out), games


def test_at_kick_off_the_defending_team_keeps_out_of_the_centre_circle():
    """The kicking team stands still (its wheels held at 0), so the kick-off lasts its
    whole time; the other team stays outside the centre circle all along, ten seeds."""
    for seed in range(10):
        match = Match.from_config("middle", blue="bezier_like", yellow="bezier", seed=seed)
        w = match.world
        kicking = match.game.team
        n = w.team_sizes[kicking]
        still = {(kicking, i): WheelCommand(0.0, 0.0) for i in range(n)}
        xy, games = robots_during(match, "kickoff", int(6.0 / w.control_dt), still)
        limit = w.league.rules.restart_seconds
        assert len(games) * w.control_dt >= limit - 2 * w.control_dt
        nb = w.team_sizes["blue"]
        rows = slice(nb, None) if kicking == "blue" else slice(0, nb)
        gap = np.hypot(xy[:, rows, 0], xy[:, rows, 1])
        assert gap.min() >= w.pitch.centre_circle_radius, (seed, gap.min())


def test_at_a_penalty_kick_the_others_wait_in_the_far_half(tmp_path):
    """Two blue field robots put in their goal area: yellow's penalty kick. Until it is
    taken, no robot but the taker and blue's keeper enters the penalty's half."""
    league = tmp_path / "league.toml"
    league.write_text("team_size = 5\n[rules]\ncrowding_seconds = 0.0\n")
    held_frames = 0
    for seed in range(3):
        match = Match.from_config(str(league), blue="bezier_like", yellow="bezier", seed=seed)
        w = match.world
        match.step()
        p, side = w.pitch, match.referee.sides["blue"]
        x = side * (p.half_length - p.goal_area_depth / 2)
        w.place_robot("blue", 2, x, 0.1, 0.0)
        w.place_robot("blue", 4, x, -0.1, 0.0)
        for _ in range(30):
            match.step()
            if match.game.phase == "penalty_kick":
                break
        assert match.game.phase == "penalty_kick" and match.game.team == "yellow"
        nb = w.team_sizes["blue"]
        spot = np.array(match.game.spot)
        s = w.state().all_robots()
        taker = nb + int(np.argmin(np.hypot(*(s[nb:, :2] - spot).T)))
        others = [j for j in range(len(s)) if j not in (0, taker)]  # blue's keeper is 0
        xy, games = robots_during(match, "penalty_kick", int(6.0 / w.control_dt))
        held_frames += len(games)
        if len(games):
            assert (xy[:, others, 0] * side < 0).all(), seed
    assert held_frames > 0
