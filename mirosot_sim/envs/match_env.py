"""Full matches: the agent plays one team (all of it, or the robots in ``controlled``), the
built-in team the other; ends swap at half time and the agent's frame swaps with them."""

from __future__ import annotations

from typing import Any

from mirosot_sim.envs.core import MiroSotEnv


class MatchEnv(MiroSotEnv):
    """A whole match (to full time) from kick-off; goals restart play unless
    ``terminate_on_goal``."""

    @classmethod
    def default_config(cls) -> dict[str, Any]:
        return {
            "league": "middle",
            "frame_skip": 2,
            "terminate_on_goal": False,
            "reward": {
                "goal_for": 1.0,
                "goal_against": 1.0,
                "ball_progress": 0.1,
                "approach": 0.02,
                "energy": 0.001,
                "contacts": 0.01,
                "penalty_conceded": 0.3,
            },
        }


class Match3v3Env(MatchEnv):
    """The small league: 3 a side on 150 × 130 cm."""

    @classmethod
    def default_config(cls) -> dict[str, Any]:
        return {**super().default_config(), "league": "small"}


class Match5v5Env(MatchEnv):
    """The middle league: 5 a side on 220 × 180 cm."""
