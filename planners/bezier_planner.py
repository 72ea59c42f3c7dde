"""The paper's planner: obstacles as Bézier control points (§3-§5), plus a clearance repair.

Control polygon, in order: the robot P0, a virtual point ahead of its velocity (distance
grows with speed), the obstacles that stand near the way to the target (sorted along
it), a virtual point behind the target (sets the hitting angle), the target. The order
of the curve is the number of points minus one; the paper's Fig. 2 is robot, virtual
point, two obstacles, ball (no hitting-angle point).

The paper says the curve "avoids obstacles automatically". It does not: an obstacle used
as a control point pulls the curve towards itself, and obstacles not on the chord are not
considered at all. So every path is checked against every obstacle and, if it comes
closer than the clearance, the polygon is repaired: the movable control points (obstacle
points and inserted points) are pushed by the least-norm displacement that moves the
closest curve point out to the clearance (exact to first order, since the curve is
linear in its control points); when no movable point has enough weight there, an offset
point is inserted. ``Path.clear`` says whether that worked.

Everything is batched over robots: one gather of a cached basis stack and one matmul
evaluate all curves, whatever their orders.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from functools import lru_cache

import numpy as np

from . import _validate
from .base import ClearanceConfig, Planner
from .bezier import bernstein_like_derivatives, check_lambda, signed_curvature
from .geometry import cumulative_length, segment_distances
from .path import Path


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
    max_repair_iters: int = 10
    max_inserted: int = 2
    repair_margin: float = 0.004
    allow_reverse: bool = True
    reverse_speed_eps: float = 0.05

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.num_points < 2:
            raise ValueError(f"num_points must be >= 2, got {self.num_points}")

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
def _basis_stack(lam: float, m: int, N: int) -> np.ndarray:
    """(N, 3m, N): for each order n < N, rows [basis; d/dt; d²/dt²] zero-padded to N columns.

    Gathering rows of this stack by each robot's order lets one matmul evaluate curves of
    different orders at once.
    """
    t = np.linspace(0.0, 1.0, m)
    out = np.zeros((N, 3 * m, N))
    for n in range(1, N):
        if lam != 0.0 and n < 2:
            continue  # the Bernstein-like basis needs n >= 2; such orders never occur
        b, d1, d2 = bernstein_like_derivatives(n, t, lam)
        out[n, :, : n + 1] = np.vstack([b, d1, d2])
    out.setflags(write=False)
    return out


class PathBatch(Sequence):
    """B paths stored as stacked arrays; indexing gives a :class:`Path`.

    The controller reads the stacked arrays directly, so nothing is split per robot in the
    hot loop.
    """

    def __init__(self, **arrays) -> None:
        self.points: np.ndarray = arrays["points"]  # (B, m, 2)
        self.s: np.ndarray = arrays["s"]  # (B, m)
        self.curvature: np.ndarray = arrays["curvature"]
        self.heading: np.ndarray = arrays["heading"]
        self.goal: np.ndarray = arrays["goal"]  # (B, 3)
        self.clear: np.ndarray = arrays["clear"]  # (B,)
        self.repaired: np.ndarray = arrays["repaired"]
        self.min_clearance: np.ndarray = arrays["min_clearance"]
        self.control_points: np.ndarray = arrays["control_points"]  # (B, N, 2) padded
        self.order: np.ndarray = arrays["order"]  # (B,) curve order n
        self.clearance: float = arrays["clearance"]
        self.lam: float = arrays["lam"]
        self.planner: str = arrays["planner"]

    def __len__(self) -> int:
        return self.points.shape[0]

    @property
    def length(self) -> np.ndarray:
        return self.s[:, -1]

    def __getitem__(self, i):  # type: ignore[override]
        if isinstance(i, slice):
            return [self[j] for j in range(*i.indices(len(self)))]
        if i < 0:
            i += len(self)
        if not 0 <= i < len(self):
            raise IndexError(i)
        return Path(
            points=self.points[i],
            s=self.s[i],
            curvature=self.curvature[i],
            heading=self.heading[i],
            goal=self.goal[i],
            clear=bool(self.clear[i]),
            repaired=bool(self.repaired[i]),
            min_clearance=float(self.min_clearance[i]),
            clearance=self.clearance,
            control_points=self.control_points[i, : self.order[i] + 1],
            lam=self.lam,
            planner=self.planner,
        )


class BezierPlanner(Planner):
    """The paper's classical Bézier planner (λ = 0)."""

    name = "bezier"
    Config = BezierConfig

    # ------------------------------------------------------------------ polygon
    def _polygon(self, starts: np.ndarray, goals: np.ndarray, obs: np.ndarray):
        """Padded control polygons (B, N, 2) and curve orders (B,)."""
        cfg = self.config
        B, k = starts.shape[0], obs.shape[1]
        K = min(cfg.max_obstacles, k)
        heading_pts = 1 if cfg.use_goal_heading else 0
        N = 3 + heading_pts + K + cfg.max_inserted * cfg.repair
        p0 = starts[:, :2]
        g = goals[:, :2]
        chord = g - p0
        dist = np.hypot(chord[:, 0], chord[:, 1])
        th, v = starts[:, 2], starts[:, 3]
        hd = np.stack([np.cos(th), np.sin(th)], axis=1)
        # Leave along the velocity; at rest a symmetric robot may leave backwards.
        sgn = np.where(v < 0, -1.0, 1.0)
        if cfg.allow_reverse:
            at_rest = np.abs(v) < cfg.reverse_speed_eps
            behind = (hd * chord).sum(1) < 0
            sgn = np.where(at_rest, np.where(behind, -1.0, 1.0), sgn)
        d_ahead = np.minimum(
            cfg.ahead_base + cfg.ahead_gain * np.abs(v), cfg.ahead_max_fraction * dist
        )
        ctrl = np.zeros((B, N, 2))
        ctrl[:, 0] = p0
        ctrl[:, 1] = p0 + (sgn * d_ahead)[:, None] * hd
        count = np.zeros(B, dtype=np.intp)
        if K > 0:
            safe = np.where(dist > 0, dist, 1.0)
            rel = obs - p0[:, None, :]
            proj = (rel * chord[:, None, :]).sum(-1) / safe[:, None]
            lat = np.abs(rel[..., 0] * chord[:, None, 1] - rel[..., 1] * chord[:, None, 0])
            lat = lat / safe[:, None]
            on_way = (proj > 0) & (proj < dist[:, None]) & (lat < cfg.corridor)
            key = np.where(on_way, lat, np.inf)
            pick = np.argsort(key, axis=1)[:, :K]  # the K obstacles closest to the chord
            valid = np.isfinite(np.take_along_axis(key, pick, 1))
            along = np.where(valid, np.take_along_axis(proj, pick, 1), np.inf)
            order = np.argsort(along, axis=1)  # invalid ones sort last
            pick = np.take_along_axis(pick, order, 1)
            count = valid.sum(1)
            ctrl[:, 2 : 2 + K] = np.take_along_axis(obs, pick[..., None], 1)
        rows = np.arange(B)
        nxt = 2 + count
        if cfg.use_goal_heading:
            gh = np.stack([np.cos(goals[:, 2]), np.sin(goals[:, 2])], axis=1)
            d_b = np.minimum(cfg.behind_distance, cfg.behind_max_fraction * dist)
            ctrl[rows, nxt] = g - d_b[:, None] * gh
            nxt = nxt + 1
        ctrl[rows, nxt] = g
        # Padding repeats the target so unused slots are harmless (their basis columns are 0).
        col = np.arange(N)
        ctrl = np.where((col[None, :] > nxt[:, None])[..., None], g[:, None, :], ctrl)
        return ctrl, nxt

    # ------------------------------------------------------------------ repair
    def _repair(self, ctrl, order, stack, m, obs, p0, g, out, pts):
        """Push or insert control points until the polyline keeps the clearance."""
        cfg = self.config
        B, N = ctrl.shape[:2]
        need_c = cfg.clearance
        target = need_c + cfg.repair_margin
        repaired = np.zeros(B, dtype=bool)
        dist, seg, u, closest = segment_distances(pts, obs)
        closest = np.array(closest)  # writable: rows are updated in the loop
        # An obstacle within the clearance of an end point cannot be avoided by moving the
        # interior of the curve; it is reported (clear=False) but not chased.
        d0 = np.hypot(*(obs - p0[:, None, :]).transpose(2, 0, 1))
        dg = np.hypot(*(obs - g[:, None, :]).transpose(2, 0, 1))
        fixable = (d0 >= need_c) & (dg >= need_c)
        if not cfg.repair:
            return ctrl, order, out, pts, dist, repaired
        inserted = np.zeros(B, dtype=np.intp)
        col = np.arange(N)
        last_fixed = 2 if cfg.use_goal_heading else 1  # P_{n-1} sets the hitting angle
        for _ in range(cfg.max_repair_iters):
            viol = (dist < need_c) & fixable
            act = np.flatnonzero(viol.any(1))
            if act.size == 0:
                break
            repaired[act] = True
            j = np.argmin(np.where(viol[act], dist[act], np.inf), axis=1)
            o = obs[act, j]
            c = closest[act, j]
            sj, uj = seg[act, j], u[act, j]
            away = c - o
            nrm = np.hypot(away[:, 0], away[:, 1])
            tan = pts[act, sj + 1] - pts[act, sj]
            tn = np.maximum(np.hypot(tan[:, 0], tan[:, 1]), 1e-300)
            normal = np.stack([-tan[:, 1], tan[:, 0]], 1) / tn[:, None]
            a = np.where((nrm > 1e-9)[:, None], away / np.maximum(nrm, 1e-300)[:, None], normal)
            bas = stack[order[act]]  # (A, 3m, N); value rows are the first m
            ai = np.arange(act.size)
            movable = (col[None, :] >= 2) & (col[None, :] <= (order[act] - last_fixed)[:, None])
            # Weights of every control point at each obstacle's closest polyline point; the
            # polyline point is exactly w @ ctrl, so pushes below are exact to first order.
            sa, ua = seg[act], u[act]  # (A, k)
            w_all = (1 - ua)[..., None] * bas[ai[:, None], sa] + ua[..., None] * bas[
                ai[:, None], sa + 1
            ]
            wm_all = np.where(movable[:, None, :], w_all, 0.0)  # (A, k, N)
            w2 = (wm_all[ai, j] ** 2).sum(1)
            # A push whose weight is small would fling the point far away: insert instead.
            push = w2 > 0.15**2
            if push.any():
                # Least-norm displacement that moves every violated obstacle's closest point
                # out to the target and does not move it towards obstacles that are nearly
                # violated (need 0): one small linear solve per robot.
                da = dist[act][push]
                away_all = closest[act][push] - obs[act][push]
                na = np.hypot(away_all[..., 0], away_all[..., 1])
                a_all = away_all / np.maximum(na, 1e-300)[..., None]
                a_all[np.arange(a_all.shape[0]), j[push]] = a[push]  # robust worst direction
                wp = wm_all[push]
                near = (da < target + 0.25 * need_c) & fixable[act][push]
                need_all = np.where(near, np.maximum(target - da, 0.0), 0.0)
                gram = np.einsum("bjn,bln->bjl", wp, wp) * np.einsum("bjd,bld->bjl", a_all, a_all)
                gram = gram * (near[:, :, None] & near[:, None, :])
                kk = gram.shape[1]
                diag = np.where(near, 1e-4, 1.0)  # inactive rows: lambda = 0
                gram = gram + diag[:, :, None] * np.eye(kk)
                lam_c = np.linalg.solve(gram, need_all[..., None])[..., 0]
                delta = np.einsum("bj,bjn,bjd->bnd", lam_c, wp, a_all)
                # Keep one step bounded when constraints conflict (obstacles too close to
                # pass between): the next iteration re-linearises.
                big = np.hypot(delta[..., 0], delta[..., 1]).max(1)
                scale = np.minimum(1.0, 8.0 * target / np.maximum(big, 1e-300))
                ctrl[act[push]] += delta * scale[:, None, None]
            ins = ~push & (inserted[act] < cfg.max_inserted)
            if ins.any():
                r = act[ins]
                n_r = order[r]
                t_star = (sj[ins] + uj[ins]) / (m - 1)
                pos = np.clip(np.floor(t_star * n_r).astype(np.intp) + 1, 2, n_r + 1 - last_fixed)
                q = o[ins] + 2.0 * target * a[ins]  # beyond the obstacle, on the path's side
                src = col[None, :] - (col[None, :] > pos[:, None])
                new = np.take_along_axis(ctrl[r], src[..., None], 1)
                new[np.arange(r.size), pos] = q
                ctrl[r] = new
                order[r] += 1
                inserted[r] += 1
            stuck = ~push & ~ins
            if stuck.all():
                break
            # Re-evaluate only the robots that were modified.
            out[act] = stack[order[act]] @ ctrl[act]
            pts = out[:, :m]
            d_a, s_a, u_a, c_a = segment_distances(pts[act], obs[act])
            dist[act], seg[act], u[act], closest[act] = d_a, s_a, u_a, c_a
        return ctrl, order, out, pts, dist, repaired

    # ------------------------------------------------------------------ API
    def _plan_arrays(self, starts: np.ndarray, goals: np.ndarray, obs: np.ndarray) -> PathBatch:
        cfg = self.config
        m = cfg.num_points
        ctrl, order = self._polygon(starts, goals, obs)
        B, N = ctrl.shape[:2]
        stack = _basis_stack(cfg.lam_value, m, N)
        out = stack[order] @ ctrl  # (B, 3m, 2): points, d/dt, d²/dt²
        p0, g = starts[:, :2], goals[:, :2]
        zl = (p0 == g).all(1)
        if zl.any():  # start == goal: exactly zero length (basis rows sum to 1 only to 1 ulp)
            out[zl] = 0.0
            out[zl, :m] = p0[zl][:, None, :]
        pts = out[:, :m]
        repaired = np.zeros(B, dtype=bool)
        if obs.shape[1] > 0:
            ctrl, order, out, pts, dist, repaired = self._repair(
                ctrl, order, stack, m, obs, p0, g, out, pts
            )
            clear = (dist >= cfg.clearance).all(1)
            dmin = dist.min(1)
        else:
            clear = np.ones(B, dtype=bool)
            dmin = np.full(B, np.inf)
        d1, d2 = out[:, m : 2 * m], out[:, 2 * m :]
        # At a stationary point (|P'| = 0) the curve leaves along P''; use it for the heading.
        still = (np.abs(d1) < 1e-12).all(-1, keepdims=True)
        tan = np.where(still, d2, d1)
        heading = np.arctan2(tan[..., 1], tan[..., 0])
        zero = (np.abs(tan) < 1e-12).all(-1)  # zero-length path: keep the goal heading
        heading = np.where(zero, goals[:, 2:3], heading)
        return PathBatch(
            points=pts,
            s=cumulative_length(pts),
            curvature=signed_curvature(d1, d2),
            heading=heading,
            goal=goals,
            clear=clear,
            repaired=repaired,
            min_clearance=dmin,
            control_points=ctrl,
            order=order,
            clearance=cfg.clearance,
            lam=cfg.lam_value,
            planner=self.name,
        )

    def plan(self, start, goal, obstacles=None) -> Path:
        """Plan one path; start (x, y, theta, v), goal (x, y, theta), obstacles (k, 2)."""
        s, g = _validate.start_goal(start, goal)
        obs = _validate.obstacles(obstacles)
        return self._plan_arrays(np.array([s]), np.array([g]), obs[None])[0]

    def plan_batch(self, starts, goals, obstacles=None) -> PathBatch:
        """Plan B paths in one vectorised pass; returns a PathBatch (a sequence of Path)."""
        s, g = _validate.batch_arrays(starts, goals)
        obs = _validate.obstacles(obstacles, batch=s.shape[0])
        return self._plan_arrays(s, g, obs)


class BezierLikePlanner(BezierPlanner):
    """The paper's shape-adjustable planner on the Bernstein-like basis (eq. 17-18)."""

    name = "bezier_like"
    Config = BezierLikeConfig
