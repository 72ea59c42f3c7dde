"""The PettingZoo ``ParallelEnv``: robots of both teams as agents ``blue_0`` … ``yellow_4``.

Any mix: ``agents`` names the robots that are agents (default: every robot), the built-in
teams play the others. Each agent sees the match from its own team's side (its team
attacks +x) with itself as the driven robot (ego-centric by default), acts for itself with
the chosen action type, and is rewarded with its team's terms (goals, ball progress,
contacts, penalties) plus its own (approach, energy).
"""

from __future__ import annotations

import functools
import math
from typing import Any

import numpy as np
from pettingzoo import ParallelEnv

from mirosot_sim.envs.actions import ACTIONS
from mirosot_sim.envs.config import merge
from mirosot_sim.envs.core import Camera, MiroSotEnv, View, league_config
from mirosot_sim.envs.observations import Observer
from mirosot_sim.envs.rewards import RewardTracker
from mirosot_sim.match import Match
from mirosot_sim.physics import World
from mirosot_sim.state import TEAMS

# EnvConfig keys that have no meaning here: every robot is named by ``agents``
_NOT_HERE = ("team", "controlled", "team_size", "opponents", "wander", "hit_angle_deg")


class MiroSotParallelEnv(ParallelEnv):
    """A match in which the robots named in ``agents`` are PettingZoo agents.

    Keywords are the single-agent envs' (``league``, ``action_type``,
    ``observation_type``, ``ego``, ``frame_skip``, ``vision_noise_mm`` / ``_deg``,
    ``half_seconds``, ``episode_seconds``, ``terminate_on_goal``, ``reward``), with
    ``planner`` the blue team's built-in planner and ``opponent`` the yellow team's.
    """

    metadata: dict[str, Any] = {
        "name": "mirosot_parallel_v0",
        "render_modes": ["human", "rgb_array"],
        "render_fps": 30,
    }

    def __init__(
        self, agents: list[str] | None = None, render_mode: str | None = None, **overrides: Any
    ):
        if overrides.get("domain_randomisation"):
            raise ValueError(
                "parallel_env has no domain_randomisation yet: use the single-agent envs"
            )
        for key in _NOT_HERE:
            if key in overrides:
                raise ValueError(f"parallel_env has no key {key!r}: name the robots in 'agents'")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(
                f"render_mode must be None or one of {self.metadata['render_modes']}, "
                f"got {render_mode!r}"
            )
        self.render_mode = render_mode
        defaults = {**MiroSotEnv.default_config(), "ego": True, "reward": _REWARD}
        self.config = cfg = merge(defaults, overrides)
        lg = league_config(cfg)
        world = World(lg)
        self.match = Match(world, {"blue": cfg.planner, "yellow": cfg.opponent}, seed=0)
        everyone = [f"{t}_{i}" for t in TEAMS for i in range(world.team_sizes[t])]
        chosen = everyone if agents is None else list(agents)
        unknown = [a for a in chosen if a not in everyone]
        if unknown or not chosen or len(set(chosen)) != len(chosen):
            raise ValueError(
                f"agents must be distinct names from {everyone}, got {agents!r}"
                + (f" (unknown: {unknown})" if unknown else "")
            )
        self.possible_agents = [a for a in everyone if a in chosen]  # blue first, by index
        self.agents: list[str] = []
        self._robot = {a: (a.split("_")[0], int(a.split("_")[1])) for a in self.possible_agents}
        self._actions = {
            a: ACTIONS[cfg.action_type](self.match, [r]) for a, r in self._robot.items()
        }
        self._observers = {
            a: Observer(world, t, [i], cfg.ego, cfg.observation_type)
            for a, (t, i) in self._robot.items()
        }
        self._rewards = {
            a: RewardTracker(self.match, t, [i], cfg.reward) for a, (t, i) in self._robot.items()
        }
        self.camera = Camera(lg)
        steps = cfg.episode_seconds or lg.rules.half_seconds * lg.rules.halves
        self.max_steps = math.ceil(round(steps * lg.physics.control_hz, 6) / cfg.frame_skip)
        fps = lg.physics.control_hz / cfg.frame_skip
        self.metadata = {**self.metadata, "render_fps": fps}
        self._view = (
            None if render_mode is None else View(self.match, render_mode, cfg.render_width, fps)
        )
        self.np_random = np.random.default_rng()
        self._steps_done = 0

    @functools.cache  # noqa: B019  (PettingZoo wants the very same object on every call)
    def observation_space(self, agent: str):
        return self._observers[agent].space

    @functools.cache  # noqa: B019
    def action_space(self, agent: str):
        return self._actions[agent].space

    def _observe(self) -> dict[str, Any]:
        robots, ball, wheels = self.camera.look(self.match, self.np_random)
        sides = self.match.referee.sides
        if self.match.estimates:  # each agent through its own team's camera and estimator
            views = {t: (robots[i], ball[i]) for i, t in enumerate(TEAMS)}
            return {
                a: self._observers[a].observe(*views[t], wheels, sides[t])
                for a in self.agents
                for t in (self._robot[a][0],)
            }
        return {
            a: self._observers[a].observe(robots, ball, wheels, sides[self._robot[a][0]])
            for a in self.agents
        }

    def reset(self, seed: int | None = None, options: dict | None = None):
        if seed is not None:
            self.np_random = np.random.default_rng(seed)
            for k, a in enumerate(self.possible_agents):
                self.action_space(a).seed(seed + 1 + k)
        self.match.reset(int(self.np_random.integers(2**31 - 1)))
        for r in self._rewards.values():
            r.reset()
        self.agents = list(self.possible_agents)
        self._steps_done = 0
        if self.render_mode == "human":
            self._view.show()
        return self._observe(), {a: {} for a in self.agents}

    def step(self, actions: dict[str, Any]):
        if not self.agents:
            raise RuntimeError("step() before reset(), or after the episode ended: call reset()")
        missing = [a for a in self.agents if a not in actions]
        extra = [a for a in actions if a not in self.agents]
        if missing or extra:
            raise ValueError(
                f"actions must name every live agent once: missing {missing}, not agents {extra}"
            )
        cmds: dict = {}
        sides = self.match.referee.sides
        for a in self.agents:  # every action checked before any is applied
            cmds.update(self._actions[a].commands(actions[a], sides))
        over = self.match.commands(cmds)
        goal = False
        for _ in range(self.config.frame_skip):
            ev = self.match.step(over)
            for r in self._rewards.values():
                r.frame(ev)
            goal = goal or any(e.kind == "goal" for e in ev)
            if self.match.finished or (goal and self.config.terminate_on_goal):
                break
        self._steps_done += 1
        end = goal and self.config.terminate_on_goal
        cut = not end and (self.match.finished or self._steps_done >= self.max_steps)
        obs = self._observe()
        rewards, infos = {}, {}
        score = self.match.referee.score
        for a in self.agents:
            team = self._robot[a][0]
            rewards[a], terms = self._rewards[a].finish()
            infos[a] = {
                "reward_terms": terms,
                "score": {"for": score[team], "against": score[TEAMS[1 - TEAMS.index(team)]]},
            }
        terminated = dict.fromkeys(self.agents, end)
        truncated = dict.fromkeys(self.agents, cut)
        if end or cut:
            self.agents = []
        if self.render_mode == "human":
            self._view.show()
        return obs, rewards, terminated, truncated, infos

    def render(self):
        """As the single-agent envs': an (H, W, 3) uint8 array for ``rgb_array``."""
        if self._view is None:
            return None
        if self.render_mode == "rgb_array":
            return self._view.draw()
        self._view.show()
        return None

    def close(self) -> None:
        if self._view is not None:
            self._view.close()


# the match envs' weights, approach a little stronger: each agent is paid for its own run
_REWARD = {
    "goal_for": 1.0,
    "goal_against": 1.0,
    "ball_progress": 0.1,
    "approach": 0.05,
    "energy": 0.001,
    "contacts": 0.01,
    "penalty_conceded": 0.3,
}
