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
from functools import lru_cache

import numpy as np

from . import _validate
from .base import ClearanceConfig, Planner
from .bezier import bernstein_like_derivatives, check_lambda, signed_curvature
from .geometry import cumulative_length_xy, segment_distances_xy
from .path import Path, PathBatch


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


@lru_cache(maxsize=64)
def _value_stack(lam: float, m: int, N: int) -> np.ndarray:
    """The value rows (N, m, N) of _basis_stack, contiguous (the repair loop needs only these)."""
    out = np.ascontiguousarray(_basis_stack(lam, m, N)[:, :m])
    out.setflags(write=False)
    return out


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
        p0x, p0y = starts[:, 0], starts[:, 1]
        gx, gy = goals[:, 0], goals[:, 1]
        chx, chy = gx - p0x, gy - p0y
        dist = np.hypot(chx, chy)
        th, v = starts[:, 2], starts[:, 3]
        hx, hy = np.cos(th), np.sin(th)
        # Leave along the velocity; at rest a symmetric robot may leave backwards.
        sgn = np.where(v < 0, -1.0, 1.0)
        if cfg.allow_reverse:
            at_rest = np.abs(v) < cfg.reverse_speed_eps
            behind = (hx * chx + hy * chy) < 0
            sgn = np.where(at_rest, np.where(behind, -1.0, 1.0), sgn)
        d_ahead = np.minimum(
            cfg.ahead_base + cfg.ahead_gain * np.abs(v), cfg.ahead_max_fraction * dist
        )
        ctrl = np.empty((B, N, 2))
        ctrl[:, 0] = starts[:, :2]
        sd = sgn * d_ahead
        ctrl[:, 1, 0] = p0x + sd * hx
        ctrl[:, 1, 1] = p0y + sd * hy
        rows = np.arange(B)
        nxt = 2
        if K > 0:
            safe = np.where(dist > 0, dist, 1.0)[:, None]
            relx = obs[..., 0] - p0x[:, None]
            rely = obs[..., 1] - p0y[:, None]
            cx, cy = chx[:, None], chy[:, None]
            proj = (relx * cx + rely * cy) / safe
            lat = np.abs(relx * cy - rely * cx) / safe
            on_way = (proj > 0) & (proj < dist[:, None]) & (lat < cfg.corridor)
            key = np.where(on_way, lat, np.inf)
            pick = np.argsort(key, axis=1)[:, :K]  # the K obstacles closest to the chord
            r2 = rows[:, None]
            valid = np.isfinite(key[r2, pick])
            along = np.where(valid, proj[r2, pick], np.inf)
            order = np.argsort(along, axis=1)  # invalid ones sort last
            pick = pick[r2, order]
            nxt = 2 + valid.sum(1)
            ctrl[:, 2 : 2 + K] = obs[r2, pick]
        if cfg.use_goal_heading:
            d_b = np.minimum(cfg.behind_distance, cfg.behind_max_fraction * dist)
            gth = goals[:, 2]
            ctrl[rows, nxt, 0] = gx - d_b * np.cos(gth)
            ctrl[rows, nxt, 1] = gy - d_b * np.sin(gth)
            nxt = nxt + 1
        # Padding repeats the target so unused slots are harmless (their basis columns are 0).
        pad = np.arange(N) >= (nxt if np.ndim(nxt) == 0 else nxt[:, None])
        if np.ndim(nxt) == 0:
            ctrl[:, nxt:] = goals[:, None, :2]
            nxt = np.full(B, nxt, dtype=np.intp)
        else:
            ctrl[pad] = np.repeat(goals[:, :2], pad.sum(1), axis=0)
        return ctrl, nxt

    # ------------------------------------------------------------------ repair
    def _repair(self, ctrl, order, V, m, obs, p0, g, pts):
        """Push or insert control points until the polyline keeps the clearance.

        pts (B, m, 2) are the current curve samples (V[order] @ ctrl). Returns the
        repaired (ctrl, order, pts, dist, repaired, changed): changed marks the robots
        whose polygon was modified.
        """
        cfg = self.config
        B, N = ctrl.shape[:2]
        k = obs.shape[1]
        need_c = cfg.clearance
        target = need_c + cfg.repair_margin
        repaired = np.zeros(B, dtype=bool)
        ox, oy = np.ascontiguousarray(obs[..., 0]), np.ascontiguousarray(obs[..., 1])
        dist, seg, u, cx, cy = segment_distances_xy(
            np.ascontiguousarray(pts[..., 0]), np.ascontiguousarray(pts[..., 1]), ox, oy
        )
        if not cfg.repair:
            return ctrl, order, pts, dist, repaired, repaired
        # An obstacle within the clearance of an end point cannot be avoided by moving the
        # interior of the curve; it is reported (clear=False) but not chased.
        d0 = np.hypot(ox - p0[:, :1], oy - p0[:, 1:])
        dg = np.hypot(ox - g[:, :1], oy - g[:, 1:])
        fixable = (d0 >= need_c) & (dg >= need_c)
        viol = (dist < need_c) & fixable
        act = np.flatnonzero(viol.any(1))
        if act.size == 0:
            return ctrl, order, pts, dist, repaired, repaired
        pts = np.array(pts)  # writable: rows are updated in the loop
        inserted = np.zeros(B, dtype=np.intp)
        stuck = np.zeros(B, dtype=bool)  # neither pushed nor inserted: stays so for good
        col = np.arange(N)
        last_fixed = 2 if cfg.use_goal_heading else 1  # P_{n-1} sets the hitting angle
        near_lim = target + 0.25 * need_c
        for _ in range(cfg.max_repair_iters):
            repaired[act] = True
            A = act.size
            ai = np.arange(A)
            va = viol[act]
            da = dist[act]
            j = np.argmin(np.where(va, da, np.inf), axis=1)
            ox_a, oy_a = ox[act], oy[act]
            cx_a, cy_a = cx[act], cy[act]
            oxj, oyj = ox_a[ai, j], oy_a[ai, j]
            sa, ua = seg[act], u[act]  # (A, k)
            sj, uj = sa[ai, j], ua[ai, j]
            awx, awy = cx_a[ai, j] - oxj, cy_a[ai, j] - oyj
            nrm = np.hypot(awx, awy)
            pa = pts[act]
            tanx = pa[ai, sj + 1, 0] - pa[ai, sj, 0]
            tany = pa[ai, sj + 1, 1] - pa[ai, sj, 1]
            tn = np.maximum(np.hypot(tanx, tany), 1e-300)
            far = nrm > 1e-9
            nrm_safe = np.maximum(nrm, 1e-300)
            ajx = np.where(far, awx / nrm_safe, -tany / tn)
            ajy = np.where(far, awy / nrm_safe, tanx / tn)
            order_a = order[act]
            bas = V[order_a]  # (A, m, N)
            movable = (col >= 2) & (col <= (order_a - last_fixed)[:, None])
            # Weights of every control point at each obstacle's closest polyline point; the
            # polyline point is exactly w @ ctrl, so pushes below are exact to first order.
            a2 = ai[:, None]
            w_all = (1 - ua)[..., None] * bas[a2, sa] + ua[..., None] * bas[a2, sa + 1]
            wm_all = np.where(movable[:, None, :], w_all, 0.0)  # (A, k, N)
            wj = wm_all[ai, j]
            w2 = (wj * wj).sum(1)
            # A push whose weight is small would fling the point far away: insert instead.
            push = w2 > 0.15**2
            if push.any():
                # Least-norm displacement that moves every violated obstacle's closest point
                # out to the target and does not move it towards obstacles that are nearly
                # violated (need 0): one small linear solve per robot.
                pi = np.flatnonzero(push)
                P = pi.size
                dp = da[pi]
                ax_all = cx_a[pi] - ox_a[pi]
                ay_all = cy_a[pi] - oy_a[pi]
                na = np.maximum(np.hypot(ax_all, ay_all), 1e-300)
                ax_all /= na
                ay_all /= na
                jp = j[pi]
                pr = np.arange(P)
                ax_all[pr, jp] = ajx[pi]  # robust worst direction
                ay_all[pr, jp] = ajy[pi]
                wp = wm_all[pi]
                near = (dp < near_lim) & fixable[act[pi]]
                need_all = np.where(near, np.maximum(target - dp, 0.0), 0.0)
                gram = np.einsum("bjn,bln->bjl", wp, wp) * (
                    ax_all[:, :, None] * ax_all[:, None, :]
                    + ay_all[:, :, None] * ay_all[:, None, :]
                )
                gram = gram * (near[:, :, None] & near[:, None, :])
                diag = np.where(near, 1e-4, 1.0)  # inactive rows: lambda = 0
                gram = gram + diag[:, :, None] * np.eye(k)
                lam_c = np.linalg.solve(gram, need_all[..., None])[..., 0]
                lw = lam_c[:, :, None] * wp  # (P, k, N)
                dlx = np.einsum("bjn,bj->bn", lw, ax_all)
                dly = np.einsum("bjn,bj->bn", lw, ay_all)
                # Keep one step bounded when constraints conflict (obstacles too close to
                # pass between): the next iteration re-linearises.
                big = np.hypot(dlx, dly).max(1)
                scale = np.minimum(1.0, 8.0 * target / np.maximum(big, 1e-300))[:, None]
                rp = act[pi]
                ctrl[rp, :, 0] += dlx * scale
                ctrl[rp, :, 1] += dly * scale
            ins = ~push & (inserted[act] < cfg.max_inserted)
            if ins.any():
                r = act[ins]
                n_r = order[r]
                t_star = (sj[ins] + uj[ins]) / (m - 1)
                pos = np.clip(np.floor(t_star * n_r).astype(np.intp) + 1, 2, n_r + 1 - last_fixed)
                # beyond the obstacle, on the path's side
                qx = oxj[ins] + 2.0 * target * ajx[ins]
                qy = oyj[ins] + 2.0 * target * ajy[ins]
                src = col[None, :] - (col[None, :] > pos[:, None])
                new = ctrl[r[:, None], src]
                ri = np.arange(r.size)
                new[ri, pos, 0] = qx
                new[ri, pos, 1] = qy
                ctrl[r] = new
                order[r] += 1
                inserted[r] += 1
            st = ~push & ~ins
            if st.all():
                break
            stuck[act[st]] = True
            # Re-evaluate only the robots that were modified.
            mod = act[~st]
            pm = V[order[mod]] @ ctrl[mod]
            pts[mod] = pm
            d_a, s_a, u_a, cx[mod], cy[mod] = segment_distances_xy(
                np.ascontiguousarray(pm[..., 0]), np.ascontiguousarray(pm[..., 1]), ox[mod], oy[mod]
            )
            dist[mod], seg[mod], u[mod] = d_a, s_a, u_a
            viol[mod] = (d_a < need_c) & fixable[mod]
            act = np.flatnonzero(viol.any(1) & ~stuck)
            if act.size == 0:
                break
        return ctrl, order, pts, dist, repaired, repaired

    # ------------------------------------------------------------------ API
    def _plan_arrays(self, starts: np.ndarray, goals: np.ndarray, obs: np.ndarray) -> PathBatch:
        cfg = self.config
        m = cfg.num_points
        ctrl, order = self._polygon(starts, goals, obs)
        B, N = ctrl.shape[:2]
        stack = _basis_stack(cfg.lam_value, m, N)
        p0, g = starts[:, :2], goals[:, :2]
        zl = (starts[:, 0] == goals[:, 0]) & (starts[:, 1] == goals[:, 1])
        any_zl = zl.any()
        repaired = np.zeros(B, dtype=bool)
        if obs.shape[1] > 0:
            V = _value_stack(cfg.lam_value, m, N)
            pts = V[order] @ ctrl
            if any_zl:
                pts[zl] = p0[zl][:, None, :]
            ctrl, order, pts, dist, repaired, _ = self._repair(ctrl, order, V, m, obs, p0, g, pts)
            clear = (dist >= cfg.clearance).all(1)
            dmin = dist.min(1)
        else:
            clear = np.ones(B, dtype=bool)
            dmin = np.full(B, np.inf)
        out = stack[order] @ ctrl  # (B, 3m, 2): points, d/dt, d²/dt²
        if any_zl:  # start == goal: exactly zero length (basis rows sum to 1 only to 1 ulp)
            out[zl] = 0.0
            out[zl, :m] = p0[zl][:, None, :]
        pts = out[:, :m]
        d1, d2 = out[:, m : 2 * m], out[:, 2 * m :]
        d1x, d1y = d1[..., 0], d1[..., 1]
        # At a stationary point (|P'| = 0) the curve leaves along P''; use it for the heading.
        still = (np.abs(d1x) < 1e-12) & (np.abs(d1y) < 1e-12)
        if still.any():
            tx = np.where(still, d2[..., 0], d1x)
            ty = np.where(still, d2[..., 1], d1y)
            heading = np.arctan2(ty, tx)
            zero = (np.abs(tx) < 1e-12) & (np.abs(ty) < 1e-12)  # zero-length: goal heading
            heading = np.where(zero, goals[:, 2:3], heading)
        else:
            heading = np.arctan2(d1y, d1x)
        return PathBatch(
            points=pts,
            s=cumulative_length_xy(pts[..., 0], pts[..., 1]),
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
