"""The compiled Bézier planner (numba) plans what the numpy reference plans.

Every discrete outcome (face, curve order, sample count, clear, repaired) must be
identical; points, arc lengths, headings and the reported distances agree to rounding
(the repair's divisions by small basis weights amplify it a little), curvature relative
to its size.
"""

import os
import subprocess
import sys

import numpy as np
import pytest

from planners import Path, accel, get_planner, plan_together
from planners.scenes import MIDDLE_AREAS, MIDDLE_FIELD, random_scene

pytestmark = pytest.mark.skipif(
    not accel.available(), reason="compiled kernels are off (MIROSOT_NUMPY=1 or no numba)"
)

FIELD, AREA = MIDDLE_FIELD, MIDDLE_AREAS
CONFIGS = [
    ("bezier_like", {**AREA, "escape_within": 0.05}),
    ("bezier", {**AREA, "keep_out_margin": 0.0}),
    ("bezier", {}),
    ("bezier_like", {}),
    ("bezier_like", FIELD),
    ("bezier", {**FIELD, "straight_end": True}),
    ("bezier_like", {"lam": 0.6, "max_obstacles": 2}),
    ("bezier", {"use_goal_heading": False, "allow_reverse": False}),
    ("bezier_like", {"obstacle_offset": 0.0, "max_repair_iters": 6}),
    ("bezier", {"repair": False, "num_points": 17, "run_in_points": 3}),
    ("bezier", {"max_obstacles": 0}),  # the obstacles are only checked
]


def awkward_scenes(rng):
    """Random scenes plus the corners of the algorithm, as (starts, goals, obstacles,
    run-ins, face hints, keep-out sides, balls or None)."""
    for i in range(30):
        s, g, o = random_scene(rng, 10, 9)
        s[:4, 3] = 0.0  # some at rest
        run = np.where(rng.random(10) < 0.5, rng.uniform(0.05, 0.3, 10), 0.0)
        keep = rng.integers(-1, 2, 10)
        if i % 3 == 0:  # starts and goals round the goal areas: in, out, across
            s[:4, 0] = np.sign(s[:4, 0]) * rng.uniform(0.7, 1.05, 4)
            g[4:7, 0] = np.sign(g[4:7, 0]) * rng.uniform(0.8, 1.05, 3)
            keep[:7] = np.where(rng.random(7) < 0.8, np.sign(s[:7, 0]), -np.sign(s[:7, 0]))
        balls = None
        if i % 2:  # a ball to play: on some robots' goals (a strike), elsewhere for others
            balls = rng.uniform(-1.0, 1.0, (10, 2))
            on = rng.random(10) < 0.6
            balls[on] = g[on, :2] + 0.059 * np.c_[np.cos(g[on, 2]), np.sin(g[on, 2])]
        yield s, g, o, run, rng.integers(-1, 2, 10), keep, balls
    s, g, o = random_scene(rng, 10, 9)
    g[:3, :2] = s[:3, :2]  # start == goal
    o[3, 0] = g[3, :2] + [0.03, 0.0]  # an obstacle on the goal
    o[4, 0] = s[4, :2] + [0.0, 0.05]  # and one on the start
    chord = np.linspace(0.2, 0.8, 9)[:, None]
    o[5] = s[5, :2] + chord * (g[5, :2] - s[5, :2])  # a wall of obstacles along the way
    o[6, :4] = o[6, 0]  # four obstacles at one spot (ties everywhere)
    s[7, 3] = 0.0  # at rest with the target behind: may leave backwards
    g[7, :2] = s[7, :2] - 0.5 * np.array([np.cos(s[7, 2]), np.sin(s[7, 2])])
    u = np.array([np.cos(g[8, 2]), np.sin(g[8, 2])])
    s[8, :2], s[8, 2] = g[8, :2] - 0.08 * u, g[8, 2]  # row 8 stands in its run-in's funnel
    run = np.full(10, 0.15)
    for cut in (9, 1, 0):  # all, a single obstacle, none
        yield s, g, o[:, :cut], run, np.zeros(10, dtype=int), np.sign(s[:, 0]).astype(int), None
    # the ball on every goal, one more robot beside it
    yield s, g, o, run, np.zeros(10, dtype=int), np.zeros(10, dtype=int), g[:, :2] + 0.03
    # nose to nose with an obstacle, the goal beyond it: the escape (boxed in for some)
    s, g, o = random_scene(rng, 10, 3)
    s[:, 3] = 0.0
    u = np.c_[np.cos(s[:, 2]), np.sin(s[:, 2])]
    o[:, 0] = s[:, :2] + rng.uniform(0.09, 0.14, (10, 1)) * u
    o[::3, 1] = s[::3, :2] - 0.12 * u[::3]
    g[:, :2] = s[:, :2] + 0.6 * u
    for balls in (None, g[:, :2] + 0.059 * np.c_[np.cos(g[:, 2]), np.sin(g[:, 2])]):
        yield s, g, o, run, np.zeros(10, dtype=int), np.zeros(10, dtype=int), balls


def assert_same(ref, fast, note):
    for field in ("face", "order", "count", "clear", "repaired"):
        np.testing.assert_array_equal(
            getattr(fast, field), getattr(ref, field), err_msg=note + field
        )
    for field in (
        "goal",
        "points",
        "s",
        "min_clearance",
        "tight_s",
        "blocked_s",
        "run_in_s",
    ):
        a, b = getattr(ref, field), getattr(fast, field)
        np.testing.assert_array_equal(np.isfinite(a), np.isfinite(b), err_msg=note + field)
        ok = np.isfinite(a)
        np.testing.assert_allclose(b[ok], a[ok], rtol=0, atol=1e-6, err_msg=note + field)
    # headings of π and -π are one heading (rounding picks the side of atan2's cut)
    turn = np.angle(np.exp(1j * (fast.heading - ref.heading)))
    assert np.abs(turn).max() < 1e-6, note + "heading"
    scale = np.maximum(1.0, np.abs(ref.curvature))
    assert np.all(np.abs(fast.curvature - ref.curvature) / scale < 1e-5), note + "curvature"
    for b in range(len(ref)):
        np.testing.assert_allclose(
            fast[b].control_points, ref[b].control_points, rtol=0, atol=1e-6, err_msg=note
        )


@pytest.mark.parametrize(("name", "params"), CONFIGS)
def test_compiled_planner_matches_the_numpy_reference(name, params):
    p = get_planner(name, **params)
    rng = np.random.default_rng(len(name) + len(params))
    for i, (s, g, o, run, faces, keep, balls) in enumerate(awkward_scenes(rng)):
        kw = dict(balls=balls, run_in=run, faces=faces, keep_out=keep)
        with accel.forced(False):
            ref = p.plan_batch(s, g, o, **kw)
        with accel.forced(True):
            fast = p.plan_batch(s, g, o, **kw)
        assert_same(ref, fast, f"{name} {params} scene {i}: ")


def test_the_sweep_exercises_the_repair_the_run_in_and_both_faces():
    p = get_planner("bezier_like", **CONFIGS[0][1])
    repaired = inserted = direct = backwards = moved = escaped = 0
    for s, g, o, run, faces, keep, balls in awkward_scenes(np.random.default_rng(0)):
        with accel.forced(True):
            b = p.plan_batch(s, g, o, balls=balls, run_in=run, faces=faces, keep_out=keep)
        out = np.hypot(*(b.goal[:, :2] - g[:, :2]).T) > 0.3  # sent to an escape point
        escaped += int(out.sum())
        repaired += int(b.repaired.sum())
        inserted += int((b.order > 3).sum())  # obstacle points in the polygon
        direct += int((b.run_in_s == 0.0).sum())
        backwards += int((b.face < 0).sum())
        moved += int(((np.abs(b.goal[:, 0] - np.clip(g[:, 0], -1.055, 1.055)) > 1e-9) & ~out).sum())
    assert repaired > 20 and inserted > 20 and direct >= 1 and backwards > 20
    assert moved >= 5  # goals taken out of a keep-out box
    assert escaped >= 5  # robots sent out from an obstacle they touch


def test_compiled_joint_planning_with_per_robot_lambda_matches_the_reference():
    rng = np.random.default_rng(3)
    a, b, c = get_planner("bezier_like"), get_planner("bezier_like", lam=0.4), get_planner("bezier")
    for _ in range(10):
        s, g, o = random_scene(rng, 9, 9)
        run = np.where(rng.random(9) < 0.5, 0.15, 0.0)
        reqs = [
            (pl, s[i : i + 3], g[i : i + 3], o[i : i + 3], run[i : i + 3])
            for pl, i in ((a, 0), (b, 3), (c, 6))
        ]
        with accel.forced(False):
            ref = plan_together(reqs)
        with accel.forced(True):
            fast = plan_together(reqs)
        for r, f in zip(ref, fast, strict=True):
            assert f.lam == r.lam and f.planner == r.planner
            assert_same(r, f, "joint: ")


@pytest.mark.parametrize(
    "block",
    ["import os; os.environ['MIROSOT_NUMPY'] = '1'", "import sys; sys.modules['numba'] = None"],
)
def test_planners_and_the_simulator_run_on_numpy_alone(block):
    # numba is a dependency of the simulator, not of the planners: without it (or with
    # MIROSOT_NUMPY=1) the same paths come from the numpy reference, and a match plays
    code = (
        f"{block}\n"
        "from planners import accel, get_planner\n"
        "p = get_planner('bezier_like').plan((0, 0, 0, 0.5), (1, 0.2, 0), [[0.5, 0.05]], "
        "run_in=0.1)\n"
        "assert not accel.enabled() and p.clear and p.repaired, p\n"
        "from mirosot_sim.match import Match\n"
        "m = Match.from_config('small', seed=0)\n"
        "m.run(seconds=1.0)\n"
        "assert m.world.t > 0.99 and not m.world.compiled\n"
        "print(round(p.min_clearance, 9))\n"
    )
    env = {k: v for k, v in os.environ.items() if k != "MIROSOT_NUMPY"}
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env)
    assert out.returncode == 0, out.stderr
    with accel.forced(True):
        here = get_planner("bezier_like").plan(
            (0, 0, 0, 0.5), (1, 0.2, 0), [[0.5, 0.05]], run_in=0.1
        )
    assert abs(float(out.stdout) - here.min_clearance) < 1e-6


@pytest.mark.parametrize(("name", "params"), CONFIGS[:4])
def test_one_robot_call_is_its_row_of_the_batch(name, params):
    # plan() skips the batch (its own validation and Path); every field must be the row's
    p = get_planner(name, **params)
    rng = np.random.default_rng(7)
    fields = [f for f in Path.__dataclass_fields__ if f not in ("control_points",)]
    with accel.forced(True):
        for s, g, o, run, faces, keep, balls in awkward_scenes(rng):
            batch = p.plan_batch(s, g, o, balls=balls, run_in=run, faces=faces, keep_out=keep)
            for b in range(len(s)):
                one = p.plan(
                    s[b],
                    g[b],
                    o[b],
                    ball=None if balls is None else balls[b],
                    run_in=float(run[b]),
                    face=int(faces[b]),
                    keep_out=int(keep[b]),
                )
                row = batch[b]
                for f in fields:
                    a, c = getattr(one, f), getattr(row, f)
                    if isinstance(a, np.ndarray):
                        np.testing.assert_array_equal(a, c, err_msg=f)
                    else:
                        assert a == c, f
                np.testing.assert_array_equal(one.control_points, row.control_points)
