"""A match: a world, a referee and two teams, wired planner → controller → motors.

Each control frame: the world's state (seen through vision noise) → each team's roles and
targets → every robot's planner → the wheel-speed controller → wheel set-points → the
motors → pymunk → the referee judges the new state.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

from mirosot_sim.config import LeagueConfig, load_league, load_planner_params
from mirosot_sim.match.result import MatchResult
from mirosot_sim.match.stats import StatsKeeper
from mirosot_sim.physics import World
from mirosot_sim.referee import Referee
from mirosot_sim.state import TEAMS, WorldState
from mirosot_sim.team import Team, drive, plan_teams
from mirosot_sim.team.striking import strike_config
from planners.warmup import warm_up

ProgressFn = Callable[[float, float], None]  # (sim seconds, wall seconds)


class Match:
    """Two teams playing under the referee; ``step()`` is one control frame."""

    def __init__(
        self,
        world: World,
        planners: dict[str, str | Sequence[str]],
        seed: int = 0,
        planner_params: dict[str, dict] | None = None,
        record: bool = False,
    ):
        self.world = world
        self.seed = seed
        self.rng = np.random.default_rng(seed)
        params = planner_params if planner_params is not None else load_planner_params()
        self.planner_params = params
        ctrl = {
            k: v
            for k, v in params.get("controller", {}).items()
            if k not in ("wheel_radius", "axle_length", "max_wheel_speed", "max_accel")
        }
        lg, spec = world.league, world.robot
        self.planners = {
            t: planners[t] if isinstance(planners[t], str) else ",".join(planners[t]) for t in TEAMS
        }
        self.teams = {
            t: Team(
                t,
                world.team_sizes[t],
                world.pitch,
                spec,
                world.ball_radius,
                lg.ball.rolling_resistance,
                planners[t],
                params,
                ctrl,
                strike_config(lg),
            )
            for t in TEAMS
        }
        self.controller = self.teams["blue"].controller  # same robots: one controller
        self.referee = Referee(world)
        self.stats = StatsKeeper(
            world.pitch, world.team_sizes, spec.size, spec.radius, world.ball_radius
        )
        self.noise_xy = lg.match.vision_noise_mm / 1000.0
        self.noise_th = math.radians(lg.match.vision_noise_deg)
        self.wall_seconds = 0.0
        self.referee.start()
        warm_up()  # compiling is not play: keep it out of the clocks
        # whatever is set here is called at the end of every step (a replay recorder)
        self.recorder = None
        if record:
            from mirosot_sim.replay.recorder import Recorder

            self.recorder = Recorder(self)

    @classmethod
    def from_config(
        cls,
        league: str | Path | LeagueConfig = "middle",
        blue: str | Sequence[str] = "bezier_like",
        yellow: str | Sequence[str] = "bezier",
        seed: int = 0,
        blue_size: int | None = None,
        yellow_size: int | None = None,
        record: bool = False,
    ) -> Match:
        """A match in a league (name or TOML path) between two planners (registry names,
        one per team or one per robot); ``record``: keep a replay (``match.recorder``)."""
        if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
            raise ValueError(f"seed must be a whole number >= 0, got {seed!r}")
        cfg = league if isinstance(league, LeagueConfig) else load_league(league)
        world = World(cfg, blue=blue_size, yellow=yellow_size)
        world.reset(seed=seed)
        return cls(world, {"blue": blue, "yellow": yellow}, seed=seed, record=record)

    @property
    def finished(self) -> bool:
        return self.referee.finished

    def _observe(self, s: WorldState) -> tuple[np.ndarray, np.ndarray]:
        """What the cameras report: every robot (N, 6) and the ball (4,), with noise."""
        robots, ball = s.all_robots().copy(), s.ball.copy()
        if self.noise_xy > 0 or self.noise_th > 0:
            noise = self.rng.standard_normal((len(robots) + 1, 3))
            robots[:, :2] += noise[:-1, :2] * self.noise_xy
            robots[:, 2] += noise[:-1, 2] * self.noise_th
            ball[:2] += noise[-1, :2] * self.noise_xy
        return robots, ball

    def step(self) -> list:
        """Play one control frame; returns the referee's events of this frame."""
        world, ref = self.world, self.referee
        if ref.finished:
            return []
        t0 = time.perf_counter()
        before = world.state()
        robots, ball = self._observe(before)
        nb = world.team_sizes["blue"]
        split = {"blue": (robots[:nb], robots[nb:]), "yellow": (robots[nb:], robots[:nb])}
        teams = [self.teams[t] for t in TEAMS]
        plans = [
            team.prepare(*split[t], ball, ref.sides[t])
            for t, team in zip(TEAMS, teams, strict=True)
        ]
        plan_teams(teams, plans)  # both teams' robots in as few planner calls as possible
        wheels = drive(self.controller, plans, world.control_dt)
        world.set_all_wheel_speeds(np.concatenate(wheels))
        world.step(1)
        after = world.state()
        self.stats.update(before, after, ref.sides)
        events = ref.update(after)
        if events:
            world.set_score(ref.score)
        if self.recorder is not None:
            self.recorder.capture(self, events)
        self.wall_seconds += time.perf_counter() - t0
        return events

    def run(self, seconds: float | None = None, progress: ProgressFn | None = None) -> MatchResult:
        """Play to full time, or for ``seconds`` of match time (at most to full time)."""
        if seconds is not None and not (
            isinstance(seconds, int | float) and seconds >= 0 and math.isfinite(seconds)
        ):
            raise ValueError(f"seconds must be a finite number >= 0, got {seconds!r}")
        world = self.world
        end = math.inf if seconds is None else world.t + seconds
        frames_left = math.inf if seconds is None else round(seconds / world.control_dt)
        done = 0
        while not self.referee.finished and done < frames_left and world.t < end + 1e-9:
            self.step()
            done += 1
            if progress is not None and done % 30 == 0:
                progress(world.t, self.wall_seconds)
        if progress is not None:
            progress(world.t, self.wall_seconds)
        return self.result()

    def result(self) -> MatchResult:
        """The match so far."""
        clocks = {
            t: (self.teams[t].clock.per_replan_us, self.teams[t].clock.replans) for t in TEAMS
        }
        return MatchResult(
            league=self.world.league.name,
            seed=self.seed,
            planners=dict(self.planners),
            score=dict(self.referee.score),
            events=[e.to_dict() for e in self.referee.events],
            stats=self.stats.finish(self.referee.score, clocks),
            sim_seconds=self.world.t,
            wall_seconds=self.wall_seconds,
            finished=self.referee.finished,
        )
