"""Wheel kinematics (eq. 7-11); wheel order [left, right] as everywhere in the package."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from planners import body_velocity, wheel_speeds
from planners.kinematics import unicycle_step, wrap_angle

R, L = 0.025, 0.066
finite = st.floats(min_value=-50.0, max_value=50.0, allow_nan=False)


@settings(max_examples=200, deadline=None)
@given(v=finite, w=finite)
def test_wheel_speeds_and_body_velocity_are_inverse(v, w):
    wl, wr = wheel_speeds(v, w, R, L)
    v2, w2 = body_velocity(wl, wr, R, L)
    np.testing.assert_allclose([v2, w2], [v, w], atol=1e-9)


def test_eq10_and_eq9_by_hand():
    wl, wr = wheel_speeds(1.0, 2.0, R, L)  # turning left: the right wheel is faster
    assert np.isclose(wr, 1.0 / R + L / (2 * R) * 2.0)
    assert np.isclose(wl, 1.0 / R - L / (2 * R) * 2.0)
    M = np.array([[R / 2, R / 2], [R / L, -R / L]])  # eq. 9, written for (ω_R, ω_L)
    np.testing.assert_allclose(body_velocity(wl, wr, R, L), M @ [wr, wl])


def test_vectorised():
    v = np.array([0.0, 1.0, -1.0])
    w = np.array([3.0, 0.0, 1.0])
    wl, wr = wheel_speeds(v, w, R, L)
    assert wr.shape == (3,)
    np.testing.assert_allclose(body_velocity(wl, wr, R, L), [v, w])


def test_wrap_angle_range():
    a = np.linspace(-20, 20, 10001)
    w = wrap_angle(a)
    assert (w > -np.pi).all() and (w <= np.pi).all()
    np.testing.assert_allclose(np.cos(w), np.cos(a), atol=1e-12)
    assert wrap_angle(-np.pi) == np.pi


def test_unicycle_step_exact_circle_and_no_side_slip():
    # constant v, ω traces a circle of radius v/ω; the full turn returns to the start
    pose = np.array([0.0, 0.0, 0.0])
    v, w, n = 1.0, 2.0, 1000
    dt = 2 * np.pi / w / n
    traj = [pose]
    for _ in range(n):
        pose = unicycle_step(pose, v, w, dt)
        traj.append(pose)
    traj = np.array(traj)
    np.testing.assert_allclose(traj[-1, :2], 0.0, atol=1e-9)
    np.testing.assert_allclose(np.hypot(traj[:, 0], traj[:, 1] - v / w), v / w, atol=1e-9)
    # eq. 12: displacement direction matches heading at the chord midpoint
    d = np.diff(traj[:, :2], axis=0)
    mid = traj[:-1, 2] + w * dt / 2
    np.testing.assert_allclose(d[:, 0] * np.sin(mid) - d[:, 1] * np.cos(mid), 0.0, atol=1e-12)
