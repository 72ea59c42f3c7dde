"""Scenario suites: seeded scenes, their rules, and the metrics measured in the physics."""

from __future__ import annotations

import math

import numpy as np
import pytest

from mirosot_sim.config import ConfigError
from mirosot_sim.scenarios.fig4 import fig4_scene
from mirosot_sim.scenarios.metrics import max_curvature
from mirosot_sim.scenarios.pose import PoseScene
from mirosot_sim.scenarios.suites import available_suites, load_suite


def test_the_shipped_suites():
    assert available_suites() == ["fig4", "passage", "pose", "strike", "wall"]


@pytest.mark.parametrize("name", ["fig4", "passage", "pose", "strike", "wall"])
def test_the_same_seed_gives_the_same_scene(name):
    suite = load_suite(name)
    assert suite.scene(3) == load_suite(name).scene(3)
    assert suite.scene(3) != suite.scene(4)


def test_fig4_seed_0_is_the_papers_scene_scaled_about_the_centre_spot():
    suite = load_suite("fig4")
    scene = suite.scene(0)
    assert scene.robot[:2] == pytest.approx((-0.4, -0.6))
    assert scene.ball[:2] == pytest.approx((0.6, 0.6))
    assert [o[:2] for o in scene.others] == [pytest.approx((-0.2, 0.4)), pytest.approx((0.2, 0.2))]
    # moving towards the virtual point (200, 400) -> (-0.6, 0.0)
    assert scene.robot[2] == pytest.approx(math.atan2(0.6, -0.2))
    assert fig4_scene(0, suite._pitch, suite.config) == scene


def test_a_passage_scene_has_one_gap_of_the_drawn_width_across_the_way():
    suite = load_suite("passage")
    for seed in range(5):
        s = suite.scene(seed)
        walls = np.array([o[:2] for o in s.others])
        assert len(walls) == 4
        gap = np.linalg.norm(walls[0] - walls[2]) - 0.075  # the two robots flanking it
        assert suite.config.min_gap - 1e-9 <= gap <= suite.config.max_gap + 1e-9
        mid = (walls[0] + walls[2]) / 2
        start, target = np.array(s.robot[:2]), np.array(s.target[:2])
        assert np.dot(mid - start, target - mid) > 0  # the gap lies between them


def test_an_unknown_suite_or_parameter_lists_the_valid_ones():
    with pytest.raises(ConfigError, match="strike"):
        load_suite("slalom")
    with pytest.raises(ConfigError, match="max_others"):
        load_suite("pose", {"robots": 3})


def test_curvature_of_a_driven_circle_is_one_over_its_radius():
    t = np.linspace(0, math.pi, 400)
    arc = np.c_[0.4 * np.cos(t), 0.4 * np.sin(t)]
    assert max_curvature(arc) == pytest.approx(2.5, rel=0.02)
    assert max_curvature(np.c_[t, 0 * t]) == pytest.approx(0.0, abs=1e-9)


def _pose(others=(), target=(0.6, 0.0, 0.0)) -> PoseScene:
    return PoseScene(
        "pose", 0, (-0.6, 0.0, 0.0, 0.0), target, (0.0, 0.7), tuple(others), (False,) * len(others)
    )


def test_a_clear_pose_is_reached_in_time_with_every_metric():
    runner = load_suite("pose").runner("bezier_like")
    result, m = runner._pose.measure(_pose())
    assert result.success and 0.5 < result.time_s < 3.0
    assert result.heading_err_deg <= 90
    assert m.distance_m == pytest.approx(1.2, abs=0.1)
    assert m.contacts == 0 and m.contact_impulse == 0.0
    assert math.isnan(m.min_clearance_m)  # no other robot
    assert m.replans > 10 and m.plan_us_p95 >= 0


def test_driving_straight_through_a_robot_counts_the_contact_and_its_impulse():
    runner = load_suite("pose").runner("straight")
    result, m = runner._pose.measure(_pose(others=[(0.0, 0.0, 0.0)]))
    assert m.contacts >= 1 and m.contact_impulse > 0
    assert m.min_clearance_m < 0.01  # face to face, or nearer at a corner
    bezier = load_suite("pose").runner("bezier_like")
    _, m2 = bezier._pose.measure(_pose(others=[(0.0, 0.0, 0.0)]))
    assert m2.contacts == 0 and m2.min_clearance_m > 0.02  # it plans round the robot


def test_a_strike_trial_reports_success_by_the_strike_rule():
    runner = load_suite("strike").runner("bezier_like")
    out = runner.run(0)
    assert out.outcome == "hit" and out.success is True and abs(out.angle_deg) <= 30
    assert 0 < out.time_s < 6 and 0 <= out.heading_err_deg <= 90
