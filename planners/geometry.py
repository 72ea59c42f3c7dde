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
