"""Benchmark a full headless match: all robots replanning at 60 Hz, and what it played.

Plays a whole match (default: the middle league, 5 a side, 2 x 5 min) and prints the
wall time, the real-time factor and where the time went. The baseline, measured in the
same run, is the bare physics: the same world stepped for the same number of frames with
wheel commands held fixed (no planning, no referee), so the ratio says what the game
logic costs on top of the physics. The match's own clock (``Match.stage_seconds``) splits
each frame into its stages, in µs per frame: observe (the snapshot and vision noise),
prepare (roles, targets, requests), plan, drive (the controller), physics (set-points,
the pymunk step, the new snapshot), stats and referee.

Beside the timing it prints what was played, as rates per 10 minutes of play (a full
match) from the match's statistics (README, "Statistics per team"): goals (and own
goals), penalty kicks, free balls, goal kicks, separations, robot-robot contact episodes
per pair type (own-team pairs of both teams, opponent pairs once each) with their
impulses (N·s), the share of planned paths that were not clear, and the field robots'
seconds in their own goal area. With several seeds, each match is printed and then the
mean rates over them.

Last, the team preparation (roles to planning requests, ``prepare_kernel``) against its
Python reference in the same run: a minute of the first seed's frames recorded, then
replayed on fresh teams compiled and in Python (the reference throughout: the aim and the
contact pose in Python too).

    python scripts/bench_match.py [--league middle] [--blue bezier_like] [--yellow bezier]
                                  [--seconds 600] [--seed 1 | --seeds 1,2,3,4,5]
                                  [--preset ideal|real]

The baseline's physics runs under the same preset (``real``: the torque drive and the
robots' spread).
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)  # this checkout's code, not whatever the venv has installed

from mirosot_sim.config import LeagueConfig, load_league, with_preset  # noqa: E402
from mirosot_sim.match import Match, MatchResult  # noqa: E402
from mirosot_sim.physics import World  # noqa: E402
from planners import accel  # noqa: E402

TEAMS = ("blue", "yellow")
PER = 600.0  # s: rates are per 10 minutes of play


def rates(result: MatchResult) -> dict[str, float]:
    """What the match played, per 10 minutes of play (shares as fractions)."""
    st = result.stats
    scale = PER / result.sim_seconds if result.sim_seconds > 0 else 0.0

    def total(key: str) -> float:
        return sum(st[t][key] for t in TEAMS)

    paths = total("paths")
    out = {
        "goals": total("goals"),
        "own goals": total("own_goals"),
        "  of which the keeper's": total("own_goals_keeper"),
        "penalty kicks": total("penalties_conceded"),
        "free balls": total("free_balls"),
        "goal kicks": total("goal_kicks_awarded"),
        "separations": total("separations"),
        "own-team contacts": total("own_contacts"),
        "opponent contacts": total("opponent_contacts"),
        "own-team impulse N·s": total("own_contact_impulse"),
        "opponent impulse N·s": total("opponent_contact_impulse"),
        "in own goal area s": total("own_goal_area_s"),
    }
    out = {k: v * scale for k, v in out.items()}
    out["not-clear paths"] = total("paths_not_clear") / paths if paths else 0.0
    for t in TEAMS:
        out[f"{t} penalties conceded"] = st[t]["penalties_conceded"] * scale
        out[f"{t} not-clear paths"] = st[t]["not_clear_share"]
        out[f"{t} in own goal area s"] = st[t]["own_goal_area_s"] * scale
    return out


def print_rates(r: dict[str, float], title: str) -> None:
    print(f"  {title} (per 10 min of play; shares of all planned paths):")
    for key, value in r.items():
        text = f"{100 * value:6.1f} %" if "not-clear" in key else f"{value:8.1f}"
        print(f"    {key:28s} {text}")


def play(args: argparse.Namespace, league: LeagueConfig, seed: int) -> dict[str, float]:
    match = Match.from_config(league, blue=args.blue, yellow=args.yellow, seed=seed)
    t0 = time.perf_counter()
    result = match.run(seconds=args.seconds)
    wall = time.perf_counter() - t0
    frames = match.world.frame

    world = World(league)
    world.reset(seed=seed)
    world.set_all_wheel_speeds(np.tile([[30.0, 35.0]], (world.n_robots, 1)))
    t1 = time.perf_counter()
    for _ in range(frames):
        world.step(1)
        world.state()
    physics = time.perf_counter() - t1

    plan_us = {t: s["planner_us_per_replan"] for t, s in result.stats.items()}
    replans = sum(s["replans"] for s in result.stats.values())
    plan_s = sum(s["planner_us_per_replan"] * s["replans"] for s in result.stats.values()) / 1e6
    print(
        f"match: {result.league} {match.world.n_robots} robots, preset {result.preset}, blue "
        f"{args.blue} vs yellow {args.yellow}, seed {seed}, score "
        f"{result.score['blue']}-{result.score['yellow']}"
    )
    print(
        f"  {result.sim_seconds:7.1f} s of play in {wall:6.2f} s wall: "
        f"{result.sim_seconds / wall:6.1f}x real time ({frames} frames, "
        f"{1e6 * wall / frames:6.0f} µs/frame)"
    )
    print(
        f"  bare physics, same frames: {physics:6.2f} s ({frames / physics / 60:6.1f}x real time);"
        f" match / physics = {wall / physics:5.2f}x the cost"
    )
    print(
        f"  planning: {plan_s:6.2f} s ({100 * plan_s / wall:4.1f} % of the match), "
        f"{replans} replans, µs per replan: blue {plan_us['blue']:.0f}, "
        f"yellow {plan_us['yellow']:.0f}"
    )
    stages = "  ".join(f"{k} {1e6 * v / frames:.0f}" for k, v in match.stage_seconds.items())
    print(f"  µs/frame by stage: {stages}")
    print(f"  referee calls: {len(result.events)}")
    r = rates(result)
    print_rates(r, "played")
    return r


def preparation(args: argparse.Namespace, league: LeagueConfig, seed: int) -> None:
    """The team preparation compiled against its Python reference, in the same run: one
    minute of the match's inputs recorded, then replayed on fresh teams both ways."""
    frames = []
    match = Match.from_config(league, blue=args.blue, yellow=args.yellow, seed=seed)
    for team in match.teams.values():
        team._fused = None  # step by step, so that prepare sees every frame
        spy = team.prepare

        def record(own, others, ball, side, targets=None, *, game=None, team=team, spy=spy):
            frames.append((team.name, own.copy(), others.copy(), ball.copy(), side, game))
            return spy(own, others, ball, side, targets, game=game)

        team.prepare = record
    match.run(seconds=60.0)

    def replay(on: bool) -> float:
        best = math.inf
        for _ in range(3):  # the fastest of three: the machine is shared
            with accel.forced(on):
                teams = Match.from_config(
                    league, blue=args.blue, yellow=args.yellow, seed=seed
                ).teams
                t0 = time.perf_counter()
                for name, own, others, ball, side, game in frames:
                    teams[name].prepare(own, others, ball, side, game=game)
                best = min(best, time.perf_counter() - t0)
        return 1e6 * best / (len(frames) / 2)

    fast, ref = replay(True), replay(False)
    print(
        f"team preparation, 60 s of seed {seed}'s frames replayed: compiled {fast:.1f} µs a "
        f"frame (both teams), Python {ref:.1f} µs (x{ref / fast:.1f})"
    )

    def whole(fused: bool) -> float:
        best = math.inf
        dt = 1.0 / league.physics.control_hz
        for _ in range(3):
            teams = Match.from_config(league, blue=args.blue, yellow=args.yellow, seed=seed).teams
            if not fused:
                for team in teams.values():
                    team._fused = None
            t0 = time.perf_counter()
            for name, own, others, ball, side, game in frames:
                teams[name].frame(own, others, ball, side, game=game, dt=dt)
            best = min(best, time.perf_counter() - t0)
        return 1e6 * best / (len(frames) / 2)

    teams = Match.from_config(league, blue=args.blue, yellow=args.yellow, seed=seed).teams
    if any(t.fused for t in teams.values()):
        one, three = whole(True), whole(False)
        print(
            f"team frame (prepare, plan, control), the same frames: one compiled call "
            f"{one:.1f} µs a frame (both teams), three steps {three:.1f} µs (x{three / one:.1f})"
        )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--league", default="middle")
    ap.add_argument("--blue", default="bezier_like")
    ap.add_argument("--yellow", default="bezier")
    ap.add_argument("--seconds", type=float, default=None, help="default: full time")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument(
        "--seeds",
        default=None,
        help="comma list of seeds, one match each, then the mean rates (overrides --seed)",
    )
    ap.add_argument("--preset", default=None, help="ideal or real (default: the league's)")
    args = ap.parse_args()
    seeds = [args.seed] if args.seeds is None else [int(s) for s in args.seeds.split(",")]

    league = load_league(args.league)
    if args.preset is not None:
        league = with_preset(league, args.preset)
    played = [play(args, league, seed) for seed in seeds]
    if len(played) > 1:
        mean = {k: float(np.mean([r[k] for r in played])) for k in played[0]}
        print(f"mean over {len(played)} matches, seeds {','.join(map(str, seeds))}:")
        print_rates(mean, "played")
    if accel.enabled():
        preparation(args, league, seeds[0])
    print(f"  kernels: {accel.describe()}")


if __name__ == "__main__":
    main()
