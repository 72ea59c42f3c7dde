"""Draw strike trials: where the striker, the other robots and the ball went (not a test).

    python scripts/draw_strikes.py --failures failed.csv --out failed.png [--max 12]
    python scripts/draw_strikes.py --scenes open:20,wall:59 --planner bezier_like --out s.png

Replays each trial in the physics world (``StrikeRunner``, the same as
``bench_strike.py``) and draws a panel per trial: the pitch with its goals and corners,
the striker's track (ticks show its heading every 1/3 s) and the last path it was given
before the touch, the other robots' tracks and where they ended (a disc, and the dotted
circle of the planners' clearance), the ball's track, and the line to the aim. The title
gives the outcome, the ball's angle off the aim, the time of the touch and the last path's
face, blocked distance (m) and whether it was clear. The trials come from a
``bench_strike.py --failures`` CSV (its planner, family and seed columns) or from
``--scenes`` (family:seed, comma-separated) with ``--planner``. Needs matplotlib (the
``plot`` extra).
"""

from __future__ import annotations

import argparse
import csv
import math
import os
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)  # run from a checkout without installing

from mirosot_sim.replay.io import atomic_write  # noqa: E402
from mirosot_sim.scenarios import StrikeRunner, strike_scenes  # noqa: E402
from mirosot_sim.scenarios.strike import FAMILIES  # noqa: E402
from planners import list_planners  # noqa: E402

COLS = 4
TICK_FRAMES = 20  # a heading tick every 20 frames (1/3 s at 60 Hz)


def _trials(args) -> list[tuple[str, str, int]]:
    """(planner, family, seed) of every trial to draw; ValueError names a bad input."""
    if bool(args.failures) == bool(args.scenes):
        raise ValueError("give either --failures F.csv or --scenes family:seed,...")
    out = []
    if args.failures:
        try:
            with open(args.failures, newline="") as f:
                rows = list(csv.DictReader(f))
        except OSError as exc:
            raise ValueError(f"{args.failures}: {exc.strerror}") from exc
        for i, row in enumerate(rows, start=2):
            try:
                out.append((row["planner"], row["family"], int(row["seed"])))
            except (KeyError, TypeError, ValueError) as exc:
                raise ValueError(
                    f"{args.failures}, line {i}: needs planner, family and an integer seed"
                ) from exc
    else:
        for spec in args.scenes.split(","):
            family, _, seed = spec.strip().partition(":")
            if not seed.lstrip("-").isdigit():
                raise ValueError(f"--scenes: {spec.strip()!r} is not family:seed")
            out.append((args.planner, family, int(seed)))
    if not out:
        raise ValueError(f"{args.failures}: no trials in it")
    for planner, family, _ in out:
        if family not in FAMILIES:
            raise ValueError(f"unknown family {family!r} (families: {', '.join(FAMILIES)})")
        if planner not in list_planners():
            raise ValueError(
                f"unknown planner {planner!r} (planners: {', '.join(list_planners())})"
            )
    return out[: args.max]


def _replay(runner: StrikeRunner, family: str, seed: int) -> dict:
    """One trial's outcome and what it drew on: tracks (frames, ...) and the last path."""
    scene = strike_scenes(1, family, first_seed=seed)[0]
    me, others, ball, last = [], [], [], {}

    def observe(state, path) -> None:
        me.append(state.robots["blue"][0][:3].copy())
        others.append(state.robots["yellow"][:, :2].copy())
        ball.append(state.ball[:2].copy())
        if path is not None:
            last["path"] = path

    result = runner.measure(scene, observe)[0]
    return dict(
        scene=scene,
        result=result,
        me=np.array(me),
        others=np.array(others),
        ball=np.array(ball),
        path=last.get("path"),
    )


def _panel(ax, trial: dict, pitch, robot_size: float, clearance: float) -> None:
    import matplotlib.patches as mp

    hl, hw, g, d = pitch.half_length, pitch.half_width, pitch.goal_half_width, pitch.goal_depth
    ax.add_patch(mp.Rectangle((-hl, -hw), 2 * hl, 2 * hw, fill=False, lw=1))
    for tri in pitch.corner_triangles():
        ax.add_patch(mp.Polygon(tri, color="0.6"))
    for side, colour in ((-1, "tab:blue"), (1, "gold")):
        x = side * hl if side > 0 else -hl - d
        ax.add_patch(mp.Rectangle((x, -g), d, 2 * g, color=colour, alpha=0.5))
    me, scene, r = trial["me"], trial["scene"], trial["result"]
    ax.plot(me[:, 0], me[:, 1], color="tab:blue", lw=1)
    for x, y, th in me[::TICK_FRAMES]:
        ax.plot(
            [x, x + 0.04 * math.cos(th)], [y, y + 0.04 * math.sin(th)], color="tab:blue", lw=0.6
        )
    x, y, th = me[-1]
    h = robot_size / 2
    c, s = math.cos(th), math.sin(th)
    square = np.array([[h, h], [-h, h], [-h, -h], [h, -h]]) @ np.array([[c, s], [-s, c]])
    ax.add_patch(mp.Polygon(square + [x, y], fill=False, color="tab:blue", lw=1.5))
    for j in range(trial["others"].shape[1]):
        track = trial["others"][:, j]
        ax.plot(track[:, 0], track[:, 1], color="tab:green", lw=0.8)
        ax.add_patch(mp.Circle(track[-1], h * math.sqrt(2), color="tab:green", alpha=0.4))
        ax.add_patch(mp.Circle(track[-1], clearance, color="tab:green", fill=False, ls=":"))
    b = trial["ball"]
    ax.plot(b[:, 0], b[:, 1], color="darkorange", lw=1)
    ax.plot(*scene.ball[:2], "o", color="darkorange", ms=4)
    ax.plot([scene.ball[0], scene.aim[0]], [scene.ball[1], scene.aim[1]], "k:", lw=0.8)
    p = trial["path"]
    extra = ""
    if p is not None:
        ax.plot(p.points[:, 0], p.points[:, 1], color="tab:purple", lw=1)
        extra = f" face {p.face:+d} blocked {p.blocked_s:.2f} clear {p.clear}"
    what = r.outcome
    if not math.isnan(r.angle_deg):
        what += f" {r.angle_deg:.0f}° at {r.time_s:.2f} s"
    ax.set_title(f"{r.planner} {r.family} {r.seed}: {what}\n{extra}", fontsize=8)
    ax.set_aspect("equal")
    ax.set_xlim(-hl - d - 0.02, hl + d + 0.02)
    ax.set_ylim(-hw - 0.05, hw + 0.05)
    ax.tick_params(labelsize=6)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--failures", help="a CSV from bench_strike.py --failures")
    ap.add_argument("--scenes", help="family:seed,... (with --planner)")
    ap.add_argument("--planner", default="bezier_like", help="for --scenes (default bezier_like)")
    ap.add_argument("--out", required=True, help="the PNG to write")
    ap.add_argument("--max", type=int, default=12, help="draw at most this many (default 12)")
    args = ap.parse_args()
    try:
        if args.max < 1:
            raise ValueError(f"--max must be at least 1, got {args.max}")
        if not args.out.lower().endswith(".png"):
            raise ValueError(f"--out must name a .png file, got {args.out!r}")
        trials = _trials(args)
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("draw_strikes.py needs matplotlib: pip install '.[plot]'", file=sys.stderr)
        raise SystemExit(2) from None
    except ValueError as exc:
        print(f"draw_strikes.py: {exc}", file=sys.stderr)
        raise SystemExit(2) from None
    runners: dict[str, StrikeRunner] = {}
    drawn = []
    for i, (planner, family, seed) in enumerate(trials):
        runner = runners.get(planner) or runners.setdefault(planner, StrikeRunner(planner))
        drawn.append(_replay(runner, family, seed))
        if sys.stderr.isatty():
            print(f"\r{i + 1}/{len(trials)} trials replayed", end="", file=sys.stderr)
    if sys.stderr.isatty():
        print(file=sys.stderr)
    first = next(iter(runners.values()))
    pitch, size, clearance = first.pitch, first.robot.size, first.planner.config.clearance
    rows = (len(drawn) + COLS - 1) // COLS
    cols = min(COLS, len(drawn))
    fig, axs = plt.subplots(rows, cols, figsize=(4.6 * cols, 4.0 * rows), squeeze=False)
    for ax, trial in zip(axs.ravel(), drawn, strict=False):
        _panel(ax, trial, pitch, size, clearance)
    for ax in axs.ravel()[len(drawn) :]:
        ax.axis("off")
    fig.tight_layout()
    try:
        os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
        atomic_write(args.out, lambda fh: fig.savefig(fh, format="png", dpi=90))
    except OSError as exc:
        print(f"draw_strikes.py: {args.out}: {exc}", file=sys.stderr)
        raise SystemExit(2) from None
    print(f"{len(drawn)} trials drawn to {args.out}")
    for t in drawn:
        r = t["result"]
        print(f"  {r.planner:12s} {r.family:5s} {r.seed:5d}  {r.outcome:9s} {r.angle_deg:7.1f}°")


if __name__ == "__main__":
    main()
