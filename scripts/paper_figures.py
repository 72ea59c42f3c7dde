"""Reproduce the paper's Fig. 2-5 and measure its two claims about λ = -0.8.

Scenario (paper §4, paper units): robot (300,100), virtual point (200,400), obstacles
(400,600) and (600,500), ball (800,700). For the timing, paper units are read as mm
(the scenario then fits the 2.2 x 1.8 m pitch) and the robot limits are SI defaults.

    python scripts/paper_figures.py --out out/figures
"""

from __future__ import annotations

import argparse
import os
import pathlib

import numpy as np

from planners import bezier as bz
from planners import wheel_speeds

FIG2 = np.array([[300, 100], [200, 400], [400, 600], [600, 500], [800, 700]], float)
OBSTACLES = FIG2[2:4]
# Fig. 5 "fewer obstacles": robot, the same virtual point, a hitting-angle point, ball (our choice).
FIG5 = np.array([[300, 100], [200, 400], [600, 700], [800, 700]], float)
LAMS = (0.0, -0.8)
R_MM, L_MM = 25.0, 66.0  # wheel radius and axle length in the same units (mm)


def traverse_time(P, lam, vmax=2.0, a=6.0, a_lat=4.0, unit=1e-3, m=4001):
    """Minimum time (s) along the curve under |v| <= min(vmax, sqrt(a_lat/κ)), |dv/dt| <= a.

    Starts and ends at rest; forward/backward passes on a dense arc-length grid.
    """
    t = np.linspace(0, 1, m)
    pts = bz.curve(P, t, lam) * unit
    k = np.abs(bz.curvature(P, t, lam)) / unit
    ds = np.hypot(*np.diff(pts, axis=0).T)
    v = np.minimum(vmax, np.sqrt(a_lat / np.maximum(k, 1e-12)))
    v[0] = v[-1] = 0.0
    for i in range(1, m):
        v[i] = min(v[i], np.sqrt(v[i - 1] ** 2 + 2 * a * ds[i - 1]))
    for i in range(m - 2, -1, -1):
        v[i] = min(v[i], np.sqrt(v[i + 1] ** 2 + 2 * a * ds[i]))
    vm = 0.5 * (v[1:] + v[:-1])
    return float((ds / np.maximum(vm, 1e-12)).sum())


def measure(P, lam, obstacles):
    t = np.linspace(0, 1, 20001)
    pts = bz.curve(P, t, lam)
    k = np.abs(bz.curvature(P, t, lam))
    clear = [float(np.hypot(*(pts - o).T).min()) for o in obstacles]
    return bz.arc_length(P, lam), 1.0 / k.max(), clear, traverse_time(P, lam)


def save(fig, path: pathlib.Path) -> None:
    """Write a PNG atomically: a reader never sees half a file."""
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    fig.savefig(tmp, dpi=120, format="png")
    os.replace(tmp, path)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="out/figures", help="output directory for PNGs")
    args = ap.parse_args()
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    t = np.linspace(0, 1, 400)

    # Fig. 2: the fourth-order classical path.
    fig, ax = plt.subplots(figsize=(5, 5))
    c = bz.curve(FIG2, t)
    ax.plot(*c.T, "r-", label="classical Bézier (n = 4)")
    ax.plot(*FIG2.T, "k--o", ms=4, lw=0.8, label="control polygon")
    for o in OBSTACLES:
        ax.add_patch(plt.Circle(o, 37.5, color="tab:blue", alpha=0.4))
    ax.set_aspect("equal")
    ax.set_title("Fig. 2: fourth-order Bézier path")
    ax.legend(loc="lower right")
    save(fig, out / "fig2_bezier_path.png")
    plt.close(fig)

    # Fig. 3: control variables over the curve parameter t (units: mm, per unit t).
    d1 = bz.derivative(FIG2, t)
    v = np.hypot(*d1.T)
    omega = bz.curvature(FIG2, t) * v  # dθ/dt = κ v
    w_r, w_l = wheel_speeds(v, omega, R_MM, L_MM)
    fig, axs = plt.subplots(2, 2, figsize=(9, 6), sharex=True)
    axs[0, 0].plot(t, d1[:, 0], label="$v_x$")
    axs[0, 0].plot(t, d1[:, 1], label="$v_y$")
    axs[0, 1].plot(t, v, label="v")
    axs[1, 0].plot(t, omega, label="ω")
    axs[1, 1].plot(t, w_r, label="$ω_R$")
    axs[1, 1].plot(t, w_l, label="$ω_L$")
    for a_ in axs.ravel():
        a_.legend()
        a_.grid(alpha=0.3)
    for a_ in axs[1]:
        a_.set_xlabel("t")
    fig.suptitle("Fig. 3: motion control (per unit t; r = 25, L = 66 in path units)")
    save(fig, out / "fig3_motion_control.png")
    plt.close(fig)

    # Fig. 4 / 5: classical vs Bézier-like λ = -0.8.
    for name, P, obs in (("fig4", FIG2, OBSTACLES), ("fig5", FIG5, np.zeros((0, 2)))):
        fig, ax = plt.subplots(figsize=(5, 5))
        ax.plot(*bz.curve(P, t).T, "r-", label="classical (λ = 0)")
        ax.plot(*bz.curve(P, t, -0.8).T, "g--", label="Bézier-like (λ = -0.8)")
        ax.plot(*P.T, "k:o", ms=4, lw=0.8, label="control polygon")
        for o in obs:
            ax.add_patch(plt.Circle(o, 37.5, color="tab:blue", alpha=0.4))
        ax.set_aspect("equal")
        ax.legend(loc="lower right")
        ax.set_title(f"{name}: classical vs Bézier-like")
        save(fig, out / f"{name}_bezier_like.png")
        plt.close(fig)

    print(f"figures written to {out}/")
    head = "scenario  lambda  length  min_radius  clearance_to_obstacles  time_s(mm->m, 2 m/s)"
    print(head)
    for name, P, obs in (("fig2/4", FIG2, OBSTACLES), ("fig5", FIG5, OBSTACLES)):
        for lam in LAMS:
            length, rmin, clear, tt = measure(P, lam, obs)
            cl = ", ".join(f"{x:.1f}" for x in clear)
            print(f"{name:8s}  {lam:+.1f}  {length:7.1f}  {rmin:9.1f}  [{cl}]  {tt:.3f}")


if __name__ == "__main__":
    main()
