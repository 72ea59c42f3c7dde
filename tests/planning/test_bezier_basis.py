"""Mathematical facts about the Bernstein and Bernstein-like bases (eq. 1-3, 17-18)."""

from math import comb

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from planners import bezier as bz

orders = st.integers(min_value=2, max_value=8)
lams = st.floats(min_value=-1.0, max_value=1.0, allow_nan=False)
ts = st.lists(st.floats(min_value=0.0, max_value=1.0), min_size=1, max_size=20)


@settings(max_examples=200, deadline=None)
@given(n=orders, lam=lams, t=ts)
def test_bernstein_like_partition_of_unity_and_nonnegative(n, lam, t):
    b = bz.bernstein_like(n, t, lam)
    assert b.shape == (len(t), n + 1)
    np.testing.assert_allclose(b.sum(axis=1), 1.0, atol=1e-12)
    assert (b >= -1e-14).all()


@settings(max_examples=100, deadline=None)
@given(n=st.integers(min_value=0, max_value=12), t=ts)
def test_bernstein_partition_of_unity_and_nonnegative(n, t):
    b = bz.bernstein(n, t)
    np.testing.assert_allclose(b.sum(axis=1), 1.0, atol=1e-12)
    assert (b >= 0).all()


def test_bernstein_matches_closed_form():
    t = np.linspace(0, 1, 7)
    b = bz.bernstein(4, t)
    for i in range(5):
        np.testing.assert_allclose(b[:, i], comb(4, i) * t**i * (1 - t) ** (4 - i))


def test_bernstein_like_matches_eq17_written_out_for_quartic():
    # eq. 17 for n = 4, written by hand from the paper's formula with C(q, p) = 0 conventions.
    t = np.linspace(0, 1, 11)
    lam = -0.8
    C = [[1], [1, 1], [1, 2, 1], [1, 3, 3, 1], [1, 4, 6, 4, 1]]

    def c(q, p):
        return 0 if p < 0 or p > q else C[q][p]

    expected = np.stack(
        [
            (
                1
                + (3 * c(2, i - 1) + c(3, i) - c(4, i)) / c(4, i) * lam
                - 2 * c(3, i) / c(4, i) * lam * t
                + lam * t**2
            )
            * c(4, i)
            * t**i
            * (1 - t) ** (4 - i)
            for i in range(5)
        ],
        axis=1,
    )
    np.testing.assert_allclose(bz.bernstein_like(4, t, lam), expected, atol=1e-14)


@pytest.mark.parametrize("n", range(2, 9))
def test_lambda_zero_is_bernstein(n):
    t = np.linspace(0, 1, 33)
    np.testing.assert_allclose(bz.bernstein_like(n, t, 0.0), bz.bernstein(n, t), atol=1e-14)


@settings(max_examples=100, deadline=None)
@given(n=orders, lam=lams, seed=st.integers(0, 2**31 - 1))
def test_end_points_interpolated(n, lam, seed):
    P = np.random.default_rng(seed).normal(size=(n + 1, 2)) * 100
    ends = bz.curve(P, [0.0, 1.0], lam)
    np.testing.assert_allclose(ends[0], P[0], atol=1e-9)
    np.testing.assert_allclose(ends[1], P[-1], atol=1e-9)


@settings(max_examples=100, deadline=None)
@given(n=orders, lam=lams, seed=st.integers(0, 2**31 - 1))
def test_end_tangents_keep_direction_but_scale_by_n_plus_2lambda(n, lam, seed):
    # Derived from eq. 17 and checked here:
    #   P*'(0) = (n + 2λ)(P1 - P0),  P*'(1) = (n + 2λ)(Pn - Pn-1).
    # So λ keeps the end headings (hitting angle) but changes the end speed in t; for
    # n = 2, λ = -1 the ends become stationary points.
    P = np.random.default_rng(seed).normal(size=(n + 1, 2))
    d = bz.derivative(P, [0.0, 1.0], lam)
    np.testing.assert_allclose(d[0], (n + 2 * lam) * (P[1] - P[0]), atol=1e-9)
    np.testing.assert_allclose(d[1], (n + 2 * lam) * (P[-1] - P[-2]), atol=1e-9)


def test_quadratic_lambda_minus_one_has_stationary_ends_and_finite_curvature():
    P = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]])
    d = bz.derivative(P, [0.0, 1.0], -1.0)
    np.testing.assert_allclose(d, 0.0, atol=1e-12)
    k = bz.curvature(P, np.linspace(0, 1, 11), -1.0)
    assert np.isfinite(k).all()


@settings(max_examples=60, deadline=None)
@given(n=orders, lam=lams, seed=st.integers(0, 2**31 - 1))
def test_derivatives_match_finite_differences(n, lam, seed):
    P = np.random.default_rng(seed).normal(size=(n + 1, 2))
    t = np.linspace(0.05, 0.95, 19)
    h = 1e-6
    fd1 = (bz.curve(P, t + h, lam) - bz.curve(P, t - h, lam)) / (2 * h)
    np.testing.assert_allclose(bz.derivative(P, t, lam), fd1, rtol=1e-6, atol=1e-6)
    h2 = 1e-5
    d2 = bz.second_derivative(P, t, lam)
    fd2 = (bz.derivative(P, t + h2, lam) - bz.derivative(P, t - h2, lam)) / (2 * h2)
    np.testing.assert_allclose(d2, fd2, rtol=1e-6, atol=1e-6 * np.abs(d2).max())


def test_classical_derivative_equals_eq15_hodograph():
    P = np.array([[300, 100], [200, 400], [400, 600], [600, 500], [800, 700]], float)
    t = np.linspace(0, 1, 21)
    hodo = bz.bernstein(3, t) @ (4 * np.diff(P, axis=0))
    np.testing.assert_allclose(bz.derivative(P, t), hodo, atol=1e-9)


def test_curvature_of_circle_like_quadratic_and_sign():
    # A counter-clockwise turn has positive curvature; a mirrored one negative.
    P = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]])
    t = np.linspace(0, 1, 9)
    k = bz.curvature(P, t)
    assert (k > 0).all()
    assert (bz.curvature(P * [1, -1], t) < 0).all()
    # At t = 0.5: P' = (1, 1), P'' = (-2, 2)  ->  κ = (1*2 - 1*(-2)) / 2^(3/2)
    np.testing.assert_allclose(bz.curvature(P, [0.5]), 4 / 2**1.5)


@pytest.mark.parametrize("lam", [0.0, -0.8, 0.6])
def test_arc_length_matches_dense_polyline(lam):
    P = np.array([[300, 100], [200, 400], [400, 600], [600, 500], [800, 700]], float)
    pts = bz.curve(P, np.linspace(0, 1, 200001), lam)
    poly = np.hypot(*np.diff(pts, axis=0).T).sum()
    assert bz.arc_length(P, lam) == pytest.approx(poly, rel=1e-8)


def test_batched_evaluation_equals_single():
    rng = np.random.default_rng(3)
    P = rng.normal(size=(5, 4, 2))
    t = np.linspace(0, 1, 17)
    out = bz.curve(P, t, -0.5)
    assert out.shape == (5, 17, 2)
    for b in range(5):
        np.testing.assert_allclose(out[b], bz.curve(P[b], t, -0.5))
    np.testing.assert_allclose(bz.arc_length(P, -0.5)[2], bz.arc_length(P[2], -0.5))


def test_basis_cache_is_read_only():
    b, _, _ = bz.basis_matrices(4, -0.8, 16)
    with pytest.raises(ValueError):
        b[0, 0] = 5.0


@pytest.mark.parametrize("lam", [1.5, -1.01, float("nan"), float("inf")])
def test_bad_lambda_named(lam):
    with pytest.raises(ValueError, match="lam"):
        bz.bernstein_like(3, [0.5], lam)
    with pytest.raises(ValueError, match="lam"):
        bz.curve(np.zeros((4, 2)), [0.5], lam)


def test_bad_polygons():
    with pytest.raises(ValueError, match="at least two"):
        bz.curve(np.zeros((1, 2)), [0.5])
    with pytest.raises(ValueError, match="finite"):
        bz.curve(np.array([[0.0, 0.0], [np.nan, 1.0]]), [0.5])
    with pytest.raises(ValueError, match="n >= 2"):
        bz.curve(np.zeros((2, 2)), [0.5], lam=-0.5)
    with pytest.raises(ValueError, match=">= 2"):
        bz.bernstein_like(1, [0.5], 0.3)
