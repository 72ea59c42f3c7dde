"""Baseline: univector field navigation (Lim et al.; used by IEEE VSS teams).

Move-to-goal field: two hyperbolic spirals (radius ``de``, smoothing ``kr``) around
centres at ±de beside the goal, so every streamline arrives at the goal along its
heading; avoid-obstacle field: radial, blended in with a Gaussian of width ``delta``
outside ``d_min`` (pure repulsion inside). The unit field is integrated into a path with
a step that grows with the distance to the goal and to the nearest obstacle's ``d_min``
(``step_gain`` times the smaller, between ``step`` and ``max_step``: the field bends on
those scales), then resampled to ``num_points`` samples. A path that stalls (oscillating
where the fields cancel, or circling the goal) is closed by a straight segment there, as
one that reaches ``max_steps``; the clearance check reports the result honestly.
Default de, kr and delta are Lim et al.'s evolved values in metres; d_min is our
clearance so that the path keeps it. All robots are integrated together (complex).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from . import approach
from .base import ClearanceConfig, Planner, Request
from .path import PathBatch
from .polyline import finish, resample


@dataclasses.dataclass(frozen=True)
class UnivectorConfig(ClearanceConfig):
    de: float = 0.0537
    kr: float = 0.0415
    delta: float = 0.0457
    d_min: float = 0.13
    step: float = 0.01
    max_step: float = 0.1
    step_gain: float = 0.4
    max_steps: int = 400
    num_points: int = 48


def _spiral(px: float, py: float, cw: bool, de: float, kr: float) -> float:
    theta = math.atan2(py, px)
    rho = math.hypot(px, py)
    turn = 0.5 * math.pi * (2.0 - (de + kr) / (rho + kr) if rho > de else math.sqrt(rho / de))
    return theta - turn if cw else theta + turn


def move_to_goal_angle(px: float, py: float, de: float, kr: float) -> float:
    """Field direction (rad, goal frame: goal at origin, heading +x) at (px, py)."""
    if py >= de:
        return _spiral(px, py - de, False, de, kr)
    if py < -de:
        return _spiral(px, py + de, True, de, kr)
    a_ccw = _spiral(px, py - de, False, de, kr)
    a_cw = _spiral(px, py + de, True, de, kr)
    w_ccw, w_cw = (py + de) / (2 * de), (de - py) / (2 * de)
    return math.atan2(
        w_ccw * math.sin(a_ccw) + w_cw * math.sin(a_cw),
        w_ccw * math.cos(a_ccw) + w_cw * math.cos(a_cw),
    )


class UnivectorPlanner(Planner):
    name = "univector"
    Config = UnivectorConfig

    def field(self, x: float, y: float, goal, obs: np.ndarray) -> float:
        """Field direction (rad, world frame) at (x, y) (the scalar form of the field)."""
        cfg = self.config
        gx, gy, gth = goal
        c, s = math.cos(gth), math.sin(gth)
        dx, dy = x - gx, y - gy
        phi = move_to_goal_angle(c * dx + s * dy, -s * dx + c * dy, cfg.de, cfg.kr) + gth
        if obs.shape[0]:
            rel = np.array([x, y]) - obs
            d = np.hypot(rel[:, 0], rel[:, 1])
            j = int(d.argmin())
            r = float(d[j])
            phi_auf = math.atan2(rel[j, 1], rel[j, 0])
            if r <= cfg.d_min:
                return phi_auf
            gw = math.exp(-((r - cfg.d_min) ** 2) / (2 * cfg.delta**2))
            return math.atan2(
                gw * math.sin(phi_auf) + (1 - gw) * math.sin(phi),
                gw * math.cos(phi_auf) + (1 - gw) * math.cos(phi),
            )
        return phi

    def field_batch(self, x: np.ndarray, goals: np.ndarray, obs: np.ndarray) -> np.ndarray:
        """Field directions (B,) unit complex at positions x (B,) complex (as field())."""
        g = goals[:, 0] + 1j * goals[:, 1]
        eg = np.exp(1j * goals[:, 2])
        o = obs[..., 0] + 1j * obs[..., 1]
        return self._field(x, g, eg, o, _offsets(obs.shape[0], obs.shape[1]))[0]

    def _field(self, x, g, eg, o, offs):
        """(unit field vector, distance to the nearest obstacle or inf) at x (B,) complex."""
        cfg = self.config
        de, kr = cfg.de, cfg.kr
        B = x.shape[0]
        q = (x - g) * eg.conj()  # goal frame
        # Both spirals at once: row 0 counter-clockwise about +de, row 1 clockwise about -de.
        p = q + _SPIRAL_CENTRES * de
        rho = np.abs(p)
        outer = np.pi - (0.5 * np.pi * (de + kr)) / (rho + kr)
        if min(rho.ravel().tolist()) <= de:
            outer = np.where(rho > de, outer, (0.5 * np.pi) * np.sqrt(rho * (1.0 / de)))
        # direction θ ± turn, θ = angle of p (0 at the centre itself, as atan2(0, 0))
        # (no in-place complex products: their SIMD loop rounds differently by length,
        # and a robot's path must not depend on the batch it is planned in)
        unit = np.divide(p, rho, out=np.ones((2, B), dtype=np.complex128), where=rho > 0)
        dirs = np.exp(_SPIRAL_TURN * outer) * unit
        w = np.clip((q.imag + de) * (0.5 / de), 0.0, 1.0)  # weight of the ccw spiral
        v = dirs[1] + w * (dirs[0] - dirs[1])
        un = np.abs(v)
        # world frame, unit length (atan2(0, 0) = 0: along the goal heading)
        u = np.divide(eg, un, out=eg.copy(), where=un > 0) * np.where(un > 0, v, 1.0)
        if o.shape[1] == 0:
            return u, np.full(B, np.inf)
        rel = x[:, None] - o
        d = np.abs(rel)
        j = d.argmin(1) + offs
        r = d.reshape(-1)[j]
        ua = np.divide(rel.reshape(-1)[j], r, out=np.ones(B, dtype=np.complex128), where=r > 0)
        gap = np.maximum(r - cfg.d_min, 0.0)
        gw = np.exp(gap * gap * (-0.5 / cfg.delta**2))  # 1 inside d_min: pure repulsion
        ua -= u
        ua *= gw
        u += ua
        un = np.abs(u)
        return np.divide(u, un, out=u, where=un > 0), r

    def _plan_arrays(self, req: Request) -> PathBatch:
        cfg = self.config
        prep = approach.prepare(req, cfg)
        starts, goals, obs = req.starts, prep.ends, req.obstacles
        B = starts.shape[0]
        h = cfg.step
        x = starts[:, 0] + 1j * starts[:, 1]
        g = goals[:, 0] + 1j * goals[:, 1]
        eg = np.exp(1j * goals[:, 2])
        o = obs[..., 0] + 1j * obs[..., 1]
        offs = _offsets(B, obs.shape[1])
        pts = np.empty((B, cfg.max_steps + 2), dtype=np.complex128)
        pts[:, 0] = x
        count = np.ones(B, dtype=np.intp)
        active = np.ones(B, dtype=bool)
        travel = np.zeros(B)
        ref, ref_travel = x, travel
        for i in range(cfg.max_steps):
            dg = np.abs(g - x)
            active &= dg > h
            if i % STALL_WINDOW == 0 and i:
                # oscillating in place or circling: it moved far less than it travelled
                moved = np.abs(x - ref)
                active &= moved >= STALL_FRACTION * (travel - ref_travel)
                ref, ref_travel = x, travel
            if not np.count_nonzero(active):
                break
            u, r = self._field(x, g, eg, o, offs)
            # step: step_gain x (distance to the goal, or beyond d_min), within the limits
            length = np.minimum(dg, r - cfg.d_min)
            length *= cfg.step_gain
            np.clip(length, h, cfg.max_step, out=length)
            length *= active
            x = x + u * length
            travel = travel + length
            pts[:, i + 1] = x
            count += active
        lines = resample(pts, count, goals, cfg.num_points)
        return finish(lines, req, prep, cfg, self.name)


# Every STALL_WINDOW steps, a path that moved less than STALL_FRACTION of the length it
# travelled is stuck (oscillating where the fields cancel, or circling): it is closed there.
STALL_WINDOW = 16
STALL_FRACTION = 0.3

_SPIRAL_CENTRES = np.array([-1j, 1j])[:, None]  # p - i·de (ccw), p + i·de (cw)
_SPIRAL_TURN = np.array([1j, -1j])[:, None]  # θ + turn, θ - turn


def _offsets(B: int, k: int) -> np.ndarray:
    return np.arange(0, B * k, k) if k else np.zeros(B, dtype=np.intp)
