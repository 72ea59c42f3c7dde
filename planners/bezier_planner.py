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
(B, 3, N) with coordinates as rows and a third row of ones (the basis sums to 1, so one
matmul of [-2x, -2y, x² + y²] of the obstacles with the samples gives all squared
distances, reduced along contiguous rows), per-robot curve orders (and, planning
jointly, per-robot λ) gathered from cached basis stacks, and masks instead of per-robot
loops. That numpy code is the reference; with numba (``accel.enabled()``) the same
algorithm runs compiled, robot by robot (``bezier_kernel``), and tests hold the two equal.
"""

from __future__ import annotations

import dataclasses
from functools import lru_cache

import numpy as np

from . import accel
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


def _width(cfg: BezierConfig, k: int) -> int:
    """Columns of a padded control polygon with k obstacles: robot, virtual point ahead,
    up to max_obstacles obstacles, the hitting-angle point, the target, an inserted point."""
    inserted = cfg.max_inserted if cfg.repair else 0
    return 3 + int(cfg.use_goal_heading) + min(cfg.max_obstacles, k) + inserted


@lru_cache(maxsize=64)
def _stacks(lam: float, m: int, N: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Basis rows per curve order n < N, zero-padded to N (read-only).

    V (N, m, N): values on the uniform grid of m points, and VT (N, N, m) the same
    transposed; DT (N, N, 2m): [d/dt, d²/dt²] side by side. Gathering them by each
    robot's order lets one matmul evaluate curves of different orders at once.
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
    VT = np.ascontiguousarray(V.transpose(0, 2, 1))
    DT = np.ascontiguousarray(D.transpose(0, 2, 1))
    for a in (V, VT, DT):
        a.setflags(write=False)
    return V, VT, DT


@lru_cache(maxsize=16)
def _joint_stacks(lams: tuple[float, ...], m: int, N: int) -> tuple[np.ndarray, ...]:
    """The stacks of _stacks for several λ, stacked on a leading axis (read-only)."""
    per_lam = [_stacks(lam, m, N) for lam in lams]
    out = tuple(np.stack([st[i] for st in per_lam]) for i in range(3))
    for a in out:
        a.setflags(write=False)
    return out


@lru_cache(maxsize=16)
def _kernel_stacks(lams: tuple[float, ...], m: int, N: int) -> tuple[np.ndarray, np.ndarray]:
    """VT (L, N, N, m) and DT (L, N, N, 2m) of _stacks for each λ, for the compiled kernel."""
    VT = np.stack([_stacks(lam, m, N)[1] for lam in lams])
    DT = np.stack([_stacks(lam, m, N)[2] for lam in lams])
    for a in (VT, DT):
        a.setflags(write=False)
    return VT, DT


@lru_cache(maxsize=64)
def _lam_rows(parts: tuple[tuple[float, int], ...]) -> tuple[tuple[float, ...], np.ndarray]:
    """For requests' (λ, robots): the distinct λ values and each robot's index among them."""
    lams = tuple(dict.fromkeys(lam for lam, _ in parts))
    rows = np.concatenate([np.full(n, lams.index(lam), dtype=np.intp) for lam, n in parts])
    rows.setflags(write=False)
    return lams, rows


@lru_cache(maxsize=8)
def _zeros_intp(B: int) -> np.ndarray:
    out = np.zeros(B, dtype=np.intp)
    out.setflags(write=False)
    return out


@lru_cache(maxsize=64)
def _indices(B: int, N: int, m: int, k: int) -> tuple[np.ndarray, ...]:
    """Index helpers for a batch shape (read-only): rows, polygon columns, flat offsets."""
    out = (
        np.arange(B),
        np.arange(B)[:, None],
        np.arange(N),
        np.arange(N) >= 2,
        np.arange(B * k).reshape(B, k) * m,  # d2.reshape(-1)[i + this]: d2 is (B, k, m)
        np.arange(B)[:, None] * k,  # (B, k) arrays, flat
        np.arange(B)[:, None] * m,  # (B, m) arrays, flat
        np.arange(B)[:, None] * (3 * m),  # samples (B, 3, m), flat
    )
    for a in out:
        a.setflags(write=False)
    return out


def _measure(pts: np.ndarray, OA: np.ndarray, flat_km: np.ndarray):
    """For samples pts (B, 3, m) (rows x, y, 1) and obstacles OA (B, k, 3):
    squared segment lengths h2 (B, m-1), the sampling allowance (B,), squared distances
    d2 (B, k, m), each obstacle's closest sample ia (B, k) and its squared distance dj2."""
    x, y = pts[:, 0], pts[:, 1]
    hx = x[:, 1:] - x[:, :-1]
    hy = y[:, 1:] - y[:, :-1]
    h2 = hx * hx
    h2 += hy * hy
    allow = 0.25 * h2.max(1)  # polyline >= sqrt(d² - h²/4) when every sample is >= d
    d2 = OA @ pts  # |o|² - 2 o·p
    pp = x * x
    pp += y * y
    d2 += pp[:, None, :]
    ia = d2.argmin(2)
    dj2 = d2.reshape(-1)[ia + flat_km]
    return h2, allow, ia, dj2


class BezierPlanner(Planner):
    """The paper's classical Bézier planner (λ = 0)."""

    name = "bezier"
    Config = BezierConfig

    # ------------------------------------------------------------------ polygon
    def _polygon(self, starts: np.ndarray, goals: np.ndarray, obs: np.ndarray):
        """Padded polygons (B, 3, N) (rows x, y, 1), orders (B,), squared chord (B,).

        Also returns the obstacle matrix OA (B, k, 3) = [-2x, -2y, x² + y²]; for
        obstacles within the clearance of an end point (no interior change can clear
        them), a (B, k) penalty the repair adds to their distances, or None.
        """
        cfg = self.config
        B, k = starts.shape[0], obs.shape[1]
        K = min(cfg.max_obstacles, k)
        hp = 1 if cfg.use_goal_heading else 0
        N = _width(cfg, k)
        rows, r2 = _indices(B, N, cfg.num_points, k)[:2]
        p0x, p0y, th, v = starts.T
        gx, gy, gth = goals.T
        chx = gx - p0x
        chy = gy - p0y
        dd = chx * chx
        dd += chy * chy
        dist = np.sqrt(dd)
        hx, hy = np.cos(th), np.sin(th)
        # Leave along the velocity; at rest a symmetric robot may leave backwards.
        av = np.abs(v)
        d_ahead = np.minimum(cfg.ahead_base + cfg.ahead_gain * av, cfg.ahead_max_fraction * dist)
        if cfg.allow_reverse:
            rev = np.where(av < cfg.reverse_speed_eps, hx * chx + hy * chy < 0, v < 0)
        else:
            rev = v < 0
        np.negative(d_ahead, out=d_ahead, where=rev)
        ctrl = np.empty((B, 3, N))
        cx, cy = ctrl[:, 0], ctrl[:, 1]
        ctrl[:, 2] = 1.0
        cx[:, 2:] = gx[:, None]
        cy[:, 2:] = gy[:, None]
        cx[:, 0] = p0x
        cy[:, 0] = p0y
        cx[:, 1] = p0x + d_ahead * hx
        cy[:, 1] = p0y + d_ahead * hy
        nv = 0
        OA = ignored = None
        if k:
            ox, oy = obs[..., 0], obs[..., 1]
            relx = ox - p0x[:, None]
            rely = oy - p0y[:, None]
            ccx, ccy = chx[:, None], chy[:, None]
            # Along the chord and across it, both scaled by |chord| (compared likewise).
            proj = relx * ccx + rely * ccy
            lat = np.abs(relx * ccy - rely * ccx)
            on_way = (proj > 0) & (proj < dd[:, None]) & (lat < cfg.corridor * dist[:, None])
            if 0 < K < k and (on_way.sum(1) > K).any():
                # keep the K closest to the chord
                key = np.where(on_way, lat, np.inf)
                on_way &= key <= np.sort(key, axis=1)[:, K - 1 : K]
            pick = np.argsort(np.where(on_way, proj, np.inf), axis=1, kind="stable")[:, :K]
            valid = on_way[r2, pick]
            nv = valid.sum(1)
            cx[:, 2 : 2 + K] = np.where(valid, ox[r2, pick], ccx + p0x[:, None])
            cy[:, 2 : 2 + K] = np.where(valid, oy[r2, pick], ccy + p0y[:, None])
            R2 = cfg.clearance**2
            dgx, dgy = relx - ccx, rely - ccy
            near = (relx * relx + rely * rely < R2) | (dgx * dgx + dgy * dgy < R2)
            # The repair ignores them; distances stay exact for the report.
            ignored = np.where(near, _IGNORE, 0.0) if near.any() else None
            OA = np.empty((B, k, 3))
            np.multiply(obs, -2.0, out=OA[..., :2])
            o2 = OA[..., 2]
            np.multiply(ox, ox, out=o2)
            o2 += oy * oy
        if hp:
            d_b = np.minimum(cfg.behind_distance, cfg.behind_max_fraction * dist)
            slot = 2 + nv
            cx[rows, slot] = gx - d_b * np.cos(gth)
            cy[rows, slot] = gy - d_b * np.sin(gth)
        order = np.asarray(2 + hp + nv, dtype=np.intp)
        if order.ndim == 0:
            order = np.full(B, order)
        return ctrl, order, dd, OA, ignored

    # ------------------------------------------------------------------ API
    def joint_key(self) -> tuple | None:
        """Bézier planners whose configs differ only in λ plan in one vectorised call."""
        key = self.__dict__.get("_joint_key")
        if key is None:  # the config is frozen: build the key once
            fields = dataclasses.asdict(self.config)
            fields.pop("lam", None)
            key = self.__dict__["_joint_key"] = ("bezier-family", *sorted(fields.items()))
        return key

    @classmethod
    def _plan_joint(cls, parts: list) -> list[PathBatch]:
        """Plan several (planner, starts, goals, obstacles) requests with equal joint keys
        (and obstacle counts) in one call; one PathBatch per request."""
        first = parts[0][0]
        starts = np.concatenate([p[1] for p in parts])
        goals = np.concatenate([p[2] for p in parts])
        obs = np.concatenate([p[3] for p in parts])
        lams = _lam_rows(tuple((p[0].config.lam_value, len(p[1])) for p in parts))
        batch = first._plan_arrays(starts, goals, obs, lams)
        out, row = [], 0
        for planner, s, _, _ in parts:
            out.append(
                batch.rows(row, row + len(s), lam=planner.config.lam_value, planner=planner.name)
            )
            row += len(s)
        return out

    def _plan_arrays(
        self, starts: np.ndarray, goals: np.ndarray, obs: np.ndarray, lams=None
    ) -> PathBatch:
        """lams: None (this planner's λ) or (λ values, (B,) index of each robot's λ)."""
        if accel.enabled():
            return self._plan_compiled(starts, goals, obs, lams)
        return self._plan_numpy(starts, goals, obs, lams)

    def _plan_compiled(
        self, starts: np.ndarray, goals: np.ndarray, obs: np.ndarray, lams=None
    ) -> PathBatch:
        """_plan_numpy's algorithm compiled (``bezier_kernel``), robot by robot."""
        from . import bezier_kernel

        cfg = self.config
        m = cfg.num_points
        B, k = starts.shape[0], obs.shape[1]
        N = _width(cfg, k)
        if lams is None:
            lam = cfg.lam_value
            lam_key, lam_rows = (lam,), _zeros_intp(B)
        else:
            lam_key, lam_rows = lams
            lam = lam_key[0] if len(lam_key) == 1 else None
        VT, DT = _kernel_stacks(lam_key, m, N)
        params = self.__dict__.get("_kernel_params")
        if params is None:  # the config is frozen: build the vectors once
            params = self.__dict__["_kernel_params"] = bezier_kernel.kernel_params(cfg)
        # one compiled signature: contiguous inputs (a broadcast or sliced array would
        # make numba compile the kernel again for its layout)
        c = np.ascontiguousarray
        starts, goals, obs = c(starts), c(goals), c(obs)
        points = np.empty((B, m, 2))
        s, curv, heading = np.empty((B, m)), np.empty((B, m)), np.empty((B, m))
        flags = np.empty((B, 2), dtype=bool)
        dmin = np.empty(B)
        ctrl = np.empty((B, N, 2))
        order = np.empty(B, dtype=np.intp)
        bezier_kernel.plan(
            starts, goals, obs, lam_rows, VT, DT, *params,
            points, s, curv, heading, flags, dmin, ctrl, order,
        )  # fmt: skip
        return PathBatch(
            points=points,
            s=s,
            curvature=curv,
            heading=heading,
            goal=goals,
            clear=flags[:, 0],
            repaired=flags[:, 1],
            min_clearance=dmin,
            control_points=ctrl,
            order=order,
            clearance=cfg.clearance,
            lam=lam,
            planner=self.name,
        )

    def _plan_numpy(
        self, starts: np.ndarray, goals: np.ndarray, obs: np.ndarray, lams=None
    ) -> PathBatch:
        """The reference: every robot at once, in fixed-shape numpy arrays."""
        cfg = self.config
        m = cfg.num_points
        B, k = starts.shape[0], obs.shape[1]
        ctrl, order, dd, OA, ignored = self._polygon(starts, goals, obs)
        N = ctrl.shape[2]
        if lams is None or len(lams[0]) == 1:
            lam = cfg.lam_value if lams is None else lams[0][0]
            V, VT, DT = _stacks(lam, m, N)
        else:
            # one stack per λ: gather [robot's λ, robot's order]
            lam = None
            Vj, VTj, DTj = _joint_stacks(lams[0], m, N)
            li = lams[1]
            V, VT, DT = _Rows(Vj, li), _Rows(VTj, li), _Rows(DTj, li)
        rows, _, col, col2, flat_km, rowk, rowm, row3m = _indices(B, N, m, k)
        R2 = cfg.clearance**2
        zl = dd == 0.0
        any_zl = bool(zl.any())
        pts = ctrl @ VT[order]  # (B, 3, m); the third row is 1 (to an ulp)
        if any_zl:  # start == goal: exactly zero length (basis rows sum to 1 only to 1 ulp)
            pts[zl, :2] = starts[zl, :2, None]
        repaired = np.zeros(B, dtype=bool)
        if k:
            h2, allow, ia, dj2 = _measure(pts, OA, flat_km)
        else:
            hx = pts[:, 0, 1:] - pts[:, 0, :-1]
            hy = pts[:, 1, 1:] - pts[:, 1, :-1]
            h2 = hx * hx + hy * hy
        iters = cfg.max_repair_iters if (cfg.repair and k) else 0
        last_fixed = 2 if cfg.use_goal_heading else 1  # P_{n-1} sets the hitting angle
        movable = col2 & (col <= (order - last_fixed)[:, None])
        inserted = np.zeros(B, dtype=bool)
        gap = 0.25 * cfg.clearance
        P = pts.reshape(-1)
        for it in range(iters):
            # Obstacles on an end point cannot be cleared: the repair ignores them.
            djr = dj2 if ignored is None else dj2 + ignored
            # The two worst obstacles (by their closest samples), worst first.
            if k > 1:
                jj = np.argpartition(djr, 1, axis=1)[:, :2] + rowk
            else:
                jj = np.repeat(rowk, 2, axis=1)
            dw2 = djr.reshape(-1)[jj]  # (B, 2)
            viol = dw2[:, 0] < R2 + allow
            if it == 0:
                repaired = viol
            if not viol.any():
                break
            tgt = np.sqrt(R2 + allow) + cfg.repair_margin
            dw = np.sqrt(np.maximum(dw2, 1e-24))
            iw = ia.reshape(-1)[jj]  # their closest samples (B, 2)
            fx = iw + row3m
            oj = obs.reshape(-1, 2)[jj]  # (B, 2, 2)
            ux = (P[fx] - oj[..., 0]) / dw  # unit vectors obstacle -> sample
            uy = (P[fx + m] - oj[..., 1]) / dw
            on_curve = dw2 < allow[:, None]
            if on_curve.any():
                # The obstacle sits on the curve (within a sample spacing): push sideways.
                nxt = np.minimum(fx + 1, row3m + (m - 1))
                prv = np.maximum(fx - 1, row3m)
                tx, ty = P[nxt] - P[prv], P[nxt + m] - P[prv + m]
                side = np.where(uy * tx - ux * ty < 0, -1.0, 1.0)
                side /= np.maximum(np.sqrt(tx * tx + ty * ty), 1e-300)
                ux = np.where(on_curve, -ty * side, ux)
                uy = np.where(on_curve, tx * side, uy)
            W = V[order].reshape(-1, N)[iw + rowm]  # basis weights there (B, 2, N)
            W *= movable[:, None, :]
            G = W @ W.transpose(0, 2, 1)  # (B, 2, 2) Gram matrix of the two constraints
            g11 = G[:, 0, 0]
            push = viol & (g11 > _MIN_WEIGHT2)
            ins = viol & ~push & ~inserted if cfg.max_inserted else push & False
            if not (push.any() or ins.any()):
                break  # nothing left that a pass could change (e.g. an obstacle at the goal)
            # Least-norm displacement moving the worst sample out to the target and the
            # second one (if nearly violated) to the target or not at all, to first order:
            # a 2 x 2 Gram system solved in closed form.
            second = push & (dw[:, 1] < tgt + gap) if k > 1 else push & False
            n1 = np.where(push, (tgt - dw[:, 0]) * _OVERSHOOT, 0.0)
            n2 = np.where(second, np.maximum(tgt - dw[:, 1], 0.0), 0.0)
            g12 = np.where(second, G[:, 0, 1] * (ux[:, 0] * ux[:, 1] + uy[:, 0] * uy[:, 1]), 0.0)
            g22 = np.where(second, G[:, 1, 1] + 1e-4, 1.0)
            g11 = g11 + 1e-4
            inv = 1.0 / (g11 * g22 - g12 * g12)
            l1 = (g22 * n1 - g12 * n2) * inv
            l2 = (g11 * n2 - g12 * n1) * inv
            M = np.empty((B, 2, 2))
            M[:, 0, 0] = l1 * ux[:, 0]
            M[:, 0, 1] = l2 * ux[:, 1]
            M[:, 1, 0] = l1 * uy[:, 0]
            M[:, 1, 1] = l2 * uy[:, 1]
            delta = M @ W  # (B, 2, N): x and y displacements of the control points
            # Keep one step bounded when constraints conflict (obstacles too close to pass
            # between): the next pass re-linearises.
            big = np.abs(delta).reshape(B, -1).max(1)
            delta *= np.minimum(1.0, 8.0 * tgt / np.maximum(big, 1e-300))[:, None, None]
            ctrl[:, :2] += delta
            if cfg.max_inserted and ins.any():
                inserted = inserted | ins
                # One offset point beyond the worst obstacle, on the path's side, between
                # the control points around its closest sample (a precomputed shuffle).
                pos = np.floor(iw[:, 0] * (1.0 / (m - 1)) * order).astype(np.intp) + 1
                pos = np.minimum(np.maximum(pos, 2), order + 1 - last_fixed)
                pos = np.where(ins, pos, N - 1)  # N - 1 is padding for the others
                qx = np.where(ins, oj[:, 0, 0] + 2.0 * tgt * ux[:, 0], goals[:, 0])
                qy = np.where(ins, oj[:, 0, 1] + 2.0 * tgt * uy[:, 0], goals[:, 1])
                ctrl = np.take_along_axis(ctrl, (col - (col > pos[:, None]))[:, None], 2)
                ctrl[rows, 0, pos] = qx
                ctrl[rows, 1, pos] = qy
                order = order + ins
                movable = col2 & (col <= (order - last_fixed)[:, None])
            pts = ctrl @ VT[order]
            if any_zl:
                pts[zl, :2] = starts[zl, :2, None]
            P = pts.reshape(-1)
            h2, allow, ia, dj2 = _measure(pts, OA, flat_km)

        # Derivatives and curvature once, from the cached derivative rows.
        der = ctrl @ DT[order]  # (B, 3, 2m): [P', P''] per coordinate row
        if any_zl:
            der[zl] = 0.0
        d1x, d1y = der[:, 0, :m], der[:, 1, :m]
        d2x, d2y = der[:, 0, m:], der[:, 1, m:]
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
            # Exact distances of all obstacles. One within the clearance of an end point is
            # within it of the first or last sample, so such a path is never clear.
            lb2 = dj2.min(1) - allow
            clear = lb2 >= R2
            dmin = np.sqrt(np.maximum(lb2, 0.0))
        else:
            clear = np.ones(B, dtype=bool)
            dmin = np.full(B, np.inf)
        return PathBatch(
            points=pts[:, :2].transpose(0, 2, 1).copy(),
            s=s,
            curvature=kappa,
            heading=heading,
            goal=goals,
            clear=clear,
            repaired=repaired,
            min_clearance=dmin,
            control_points=ctrl[:, :2].transpose(0, 2, 1),
            order=order,
            clearance=cfg.clearance,
            lam=lam,
            planner=self.name,
        )


class _Rows:
    """A joint stack indexed by order alone: ``rows[order]`` is ``stack[λ index, order]``."""

    __slots__ = ("stack", "li")

    def __init__(self, stack: np.ndarray, li: np.ndarray) -> None:
        self.stack, self.li = stack, li

    def __getitem__(self, order: np.ndarray) -> np.ndarray:
        return self.stack[self.li, order]


class BezierLikePlanner(BezierPlanner):
    """The paper's shape-adjustable planner on the Bernstein-like basis (eq. 17-18)."""

    name = "bezier_like"
    Config = BezierLikeConfig
