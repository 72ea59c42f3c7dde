"""Facts the batched (fast) planner paths must keep, on 10-robot scenes like a match's."""

import numpy as np
import pytest

from planners import get_planner
from planners.base import ClearanceConfig
from planners.scenes import random_scene

_C = ClearanceConfig()
CLEAR = _C.robot_radius + _C.obstacle_radius + _C.margin  # the default clearance (m)
FAST = ["apf", "jolly_cubic", "straight", "univector"]


def scenes(seed, n=3, robots=10, k=9):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        yield random_scene(rng, robots, k)


@pytest.mark.parametrize("name", FAST)
def test_each_row_of_a_10_robot_batch_is_its_single_plan(name):
    p = get_planner(name)
    for st, gl, obs in scenes(21):
        batch = p.plan_batch(st, gl, obs)
        for b in range(10):
            single = p.plan(st[b], gl[b], obs[b])
            for attr in ("points", "s", "curvature", "heading", "goal"):
                np.testing.assert_array_equal(getattr(batch[b], attr), getattr(single, attr))
            assert batch[b].clear == single.clear
            assert batch[b].min_clearance == single.min_clearance


@pytest.mark.parametrize("name", FAST)
def test_paths_run_from_start_to_goal_and_report_clearance_honestly(name):
    p = get_planner(name)
    for st, gl, obs in scenes(22):
        batch = p.plan_batch(st, gl, obs)
        for b in range(10):
            path = batch[b]
            np.testing.assert_allclose(path.points[0], st[b, :2], atol=1e-12)
            np.testing.assert_allclose(path.points[-1], gl[b, :2], atol=1e-12)
            assert np.all(np.diff(path.s) >= 0)
            assert np.isfinite(path.curvature).all() and np.isfinite(path.heading).all()
            # min_clearance is the polyline's: never above the distance to any vertex (the
            # obstacle a goal is on is what the robot goes to: not counted near the goal)
            far = np.hypot(*(obs[b] - gl[b, :2]).T) >= path.clearance
            vertex = np.hypot(*(path.points[:, None] - obs[b][far][None]).transpose(2, 0, 1))
            vertex = vertex.min() if vertex.size else np.inf
            assert path.min_clearance <= vertex + 1e-12 or vertex >= 2 * CLEAR
            if np.hypot(*(obs[b] - st[b, :2]).T).min() >= CLEAR and far.all():  # plain cases
                assert path.clear == (path.min_clearance >= CLEAR)


@pytest.mark.parametrize("name", ["apf", "univector"])
def test_field_paths_mostly_avoid_the_obstacles(name):
    # local minima exist (then the closing segment is reported as not clear), but most
    # paths between random poses on a 9-obstacle pitch keep the clearance
    p = get_planner(name)
    clear = fixable = 0
    for st, gl, obs in scenes(23, n=6):
        batch = p.plan_batch(st, gl, obs)
        near = np.minimum(
            np.hypot(*(obs - st[:, None, :2]).transpose(2, 0, 1)).min(1),
            np.hypot(*(obs - gl[:, None, :2]).transpose(2, 0, 1)).min(1),
        )
        ok = near >= CLEAR + 0.01  # both ends free
        fixable += ok.sum()
        clear += (batch.clear & ok).sum()
    assert clear >= 0.8 * fixable  # the old 1 cm integrators: 43 and 41 of 46 here


def test_apf_free_space_path_is_the_straight_line():
    p = get_planner("apf")
    path = p.plan((-0.8, -0.5, 0.0, 0.0), (0.7, 0.4, 0.0), [[0.9, -0.8]])
    d = path.points - [-0.8, -0.5]
    direction = np.array([1.5, 0.9]) / np.hypot(1.5, 0.9)
    np.testing.assert_allclose(d[:, 0] * direction[1] - d[:, 1] * direction[0], 0, atol=1e-9)
    assert path.clear and path.points.shape[0] == p.config.num_points
