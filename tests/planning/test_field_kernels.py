"""The field planners' compiled kernels give the numpy reference's paths, bit for bit.

``polyline_kernel.row`` finishes a robot's polyline (run-in, field clamp, arc length,
curvature, clearance report) for every field planner; ``jolly_kernel.choose`` visits
Jolly's (d1, d2) candidates shortest first and stops at the first clear one where the
reference measures the whole grid. Over random match-like scenes with keep-out boxes,
balls to play, robots they may push, robots packed round the start (no clear candidate:
the fallback, the largest slack) and scenes without obstacles, both must plan exactly
what the reference plans.
"""

import numpy as np
import pytest

from planners import accel, get_planner
from planners.jolly import choose
from planners.scenes import MIDDLE_AREAS, random_scene

pytestmark = pytest.mark.skipif(
    not accel.available(), reason="compiled kernels are off (MIROSOT_NUMPY=1 or no numba)"
)

ATTRS = ("points", "s", "curvature", "heading", "goal", "clear", "blocked_s", "tight_s")


def scenes(rng, n):
    for i in range(n):
        s, g, o = random_scene(rng, 10, 9 if i % 4 else 0)
        s[:4, 3] = 0.0
        keep = rng.integers(-1, 2, 10)
        if i % 3 == 0:  # round the goal areas
            s[:4, 0] = np.sign(s[:4, 0]) * rng.uniform(0.7, 1.05, 4)
            g[4:7, 0] = np.sign(g[4:7, 0]) * rng.uniform(0.8, 1.05, 3)
            keep[:7] = np.sign(s[:7, 0])
        balls = push = None
        if i % 2 and o.shape[1]:  # a ball on the goals, a robot beside it it may push
            balls = g[:, :2] + 0.059 * np.c_[np.cos(g[:, 2]), np.sin(g[:, 2])]
            o[:, 0] = balls + 0.08 * rng.standard_normal((10, 2))
            push = np.zeros((10, o.shape[1]), dtype=bool)
            push[:, 0] = True
        if i % 5 == 1 and o.shape[1]:  # crowded: robots packed round the start
            o[:, 1:6] = s[:, None, :2] + rng.uniform(-0.12, 0.12, (10, 5, 2))
        # run-ins for half of them; some robots already in their run-in's funnel
        run = np.where(rng.random(10) < 0.5, rng.uniform(0.05, 0.3, 10), 0.0)
        funnel = rng.uniform(0.02, 0.2, 3)
        s[7:, :2] = (
            g[7:, :2] - (run[7:] + funnel)[:, None] * np.c_[np.cos(g[7:, 2]), np.sin(g[7:, 2])]
        )
        s[7:, 2] = g[7:, 2]
        yield s, g, o, keep, balls, push, run


@pytest.mark.parametrize(
    ("name", "seed"),
    [("jolly_cubic", 0), ("jolly_cubic", 1), ("straight", 2), ("apf", 3), ("univector", 4)],
)
def test_compiled_field_planners_give_the_reference_paths_bit_for_bit(name, seed):
    p = get_planner(name, **MIDDLE_AREAS)
    unclear = direct = 0
    for s, g, o, keep, balls, push, run in scenes(
        np.random.default_rng(seed), 24 if seed < 2 else 8
    ):
        kw = dict(run_in=run, keep_out=keep, balls=balls, push=push)
        with accel.forced(True):
            fast = p.plan_batch(s, g, o, **kw)
        with accel.forced(False):
            ref = p.plan_batch(s, g, o, **kw)
        for b in range(10):
            for attr in ATTRS:
                np.testing.assert_array_equal(getattr(fast[b], attr), getattr(ref[b], attr))
            unclear += not ref[b].clear
            direct += ref[b].run_in_s == 0.0
    assert direct > 0  # robots in the funnel (a straight segment to E) were among them
    assert unclear > 5  # not-clear paths (and Jolly's fallback) were exercised


def test_the_reference_picks_the_shortest_clear_candidate_else_the_largest_slack():
    # three straight candidates along y = 0, 0.2 and 0.4, given lengths 1.0, 1.1, 1.2 m,
    # an obstacle on the first: the second is the shortest clear one
    x = np.linspace(0.0, 1.0, 5)
    pts = np.stack([np.c_[x, np.full(5, y)] for y in (0.0, 0.2, 0.4)])
    length = np.array([1.0, 1.1, 1.2])
    obs, need = np.array([[0.5, 0.0]]), np.array([0.15])
    goal, none = np.array([1.0, 0.0, 0.0]), np.zeros(1, dtype=bool)
    args = (obs, need, none, goal, 0.15, (0.0, 0.0, 0.0))
    assert choose(pts, length, *args) == 1
    kernel = pytest.importorskip("planners.jolly_kernel")
    order = np.argsort(length, kind="stable")
    assert kernel.choose(pts, order, obs, need, none, goal, 0.15, 0.0, 0.0, 0.0) == 1
    # kept exactly (0.2 m off, a need of 0.2 m: a slack of 0) counts as clear
    need = np.array([0.2])
    assert choose(pts, length, obs, need, none, goal, 0.15, (0.0, 0.0, 0.0)) == 1
    assert kernel.choose(pts, order, obs, need, none, goal, 0.15, 0.0, 0.0, 0.0) == 1
    # a need none keeps (0.5 m): the farthest curve from the obstacle (y = 0.4) wins
    need = np.array([0.5])
    assert choose(pts, length, obs, need, none, goal, 0.15, (0.0, 0.0, 0.0)) == 2
    assert kernel.choose(pts, order, obs, need, none, goal, 0.15, 0.0, 0.0, 0.0) == 2
