"""The single-agent env: a :class:`~mirosot_sim.match.Match` stepped ``frame_skip`` control
frames per action, the built-in team playing every robot the agent does not drive."""

from __future__ import annotations

import dataclasses
import math
from typing import Any, ClassVar

import gymnasium as gym
import numpy as np

from mirosot_sim.config import LeagueConfig, load_league, with_preset
from mirosot_sim.envs.actions import ACTIONS
from mirosot_sim.envs.config import EnvConfig, merge
from mirosot_sim.envs.observations import Observer
from mirosot_sim.envs.randomisation import draw, ranges
from mirosot_sim.envs.rewards import RewardTracker
from mirosot_sim.match import Command, Match
from mirosot_sim.physics import World
from mirosot_sim.state import TEAMS
from mirosot_sim.vision.blur import blur


def league_config(cfg: EnvConfig) -> LeagueConfig:
    """The env's league with its overrides (preset, half length, vision noise) applied."""
    lg = load_league(cfg.league)
    if cfg.preset is not None:
        lg = with_preset(lg, cfg.preset, "env config")
    if cfg.half_seconds is not None:
        lg = dataclasses.replace(
            lg, rules=dataclasses.replace(lg.rules, half_seconds=cfg.half_seconds)
        )
    noise = {}
    if cfg.vision_noise_mm is not None:
        noise["vision_noise_mm"] = float(cfg.vision_noise_mm)
    if cfg.vision_noise_deg is not None:
        noise["vision_noise_deg"] = float(cfg.vision_noise_deg)
    if noise:
        lg = dataclasses.replace(lg, match=dataclasses.replace(lg.match, **noise))
    return lg


def other_team(team: str) -> str:
    return TEAMS[1 - TEAMS.index(team)]


class Camera:
    """What the agent sees: under the ideal preset the true state blurred by the league's
    vision noise, drawn from the env's own seeded generator (the built-in teams have
    theirs); under a preset with a camera, what its team's camera and estimator make of
    the scene (:meth:`Match.perceive`: the agent is its team's software), the robots'
    wheel speeds as their encoders read them."""

    def __init__(self, lg: LeagueConfig):
        self.xy = lg.match.vision_noise_mm / 1000.0
        self.th = math.radians(lg.match.vision_noise_deg)

    def look(self, match: Match, rng: np.random.Generator, team: str | None = None):
        if match.estimates:
            robots, balls = match.perceive()
            s = match.world.state()
            wheels = np.concatenate([s.wheels[t] for t in TEAMS])
            if team is None:  # every team's view
                return robots, balls, wheels
            i = TEAMS.index(team)
            return robots[i], balls[i], wheels
        s = match.world.state()
        robots, ball = s.all_robots(), s.ball
        wheels = np.concatenate([s.wheels[t] for t in TEAMS])
        if self.xy > 0 or self.th > 0:
            robots, ball = robots.copy(), ball.copy()
            noise = rng.standard_normal((len(robots) + 1, 3))
            blur(robots, ball, noise, self.xy, self.th)
        return robots, ball, wheels


class View:
    """Draws an env's match with :mod:`mirosot_sim.render` (imported only when a render mode
    asks for it): ``rgb_array`` returns (H, W, 3) uint8 frames, ``human`` shows them in a
    window held to ``fps``."""

    def __init__(self, match: Match, mode: str, width: int, fps: float):
        from mirosot_sim.render import Renderer

        self.match, self.mode, self.fps = match, mode, fps
        self.renderer = Renderer.for_league(match.world.league, width=width)
        self.window = None

    def frame(self):
        from mirosot_sim.frame import Frame

        return Frame.from_match(self.match)

    def draw(self) -> np.ndarray:
        return self.renderer.draw(self.frame())

    def show(self) -> None:
        from mirosot_sim.render import Window

        if self.window is None:
            self.window = Window(self.renderer, title="mirosot-sim")
        self.window.show(self.frame())
        self.window.tick(self.fps)

    def close(self) -> None:
        if self.window is not None:
            self.window.close()
            self.window = None


class MiroSotEnv(gym.Env):
    """Base of the MiroSot envs; subclasses set the scene (:meth:`default_config`,
    :meth:`_place`, :meth:`_others`, :meth:`_done`)."""

    metadata: ClassVar[dict[str, Any]] = {"render_modes": ["human", "rgb_array"], "render_fps": 30}

    @classmethod
    def default_config(cls) -> dict[str, Any]:
        """This env's defaults; ``gymnasium.make(id, **overrides)`` is merged over them."""
        return {}

    @classmethod
    def episode_steps(cls, **overrides: Any) -> int:
        """Env steps in a whole episode of a config (``max_episode_steps`` of the defaults)."""
        cfg = merge(cls.default_config(), overrides)
        return cls._steps(cfg, league_config(cfg))

    @staticmethod
    def _steps(cfg: EnvConfig, lg: LeagueConfig) -> int:
        seconds = cfg.episode_seconds
        if seconds is None:
            seconds = lg.rules.half_seconds * lg.rules.halves
        return math.ceil(round(seconds * lg.physics.control_hz, 6) / cfg.frame_skip)

    def __init__(self, render_mode: str | None = None, **overrides: Any):
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(
                f"render_mode must be None or one of {self.metadata['render_modes']}, "
                f"got {render_mode!r}"
            )
        self.render_mode = render_mode
        self.config = cfg = merge(self.default_config(), overrides)
        lg = league_config(cfg)
        self._league = lg  # as configured: domain randomisation draws from it per episode
        dr = cfg.domain_randomisation
        self._span = ranges(lg, dr if isinstance(dr, dict) else None) if dr else None
        self.randomised: dict | None = None  # the values drawn for this episode
        team, other = cfg.team, other_team(cfg.team)
        sizes = {team: cfg.team_size, other: cfg.opponents}
        world = World(lg, blue=sizes["blue"], yellow=sizes["yellow"])
        n = world.team_sizes[team]
        driven = list(range(n)) if cfg.controlled is None else list(cfg.controlled)
        if n == 0 or any(i >= n for i in driven):
            raise ValueError(
                f"env config key 'controlled' names robots {driven}, but the agent's team "
                f"{team} has robots 0..{n - 1}"
            )
        self.driven = driven
        self.match = Match(
            world, {team: cfg.planner, other: cfg.opponent}, seed=0, roles=self._roles(other)
        )
        self.team, self.other = team, other
        self.robots = [(team, i) for i in driven]
        self.actions = ACTIONS[cfg.action_type](self.match, self.robots)
        self.action_space = self.actions.space
        self.observer = Observer(world, team, driven, cfg.ego, cfg.observation_type)
        self.observation_space = self.observer.space
        self.rewards = RewardTracker(self.match, team, driven, cfg.reward)
        self.camera = Camera(lg)
        self.max_steps = self._steps(cfg, lg)
        fps = lg.physics.control_hz / cfg.frame_skip  # one drawn frame per env step
        self.metadata = {**self.metadata, "render_fps": fps}
        self._view = (
            None if render_mode is None else View(self.match, render_mode, cfg.render_width, fps)
        )
        self._steps_done = 0
        self._needs_reset = True

    # --- scene hooks -------------------------------------------------------------------

    def _roles(self, other: str) -> dict | None:
        """Fixed roles per team for a drill (None: the teams assign their own)."""
        return None

    def _place(self) -> None:
        """Put the robots and the ball where an episode starts (after the kick-off set-up)."""

    def _others(self) -> dict[tuple[str, int], Command]:
        """Commands for robots that neither the agent nor the built-in team plays."""
        return {}

    def _done(self) -> bool:
        """A drill's own success, judged after every frame."""
        return False

    # --- gymnasium API -----------------------------------------------------------------

    @property
    def sides(self) -> dict[str, int]:
        return self.match.referee.sides

    def _observe(self):
        robots, ball, wheels = self.camera.look(self.match, self.np_random, self.team)
        return self.observer.observe(robots, ball, wheels, self.sides[self.team])

    def _randomise(self) -> None:
        """A new world and match for this episode's drawn physics, vision and robots (the
        agent's spaces, actions and rewards carry over)."""
        lg, self.randomised = draw(self._league, self.np_random, self._span)
        cfg, old = self.config, self.match
        world = World(lg, blue=old.world.team_sizes["blue"], yellow=old.world.team_sizes["yellow"])
        match = Match(
            world, {self.team: cfg.planner, self.other: cfg.opponent}, seed=0,
            roles=self._roles(self.other),
        )  # fmt: skip
        self.match = self.actions.match = self.rewards.match = match
        self.camera = Camera(lg)
        if self._view is not None:
            self._view.match = match

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        seed_match = int(self.np_random.integers(2**31 - 1))
        if self._span is not None:
            self._randomise()
        self.match.reset(seed_match)
        self._place()
        self.rewards.reset()
        self._steps_done = 0
        self._needs_reset = False
        if self.render_mode == "human":
            self._view.show()
        return self._observe(), self._info([], {})

    def step(self, action):
        if self._needs_reset:
            raise RuntimeError("step() before reset(), or after the episode ended: call reset()")
        over = self.actions.overrides(action, self.sides)  # checked once, for every frame
        others = self._others()
        if others:
            over = over.merged(self.match.commands(others))
        match, rewards = self.match, self.rewards
        events: list = []
        goal = success = False
        for _ in range(self.config.frame_skip):
            ev = match.step(over)
            rewards.frame(ev)
            if ev:
                events.extend(ev)
                goal = goal or any(e.kind == "goal" for e in ev)
            success = self._done()
            if success or match.finished or (goal and self.config.terminate_on_goal):
                break
        rewards.success = success
        reward, terms = rewards.finish()
        self._steps_done += 1
        terminated = success or (goal and self.config.terminate_on_goal)
        truncated = not terminated and (match.finished or self._steps_done >= self.max_steps)
        self._needs_reset = terminated or truncated
        info = self._info(events, terms)
        info["is_success"] = success or self._scored(events)
        if self.render_mode == "human":
            self._view.show()
        return self._observe(), reward, terminated, truncated, info

    def render(self):
        """``rgb_array``: the match now as an (H, W, 3) uint8 array (``render_width`` px
        wide); ``human``: the window is drawn by every reset and step, this returns None."""
        if self._view is None:
            gym.logger.warn("render() without a render_mode: pass render_mode= to make()")
            return None
        if self.render_mode == "rgb_array":
            return self._view.draw()
        self._view.show()
        return None

    def _scored(self, events) -> bool:
        return False

    def _info(self, events, terms) -> dict[str, Any]:
        score = self.match.referee.score
        return {
            "reward_terms": dict(terms),
            "score": {"for": score[self.team], "against": score[self.other]},
            "events": [e.to_dict() for e in events],
            "t": self.match.world.t,
            "preset": self.match.preset,
            **({} if self.randomised is None else {"randomisation": dict(self.randomised)}),
        }

    def close(self) -> None:
        if self._view is not None:
            self._view.close()
