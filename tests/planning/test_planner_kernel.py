"""The compiled Bézier planner (numba) plans what the numpy reference plans.

Every discrete outcome (curve order, clear, repaired) must be identical; the paths agree
to rounding where no repair ran, and to well under a micrometre where one did (each
pass solves a small least-norm system, which amplifies rounding differences).
"""

import os
import subprocess
import sys

import numpy as np
import pytest

from planners import accel, get_planner, plan_together
from planners.scenes import random_scene

pytestmark = pytest.mark.skipif(
    not accel.enabled(), reason="compiled kernels are off (MIROSOT_NUMPY=1 or no numba)"
)

CONFIGS = [
    ("bezier", {}),
    ("bezier_like", {}),
    ("bezier_like", {"lam": 0.6, "max_obstacles": 2}),
    ("bezier", {"use_goal_heading": False, "allow_reverse": False}),
    ("bezier_like", {"max_inserted": 0, "max_repair_iters": 6}),
    ("bezier", {"repair": False, "num_points": 17}),
    ("bezier", {"max_obstacles": 0}),  # the obstacles only repaired around
]


def awkward_scenes(rng):
    """Random scenes plus the corners of the algorithm, as (starts, goals, obstacles)."""
    for _ in range(40):
        yield random_scene(rng, 10, 9)
    s, g, o = random_scene(rng, 10, 9)
    g[:3, :2] = s[:3, :2]  # start == goal
    o[3, 0] = g[3, :2] + [0.03, 0.0]  # an obstacle on the goal
    o[4, 0] = s[4, :2] + [0.0, 0.05]  # and one on the start
    chord = np.linspace(0.2, 0.8, 9)[:, None]
    o[5] = s[5, :2] + chord * (g[5, :2] - s[5, :2])  # a wall of obstacles along the chord
    o[6, :4] = o[6, 0]  # four obstacles at one spot (ties everywhere)
    s[7, 3] = 0.0  # at rest with the target behind: may leave backwards
    g[7, :2] = s[7, :2] - 0.5 * np.array([np.cos(s[7, 2]), np.sin(s[7, 2])])
    yield s, g, o
    yield s, g, o[:, :1]  # a single obstacle
    yield s, g, o[:, :0]  # none


def assert_same(ref, fast, note):
    for field in ("order", "clear", "repaired"):
        np.testing.assert_array_equal(getattr(fast, field), getattr(ref, field), err_msg=note)
    calm = ~ref.repaired
    for field, rep_tol in (
        ("points", 1e-7),
        ("s", 1e-7),
        ("heading", 1e-6),
        ("min_clearance", 1e-7),
    ):
        a, b = getattr(ref, field), getattr(fast, field)
        np.testing.assert_allclose(b[calm], a[calm], rtol=0, atol=1e-12, err_msg=note + field)
        np.testing.assert_allclose(b, a, rtol=0, atol=rep_tol, err_msg=note + field)
    # curvature can be large near a cusp: compare it relative to its size
    scale = np.maximum(1.0, np.abs(ref.curvature))
    assert np.all(np.abs(fast.curvature - ref.curvature) / scale < 1e-5), note + "curvature"
    for b in range(len(ref)):
        np.testing.assert_allclose(
            fast[b].control_points, ref[b].control_points, rtol=0, atol=1e-7, err_msg=note
        )


@pytest.mark.parametrize(("name", "params"), CONFIGS)
def test_compiled_planner_matches_the_numpy_reference(name, params):
    p = get_planner(name, **params)
    rng = np.random.default_rng(11)
    repaired = 0
    for i, (s, g, o) in enumerate(awkward_scenes(rng)):
        ref = p._plan_numpy(s, g, o)
        fast = p._plan_compiled(s, g, o)
        assert_same(ref, fast, f"{name} {params} scene {i}: ")
        repaired += int(ref.repaired.sum())
    if p.config.repair:
        assert repaired > 50  # the sweep exercises the repair, not only clean paths


def test_the_sweep_exercises_point_insertion():
    # The wall along the chord forces an offset point; the sweep must include it.
    p, p0 = get_planner("bezier_like"), get_planner("bezier_like", max_inserted=0)
    rng = np.random.default_rng(11)
    inserted = sum(
        int((p._plan_compiled(*sc).order > p0._plan_compiled(*sc).order).sum())
        for sc in awkward_scenes(rng)
    )
    assert inserted > 0


def test_compiled_joint_planning_with_per_robot_lambda_matches_the_reference():
    rng = np.random.default_rng(12)
    a, b = get_planner("bezier_like"), get_planner("bezier_like", lam=0.3)
    c = get_planner("bezier")
    for _ in range(10):
        s, g, o = random_scene(rng, 9, 9)
        reqs = [(a, s[:3], g[:3], o[:3]), (b, s[3:6], g[3:6], o[3:6]), (c, s[6:], g[6:], o[6:])]
        for (planner, st, gl, ob), joint in zip(reqs, plan_together(reqs), strict=True):
            assert joint.lam == planner.config.lam_value
            assert_same(planner._plan_numpy(st, gl, ob), joint, f"{planner.name}: ")


@pytest.mark.parametrize(
    "block",
    [
        "import os; os.environ['MIROSOT_NUMPY'] = '1'",
        "import sys; sys.modules['numba'] = None",  # numba not installed
    ],
)
def test_planners_and_the_simulator_run_on_numpy_alone(block):
    code = (
        f"{block}\n"
        "import numpy as np, sys\n"
        "from planners import accel, get_planner\n"
        "p = get_planner('bezier_like').plan((0, 0, 0, 0), (1, 0.2, 0), [[0.5, 0.1]])\n"
        "assert not accel.enabled() and p.clear and p.repaired, p\n"
        "assert 'planners.bezier_kernel' not in sys.modules\n"
        "from mirosot_sim.match import Match\n"  # and the simulator falls back too
        "m = Match.from_config('middle', seed=1)\n"
        "m.run(seconds=1.0)\n"
        "assert not m.world.compiled and m.world.t > 0.99 and sys.modules.get('numba') is None\n"
        "print(round(p.min_clearance, 9))\n"
    )
    env = {k: v for k, v in os.environ.items() if k != "MIROSOT_NUMPY"}
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, env=env, check=True
    )
    here = get_planner("bezier_like").plan((0, 0, 0, 0), (1, 0.2, 0), [[0.5, 0.1]])
    assert abs(float(out.stdout) - here.min_clearance) < 1e-7
