"""``mirosot scene``: a short headless scene of robots under random wheel commands."""

from __future__ import annotations

import argparse
import json
import time

import numpy as np

from mirosot_sim.cli.progress import COMPILING, Progress, note_if_slow
from mirosot_sim.cli.table import format_table
from mirosot_sim.physics import World
from mirosot_sim.state import TEAMS


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "scene",
        help="run a short headless scene of robots under random wheel commands",
        description="Kick-off formation, the ball shot from the centre spot, and every robot "
        "driven by random wheel set-points held for 0.1-1 s. Prints a summary per team.",
    )
    p.add_argument("--league", default="middle", help="league name or TOML path (default middle)")
    p.add_argument("--seconds", type=float, default=10.0, help="simulated seconds (default 10)")
    p.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    p.add_argument("--json", action="store_true", help="print only the summary, as JSON")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    if not 0 <= args.seconds <= 86_400:
        raise ValueError(f"--seconds must be between 0 and 86400, got {args.seconds}")
    with note_if_slow(COMPILING):
        world = World.from_config(args.league)
    world.reset(seed=args.seed)
    rng = world.np_random
    angle = rng.uniform(-np.pi, np.pi)
    world.place_ball(0.0, 0.0, 2.0 * np.cos(angle), 2.0 * np.sin(angle))
    frames = int(round(args.seconds / world.control_dt))
    n, m = world.n_robots, world.robot.max_wheel_speed
    cmd, hold = np.zeros((n, 2)), np.zeros(n, dtype=int)
    prev = world.state()
    travelled = np.zeros(n)
    top = np.zeros(n)
    ball_path = 0.0
    t0 = time.perf_counter()
    with Progress(frames, "scene") as bar:
        for f in range(frames):
            hold -= 1
            due = hold <= 0
            cmd[due] = rng.uniform(-m, m, (int(due.sum()), 2))
            hold[due] = rng.integers(6, 60, int(due.sum()))
            world.set_all_wheel_speeds(cmd)
            world.step(1)
            s = world.state()
            rob, old = s.all_robots(), prev.all_robots()
            travelled += np.hypot(*(rob[:, :2] - old[:, :2]).T)
            top = np.maximum(top, np.hypot(rob[:, 3], rob[:, 4]))
            ball_path += float(np.hypot(*(s.ball[:2] - prev.ball[:2])))
            prev = s
            wall = time.perf_counter() - t0
            bar.update(f + 1, f"t {s.t:6.1f} s  {s.t / max(wall, 1e-9):6.0f}x real time")
    wall = time.perf_counter() - t0
    sizes = world.team_sizes
    split = {"blue": slice(0, sizes["blue"]), "yellow": slice(sizes["blue"], n)}
    teams = {
        t: {
            "robots": sizes[t],
            "distance_m": float(travelled[split[t]].sum()),
            "top_speed_m_s": float(top[split[t]].max(initial=0.0)),
        }
        for t in TEAMS
    }
    summary = {
        "league": world.league.name,
        "seed": args.seed,
        "sim_seconds": world.t,
        "frames": world.frame,
        "wall_seconds": wall,
        "real_time_factor": world.t / wall if wall > 0 else 0.0,
        "ball_distance_m": ball_path,
        "ball_final": [float(v) for v in prev.ball],
        "teams": teams,
    }
    if args.json:
        print(json.dumps(summary, indent=2, allow_nan=False))
        return 0
    print(
        f"scene: {world.league.name} league, {summary['sim_seconds']:.1f} s simulated in "
        f"{wall:.2f} s ({summary['real_time_factor']:.0f}x real time), seed {args.seed}"
    )
    rows = [[t, v["robots"], v["distance_m"], v["top_speed_m_s"]] for t, v in teams.items()]
    rows.append(["ball", 1, ball_path, float(np.hypot(*prev.ball[2:]))])
    print(format_table(["", "bodies", "distance m", "top speed m/s"], rows))
    return 0
