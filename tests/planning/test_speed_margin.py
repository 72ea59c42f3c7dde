"""The Bézier planners' speed margin: room to spare from robots passed at speed, none
round the ball at the approach's end, and no change to what counts as clear."""

import numpy as np
import pytest

from planners import get_planner

R = 0.106  # the Bézier planners' clearance: two 0.053 m bounding circles, no margin


def passing(path, ob):
    """Closest approach (m) of a path's polyline to an obstacle centre."""
    return float(np.hypot(*(path.points - ob).T).min())


@pytest.mark.parametrize("name", ["bezier", "bezier_like"])
def test_a_fast_robot_keeps_room_from_what_it_passes_and_a_still_one_does_not(name):
    planner = get_planner(name)
    cfg = planner.config
    goal = (0.8, 0.0, 0.0)
    for y in (0.0, 0.03, 0.06, -0.05):  # a robot on or beside the way, mid-pitch
        ob = np.array([[0.0, y]])
        still = planner.plan((-0.8, 0.0, 0.0, 0.0), goal, ob)
        fast = planner.plan((-0.8, 0.0, 0.0, 1.5), goal, ob)
        extra = min(cfg.speed_margin * 1.5, cfg.speed_margin_max)
        assert extra == pytest.approx(0.06)
        assert still.clear and fast.clear
        # at rest: the clearance (and what the obstacle's control point adds), no more
        assert R <= passing(still, ob) < R + extra - 0.02
        # at speed the repair aims R + extra; its polyline may cut a sample's chord
        assert passing(fast, ob) >= R + extra - 0.003


@pytest.mark.parametrize("name", ["bezier", "bezier_like"])
def test_no_speed_margin_round_the_end_of_the_approach(name):
    """Robots within speed_margin_end of E (here the goal: no run-in) get the clearance
    alone, at speed too; the same robots farther from E would get the extra room."""
    planner = get_planner(name)
    everywhere = get_planner(name, speed_margin_end=0.0)
    goal, start = (0.5, 0.0, 0.0), (-0.8, 0.0, 0.0, 1.5)
    for xy in ([0.35, 0.08], [0.33, 0.05], [0.32, -0.06], [0.31, 0.0]):
        ob = np.array([xy])
        assert np.hypot(*(ob[0] - goal[:2])) < planner.config.speed_margin_end
        fast = planner.plan(start, goal, ob)
        assert fast.clear and R <= passing(fast, ob) < R + 0.02
        assert passing(everywhere.plan(start, goal, ob), ob) > R + 0.04


@pytest.mark.parametrize("name", ["bezier", "bezier_like"])
def test_a_gap_narrower_than_the_extra_room_is_still_clear(name):
    """The margin moves the curve, not the rules: between two robots 0.28 m apart (the
    way keeps 0.14 m from each, less than R + 0.06) the path is clear and has no tight
    point, so the controller drives it at speed instead of creeping."""
    planner = get_planner(name)
    obs = np.array([[0.0, 0.14], [0.0, -0.14]])
    path = planner.plan((-0.8, 0.0, 0.0, 1.5), (0.8, 0.0, 0.0), obs)
    assert path.clear and np.isinf(path.tight_s) and np.isinf(path.blocked_s)
    assert R <= min(passing(path, ob) for ob in obs) < R + 0.06


def test_speed_margin_is_validated():
    with pytest.raises(ValueError, match="speed_margin"):
        get_planner("bezier", speed_margin=-0.1)
    with pytest.raises(ValueError, match="speed_margin_max"):
        get_planner("bezier_like", speed_margin_max=float("nan"))
