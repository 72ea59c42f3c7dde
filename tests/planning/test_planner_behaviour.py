"""Behavioural facts about the planners, the controller and their interface."""

import subprocess
import sys

import numpy as np
import pytest

from planners import WheelSpeedController, body_velocity, get_planner, list_planners, scenes
from planners import bezier as bz
from planners.base import ClearanceConfig
from planners.kinematics import unicycle_step, wrap_angle

ALL = ["apf", "bezier", "bezier_like", "jolly_cubic", "straight", "univector"]
_C = ClearanceConfig()
CLEAR = _C.robot_radius + _C.obstacle_radius + _C.margin  # the default clearance (m)


def random_scene(rng, k=9):
    """One robot's (start, goal, obstacles) from the shared scene generator."""
    starts, goals, obs = scenes.random_scene(rng, 1, k)
    return starts[0], goals[0], obs[0]


def dense_clearance(path, obs):
    """Clearance of the true curve (5000 samples), independent of the planner's polyline."""
    t = np.linspace(0, 1, 5000)
    pts = bz.curve(path.control_points, t, path.lam)
    return np.hypot(*(pts[:, None, :] - obs[None]).transpose(2, 0, 1)).min()


def test_planners_import_no_simulator_or_gui_modules():
    code = (
        "import sys, pkgutil, importlib, planners\n"
        "for m in pkgutil.walk_packages(planners.__path__, 'planners.'):\n"
        "    importlib.import_module(m.name)\n"
        "bad = [m for m in sys.modules if m.split('.')[0] in "
        "('pymunk', 'gymnasium', 'pygame', 'mirosot_sim', 'matplotlib')]\n"
        "print(','.join(bad))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == ""


def test_registry_names_and_errors():
    assert list_planners() == ALL
    with pytest.raises(ValueError, match="bezier_like"):
        get_planner("bezir")
    with pytest.raises(ValueError, match="lamda"):
        get_planner("bezier_like", lamda=-0.8)
    with pytest.raises(ValueError, match="lam"):
        get_planner("bezier", lam=-0.5)  # the classical planner has no λ
    with pytest.raises(ValueError, match="lam"):
        get_planner("bezier_like", lam=1.5)
    with pytest.raises(ValueError, match="max_obstacles"):
        get_planner("bezier", max_obstacles=2.5)


def test_paper_polygon_is_rebuilt_by_the_planner_in_paper_units():
    # Fig. 2: robot (300,100) moving towards the virtual point (200,400), obstacles
    # (400,600), (600,500), ball (800,700), no hitting-angle point. Units are the paper's.
    heading = np.arctan2(300, -100)
    p = get_planner(
        "bezier",
        ahead_base=np.hypot(100, 300),
        ahead_gain=0.0,
        ahead_max_fraction=1.0,
        use_goal_heading=False,
        corridor=300.0,
        robot_radius=0,
        obstacle_radius=0,
        margin=0,
        repair=False,
    )
    path = p.plan((300, 100, heading, 1.0), (800, 700, 0.0), [[600, 500], [400, 600]])
    expected = [[300, 100], [200, 400], [400, 600], [600, 500], [800, 700]]
    np.testing.assert_allclose(path.control_points, expected, atol=1e-9)
    np.testing.assert_allclose(path.points, bz.curve(expected, np.linspace(0, 1, 48)), atol=1e-9)


@pytest.mark.parametrize("name", ["bezier", "bezier_like"])
def test_repair_achieves_clearance_on_random_scenes(name):
    """The shared random scenes pack nine robots round the way: the repair is held to the
    1.5 cm margin they were drawn for (at the default 4.5 cm many have no clear way)."""
    rng = np.random.default_rng(1)
    margin = 0.015
    planner = get_planner(name, margin=margin)
    CLEAR = _C.robot_radius + _C.obstacle_radius + margin  # noqa: N806
    fixable = succeeded = repaired = 0
    for _ in range(150):
        start, goal, obs = random_scene(rng)
        path = planner.plan(start, goal, obs)
        near_start = np.hypot(*(obs - start[:2]).T).min() < CLEAR
        to_goal = np.hypot(*(obs - goal[:2]).T).min()
        near_goal = 0.07 <= to_goal < CLEAR  # (nearer, it is what the robot goes to)
        if to_goal < 0.07:
            continue  # the robot goes to that obstacle: a case of its own (test_strike_*)
        polyline = np.hypot(*(path.points[:, None] - obs[None]).transpose(2, 0, 1)).min()
        # the reported value is never optimistic, and only left out when it is far
        assert path.min_clearance <= polyline + 1e-12 or polyline >= 2 * CLEAR
        if path.clear and not near_start:
            # both the tracked polyline and the true curve keep the clearance
            assert path.min_clearance >= CLEAR
            assert dense_clearance(path, obs) >= CLEAR - 2e-3
        if near_goal:
            assert not path.clear  # an obstacle on the goal cannot be avoided
        elif not near_start and to_goal >= CLEAR:
            fixable += 1
            succeeded += path.clear
            repaired += path.repaired
    assert repaired > 0.3 * fixable  # the paper's "automatic" avoidance often fails...
    assert succeeded >= 0.9 * fixable  # ...and the repair fixes most of it


def test_batch_equals_single():
    rng = np.random.default_rng(2)
    scenes = [random_scene(rng) for _ in range(10)]
    starts = np.array([s for s, _, _ in scenes])
    goals = np.array([g for _, g, _ in scenes])
    obs = np.array([o for _, _, o in scenes])
    for name in ["bezier", "bezier_like"]:
        p = get_planner(name)
        batch = p.plan_batch(starts, goals, obs)
        assert len(batch) == 10
        for b in range(10):
            single = p.plan(starts[b], goals[b], obs[b])
            np.testing.assert_allclose(batch[b].points, single.points, atol=1e-9)
            assert batch[b].clear == single.clear


@pytest.mark.parametrize("name", ALL)
def test_path_interface(name):
    p = get_planner(name)
    obs = np.array([[0.0, 0.3], [0.5, -0.4]])
    path = p.plan((-0.8, 0.0, 0.0, 0.5), (0.8, 0.1, 0.5), obs)
    m = path.points.shape[0]
    assert path.points.shape == (m, 2) and path.points.dtype == np.float64
    np.testing.assert_allclose(path.points[0], [-0.8, 0.0], atol=1e-9)
    np.testing.assert_allclose(path.points[-1], [0.8, 0.1], atol=1e-9)
    assert path.s.shape == path.curvature.shape == (m,)
    assert np.all(np.diff(path.s) >= 0) and path.length == pytest.approx(path.s[-1])
    assert np.isfinite(path.curvature).all()
    assert path.clear and path.min_clearance >= CLEAR
    if name in ("bezier", "bezier_like", "jolly_cubic"):
        assert path.control_points is not None
    # the batch API exists for every planner
    paths = p.plan_batch(np.array([[-0.8, 0, 0, 0.5]] * 2), np.array([[0.8, 0.1, 0.5]] * 2), obs)
    assert len(paths) == 2


@pytest.mark.parametrize("name", ALL)
def test_bad_input(name):
    p = get_planner(name)
    with pytest.raises(ValueError, match="start"):
        p.plan((0.0, np.nan, 0.0, 0.0), (1.0, 0.0, 0.0), np.zeros((0, 2)))
    with pytest.raises(ValueError, match="goal"):
        p.plan((0.0, 0.0, 0.0, 0.0), (1.0, 0.0), np.zeros((0, 2)))
    with pytest.raises(ValueError, match="obstacles"):
        p.plan((0.0, 0.0, 0.0, 0.0), (1.0, 0.0, 0.0), [[np.inf, 0.0]])
    # start equal to goal is a valid zero-length path
    path = p.plan((0.3, 0.2, 1.0, 0.0), (0.3, 0.2, 0.0), [[1.0, 1.0]])
    assert path.length == 0.0
    np.testing.assert_allclose(path.points, [[0.3, 0.2]] * path.points.shape[0])
    assert np.isfinite(path.curvature).all()


CTRL = dict(
    wheel_radius=0.025, axle_length=0.066, max_wheel_speed=80.0, max_accel=6.0, max_lat_accel=4.0
)


def simulate(planner, start, goal, obs, frames=480, noise=0.0, seed=0, replan=True):
    """Ideal unicycle (eq. 11) under the controller, replanning every frame at 60 Hz."""
    rng = np.random.default_rng(seed)
    ctrl = WheelSpeedController(**CTRL)
    dt = 1 / 60
    pose, v = np.array(start[:3], float), float(start[3])
    path = planner.plan((*pose, v), goal, obs)
    min_d, max_wheel = np.inf, 0.0
    for _ in range(frames):
        meas = pose + rng.normal(0, noise, 3) * [1, 1, 5]
        if replan:
            path = planner.plan((*meas, v), goal, obs)
        wl, wr = ctrl.command(path, meas, v, 0.0, dt)
        assert np.isfinite([wr, wl]).all()
        max_wheel = max(max_wheel, abs(wr), abs(wl))
        v, w = body_velocity(wl, wr, 0.025, 0.066)
        pose = unicycle_step(pose, v, w, dt)
        if len(obs):
            min_d = min(min_d, np.hypot(*(obs - pose[:2]).T).min())
    return pose, max_wheel, min_d


@pytest.mark.parametrize("name", ALL)
def test_robot_reaches_goal_pose_under_the_controller(name):
    planner = get_planner(name)
    obs = np.array([[0.0, 0.25], [0.45, -0.3], [-0.5, -0.5]])
    goal = (0.8, 0.2, np.pi / 2)
    pose, max_wheel, min_d = simulate(planner, (-0.8, 0.0, 0.3, 0.0), goal, obs, noise=0.002)
    assert np.hypot(pose[0] - goal[0], pose[1] - goal[1]) < 0.03
    # the robot is symmetric: either face may point along the goal heading
    assert abs(wrap_angle(2 * (pose[2] - goal[2]))) / 2 < 0.15
    assert max_wheel <= 80.0 + 1e-9
    if name != "straight":
        assert min_d > 0.053 * 2  # bodies never touch


def test_robot_drives_backwards_when_target_is_behind():
    planner = get_planner("bezier")
    ctrl = WheelSpeedController(**CTRL)
    path = planner.plan((0.0, 0.0, 0.0, 0.0), (-0.5, 0.0, 0.0), np.zeros((0, 2)))
    assert path.face == -1
    wl, wr = ctrl.command(path, (0.0, 0.0, 0.0), 0.0)
    v, _ = body_velocity(wl, wr, 0.025, 0.066)
    assert v < 0
    pose, _, _ = simulate(
        planner, (0.0, 0.0, 0.0, 0.0), (-0.5, 0.0, 0.0), np.zeros((0, 2)), frames=120
    )
    assert np.hypot(pose[0] + 0.5, pose[1]) < 0.03


def test_controller_limits_on_random_paths_and_poses():
    rng = np.random.default_rng(5)
    ctrl = WheelSpeedController(**CTRL)
    planner = get_planner("bezier_like")
    for _ in range(200):
        start, goal, obs = random_scene(rng)
        v_now = start[3]
        path = planner.plan(start, goal, obs)
        pose = start[:3] + rng.normal(0, 0.05, 3)
        wl, wr = ctrl.command(path, pose, v_now, rng.uniform(0, 1), 1 / 60)
        assert np.isfinite([wr, wl]).all()
        assert max(abs(wr), abs(wl)) <= 80.0 + 1e-9
        v, w = body_velocity(wl, wr, 0.025, 0.066)
        assert abs(v - v_now) <= 6.0 / 60 + 1e-9  # the acceleration limit, signed
        if abs(v) > 1e-6:
            assert abs(v * w) <= 4.0 + 1e-9  # the lateral acceleration v²κ = |v ω|


def test_controller_never_nan_on_degenerate_input():
    ctrl = WheelSpeedController(**CTRL)
    path = get_planner("bezier").plan((0.0, 0.0, 0.0, 0.0), (0.0, 0.0, 1.0), None)
    for pose in [(0.0, 0.0, 0.0), (np.nan, 0.0, 0.0), (5.0, -5.0, 3.0)]:
        out = ctrl.command(path, pose, np.nan)
        assert np.isfinite(out).all()


def test_command_batch_matches_single():
    rng = np.random.default_rng(7)
    ctrl = WheelSpeedController(**CTRL)
    planner = get_planner("bezier_like")
    scenes = [random_scene(rng) for _ in range(6)]
    starts = np.array([s for s, _, _ in scenes])
    goals = np.array([g for _, g, _ in scenes])
    obs = np.array([o for _, _, o in scenes])
    paths = planner.plan_batch(starts, goals, obs)
    poses = starts[:, :3] + 0.01
    batch = ctrl.command_batch(paths, poses, starts[:, 3], np.zeros(6), 1 / 60)
    from_list = ctrl.command_batch(list(paths), poses, starts[:, 3], np.zeros(6), 1 / 60)
    np.testing.assert_allclose(batch, from_list)
    for b in range(6):
        np.testing.assert_allclose(batch[b], ctrl.command(paths[b], poses[b], starts[b, 3]))


def test_controller_rejects_unknown_parameter():
    with pytest.raises(ValueError, match="max_speed"):
        WheelSpeedController(max_speed=2.0)


@pytest.mark.parametrize("name", ALL)
def test_plan_batch_is_plan_for_every_planner(name):
    # batched planners (and the padded PathBatch they return) give exactly the single paths,
    # including a zero-length path and obstacles sitting on an end point
    rng = np.random.default_rng(11)
    scenes = [random_scene(rng) for _ in range(6)]
    starts = np.array([s for s, _, _ in scenes])
    goals = np.array([g for _, g, _ in scenes])
    obs = np.array([o for _, _, o in scenes])
    goals[2, :2] = starts[2, :2]
    obs[3, 0] = starts[3, :2]
    p = get_planner(name)
    batch = p.plan_batch(starts, goals, obs)
    assert len(batch) == 6
    for b in range(6):
        single = p.plan(starts[b], goals[b], obs[b])
        for attr in ("points", "s", "curvature", "heading", "goal"):
            np.testing.assert_array_equal(getattr(batch[b], attr), getattr(single, attr))
        assert batch[b].clear == single.clear and batch[b].repaired == single.repaired
        assert batch[b].min_clearance == single.min_clearance
