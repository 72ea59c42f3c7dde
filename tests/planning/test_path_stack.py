"""Stacking paths of different planners and lengths for one controller call."""

import numpy as np
import pytest

from planners import get_planner, plan_together
from planners.path import stack_paths
from planners.scenes import random_scene


def test_paths_of_different_lengths_are_padded_by_their_ends():
    rng = np.random.default_rng(8)
    s, g, o = random_scene(rng, 4, 6)
    bez = get_planner("bezier_like").plan_batch(s[:2], g[:2], o[:2])  # 48 + 8 samples
    line = get_planner("straight").plan(s[2], g[2], o[2])  # 16
    st = stack_paths([bez, line, bez[1]])
    pts, arc, kap, goal, hd = st.points, st.s, st.curvature, st.goal, st.heading
    M = bez.points.shape[1]
    assert pts.shape == (4, M, 2) and arc.shape == kap.shape == hd.shape == (4, M)
    np.testing.assert_array_equal(pts[:2], bez.points)
    np.testing.assert_array_equal(pts[3], bez.points[1])
    m = len(line.s)
    np.testing.assert_array_equal(pts[2, :m], line.points)
    assert (pts[2, m:] == line.points[-1]).all() and (arc[2, m:] == line.length).all()
    assert (kap[2, m:] == 0.0).all() and (hd[2, m:] == line.heading[-1]).all()
    np.testing.assert_array_equal(goal, [*bez.goal, line.goal, bez.goal[1]])
    np.testing.assert_array_equal(st.face, [*bez.face, line.face, bez.face[1]])
    np.testing.assert_array_equal(st.blocked_s, [*bez.blocked_s, line.blocked_s, bez.blocked_s[1]])


def test_the_rows_of_one_joint_call_are_read_from_it_without_copies():
    rng = np.random.default_rng(9)
    s, g, o = random_scene(rng, 6, 6)
    a, b = get_planner("bezier_like"), get_planner("bezier")
    parts = plan_together([(a, s[:3], g[:3], o[:3]), (b, s[3:], g[3:], o[3:])])
    whole = parts[0].parent[0]
    assert stack_paths(parts).points is whole.points
    # out of order they are stacked, not read as one
    swapped = stack_paths(parts[::-1]).points
    np.testing.assert_array_equal(swapped, np.concatenate([parts[1].points, parts[0].points]))


def test_nothing_to_stack_is_an_error():
    with pytest.raises(ValueError, match="no paths"):
        stack_paths([])
