"""Field robots' paths keep out of their own goal area (a second robot of a team in it is
a penalty kick): every planner, random scenes round both goal areas."""

import math

import numpy as np
import pytest

from planners import get_planner
from planners.clearance import entering
from planners.field import keep_out_box
from planners.scenes import MIDDLE_AREAS

NAMES = ["apf", "bezier", "bezier_like", "jolly_cubic", "straight", "univector"]


def scenes(rng, n=10):
    """Robots and goals round the goal area each keeps out of (side ±1)."""
    for _ in range(25):
        side = rng.choice([-1, 1], n)
        starts = np.c_[
            side * rng.uniform(0.4, 1.05, n),
            rng.uniform(-0.8, 0.8, n),
            rng.uniform(-np.pi, np.pi, n),
            rng.uniform(-0.5, 1.5, n),
        ]
        goals = np.c_[
            side * rng.uniform(0.6, 1.1, n), rng.uniform(-0.5, 0.5, n), rng.uniform(-3, 3, n)
        ]
        obs = np.c_[rng.uniform(-1.0, 1.0, (n, 6, 1)), rng.uniform(-0.8, 0.8, (n, 6, 1))]
        yield starts, goals, obs, np.where(rng.random(n) < 0.5, 0.15, 0.0), side


def inside(x, y, box):
    side, front, half = box
    return side * x > front and abs(y) < half


@pytest.mark.parametrize("name", NAMES)
def test_paths_from_outside_never_enter_the_keep_out_box(name):
    p = get_planner(name, **MIDDLE_AREAS)
    rng = np.random.default_rng(7)
    outside = 0
    for starts, goals, obs, run, side in scenes(rng):
        batch = p.plan_batch(starts, goals, obs, run_in=run, keep_out=side)
        for b in range(len(side)):
            box = keep_out_box(p.config, int(side[b]))
            pts = batch[b].points
            assert not inside(*batch.goal[b, :2], box), (name, b, batch.goal[b])
            if inside(*starts[b, :2], box):
                continue
            outside += 1
            assert entering(pts, box) == len(pts), (name, starts[b], goals[b])
            # densely along the polyline too, not only at the samples
            t = np.linspace(0, 1, 9)[None, :, None]
            fine = (pts[:-1, None] * (1 - t) + pts[1:, None] * t).reshape(-1, 2)
            side_, front, half = box
            deep = (side_ * fine[:, 0] > front + 0.005) & (np.abs(fine[:, 1]) < half - 0.005)
            assert not deep.any(), (name, starts[b], goals[b])
    assert outside > 150


def test_the_box_is_the_goal_area_grown_by_the_keep_out_margin():
    p = get_planner("bezier_like", **MIDDLE_AREAS)
    m = p.config.keep_out_margin
    assert keep_out_box(p.config, 1) == pytest.approx((1.0, 1.1 - 0.15 - m, 0.25 + m))
    assert keep_out_box(p.config, -1)[0] == -1.0
    assert keep_out_box(p.config, 0)[0] == 0.0  # the keeper: no box
    # the margin is the robot's half-diagonal: a centre on the box keeps every corner out
    assert m >= 0.075 / math.sqrt(2) - 1e-9


@pytest.mark.parametrize("name", NAMES)
def test_a_goal_in_the_box_moves_to_its_nearest_edge_and_a_robot_in_it_leaves(name):
    p = get_planner(name, **MIDDLE_AREAS)
    box = keep_out_box(p.config, 1)
    _, front, half = box
    # a goal deep in the middle of the area: out by the front; one near its side: out there
    path = p.plan((0.5, 0.0, 0.0, 0.0), (1.05, 0.0, 0.0), keep_out=1)
    assert path.goal[:2] == pytest.approx((front, 0.0))
    path = p.plan((0.5, 0.6, 0.0, 0.0), (1.05, 0.28, 0.0), keep_out=1)
    assert path.goal[:2] == pytest.approx((1.05, half))
    # a robot in the box: its path ends in front of it
    path = p.plan((1.0, 0.1, math.pi, 0.0), (1.05, -0.2, 0.0), keep_out=1)
    assert path.points[-1, 0] <= front + 1e-9 and not inside(*path.points[-1], box)
    # the keeper (keep_out 0) goes where it is sent
    path = p.plan((0.5, 0.0, 0.0, 0.0), (1.05, 0.0, 0.0), keep_out=0)
    assert path.goal[:2] == pytest.approx((1.05, 0.0))


@pytest.mark.parametrize("name", ["bezier_like", "straight"])
def test_a_robot_turns_round_the_box_corner_by_way_of_a_point_beside_it(name):
    p = get_planner(name, **MIDDLE_AREAS)
    _, front, half = keep_out_box(p.config, 1)
    # in front of the box, its goal beside it: first to the corner on the goal's side
    path = p.plan((0.8, -0.1, 0.0, 0.0), (1.0, 0.5, 0.0), run_in=0.15, keep_out=1)
    assert path.goal[0] < front and path.goal[1] > half
    assert path.run_in_s == math.inf  # a way point: no run-in
    # once round (past the front line beside the box), on to the goal itself
    path = p.plan((0.95, 0.4, 0.0, 0.0), (1.0, 0.5, 0.0), keep_out=1)
    assert path.goal[:2] == pytest.approx((1.0, 0.5))
