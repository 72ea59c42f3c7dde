"""Polyline geometry: arc length, discrete curvature, clearance to obstacles. Unit-free."""

from __future__ import annotations

import numpy as np


def cumulative_length(points: np.ndarray) -> np.ndarray:
    """Arc length from the first point, ``(..., m)``, for points ``(..., m, 2)``."""
    seg = np.hypot(*np.moveaxis(np.diff(points, axis=-2), -1, 0))
    zero = np.zeros((*seg.shape[:-1], 1))
    return np.concatenate([zero, np.cumsum(seg, axis=-1)], axis=-1)


def discrete_curvature(points: np.ndarray) -> np.ndarray:
    """Signed Menger curvature 4·area/(abc) at each interior point, ends copied; (m,)."""
    m = points.shape[0]
    k = np.zeros(m)
    if m < 3:
        return k
    a = points[1:-1] - points[:-2]
    b = points[2:] - points[1:-1]
    c = points[2:] - points[:-2]
    cross = a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]
    den = np.hypot(*a.T) * np.hypot(*b.T) * np.hypot(*c.T)
    ok = den > 1e-300
    k[1:-1] = np.where(ok, 2.0 * cross / np.where(ok, den, 1.0), 0.0)
    k[0], k[-1] = k[1], k[-2]
    return k


def segment_distances(points: np.ndarray, obstacles: np.ndarray):
    """Distance from each obstacle to a polyline, batched.

    points ``(B, m, 2)``, obstacles ``(B, k, 2)`` -> (dist ``(B, k)``, segment index ``(B, k)``,
    segment parameter u ``(B, k)``, closest point ``(B, k, 2)``). k = 0 or m = 1 are fine.
    """
    B, m, _ = points.shape
    k = obstacles.shape[1]
    if m == 1 or k == 0:
        rel = obstacles - points[:, :1, :]
        d = np.hypot(rel[..., 0], rel[..., 1])
        zeros = np.zeros((B, k))
        return d, zeros.astype(np.intp), zeros, np.broadcast_to(points[:, :1, :], (B, k, 2))
    # x and y handled as separate arrays: reductions over a length-2 axis are slow.
    px, py = points[..., 0], points[..., 1]
    ax, ay = px[:, :-1, None], py[:, :-1, None]  # (B, m-1, 1)
    dx, dy = px[:, 1:, None] - ax, py[:, 1:, None] - ay
    rx = obstacles[:, None, :, 0] - ax  # (B, m-1, k)
    ry = obstacles[:, None, :, 1] - ay
    dd = dx * dx + dy * dy
    u = np.clip((rx * dx + ry * dy) / np.where(dd > 0, dd, 1.0), 0.0, 1.0)
    ox, oy = rx - u * dx, ry - u * dy
    dist2 = ox * ox + oy * oy  # (B, m-1, k)
    seg = dist2.argmin(axis=1)  # (B, k)
    bi = np.arange(B)[:, None]
    ki = np.arange(k)[None, :]
    u_best = u[bi, seg, ki]
    closest = points[bi, seg] + u_best[..., None] * (points[bi, seg + 1] - points[bi, seg])
    return np.sqrt(dist2[bi, seg, ki]), seg, u_best, closest


# ---------------------------------------------------------------------------- fast paths
# The planners call these every frame on small arrays, where numpy's per-call overhead
# dominates: x and y come as separate arrays, reductions run along the last (contiguous)
# axis and gathers use flat indices. The arithmetic is the same as in the functions above.


def cumulative_length_xy(px: np.ndarray, py: np.ndarray) -> np.ndarray:
    """cumulative_length for points given as x ``(B, m)`` and y ``(B, m)``."""
    B, m = px.shape
    s = np.empty((B, m))
    s[:, 0] = 0.0
    np.cumsum(np.hypot(px[:, 1:] - px[:, :-1], py[:, 1:] - py[:, :-1]), axis=1, out=s[:, 1:])
    return s


def segment_distances_xy(px: np.ndarray, py: np.ndarray, ox: np.ndarray, oy: np.ndarray):
    """segment_distances with x/y split: px, py ``(B, m)`` with m >= 2, ox, oy ``(B, k)``.

    Returns (dist, seg, u, closest x, closest y), each ``(B, k)``.
    """
    B, m = px.shape
    k = ox.shape[1]
    ax, ay = px[:, None, :-1], py[:, None, :-1]  # (B, 1, m-1)
    dx = px[:, 1:] - px[:, :-1]
    dy = py[:, 1:] - py[:, :-1]
    dd = dx * dx + dy * dy
    dd = np.where(dd > 0, dd, 1.0)[:, None, :]
    dx, dy = dx[:, None, :], dy[:, None, :]
    rx = ox[:, :, None] - ax  # (B, k, m-1)
    ry = oy[:, :, None] - ay
    u = (rx * dx + ry * dy) / dd
    np.maximum(u, 0.0, out=u)
    np.minimum(u, 1.0, out=u)
    rx -= u * dx
    ry -= u * dy
    rx *= rx
    ry *= ry
    rx += ry  # squared distances (B, k, m-1)
    seg = rx.argmin(axis=2)  # (B, k)
    flat = seg + np.arange(0, B * k * (m - 1), m - 1).reshape(B, k)
    u_best = u.reshape(-1)[flat]
    dist = np.sqrt(rx.reshape(-1)[flat])
    row = seg + np.arange(0, B * m, m)[:, None]
    dxs = dx.reshape(-1)[row - np.arange(B)[:, None]]  # dx is (B, m-1)
    dys = dy.reshape(-1)[row - np.arange(B)[:, None]]
    cx = px.reshape(-1)[row] + u_best * dxs
    cy = py.reshape(-1)[row] + u_best * dys
    return dist, seg, u_best, cx, cy
