"""A tiny Gymnasium env over a real Match, standing in for the envs being built elsewhere.

It exposes its match as ``env.unwrapped.match`` (as the real envs will). The action nudges
the ball's velocity, so the agent's actions change the match and a re-run must use them;
each env step plays two control frames.
"""

from __future__ import annotations

import gymnasium
import numpy as np
from gymnasium import spaces

from mirosot_sim.match import Match

ENV_ID = "MiroSotTest/BallNudge-v0"


class BallNudgeEnv(gymnasium.Env):
    metadata = {"render_modes": []}

    def __init__(self, league: str = "small", frames_per_step: int = 2, max_steps: int = 20):
        self.league, self.frames_per_step, self.max_steps = league, frames_per_step, max_steps
        self.action_space = spaces.Box(-1.0, 1.0, (2,), dtype=np.float64)
        self.observation_space = spaces.Box(-10.0, 10.0, (4,), dtype=np.float64)
        self.match: Match | None = None
        self._steps = 0

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        match_seed = int(self.np_random.integers(2**31))
        self.match = Match.from_config(
            self.league, blue="straight", yellow="straight", seed=match_seed
        )
        self._steps = 0
        return self._obs(), {}

    def step(self, action):
        a = np.clip(np.asarray(action, dtype=float), -1, 1)
        x, y, vx, vy = self.match.world.state().ball.tolist()
        self.match.world.place_ball(x, y, vx + 0.5 * a[0], vy + 0.5 * a[1])
        for _ in range(self.frames_per_step):
            self.match.step()
        self._steps += 1
        truncated = self._steps >= self.max_steps
        return self._obs(), 0.0, self.match.finished, truncated, {}

    def _obs(self) -> np.ndarray:
        return np.clip(self.match.world.state().ball.copy(), -10, 10)


if ENV_ID not in gymnasium.registry:
    gymnasium.register(ENV_ID, entry_point=f"{__name__}:BallNudgeEnv")
