"""The paper's planner: obstacles as Bézier control points (§3-§5), plus a clearance repair.

Control polygon, in order: the robot P0, a virtual point ahead of its velocity (distance
grows with speed), the obstacles that stand near the way to the target (sorted along
it), a virtual point behind the target (sets the hitting angle), the target. The order
of the curve is the number of points minus one; the paper's Fig. 2 is robot, virtual
point, two obstacles, ball (no hitting-angle point).

The paper says the curve "avoids obstacles automatically". It does not: an obstacle used
as a control point pulls the curve towards itself, and obstacles not on the chord are not
considered at all. So every path is checked against every obstacle and, if it comes
closer than the clearance, the polygon is repaired with a fixed number of passes
(``max_repair_iters``) applied to all robots at once: the worst-violated obstacle of each
robot pushes the movable control points (obstacle points and an inserted point) by the
least-norm displacement that moves the closest curve sample out to the clearance (exact
to first order, the curve being linear in its control points). When the movable points
have too little weight there, one offset point is inserted instead (first pass only).
``Path.clear`` says whether that worked.

Clearance is checked on the m curve samples: if every sample is at least d from an
obstacle, every point of the polyline is at least sqrt(d² - h²/4) from it, h being the
longest polyline segment. ``min_clearance`` is that lower bound (tight to h²/8d, under a
millimetre here), so it is never optimistic about the polyline the controller tracks.

Everything is batched over robots with fixed-shape arrays: padded control polygons
(B, N, 3) whose third column is 1 (the basis sums to 1, so one matmul against
[-2x; -2y; x² + y²] of the obstacles gives all squared distances), per-robot curve
orders gathered from a cached basis stack, and masks instead of per-robot loops.
"""

from __future__ import annotations

import dataclasses
from functools import lru_cache

import numpy as np

from .base import ClearanceConfig, Planner
from .bezier import bernstein_like_derivatives, check_lambda
from .path import PathBatch

# Squared distance added for obstacles the repair must ignore (near an end point).
_IGNORE = 1e30
# The worst sample is pushed this many times its deficit: its neighbours move less and the
# closest point shifts, so an exact first-order step usually falls short.
_OVERSHOOT = 1.6
# Least basis weight (norm over the movable points) that may push; below it, insert.
_MIN_WEIGHT2 = 0.15**2


@dataclasses.dataclass(frozen=True)
class BezierConfig(ClearanceConfig):
    """Parameters of the Bézier planner (metres and seconds; any unit if used consistently).

    ahead_base + ahead_gain·|v| is the distance of the virtual point ahead of the robot
    (ahead_gain in seconds), capped at ahead_max_fraction of the start-goal distance.
    behind_distance (capped at behind_max_fraction of that distance) places the virtual
    point behind the target; use_goal_heading=False drops it (the paper's Fig. 2).
    Obstacles within ``corridor`` of the start-goal segment become control points (at most
    max_obstacles, the closest to the segment). allow_reverse: a robot at rest may leave
    backwards when the target is behind it (the robot is symmetric).
    The repair runs max_repair_iters push passes on all robots at once and may insert at
    most max_inserted (0 or 1) offset point, in the first pass; repair_margin is added to
    the clearance it aims for.
    """

    ahead_base: float = 0.05
    ahead_gain: float = 0.15
    ahead_max_fraction: float = 0.4
    behind_distance: float = 0.10
    behind_max_fraction: float = 0.4
    use_goal_heading: bool = True
    corridor: float = 0.25
    max_obstacles: int = 4
    num_points: int = 48
    repair: bool = True
    max_repair_iters: int = 4
    max_inserted: int = 1
    repair_margin: float = 0.004
    allow_reverse: bool = True
    reverse_speed_eps: float = 0.05

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.num_points < 2:
            raise ValueError(f"num_points must be >= 2, got {self.num_points}")
        if self.max_inserted not in (0, 1):
            raise ValueError(f"max_inserted must be 0 or 1, got {self.max_inserted}")

    @property
    def lam_value(self) -> float:
        return 0.0


@dataclasses.dataclass(frozen=True)
class BezierLikeConfig(BezierConfig):
    """BezierConfig plus the shape parameter λ of the Bernstein-like basis (eq. 17)."""

    lam: float = -0.8

    def __post_init__(self) -> None:
        super().__post_init__()
        check_lambda(self.lam)

    @property
    def lam_value(self) -> float:
        return self.lam


@lru_cache(maxsize=64)
def _stacks(lam: float, m: int, N: int) -> tuple[np.ndarray, np.ndarray]:
    """Basis rows per curve order n < N, zero-padded to N columns (read-only).

    V (N, m, N): values on the uniform grid of m points; D (N, 2m, N): [d/dt; d²/dt²].
    Gathering them by each robot's order lets one matmul evaluate curves of different
    orders at once.
    """
    t = np.linspace(0.0, 1.0, m)
    V = np.zeros((N, m, N))
    D = np.zeros((N, 2 * m, N))
    for n in range(1, N):
        if lam != 0.0 and n < 2:
            continue  # the Bernstein-like basis needs n >= 2; such orders never occur
        b, d1, d2 = bernstein_like_derivatives(n, t, lam)
        V[n, :, : n + 1] = b
        D[n, :m, : n + 1] = d1
        D[n, m:, : n + 1] = d2
    V.setflags(write=False)
    D.setflags(write=False)
    return V, D


@lru_cache(maxsize=64)
def _indices(B: int, N: int, m: int, k: int) -> tuple[np.ndarray, ...]:
    """Index helpers for a batch shape (read-only): rows, polygon columns, flat row offsets."""
    out = (
        np.arange(B),
        np.arange(N),
        np.arange(N) >= 2,
        np.arange(B) * (m * k),
        np.arange(B)[:, None],
    )
    for a in out:
        a.setflags(write=False)
    return out


class BezierPlanner(Planner):
    """The paper's classical Bézier planner (λ = 0)."""

    name = "bezier"
    Config = BezierConfig

    # ------------------------------------------------------------------ polygon
    def _polygon(self, starts: np.ndarray, goals: np.ndarray, obs: np.ndarray):
        """Padded polygons (B, N, 3) (third column 1), orders (B,), squared chord (B,).

        Also returns the obstacle matrix OA (B, 3, k) = [-2x; -2y; x² + y²] with the
        squared norm raised by _IGNORE for obstacles within the clearance of an end point
        (no interior change can clear them), and which obstacles are so (B, k) or None.
        """
        cfg = self.config
        B, k = starts.shape[0], obs.shape[1]
        K = min(cfg.max_obstacles, k)
        hp = 1 if cfg.use_goal_heading else 0
        N = 3 + hp + K + (cfg.max_inserted if cfg.repair else 0)
        rows = _indices(B, N, cfg.num_points, k)[0]
        p0x, p0y, th, v = starts.T
        gx, gy, gth = goals.T
        chx, chy = gx - p0x, gy - p0y
        dd = chx * chx + chy * chy
        dist = np.sqrt(dd)
        hx, hy = np.cos(th), np.sin(th)
        # Leave along the velocity; at rest a symmetric robot may leave backwards.
        rev = v < 0
        av = np.abs(v)
        if cfg.allow_reverse:
            rev = np.where(av < cfg.reverse_speed_eps, hx * chx + hy * chy < 0, rev)
        d_ahead = np.minimum(cfg.ahead_base + cfg.ahead_gain * av, cfg.ahead_max_fraction * dist)
        sd = np.where(rev, -d_ahead, d_ahead)
        ctrl = np.empty((B, N, 3))
        ctrl[:, :, 2] = 1.0
        ctrl[:, 2:, :2] = goals[:, None, :2]
        ctrl[:, 0, :2] = starts[:, :2]
        ctrl[:, 1, 0] = p0x + sd * hx
        ctrl[:, 1, 1] = p0y + sd * hy
        nv = 0
        OA = ignored = None
        if k:
            ox, oy = obs[..., 0], obs[..., 1]
            relx = ox - p0x[:, None]
            rely = oy - p0y[:, None]
            cx, cy = chx[:, None], chy[:, None]
            # Along the chord and across it, both scaled by |chord| (compared likewise).
            proj = relx * cx + rely * cy
            lat = np.abs(relx * cy - rely * cx)
            on_way = (proj > 0) & (proj < dd[:, None]) & (lat < cfg.corridor * dist[:, None])
            if k > K and (on_way.sum(1) > K).any():
                # keep the K closest to the chord
                key = np.where(on_way, lat, np.inf)
                on_way &= key <= np.sort(key, axis=1)[:, K - 1 : K]
            pick = np.argsort(np.where(on_way, proj, np.inf), axis=1, kind="stable")[:, :K]
            r2 = rows[:, None]
            valid = on_way[r2, pick]
            nv = valid.sum(1)
            ctrl[:, 2 : 2 + K, :2] = np.where(valid[..., None], obs[r2, pick], goals[:, None, :2])
            R2 = cfg.clearance**2
            dgx, dgy = relx - cx, rely - cy
            ignored = (relx * relx + rely * rely < R2) | (dgx * dgx + dgy * dgy < R2)
            OA = np.empty((B, 3, k))
            np.multiply(ox, -2.0, out=OA[:, 0])
            np.multiply(oy, -2.0, out=OA[:, 1])
            o2 = OA[:, 2]
            np.multiply(ox, ox, out=o2)
            o2 += oy * oy
            if ignored.any():
                np.add(o2, _IGNORE, out=o2, where=ignored)
            else:
                ignored = None
        if hp:
            d_b = np.minimum(cfg.behind_distance, cfg.behind_max_fraction * dist)
            slot = 2 + nv
            ctrl[rows, slot, 0] = gx - d_b * np.cos(gth)
            ctrl[rows, slot, 1] = gy - d_b * np.sin(gth)
        order = np.asarray(2 + hp + nv, dtype=np.intp)
        if order.ndim == 0:
            order = np.full(B, order)
        return ctrl, order, dd, OA, ignored

    # ------------------------------------------------------------------ API
    def _plan_arrays(self, starts: np.ndarray, goals: np.ndarray, obs: np.ndarray) -> PathBatch:
        cfg = self.config
        m = cfg.num_points
        B, k = starts.shape[0], obs.shape[1]
        ctrl, order, dd, OA, ignored = self._polygon(starts, goals, obs)
        N = ctrl.shape[1]
        V, D = _stacks(cfg.lam_value, m, N)
        rows, col, col2, base, r2 = _indices(B, N, m, k)
        R2 = cfg.clearance**2
        zl = dd == 0.0
        any_zl = zl.any()
        Vg = V[order]
        pts = Vg @ ctrl  # (B, m, 3); the third column is 1 (to an ulp)
        if any_zl:  # start == goal: exactly zero length (basis rows sum to 1 only to 1 ulp)
            pts[zl, :, :2] = starts[zl, None, :2]
        repaired = np.zeros(B, dtype=bool)
        iters = cfg.max_repair_iters if (cfg.repair and k) else 0
        last_fixed = 2 if cfg.use_goal_heading else 1  # P_{n-1} sets the hitting angle
        movable = None
        inserted = np.zeros(B, dtype=bool)
        near_gap = 0.25 * cfg.clearance
        for it in range(iters + 1):
            px, py = pts[..., 0], pts[..., 1]
            hx = px[:, 1:] - px[:, :-1]
            hy = py[:, 1:] - py[:, :-1]
            h2 = hx * hx + hy * hy
            allow = 0.25 * h2.max(1)  # sampling allowance: polyline >= sqrt(d² - h²/4)
            if not k:
                break
            pp = px * px + py * py
            d2 = pts @ OA  # (B, m, k): |o|² - 2 p·o (+ _IGNORE)
            d2 += pp[:, :, None]
            flat = d2.reshape(B, -1).argmin(1)
            dmin2 = d2.reshape(-1)[flat + base]
            viol = dmin2 < R2 + allow
            if it == iters or not viol.any():
                break
            if it == 0:
                repaired = viol
                movable = col2 & (col <= (order - last_fixed)[:, None])
            i = flat // k
            j = flat - i * k
            target = np.sqrt(R2 + allow) + cfg.repair_margin
            # The two worst obstacles: the worst one, and the nearest other one.
            d2[rows, :, j] = _IGNORE
            flat2 = d2.reshape(B, -1).argmin(1)
            db2 = d2.reshape(-1)[flat2 + base]
            i2 = flat2 // k
            j2 = flat2 - i2 * k
            da = np.sqrt(np.maximum(dmin2, 1e-24))
            db = np.sqrt(np.maximum(db2, 1e-24))
            a1 = pts[rows, i, :2] - obs[rows, j]  # obstacle -> closest sample
            a2 = pts[rows, i2, :2] - obs[rows, j2]
            u1 = a1 / da[:, None]
            u2 = a2 / db[:, None]
            if (dmin2 < allow).any():
                # The obstacle sits on the curve (within one sample spacing): push sideways.
                tan = pts[rows, np.minimum(i + 1, m - 1), :2] - pts[rows, np.maximum(i - 1, 0), :2]
                tx, ty = tan[:, 0], tan[:, 1]
                side = np.where(a1[:, 1] * tx - a1[:, 0] * ty < 0, -1.0, 1.0)
                side /= np.maximum(np.sqrt(tx * tx + ty * ty), 1e-300)
                sideways = np.empty_like(u1)
                sideways[:, 0] = -ty * side
                sideways[:, 1] = tx * side
                u1 = np.where((dmin2 < allow)[:, None], sideways, u1)
            w1 = Vg[rows, i] * movable  # weights of the movable points at those samples
            w2 = Vg[rows, i2] * movable
            g11 = (w1 * w1).sum(1)
            push = viol & (g11 > _MIN_WEIGHT2)
            # Least-norm displacement moving the worst sample out to the target and the
            # second one (if nearly violated) to the target or not at all, to first order:
            # a 2 x 2 Gram system solved in closed form.
            second = push & (db < target + near_gap)
            n1 = np.where(push, (target - da) * _OVERSHOOT, 0.0)
            n2 = np.where(second, np.maximum(target - db, 0.0), 0.0)
            g12 = np.where(second, (w1 * w2).sum(1) * (u1 * u2).sum(1), 0.0)
            g22 = np.where(second, (w2 * w2).sum(1) + 1e-4, 1.0)
            g11 += 1e-4
            det = g11 * g22 - g12 * g12
            l1 = (g22 * n1 - g12 * n2) / det
            l2 = (g11 * n2 - g12 * n1) / det
            delta = (l1[:, None] * w1)[:, :, None] * u1[:, None, :]
            delta += (l2[:, None] * w2)[:, :, None] * u2[:, None, :]
            # Keep one step bounded when constraints conflict (obstacles too close to pass
            # between): the next pass re-linearises.
            big = np.abs(delta).reshape(B, -1).max(1)
            delta *= np.minimum(1.0, 8.0 * target / np.maximum(big, 1e-300))[:, None, None]
            if cfg.max_inserted:
                ins = viol & ~push & ~inserted
                if ins.any():
                    inserted = inserted | ins
                    # One offset point beyond the obstacle, on the path's side, between the
                    # control points around the closest sample (a precomputed shuffle).
                    pos = np.floor(i * (1.0 / (m - 1)) * order).astype(np.intp) + 1
                    pos = np.minimum(np.maximum(pos, 2), order + 1 - last_fixed)
                    pos = np.where(ins, pos, N - 1)  # N - 1 is padding for the others
                    q = obs[rows, j] + (2.0 * target)[:, None] * u1
                    q = np.where(ins[:, None], q, goals[:, :2])
                    ctrl = ctrl[r2, col - (col > pos[:, None])]
                    ctrl[rows, pos, :2] = q
                    order = order + ins
                    Vg = V[order]
                    movable = col2 & (col <= (order - last_fixed)[:, None])
            ctrl[:, :, :2] += delta
            pts = Vg @ ctrl
            if any_zl:
                pts[zl, :, :2] = starts[zl, None, :2]

        # Derivatives and curvature once, from the cached derivative rows.
        der = D[order] @ ctrl  # (B, 2m, 3)
        if any_zl:
            der[zl] = 0.0
        d1x, d1y = der[:, :m, 0], der[:, :m, 1]
        d2x, d2y = der[:, m:, 0], der[:, m:, 1]
        sp2 = d1x * d1x + d1y * d1y
        kappa = np.zeros((B, m))
        # Where the curve is stationary (|P'| = 0) the curvature is undefined: 0 there.
        np.divide(d1x * d2y - d1y * d2x, sp2 * np.sqrt(sp2), out=kappa, where=sp2 > 1e-200)
        still = sp2 < 1e-24
        if still.any():
            # At a stationary point the curve leaves along P''; zero length: goal heading.
            tx, ty = np.where(still, d2x, d1x), np.where(still, d2y, d1y)
            heading = np.arctan2(ty, tx)
            zero = (np.abs(tx) < 1e-12) & (np.abs(ty) < 1e-12)
            heading = np.where(zero, goals[:, 2:3], heading)
        else:
            heading = np.arctan2(d1y, d1x)
        s = np.empty((B, m))
        s[:, 0] = 0.0
        np.cumsum(np.sqrt(h2), axis=1, out=s[:, 1:])
        if k:
            lb2 = dmin2 - allow
            clear = lb2 >= R2
            if ignored is not None:  # obstacles on an end point count, and are not clear
                clear &= ~ignored.any(1)
                raw = np.where(ignored[:, None, :], d2 - _IGNORE, d2).reshape(B, -1).min(1)
                lb2 = np.minimum(lb2, raw - allow)
            dmin = np.sqrt(np.maximum(lb2, 0.0))
        else:
            clear = np.ones(B, dtype=bool)
            dmin = np.full(B, np.inf)
        return PathBatch(
            points=pts[..., :2],
            s=s,
            curvature=kappa,
            heading=heading,
            goal=goals,
            clear=clear,
            repaired=repaired,
            min_clearance=dmin,
            control_points=ctrl[..., :2],
            order=order,
            clearance=cfg.clearance,
            lam=cfg.lam_value,
            planner=self.name,
        )


class BezierLikePlanner(BezierPlanner):
    """The paper's shape-adjustable planner on the Bernstein-like basis (eq. 17-18)."""

    name = "bezier_like"
    Config = BezierLikeConfig
