"""Bézier and Bernstein-like curve maths (paper eq. 1-3, 13-18), vectorised.

Everything here is unit-free: control points may be metres, pixels or the paper's
figure units; the curve, its derivatives and its arc length come out in the same units
(derivatives per unit of the curve parameter ``t``, curvature in 1/units).

Shapes: ``t`` is ``(m,)``; a control polygon ``P`` is ``(n+1, 2)`` or a batch
``(B, n+1, 2)``; evaluated curves are ``(m, 2)`` or ``(B, m, 2)``.
"""

from __future__ import annotations

from functools import lru_cache
from math import comb, isfinite

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]

__all__ = [
    "arc_length",
    "basis_matrices",
    "bernstein",
    "bernstein_like",
    "bernstein_like_derivatives",
    "check_lambda",
    "curvature",
    "curve",
    "derivative",
    "second_derivative",
    "signed_curvature",
]


def _c(q: int, p: int) -> int:
    """Binomial coefficient with the paper's convention C(q, p) = 0 for p < 0 or p > q."""
    if p < 0 or p > q or q < 0:
        return 0
    return comb(q, p)


def check_lambda(lam: float) -> float:
    """Return ``lam`` as float, or raise ``ValueError`` if it is not a finite value in [-1, 1]."""
    lam_f = float(lam)
    if not isfinite(lam_f) or not -1.0 <= lam_f <= 1.0:
        raise ValueError(f"lam must be a finite value in [-1, 1], got {lam!r}")
    return lam_f


def _check_order(n: int, minimum: int = 0) -> int:
    if int(n) != n or n < minimum:
        raise ValueError(f"curve order n must be an integer >= {minimum}, got {n!r}")
    return int(n)


def _as_t(t: ArrayLike) -> FloatArray:
    t_arr = np.atleast_1d(np.asarray(t, dtype=np.float64))
    if t_arr.ndim != 1:
        raise ValueError(f"t must be a scalar or a 1-D array, got shape {t_arr.shape}")
    if not np.isfinite(t_arr).all():
        raise ValueError(f"t must be finite, got {t_arr[~np.isfinite(t_arr)][:3]!r}")
    return t_arr


def _bernstein_raw(n: int, t: FloatArray) -> FloatArray:
    """Bernstein basis of order n >= 0 (no validation); zero columns are never needed here."""
    i = np.arange(n + 1)
    coef = np.array([comb(n, k) for k in range(n + 1)], dtype=np.float64)
    # t**0 * 0**0 == 1 in numpy, which is what the end points need.
    return coef * t[:, None] ** i * (1.0 - t[:, None]) ** (n - i)


def bernstein(n: int, t: ArrayLike) -> FloatArray:
    """Bernstein basis b_{i,n}(t) (eq. 2), shape ``(len(t), n+1)``."""
    return _bernstein_raw(_check_order(n), _as_t(t))


def _shape_coefficients(n: int) -> tuple[FloatArray, FloatArray]:
    """Coefficients a_i, c_i of eq. 17: b*_i = (1 + a_i λ - c_i λ t + λ t²) b_i."""
    a = np.empty(n + 1)
    c = np.empty(n + 1)
    for i in range(n + 1):
        cni = comb(n, i)
        a[i] = (3 * _c(n - 2, i - 1) + _c(n - 1, i) - cni) / cni
        c[i] = 2 * _c(n - 1, i) / cni
    return a, c


def _shifted(b: FloatArray, n: int) -> tuple[FloatArray, FloatArray]:
    """Columns b_{i-1} and b_i (zero outside 0..n-1) of an order-(n-1) basis, for i = 0..n."""
    m = b.shape[0]
    zero = np.zeros((m, 1))
    return np.hstack([zero, b]), np.hstack([b, zero])


def bernstein_like_derivatives(
    n: int, t: ArrayLike, lam: float
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Bernstein-like basis (eq. 17) and its first and second t-derivatives.

    Each is ``(len(t), n+1)``. With g_i(t) = 1 + a_i λ - c_i λ t + λ t² and b_i the
    Bernstein basis, b*_i = g_i b_i, so
    b*_i' = g_i' b_i + g_i b_i' and b*_i'' = g_i'' b_i + 2 g_i' b_i' + g_i b_i'',
    with g_i' = λ (2t - c_i), g_i'' = 2λ and b_i' = n (b_{i-1,n-1} - b_{i,n-1}).
    For λ = 0 this is the classical Bernstein basis (any n >= 0); otherwise n >= 2.
    """
    lam = check_lambda(lam)
    n = _check_order(n, 2 if lam != 0.0 else 0)
    t_arr = _as_t(t)
    b = _bernstein_raw(n, t_arr)
    if n >= 1:
        lo, hi = _shifted(_bernstein_raw(n - 1, t_arr), n)
        db = n * (lo - hi)
    else:
        db = np.zeros_like(b)
    if n >= 2:
        b2 = _bernstein_raw(n - 2, t_arr)
        m = t_arr.shape[0]
        z = np.zeros((m, 1))
        # b_i'' = n(n-1) (b_{i-2,n-2} - 2 b_{i-1,n-2} + b_{i,n-2})
        d2b = (
            n
            * (n - 1)
            * (np.hstack([z, z, b2]) - 2 * np.hstack([z, b2, z]) + np.hstack([b2, z, z]))
        )
    else:
        d2b = np.zeros_like(b)
    if lam == 0.0:
        return b, db, d2b
    a, c = _shape_coefficients(n)
    tt = t_arr[:, None]
    g = 1.0 + a * lam - c * lam * tt + lam * tt * tt
    dg = lam * (2.0 * tt - c)
    d2g = 2.0 * lam
    return g * b, dg * b + g * db, d2g * b + 2.0 * dg * db + g * d2b


def bernstein_like(n: int, t: ArrayLike, lam: float) -> FloatArray:
    """Bernstein-like basis b*_{i,n}(t; λ) of eq. 17, shape ``(len(t), n+1)``; n >= 2."""
    lam = check_lambda(lam)
    _check_order(n, 2)
    return bernstein_like_derivatives(n, t, lam)[0]


@lru_cache(maxsize=512)
def _cached_basis(n: int, lam: float, m: int) -> tuple[FloatArray, FloatArray, FloatArray]:
    t = np.linspace(0.0, 1.0, m)
    mats = bernstein_like_derivatives(n, t, lam)
    for mat in mats:
        mat.setflags(write=False)  # shared cache entries must never be mutated
    return mats


def basis_matrices(n: int, lam: float, m: int) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Cached (read-only) basis, d/dt and d²/dt² matrices on the uniform grid of m points in [0, 1].

    Planners call this every replan; the cache turns basis evaluation into a lookup.
    """
    return _cached_basis(int(n), check_lambda(lam), int(m))


def _as_polygon(P: ArrayLike, lam: float) -> FloatArray:
    P_arr = np.asarray(P, dtype=np.float64)
    if P_arr.ndim not in (2, 3) or P_arr.shape[-1] != 2:
        raise ValueError(
            f"control points must have shape (n+1, 2) or (B, n+1, 2), got {P_arr.shape}"
        )
    if P_arr.shape[-2] < 2:
        raise ValueError(f"need at least two control points, got {P_arr.shape[-2]}")
    if lam != 0.0 and P_arr.shape[-2] < 3:
        raise ValueError(f"lam={lam} needs at least three control points (n >= 2)")
    if not np.isfinite(P_arr).all():
        bad = P_arr[~np.isfinite(P_arr)]
        raise ValueError(f"control points must be finite, got {bad[:3]!r}")
    return P_arr


def _evaluate(P: ArrayLike, t: ArrayLike, lam: float, which: int) -> FloatArray:
    lam = check_lambda(lam)
    P_arr = _as_polygon(P, lam)
    basis = bernstein_like_derivatives(P_arr.shape[-2] - 1, t, lam)[which]
    return basis @ P_arr  # (m, n+1) @ (..., n+1, 2) -> (..., m, 2)


def curve(P: ArrayLike, t: ArrayLike, lam: float = 0.0) -> FloatArray:
    """Points of the Bézier (λ = 0, eq. 1/13) or Bézier-like (eq. 18) curve at ``t``."""
    return _evaluate(P, t, lam, 0)


def derivative(P: ArrayLike, t: ArrayLike, lam: float = 0.0) -> FloatArray:
    """Analytic dP/dt (eq. 15 for λ = 0), same units as P per unit t."""
    return _evaluate(P, t, lam, 1)


def second_derivative(P: ArrayLike, t: ArrayLike, lam: float = 0.0) -> FloatArray:
    """Analytic d²P/dt²."""
    return _evaluate(P, t, lam, 2)


def signed_curvature(d1: FloatArray, d2: FloatArray) -> FloatArray:
    """Signed curvature (x'y'' - y'x'') / |P'|³ from first and second derivatives (..., 2).

    Where the curve is stationary (|P'| = 0, e.g. λ = -1 at the ends of a quadratic) the
    curvature is undefined; we return 0 there rather than NaN or inf so callers stay finite.
    """
    cross = d1[..., 0] * d2[..., 1] - d1[..., 1] * d2[..., 0]
    speed3 = np.hypot(d1[..., 0], d1[..., 1]) ** 3
    tiny = speed3 <= 1e-300
    return np.where(tiny, 0.0, cross / np.where(tiny, 1.0, speed3))


def curvature(P: ArrayLike, t: ArrayLike, lam: float = 0.0) -> FloatArray:
    """Signed curvature κ(t) in 1/units (positive = turning left/CCW), shape (..., m)."""
    lam = check_lambda(lam)
    P_arr = _as_polygon(P, lam)
    _, b1, b2 = bernstein_like_derivatives(P_arr.shape[-2] - 1, t, lam)
    return signed_curvature(b1 @ P_arr, b2 @ P_arr)


# Gauss-Legendre on sub-intervals: the speed |P'| is smooth, so 16 panels x 8 nodes is
# accurate to ~1e-12 relative for the curve orders used here.
_GL_X, _GL_W = np.polynomial.legendre.leggauss(8)


def arc_length(P: ArrayLike, lam: float = 0.0, t0: float = 0.0, t1: float = 1.0, panels: int = 16):
    """Arc length of the curve between t0 and t1 (Gauss-Legendre quadrature of |P'|).

    Returns a float for one polygon or an array ``(B,)`` for a batch.
    """
    lam = check_lambda(lam)
    P_arr = _as_polygon(P, lam)
    edges = np.linspace(t0, t1, panels + 1)
    half = 0.5 * np.diff(edges)
    mid = 0.5 * (edges[1:] + edges[:-1])
    nodes = (mid[:, None] + half[:, None] * _GL_X).ravel()
    weights = (half[:, None] * _GL_W).ravel()
    d1 = bernstein_like_derivatives(P_arr.shape[-2] - 1, nodes, lam)[1] @ P_arr
    total = np.hypot(d1[..., 0], d1[..., 1]) @ weights
    return float(total) if np.ndim(total) == 0 else total
