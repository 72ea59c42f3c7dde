"""Defence drills: legal seeded goal-mouth scenes, played out in the physics under the laws,
that tell a defence from none (README "Defence drills")."""

from __future__ import annotations

import math

import pytest

from mirosot_sim.config import load_league
from mirosot_sim.pitch import Pitch
from mirosot_sim.scenarios.defence import (
    BALL_DEPTH,
    BALL_GAP,
    BALL_SPEED,
    BALL_SPREAD,
    GAP,
    OUTCOMES,
    SECONDS,
    defence_drill,
    defence_drills,
    defence_scene,
)


@pytest.fixture(scope="module")
def pitch() -> Pitch:
    return Pitch.from_config(load_league("middle").pitch)


# the keeper's line: as near the goal line as a robot can turn (its half-diagonal)
KEEPER_X = 1.1 - 0.075 / math.sqrt(2)


def test_scenes_are_legal_goal_mouth_positions(pitch):
    half_diagonal = 0.075 / math.sqrt(2)
    for seed in range(60):
        scene = defence_scene(seed, pitch, KEEPER_X)
        bx, by, vx, vy = scene.ball
        assert BALL_DEPTH[0] <= bx + pitch.half_length <= BALL_DEPTH[1]
        speed = math.hypot(vx, vy)
        assert speed <= BALL_SPEED
        if speed > 0.05:  # rolling towards the goal's centre, give or take the spread
            to_goal = math.atan2(-by, -pitch.half_length - bx)
            off = abs(math.remainder(math.atan2(vy, vx) - to_goal, 2 * math.pi))
            assert off <= BALL_SPREAD + 1e-9
        assert len(scene.blue) == 5 and len(scene.yellow) == 5
        kx, ky, _ = scene.blue[0]
        assert kx == -KEEPER_X and abs(ky) <= pitch.goal_half_width
        robots = [*scene.blue, *scene.yellow]
        for i, (x, y, _) in enumerate(robots):
            assert abs(y) + half_diagonal < pitch.half_width
            assert math.hypot(x - bx, y - by) >= BALL_GAP
            if i > 0:  # clear of the walls, and only the keeper (at the mouth) in the goal area
                assert abs(x) + half_diagonal < pitch.half_length
                assert abs(x) + abs(y) + half_diagonal * math.sqrt(2) < (
                    pitch.half_length + pitch.half_width - pitch.corner
                )
                assert not (
                    x < -(pitch.half_length - pitch.goal_area_depth)
                    and abs(y) < pitch.goal_area_half_width
                )
            for x2, y2, _ in robots[i + 1 :]:
                assert math.hypot(x - x2, y - y2) >= GAP - 1e-9
        near = sorted(math.hypot(x - bx, y - by) for x, y, _ in scene.yellow)
        assert near[1] <= 0.30  # two attackers at the ball


def test_a_drill_is_the_same_alone_or_after_others():
    alone = defence_drill("straight", "straight", 5, seconds=3.0)
    batch = defence_drills("straight", "straight", [2, 5], seconds=3.0)
    assert batch[1] == alone
    assert alone.outcome in OUTCOMES and 0 < alone.time_s <= 3.0 + 1e-9


def test_the_drill_tells_a_defence_from_none():
    """12 seeded drills, straight attackers: with no defending robot they score in at
    least 9 (measured 11); against a full straight defence at most 3 (measured 0)."""
    empty = defence_drills("straight", "straight", range(12), defence_size=0)
    assert sum(r.outcome == "conceded" for r in empty) >= 9, [r.outcome for r in empty]
    full = defence_drills("straight", "straight", range(12))
    lost = [r for r in full if r.outcome in ("conceded", "penalty")]
    assert len(lost) <= 3, [r.outcome for r in full]
    for r in full:
        assert r.outcome in OUTCOMES
        assert r.time_s <= SECONDS + 1e-9
        if r.outcome == "held":
            assert r.time_s >= SECONDS - 1e-9


def test_bad_drill_length_is_named():
    with pytest.raises(ValueError, match="seconds"):
        defence_drills("straight", "straight", [0], seconds=0.0)
