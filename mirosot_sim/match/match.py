"""A match: a world, a referee and two teams, wired planner → controller → motors.

Each control frame: the world's state (seen through vision noise) → each team's roles and
targets → every robot's planner → the wheel-speed controller → wheel set-points → the
motors → pymunk → the referee judges the new state.

Under a preset other than ``ideal`` the state reaches each team through its own camera
(``mirosot_sim.vision``: delayed, noisy, with missed detections, no velocities) and its
estimator (``mirosot_sim.team.perception``), each team corrects its set-points for its
robots' wheels as it has measured them (``mirosot_sim.team.calibration``), and the
set-points reach the robots through the radio's delay line (``radio.py``).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path

import numpy as np

from mirosot_sim.config import LeagueConfig, load_league, load_planner_params, with_preset
from mirosot_sim.match.commands import Command, Overrides, validate
from mirosot_sim.match.radio import Radio
from mirosot_sim.match.result import MatchResult
from mirosot_sim.match.stats import StatsKeeper
from mirosot_sim.physics import World
from mirosot_sim.referee import Referee
from mirosot_sim.state import TEAMS, GameState, WorldState
from mirosot_sim.team import Role, Team, drive, plan_teams
from mirosot_sim.team.calibration import WheelCalibration
from mirosot_sim.team.perception import DriveModel, Perception
from mirosot_sim.team.striking import strike_config
from mirosot_sim.team.team import planner_names
from mirosot_sim.vision import Camera
from planners.controller import ControllerConfig
from planners.warmup import warm_up

_NO_TARGETS: dict = {}  # no agent's target poses (read, never written)

ProgressFn = Callable[[float, float], None]  # (sim seconds, wall seconds)

# the stages of a control frame, in order, as Match.stage_seconds times them
STAGES = ("observe", "prepare", "plan", "drive", "physics", "stats", "referee")


class Match:
    """Two teams playing under the referee; ``step()`` is one control frame."""

    def __init__(
        self,
        world: World,
        planners: dict[str, str | Sequence[str]],
        seed: int = 0,
        planner_params: dict[str, dict] | None = None,
        record: bool = False,
        roles: dict[str, Sequence[Role]] | None = None,
        team_params: dict[str, dict] | None = None,
    ):
        self.world = world
        self.seed = seed
        self.rng = np.random.default_rng(seed)
        params = planner_params if planner_params is not None else load_planner_params()
        self.planner_params = self._params = params
        # parameters that belong to a team, not to a planner name: two configurations of
        # one planner can play each other (applied to each of that team's planners)
        self.team_params = {t: dict(v) for t, v in (team_params or {}).items() if v}
        self._roles = dict(roles or {})  # fixed roles per team (drills), else assigned
        lg = world.league
        self.planners = {
            t: planners[t] if isinstance(planners[t], str) else ",".join(planners[t]) for t in TEAMS
        }
        self._planner_specs = {t: planners[t] for t in TEAMS}
        self._build_teams()
        self.referee = Referee(world)
        self._nb, self._n_all = world.team_sizes["blue"], world.n_robots
        from mirosot_sim.vision.blur import blur  # here: it imports numba

        self._blur = blur
        self.noise_xy = lg.match.vision_noise_mm / 1000.0
        self.noise_th = math.radians(lg.match.vision_noise_deg)
        self.preset = lg.preset.name
        self._build_senses()
        self.wall_seconds = 0.0
        self.stage_seconds = dict.fromkeys(STAGES, 0.0)
        self.referee.start()
        warm_up()  # compiling is not play: keep it out of the clocks
        # whatever is set here is called at the end of every step (a replay recorder)
        self.recorder = None
        if record:
            from mirosot_sim.replay.recorder import Recorder

            self.recorder = Recorder(self)

    def _build_senses(self) -> None:
        """Each team's camera and estimator, and the radio, where the preset has them (the
        ideal preset keeps today's exact, undelayed view through :meth:`_observe`)."""
        world, preset = self.world, self.world.league.preset
        vision, n = preset.vision, world.n_robots
        self._camera = self._perception = self._radio = self._calibration = None
        self._view: tuple[np.ndarray, np.ndarray] | None = None
        self._view_frame = -1
        if vision.velocities == "estimated":
            self._camera = Camera(
                n, vision, self.noise_xy, self.noise_th, self._camera_rng(), views=len(TEAMS)
            )
            nb = world.team_sizes["blue"]
            own = np.zeros((len(TEAMS), n), dtype=bool)
            own[0, :nb], own[1, nb:] = True, True  # each team knows its own commands
            model = DriveModel.nominal(world.robot, preset.radio.delay_frames)
            self._perception = Perception(
                preset.estimator, n, world.control_dt, vision.latency_frames, len(TEAMS), own, model
            )
            if preset.calibration.window_frames:  # each team calibrates its own robots
                view = np.r_[np.zeros(nb, np.int64), np.ones(n - nb, np.int64)]
                self._calibration = WheelCalibration.for_world(
                    world, view, (self.noise_xy, self.noise_th), model
                )
        if preset.radio.delay_frames:
            self._radio = Radio(n, preset.radio.delay_frames)

    def _camera_rng(self) -> np.random.Generator:
        return np.random.default_rng([self.seed, 0xC4])  # not the ideal view's stream

    def _build_teams(self) -> None:
        """Fresh teams and statistics (cheap: the compiled kernels are shared, not rebuilt)."""
        world, base = self.world, self._params
        planners = self._planner_specs
        params = {t: _with_team_params(base, planners[t], self.team_params.get(t)) for t in TEAMS}
        ctrl = {
            k: v
            for k, v in base.get("controller", {}).items()
            if k not in ("wheel_radius", "axle_length", "max_wheel_speed", "max_accel")
        }
        preset = world.league.preset
        delay = preset.radio.delay_frames
        if delay and preset.vision.velocities == "exact":
            # no estimator to predict over the radio's delay: the controller does (with
            # one, the estimate is already of when the commands will act)
            latency = ctrl.get("latency", ControllerConfig.latency)
            ctrl["latency"] = latency + delay * world.control_dt
        spec = world.robot
        self.teams = {
            t: Team(
                t,
                world.team_sizes[t],
                world.pitch,
                spec,
                world.ball_radius,
                world.league.ball.rolling_resistance,
                self._planner_specs[t],
                params[t],
                ctrl,
                strike_config(world.league),
                roles=self._roles.get(t),
                free_ball_distance=world.league.rules.free_ball_robot_distance_cm / 100,
                guard=base.get("guard"),
                penalty_area_max=world.league.rules.penalty_area_max_defenders,
            )
            for t in TEAMS
        }
        self.controller = self.teams["blue"].controller  # same robots: one controller
        self.stats = StatsKeeper(
            world.pitch,
            world.team_sizes,
            spec.size,
            spec.radius,
            world.ball_radius,
            world.control_dt,
        )

    def reset(self, seed: int | None = None) -> WorldState:
        """Start afresh in place: kick-off, score 0-0, clock 0, new teams, statistics and
        vision-noise generator (``seed``; None keeps the match's seed). The world and the
        compiled kernels are kept, not rebuilt."""
        if seed is not None:
            if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
                raise ValueError(f"seed must be a whole number >= 0, got {seed!r}")
            self.seed = seed
        self.rng = np.random.default_rng(self.seed)
        self.world.reset(seed=self.seed)
        self._build_teams()
        if self._camera is not None:
            self._camera.reset(self._camera_rng())
            self._perception.reset()
        if self._calibration is not None:
            self._calibration.reset()  # the world's reset drew new robots
        if self._radio is not None:
            self._radio.reset()
        self._view, self._view_frame = None, -1
        self.wall_seconds = 0.0
        self.stage_seconds = dict.fromkeys(STAGES, 0.0)
        self.referee.start()
        return self.world.state()

    def commands(self, actions: Mapping[tuple[str, int], Command]) -> Overrides:
        """Validate ``{(team, index): WheelCommand | TargetCommand}`` once, for
        :meth:`step` (to reuse over several frames); ``ValueError`` names a bad robot."""
        w = self.world
        return validate(actions, w.team_sizes, w.pitch, w.robot.radius + 0.01, w.robot.max_speed)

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
        preset: str | Path | None = None,
        preset_source: str | None = None,
        blue_params: dict | None = None,
        yellow_params: dict | None = None,
    ) -> Match:
        """A match in a league (name or TOML path) between two planners (registry names,
        one per team or one per robot, or one ``name:key=value`` spec per team such as
        ``"bezier_like:lam=-0.8"``); ``blue_params`` / ``yellow_params``: parameters of
        that team's planners, over the shipped ones; ``record``: keep a replay
        (``match.recorder``); ``preset``: ``ideal``, ``real`` or a preset TOML path (None:
        the league's); ``preset_source``: what an error in it is said to come from."""
        if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
            raise ValueError(f"seed must be a whole number >= 0, got {seed!r}")
        blue, blue_params = _spec(blue, blue_params)
        yellow, yellow_params = _spec(yellow, yellow_params)
        for team, spec in (("blue", blue), ("yellow", yellow)):  # before the slow build
            names = spec.split(",") if isinstance(spec, str) else list(spec)
            planner_names(spec, len(names), team)
        cfg = league if isinstance(league, LeagueConfig) else load_league(league)
        if preset is not None:
            cfg = with_preset(cfg, preset, preset_source)
        world = World(cfg, blue=blue_size, yellow=yellow_size)
        world.reset(seed=seed)
        team_params = {"blue": blue_params or {}, "yellow": yellow_params or {}}
        return cls(
            world,
            {"blue": blue, "yellow": yellow},
            seed=seed,
            record=record,
            team_params=team_params,
        )

    @property
    def finished(self) -> bool:
        return self.referee.finished

    @property
    def game(self) -> GameState:
        """The referee's game state now (a restart being taken, or play); each team is told
        it as ``team.game`` when it plans."""
        return self.referee.game

    def _observe(self, s: WorldState) -> tuple[np.ndarray, np.ndarray]:
        """What the cameras report: every robot (N, 6) and the ball (4,), with noise."""
        robots, ball = s.all_robots().copy(), s.ball.copy()
        if self.noise_xy > 0 or self.noise_th > 0:
            noise = self.rng.standard_normal((len(robots) + 1, 3))
            self._blur(robots, ball, noise, self.noise_xy, self.noise_th)
        return robots, ball

    @property
    def estimates(self) -> bool:
        """True where the teams see through a camera and an estimator (:meth:`perceive`)."""
        return self._camera is not None

    def perceive(self) -> tuple[np.ndarray, np.ndarray]:
        """Each team's estimate of the scene now, from its camera: (2, N, 6) robots (blue
        first) and (2, 4) balls, blue's view first. One picture per world frame: a second
        call in the same frame returns the same estimate. Only under a preset whose camera
        leaves velocities to the teams (``RuntimeError`` otherwise)."""
        if self._camera is None:
            raise RuntimeError("this match's teams see exact states: the preset has no camera")
        world = self.world
        if self._view_frame != world.frame or self._view is None:
            s = world.state()
            poses, seen = self._camera.capture(s.all_robots(), s.ball)
            self._view = self._perception.update(poses, seen)
            if self._calibration is not None:
                self._calibration.observe(poses, seen)
            self._view_frame = world.frame
        return self._view

    def step(self, actions: Mapping[tuple[str, int], Command] | Overrides | None = None) -> list:
        """Play one control frame; returns the referee's events of this frame.

        ``actions``: ``{(team, index): WheelCommand | TargetCommand}`` (or what
        :meth:`commands` made of it) for the robots an outside agent drives this frame;
        their built-in team plays every other robot. Everything is checked before anything
        is applied.
        """
        world, ref = self.world, self.referee
        if ref.finished:
            return []
        over = None
        if actions is not None:
            over = actions if isinstance(actions, Overrides) else self.commands(actions)
        clock = time.perf_counter
        t0 = clock()
        before = world.state()
        nb, n_all = self._nb, self._n_all
        if self._camera is None:
            robots, ball = self._observe(before)
            split = {"blue": (robots[:nb], robots[nb:]), "yellow": (robots[nb:], robots[:nb])}
            balls = {"blue": ball, "yellow": ball}
        else:  # each team through its own camera and estimator
            seen, seen_ball = self.perceive()
            split = {"blue": (seen[0][:nb], seen[0][nb:]), "yellow": (seen[1][nb:], seen[1][:nb])}
            balls = {"blue": seen_ball[0], "yellow": seen_ball[1]}
        # a team whose every robot is driven by wheel commands needs no planning at all
        sizes, teams = world.team_sizes, self.teams
        playing = TEAMS if over is None else [t for t in TEAMS if not over.drives_all(t, sizes[t])]
        targets = _NO_TARGETS if over is None else over.targets
        game, sides = ref.game, ref.sides
        t1 = clock()
        # a team on one compiled Bézier-family planner does its whole frame in one call
        # (timed as planning); the others prepare, plan together and drive
        stepwise, plans = [], []
        for t in playing:
            if not teams[t].fused:
                stepwise.append(t)
                plans.append(
                    teams[t].prepare(*split[t], balls[t], sides[t], targets.get(t), game=game)
                )
        wheels = {}
        t2 = clock()
        for t in playing:
            if teams[t].fused:
                wheels[t] = teams[t].frame(
                    *split[t], balls[t], sides[t], targets.get(t), game=game, dt=world.control_dt
                )[1]
        if plans:
            plan_teams([teams[t] for t in stepwise], plans)  # in as few calls as possible
        t3 = clock()
        if plans:
            driven = drive(self.controller, plans, world.control_dt)
            for t, plan, w in zip(stepwise, plans, driven, strict=True):
                wheels[t] = teams[t].guard(w, *split[t], balls[t], sides[t], plan.run_in, plan.keep)
        t4 = clock()
        setpoints = np.zeros((n_all, 2))
        for t, o in (("blue", 0), ("yellow", nb)):
            if t in wheels:
                setpoints[o : o + sizes[t]] = wheels[t]
            else:
                teams[t].last = None  # no plan: the agent drives all of it
            if over is not None and t in over.wheels:
                idx, vals = over.wheels[t]
                setpoints[o + idx] = vals
        if self._perception is not None:  # each team remembers what it sent
            self._perception.sent(setpoints)
        if self._calibration is not None:  # what each wheel needs to run as meant
            raw = None
            if over is not None and over.wheels:
                raw = np.zeros(n_all, dtype=bool)  # an outside agent's wheels go as given
                for t, o in (("blue", 0), ("yellow", nb)):
                    if t in over.wheels:
                        raw[o + over.wheels[t][0]] = True
            setpoints = self._calibration.send(setpoints, raw)
        if self._radio is not None:  # on their way: these act delay_frames from now
            setpoints = self._radio.send(setpoints)
        world._set_commands(setpoints)  # (N, 2) float64, made here
        world.step(1)
        after = world.state()
        t5 = clock()
        self.stats.update(
            before,
            after,
            sides,
            world.contacts,
            {"blue": teams["blue"].last, "yellow": teams["yellow"].last},
        )
        t6 = clock()
        events = ref.update(after)
        if events:
            world.set_score(ref.score)
            self.stats.called(events, ref.sides)
        if self.recorder is not None:
            self.recorder.capture(self, events)
        t7 = clock()
        self.wall_seconds += t7 - t0
        stage = self.stage_seconds  # a handful of clock reads: well under 1 µs a frame
        stage["observe"] += t1 - t0
        stage["prepare"] += t2 - t1
        stage["plan"] += t3 - t2
        stage["drive"] += t4 - t3
        stage["physics"] += t5 - t4
        stage["stats"] += t6 - t5
        stage["referee"] += t7 - t6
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
            preset=self.preset,
            planners=dict(self.planners),
            score=dict(self.referee.score),
            events=[e.to_dict() for e in self.referee.events],
            stats=self.stats.finish(self.referee.score, clocks),
            sim_seconds=self.world.t,
            wall_seconds=self.wall_seconds,
            finished=self.referee.finished,
            extra={"team_params": self.team_params} if self.team_params else {},
        )


def _spec(planners: str | Sequence[str], params: dict | None) -> tuple[str | Sequence[str], dict]:
    """A ``name:key=value`` spec split into the name and its parameters (under ``params``)."""
    if isinstance(planners, str) and ":" in planners:
        from mirosot_sim.batch.spec import PlannerSpec

        spec = PlannerSpec.parse(planners)
        return spec.name, {**spec.kwargs, **(params or {})}
    return planners, dict(params or {})


def _with_team_params(base: dict, planners: str | Sequence[str], extra: dict | None) -> dict:
    """``base`` (parameters keyed by planner name) with ``extra`` over each of the team's
    planners."""
    if not extra:
        return base
    names = [n.strip() for n in planners.split(",")] if isinstance(planners, str) else planners
    return {**base, **{n: {**base.get(n, {}), **extra} for n in names}}
