"""Penalty kicks: the taker aims inside the post away from the keeper, and in the physics
a Bezier striker scores most of them past a keeper that saves every one aimed at its
middle (README "Penalty kicks")."""

from __future__ import annotations

import math

import pytest

from mirosot_sim.config import load_league
from mirosot_sim.pitch import Pitch
from mirosot_sim.scenarios.penalty import penalty_kick
from mirosot_sim.team.restarts import PENALTY_POST_GAP, penalty_aim


@pytest.fixture(scope="module")
def pitch() -> Pitch:
    return Pitch.from_config(load_league("middle").pitch)


@pytest.mark.parametrize("attack", [1, -1])
def test_the_aim_is_inside_the_post_away_from_the_keeper(pitch, attack):
    gx = attack * pitch.half_length
    inside = pitch.goal_half_width - PENALTY_POST_GAP
    # the keeper is whoever stands nearest the goal's centre, not the first robot listed
    for keeper_y, aim_y in ((0.05, -inside), (-0.02, inside), (0.0, inside)):
        others = [(0.0, 0.5, 0.0), (gx - attack * 0.01, keeper_y, 0.0), (gx * 0.5, -0.3, 0.0)]
        assert penalty_aim(others, attack, pitch) == (gx, aim_y)
    # the ball (its radius) passes inside the post
    assert inside + 0.0214 < pitch.goal_half_width


def test_penalty_award_names_a_bad_team():
    from mirosot_sim.match import Match

    match = Match.from_config("middle", blue="straight", yellow="straight", seed=0)
    with pytest.raises(ValueError, match="'green'"):
        match.referee.award_penalty("green")


def test_a_bezier_striker_scores_most_penalties_past_the_side_the_keeper_leaves(pitch):
    """12 seeded penalties, the keeper within 6 cm of its goal's centre: at least 8 kicks
    score within 3 s (measured 34 of 40 on seeds 0-39; aimed at the goal's centre, as
    before the penalty aim, 0 of 40; 10 of these 12), and every one with the keeper
    clearly off-centre goes in on the other side of the mouth."""
    results = [penalty_kick("bezier_like", "straight", seed) for seed in range(12)]
    goals = [r for r in results if r.scored]
    # the kick's own goals (a kick that misses may be followed by a goal in play)
    kicks = [r for r in goals if r.time_s < 3.0]
    assert len(kicks) >= 8, [r.to_dict() for r in results]
    for r in kicks:
        assert abs(r.goal_y) < pitch.goal_half_width
        if abs(r.keeper_y) > 0.02:
            assert r.goal_y * r.keeper_y < 0, r.to_dict()
    assert all(math.isnan(r.goal_y) for r in results if not r.scored)
