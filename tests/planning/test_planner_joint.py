"""Planning several requests together gives exactly what planning them apart gives."""

import numpy as np
import pytest

from planners import get_planner, plan_together
from planners.scenes import random_scene


def test_bezier_family_plans_together_as_apart():
    rng = np.random.default_rng(3)
    like, classic = get_planner("bezier_like"), get_planner("bezier")
    for _ in range(20):
        s, g, o = random_scene(rng, 10, 12)
        joint = plan_together([(like, s[:5], g[:5], o[:5]), (classic, s[5:], g[5:], o[5:])])
        apart = [like.plan_batch(s[:5], g[:5], o[:5]), classic.plan_batch(s[5:], g[5:], o[5:])]
        for j, a in zip(joint, apart, strict=True):
            assert j.planner == a.planner and j.lam == a.lam
            np.testing.assert_array_equal(j.points, a.points)
            np.testing.assert_array_equal(j.curvature, a.curvature)
            np.testing.assert_array_equal(j.clear, a.clear)
            np.testing.assert_array_equal(j.min_clearance, a.min_clearance)
            for b in range(len(a)):
                np.testing.assert_array_equal(j[b].control_points, a[b].control_points)


def test_mixed_requests_fall_back_to_separate_calls():
    rng = np.random.default_rng(4)
    s, g, o = random_scene(rng, 6, 9)
    straight = get_planner("straight")
    like = get_planner("bezier_like")
    other_lam = get_planner("bezier_like", lam=-0.3)
    wider = get_planner("bezier_like", corridor=0.4)  # another config: not joint
    requests = [
        (straight, s[:2], g[:2], o[:2]),
        (like, s[2:4], g[2:4], o[2:4]),
        (other_lam, s[4:5], g[4:5], o[4:5]),
        (wider, s[5:], g[5:], o[5:, :4]),  # another obstacle count too
    ]
    out = plan_together(requests)
    assert [b.planner for b in out] == ["straight", "bezier_like", "bezier_like", "bezier_like"]
    assert out[2].lam == -0.3 and out[1].lam == -0.8
    for (planner, st, gl, ob), batch in zip(requests, out, strict=True):
        np.testing.assert_array_equal(batch.points, planner.plan_batch(st, gl, ob).points)


def test_plan_together_rejects_bad_input_by_name():
    like = get_planner("bezier_like")
    with pytest.raises(ValueError, match="starts"):
        plan_together([(like, np.zeros((2, 3)), np.zeros((2, 3)), np.zeros((2, 1, 2)))])
    with pytest.raises(ValueError, match="finite"):
        plan_together([(like, np.full((1, 4), np.nan), np.zeros((1, 3)), np.zeros((1, 1, 2)))])


def test_reported_clearance_is_exact_for_an_obstacle_on_the_goal():
    # An obstacle 9 cm from the goal (a robot beside it, farther than a ball could be)
    # cannot be avoided: the path is not clear, and the reported clearance is the
    # polyline's distance to it (the planner's lower bound sqrt(d² - h²/4), h the longest
    # segment), not a placeholder.
    p = get_planner("bezier_like")
    path = p.plan((0.0, 0.0, 0.0, 0.0), (1.0, 0.0, 0.0), [[1.09, 0.0], [0.5, 0.6]])
    true = np.hypot(*(path.points - [1.09, 0.0]).T).min()
    assert not path.clear
    assert 0.0 < path.min_clearance <= true
    h = np.hypot(*np.diff(path.points, axis=0).T).max()
    assert path.min_clearance == pytest.approx(np.sqrt(true**2 - h**2 / 4), abs=1e-3)
