"""The paper's planner: obstacles as Bézier control points (§3-§5), with a clearance repair.

The control polygon, in order (paper §3-§4):

- P0, the robot;
- P1, a virtual point ahead of the robot on the face it drives (``ahead_base`` +
  ``ahead_gain`` x speed away), so the curve leaves along its velocity and turns smoothly;
- one point per obstacle near the way, in the order the way passes them;
- a virtual point ``behind_distance`` behind the approach end E on the goal heading: the
  curve arrives on that heading, which is the hitting angle;
- E, the end of the approach: the goal itself, or the start of a straight run-in of the
  requested length that ends at the goal (:mod:`planners.approach`).

The curve is the classical Bézier curve (``bezier``, eq. 1-3) or the Bernstein-like one
with shape parameter λ (``bezier_like``, eq. 17-18) of that polygon.

The paper says the curve "avoids obstacles automatically". Placed where the obstacle
stands, a control point pulls the curve towards it, so it does not (measured: the
repaired paper polygon left a robot shuffling on the spot between two obstacles). Here an
obstacle's control point stands ``obstacle_offset`` clearances from the obstacle, on the
side the way passes it: the curve is pushed away from the obstacle instead
(``obstacle_offset = 0`` is the paper's own placement). Obstacles "near the way" are those
within ``corridor`` of the curve the polygon has without them. Every path is then checked
against every obstacle (:mod:`planners.clearance`) and, where it comes too close, repaired
in ``max_repair_iters`` passes: each offending obstacle pushes its own control point
outwards by what the curve lacks there, divided by that point's basis weight at the
closest sample (the curve is linear in its control points); one not yet in the polygon is
added to it first, up to ``max_obstacles`` obstacle points. Control points other than the
robot are kept on the field, so the curve (inside their convex hull: both bases are
non-negative and sum to 1) stays on it. ``Path.clear`` says whether it all worked.

This module is the reference: plain numpy, one robot at a time, written to be read. With
numba (``accel.enabled()``) the same algorithm runs compiled (``bezier_kernel``), and
tests hold the two to each other.
"""

from __future__ import annotations

import dataclasses
import math
from functools import cache, lru_cache

import numpy as np

from . import accel
from . import clearance as rules
from .approach import choose_face, free_behind, robot_field, run_in_end, touchable
from .base import ClearanceConfig, Planner, Request
from .bezier import bernstein_like_derivatives, check_lambda
from .field import clamp_point
from .path import Path, PathBatch, empty_batch
from .polyline import run_in_points
from .tuning import MIN_PUSH_WEIGHT, OVERSHOOT, STEP_LIMIT


@dataclasses.dataclass(frozen=True)
class BezierConfig(ClearanceConfig):
    """Parameters of the Bézier planner (metres and seconds).

    ahead_base + ahead_gain·|v| is the distance of the virtual point ahead of the robot
    (ahead_gain in seconds), capped at ahead_max_fraction of the distance to E.
    behind_distance (capped at behind_max_fraction of that distance) places the virtual
    point behind E; use_goal_heading=False drops it (the paper's Fig. 2). Obstacles within
    ``corridor`` of the curve without them become control points (at most max_obstacles,
    the closest), obstacle_offset clearances from the obstacle. The repair runs at most
    max_repair_iters passes, aiming repair_margin beyond the clearance; for a robot slower
    than free_start_speed (m/s) it may also turn the point ahead (the robot turns on the
    spot to set off that way).
    With escape_within > 0 (m; 0, the default: never), a robot within the clearance of
    an obstacle whose path is blocked within escape_within is given the path to a point
    escape_gap beyond the clearance straight out from the nearest such obstacle instead,
    when that path is clear or blocked farther on (:func:`escape_point`): replanning
    from there, it goes round instead of standing. Off by default: at 0.05 m it halved a
    lone striker's robot contacts on the strike suite (800 scenes: 0.013-0.026 a trial
    instead of 0.036-0.043, success alike), but a team whose robots all back out of
    every robot they brush lost its matches (bezier_like against straight, seeds 0-4 in
    both colours: -13 goals in 9 games); the team backs a stalled robot off by itself.
    A robot moving at v m/s has its curve repaired for speed_margin·|v| more than the
    clearance (speed_margin in seconds; at most speed_margin_max m) from the robots it
    passes farther than speed_margin_end from E (:func:`aimed`); the clearance report is
    not changed by it, so a path that keeps less is still clear and driven at speed, and
    round the ball, where the approach is tight, the clearance alone holds. Passing at
    the clearance and no more, a fast robot brushed robots that moved (about a quarter of
    the strike suite's contacts, 15 of 55 in 600 scenes): on 2000 fresh strike scenes
    under `real` (seeds 2000-2999, both families) contacts fell from 0.064 / 0.071 a
    trial (bezier_like / bezier) to 0.047 / 0.049 at 0.04 s (7600 scenes in five samples:
    0.076 / 0.075 to 0.060 / 0.058), ok@30° about half a point lower (README,
    "Benchmarks").
    """

    # m beyond the bounding circles: none (clearance 0.106 m). A robot that keeps 4.5 cm
    # more off every robot cedes the ball and the goal mouth to opponents that don't:
    # README, "Matches", for the drill, the matches and the strike suite that chose it
    margin: float = 0.0
    ahead_base: float = 0.05
    ahead_gain: float = 0.15
    ahead_max_fraction: float = 0.4
    behind_distance: float = 0.40
    behind_max_fraction: float = 0.6
    use_goal_heading: bool = True
    straight_end: bool = False
    corridor: float = 0.15
    max_obstacles: int = 4
    obstacle_offset: float = 1.0
    num_points: int = 48
    repair: bool = True
    max_repair_iters: int = 4
    repair_margin: float = 0.004
    free_start_speed: float = 0.3
    escape_within: float = 0.0
    escape_gap: float = 0.03
    speed_margin: float = 0.04
    speed_margin_max: float = 0.06
    speed_margin_end: float = 0.2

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


def polygon_width(cfg: BezierConfig) -> int:
    """Most control points a polygon can have: robot, point ahead, obstacle points,
    hitting-angle point, approach end."""
    return 3 + int(cfg.use_goal_heading) * (1 + int(cfg.straight_end)) + cfg.max_obstacles


@lru_cache(maxsize=256)
def basis(n: int, lam: float, m: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Basis values, d/dt and d²/dt² (m, n+1) of order n on m uniform samples (read-only)."""
    t = np.linspace(0.0, 1.0, m)
    mats = bernstein_like_derivatives(n, t, lam)
    for a in mats:
        a.setflags(write=False)
    return mats


def _evaluate(P: np.ndarray, lam: float, m: int, start: np.ndarray) -> np.ndarray:
    """Curve samples (m, 2) of polygon P; exactly the start when the polygon has no size."""
    if not np.any(P[0] != P):
        return np.repeat(start[None], m, axis=0)
    return basis(P.shape[0] - 1, lam, m)[0] @ P


def passing_sides(
    curve: np.ndarray,
    idx: np.ndarray,
    obs: np.ndarray,
    clearance: float,
    limits: tuple[float, float, float],
) -> np.ndarray:
    """For each obstacle, the unit normal of the curve at its closest sample pointing to
    the side the curve passes it on, (k, 2).

    An obstacle beside the curve is passed on the far side from it. Obstacles closer to
    each other than two clearances leave no way between them: they are passed together,
    on the side away from most of them. Where that side has no room for the robot before
    the field's edge, and the other has, the other is taken.
    """
    k, m = obs.shape[0], curve.shape[0]
    normals = np.empty((k, 2))
    lean = np.empty(k)  # > 0: the obstacle stands left of the curve
    for j in range(k):
        i = int(idx[j])
        t = curve[min(i + 1, m - 1)] - curve[max(i - 1, 0)]
        t = t / max(math.hypot(t[0], t[1]), 1e-12)
        normals[j] = -t[1], t[0]  # left
        lean[j] = (obs[j] - curve[i]) @ normals[j]
    group = list(range(k))  # union-find of obstacles too close to pass between

    def root(a: int) -> int:
        while group[a] != a:
            a = group[a]
        return a

    for a in range(k):
        for b in range(a + 1, k):
            if math.hypot(*(obs[a] - obs[b])) < 2.0 * clearance:
                group[root(b)] = root(a)
    out = np.empty((k, 2))
    for j in range(k):
        members = [a for a in range(k) if root(a) == root(j)]
        side = -1.0 if sum(lean[a] for a in members) >= 0.0 else 1.0  # pass away from them
        if not _room(obs[j], side * normals[j], clearance, limits) and _room(
            obs[j], -side * normals[j], clearance, limits
        ):
            side = -side
        out[j] = side * normals[j]
    return out


def _room(o: np.ndarray, n: np.ndarray, clearance: float, limits) -> bool:
    """Whether a robot centre can pass an obstacle at o on the side n, inside the field."""
    q = o + clearance * n
    return clamp_point(q[0], q[1], limits) == (q[0], q[1])


def around(points: np.ndarray, obstacles: np.ndarray, reach: float) -> np.ndarray:
    """(k,) which obstacles lie within ``reach`` of the samples' bounding box (the others
    are farther than that from every sample)."""
    lo, hi = points.min(0) - reach, points.max(0) + reach
    return ((obstacles >= lo) & (obstacles <= hi)).all(1)


def _closest(points: np.ndarray, obstacles: np.ndarray, mask: np.ndarray):
    """Each obstacle's closest checked sample: index (k,) and squared distance (k,)."""
    d2 = ((points[:, None, :] - obstacles[None, :, :]) ** 2).sum(-1)
    d2 = np.where(mask, d2, np.inf)
    idx = d2.argmin(0)
    return idx, d2[idx, np.arange(obstacles.shape[0])]


def plan_one(
    cfg: BezierConfig,
    lam: float,
    start,
    goal,
    run_in: float,
    hint: int,
    obs,
    keep: int = 0,
    touch: int = 0,
):
    """One robot's path as a dict of PathBatch row arrays (see :func:`_plan_reference`);
    keep: the side of the goal area it keeps out of (0: none); touch: how many of the last
    obstacles it may touch at its goal (the ball it plays and what contests it)."""
    m, R = cfg.num_points, cfg.clearance
    x0, y0, th, v = (float(a) for a in start)
    gx, gy, gth, run_in, limits, box = robot_field(
        cfg, x0, y0, float(goal[0]), float(goal[1]), float(goal[2]), run_in, keep
    )
    G = np.array([gx, gy, gth])
    struck = touchable(obs, gx, gy, touch, cfg.strike_radius, R)
    ex, ey, length, direct = run_in_end(x0, y0, th, v, gx, gy, gth, run_in, limits, obs, R, struck)
    face = choose_face(
        th,
        v,
        x0,
        y0,
        ex,
        ey,
        gth,
        hint,
        obs,
        R,
        cfg.face_hysteresis,
        cfg.face_speed_cost,
        cfg.allow_reverse,
        struck,
    )

    # --- the polygon without obstacles: robot, point ahead, point behind, E
    P0, E = np.array([x0, y0]), np.array([ex, ey])
    dist = math.hypot(ex - x0, ey - y0)
    d_ahead = min(cfg.ahead_base + cfg.ahead_gain * abs(v), cfg.ahead_max_fraction * dist)
    ahead = clamp_point(
        x0 + face * d_ahead * math.cos(th), y0 + face * d_ahead * math.sin(th), limits
    )
    head = [P0, np.array(ahead)]
    tail = [E]
    if direct:  # in the run-in's funnel: straight onto the line (a degenerate polygon)
        head = [P0, 0.5 * (P0 + E)]
    elif cfg.use_goal_heading:
        d_b = min(cfg.behind_distance, cfg.behind_max_fraction * dist)
        # like the run-in, the hitting-angle point stays clear of obstacles behind E
        d_b = max(free_behind(ex, ey, gth, d_b, obs, R - cfg.margin, struck), 0.25 * d_b)
        behind = [
            np.array(
                clamp_point(ex - f * d_b * math.cos(gth), ey - f * d_b * math.sin(gth), limits)
            )
            for f in ((2.0, 1.0) if cfg.straight_end else (1.0,))
        ]
        tail = [*behind, E]
    need, struck = rules.required(P0, obs, R, struck, cfg.margin)
    extra = min(cfg.speed_margin * abs(v), cfg.speed_margin_max)
    aim = aimed(need, struck, obs, E, R, extra, cfg.speed_margin_end)
    free_start = abs(v) < cfg.free_start_speed  # it can still turn on the spot

    # --- obstacles near the way become control points, in the order the way passes them
    members: list[tuple[int, np.ndarray]] = []  # (obstacle, its control point)
    k = obs.shape[0]
    sides = np.zeros((k, 2))  # the way each obstacle's point pushes the curve (unit)
    if k and not direct:
        ref = _evaluate(np.array(head + tail), lam, m, P0)
        idx, d2 = _closest(ref, obs, rules.checked(ref, G, struck, R, obs))
        # only obstacles round the way matter here (the kernel looks at no others)
        seen = np.flatnonzero(around(ref, obs, cfg.corridor + R))
        sides[seen] = passing_sides(ref, idx[seen], obs[seen], R, limits)
        d2[np.setdiff1d(np.arange(k), seen)] = np.inf
        near = [j for j in range(k) if d2[j] < cfg.corridor**2 and need[j] == R]
        near = sorted(near, key=lambda j: (d2[j], j))[: cfg.max_obstacles]
        for j in sorted(near, key=lambda j: (idx[j], j)):
            q = obs[j] + cfg.obstacle_offset * R * sides[j]
            members.append((j, np.array(clamp_point(q[0], q[1], limits))))

    def polygon() -> np.ndarray:
        return np.array(head + [q for _, q in members] + tail)

    # --- repair: each offending obstacle pushes its own control point outwards
    P = polygon()
    pts = _evaluate(P, lam, m, P0)
    repaired = False
    for it in range(cfg.max_repair_iters if (cfg.repair and k and not direct) else 0):
        h = np.hypot(*np.diff(pts, axis=0).T)
        allow = 0.25 * float(h.max()) ** 2
        idx, d2 = _closest(pts, obs, rules.checked(pts, G, struck, R, obs))
        bad = [j for j in range(k) if d2[j] < aim[j] ** 2 + allow]
        if it == 0:
            repaired = bool(bad)
        if not bad:
            break
        owned = [j for j, _ in members]
        for j in bad:  # newcomers first: the pushes below use the final polygon's weights
            if j not in owned and len(members) < cfg.max_obstacles and need[j] == R:
                pos = sum(1 for jj, _ in members if idx[jj] <= idx[j])
                members.insert(pos, (j, pts[idx[j]].copy()))
                owned.insert(pos, j)
        W = basis(len(head) + len(members) + len(tail) - 1, lam, m)[0]
        changed = False
        turn = np.zeros(2)  # pushes on the point ahead, from obstacles near the start
        slots = {j: slot for slot, (j, _) in enumerate(members)}
        for j in bad:
            i = int(idx[j])
            slot = slots.get(j)
            w = 0.0 if slot is None else W[i, len(head) + slot]
            lack = math.sqrt(aim[j] ** 2 + allow) + cfg.repair_margin - math.sqrt(d2[j])
            if free_start and W[i, 1] > w:
                turn += OVERSHOOT * lack / W[i, 1] * sides[j]
                continue  # the start's direction decides there: turn it instead
            if slot is None or w < MIN_PUSH_WEIGHT:
                continue  # no point of its own, or one that hardly moves the curve there
            step = min(OVERSHOOT * lack / w, STEP_LIMIT * R)
            q = members[slot][1] + step * sides[j]
            members[slot] = (j, np.array(clamp_point(q[0], q[1], limits)))
            changed = True
        if turn @ turn > 0.0:  # a robot nearly at rest may set off another way
            a = head[1] + turn
            d = math.hypot(a[0] - x0, a[1] - y0)
            if d > 1e-9:
                head[1] = np.array(
                    clamp_point(
                        x0 + d_ahead * (a[0] - x0) / d, y0 + d_ahead * (a[1] - y0) / d, limits
                    )
                )
                changed = True
        P = polygon()
        pts = _evaluate(P, lam, m, P0)
        if not changed:
            break  # nothing a pass can still change (e.g. an obstacle on E)

    # --- the finished path: approach curve, run-in, geometry, clearance report
    n = P.shape[0] - 1
    if np.any(P[0] != P):
        _, D1, D2 = basis(n, lam, m)
        d1, d2v = D1 @ P, D2 @ P
    else:
        d1 = d2v = np.zeros((m, 2))
    sp2 = (d1 * d1).sum(1)
    cross = d1[:, 0] * d2v[:, 1] - d1[:, 1] * d2v[:, 0]
    # a standing point's curvature is rounding noise (|P'| ~ 1e-17 gives 1e32): 0 there
    kap = np.divide(cross, sp2 * np.sqrt(sp2), out=np.zeros(m), where=sp2 >= 1e-24)
    # where the curve stands still it leaves along P''; no length at all: the goal heading
    tan = np.where((sp2 < 1e-24)[:, None], d2v, d1)
    heading = np.arctan2(tan[:, 1], tan[:, 0])
    heading[np.hypot(tan[:, 0], tan[:, 1]) < 1e-12] = gth
    run = run_in_points(ex, ey, G, length, cfg.run_in_points)
    points = np.vstack([pts, run])
    curvature = np.concatenate([kap, np.zeros(run.shape[0])])
    headings = np.concatenate([heading, np.full(run.shape[0], math.atan2(gy - ey, gx - ex))])
    seg = np.hypot(*np.diff(points, axis=0).T)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    clear, dmin, tight, blocked = rules.report(points, s, obs, need, struck, G, R, cfg.margin, box)
    run_at = 0.0 if direct else (float(s[m - 1]) if run.shape[0] else math.inf)
    return dict(
        goal=np.array([gx, gy, gth]),
        points=points,
        s=s,
        curvature=curvature,
        heading=headings,
        clear=clear,
        repaired=repaired,
        min_clearance=dmin,
        tight_s=tight,
        blocked_s=blocked,
        face=face,
        run_in_s=run_at,
        control_points=P,
        order=n,
    )


def aimed(need, struck, obs, E, R: float, extra: float, end: float) -> np.ndarray:
    """(k,) the distance (m) the repair aims for from each obstacle (centre to centre):
    ``extra`` m beyond the clearance R from those the path must keep R from (not touched,
    not struck) and farther than ``end`` m from E; their need elsewhere."""
    far = np.hypot(obs[:, 0] - E[0], obs[:, 1] - E[1]) > end
    return np.where((need == R) & ~struck & far, R + extra, need)


def escape_point(x0: float, y0: float, obs: np.ndarray, n: int, cfg: BezierConfig):
    """(x, y, θ) escape_gap beyond the clearance straight out from the nearest of the
    first n obstacles that a robot at (x0, y0) stands within the clearance of, heading
    away from it; None when it stands within the clearance of none."""
    R = cfg.clearance
    best, bd = -1, R
    for j in range(n):
        d = math.hypot(obs[j, 0] - x0, obs[j, 1] - y0)
        if bd > d > 1e-9:
            best, bd = j, d
    if best < 0:
        return None
    ux, uy = (x0 - obs[best, 0]) / bd, (y0 - obs[best, 1]) / bd
    r = R + cfg.escape_gap
    return obs[best, 0] + r * ux, obs[best, 1] + r * uy, math.atan2(uy, ux)


def plan_escaping(cfg: BezierConfig, lam: float, start, goal, run_in, hint, obs, keep, touch):
    """:func:`plan_one`, or the escape from the obstacle it touches when its path is
    blocked near the start (see BezierConfig)."""
    row = plan_one(cfg, lam, start, goal, run_in, hint, obs, keep, touch)
    if row["clear"] or not row["blocked_s"] < cfg.escape_within:
        return row
    k = obs.shape[0]
    point = escape_point(float(start[0]), float(start[1]), obs, k - 1 if touch > 0 else k, cfg)
    if point is None:
        return row
    out = plan_one(cfg, lam, start, np.array(point), 0.0, hint, obs, keep, 0)
    if out["clear"] or out["blocked_s"] > max(row["blocked_s"], cfg.escape_within):
        return out
    return row


def _plan_reference(cfg: BezierConfig, lams: np.ndarray, req: Request, name: str) -> PathBatch:
    """Every robot of the request through :func:`plan_one`; lams (B,) each robot's λ."""
    B = len(req)
    M = cfg.num_points + cfg.run_in_points
    N = polygon_width(cfg)
    out = empty_batch(
        B,
        M,
        goal=req.goals.copy(),
        control_points=np.zeros((B, N, 2)),
        order=np.zeros(B, dtype=np.intp),
    )
    for b in range(B):
        row = plan_escaping(
            cfg,
            float(lams[b]),
            req.starts[b],
            req.goals[b],
            float(req.run_in[b]),
            int(req.faces[b]),
            req.obstacles[b],
            int(req.keep_out[b]),
            int(req.touch[b]),
        )
        out["goal"][b] = row["goal"]
        c = row["points"].shape[0]
        for key in ("points", "s", "heading"):
            out[key][b, :c], out[key][b, c:] = row[key], row[key][-1]
        out["curvature"][b, :c] = row["curvature"]
        out["count"][b] = c
        for key in (
            "clear",
            "repaired",
            "min_clearance",
            "tight_s",
            "blocked_s",
            "face",
            "run_in_s",
            "order",
        ):
            out[key][b] = row[key]
        cp = row["control_points"]
        out["control_points"][b, : cp.shape[0]] = cp
        out["control_points"][b, cp.shape[0] :] = cp[-1]
    lam = float(lams[0]) if B and np.all(lams == lams[0]) else None
    return PathBatch(**out, clearance=cfg.clearance, lam=lam, planner=name)


class BezierPlanner(Planner):
    """The paper's classical Bézier planner (λ = 0)."""

    name = "bezier"
    Config = BezierConfig

    def joint_key(self) -> tuple | None:
        """Bézier planners whose configs differ only in λ plan in one call."""
        key = self.__dict__.get("_joint_key")
        if key is None:  # the config is frozen: build the key once
            fields = dataclasses.asdict(self.config)
            fields.pop("lam", None)
            key = self.__dict__["_joint_key"] = ("bezier-family", *sorted(fields.items()))
        return key

    @classmethod
    def _plan_joint(cls, parts: list[tuple[Planner, Request]]) -> list[PathBatch]:
        """Requests of Bézier planners with equal joint keys in one call, a batch each."""
        first = parts[0][0]
        reqs, cat = [r for _, r in parts], np.concatenate
        req = Request(
            cat([r.starts for r in reqs]),
            cat([r.goals for r in reqs]),
            cat([r.obstacles for r in reqs]),
            cat([r.run_in for r in reqs]),
            cat([r.faces for r in reqs]),
            cat([r.keep_out for r in reqs]),
            cat([r.touch for r in reqs]),
        )
        lams = _lams(tuple((p.config.lam_value, len(r)) for p, r in parts))
        batch = first._plan_lams(req, lams)
        out, row = [], 0
        for planner, r in parts:
            out.append(
                batch.rows(row, row + len(r), lam=planner.config.lam_value, planner=planner.name)
            )
            row += len(r)
        return out

    def _plan_arrays(self, req: Request) -> PathBatch:
        return self._plan_lams(req, _lams(((self.config.lam_value, len(req)),)))

    def _plan_one(self, *arrays: np.ndarray) -> Path:
        if accel.enabled():
            return _kernel().plan_one_compiled(self, arrays)
        return self._plan_arrays(Request(*arrays))[0]

    def _plan_lams(self, req: Request, lams: np.ndarray) -> PathBatch:
        if accel.enabled():
            return _kernel().plan_compiled(self, req, lams)
        return _plan_reference(self.config, lams, req, self.name)


@cache
def _kernel():
    """The compiled module, imported on first use (numba's import takes ~0.2 s; an import
    statement in every replan would cost a microsecond of it)."""
    from . import bezier_kernel

    return bezier_kernel


@lru_cache(maxsize=64)
def _lams(runs: tuple[tuple[float, int], ...]) -> np.ndarray:
    """(B,) each robot's λ from runs of (λ, robots), read-only (the same every frame)."""
    out = np.concatenate([np.full(k, lam) for lam, k in runs]) if runs else np.zeros(0)
    out.setflags(write=False)
    return out


class BezierLikePlanner(BezierPlanner):
    """The paper's shape-adjustable planner on the Bernstein-like basis (eq. 17-18)."""

    name = "bezier_like"
    Config = BezierLikeConfig
