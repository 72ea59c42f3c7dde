"""Gymnasium and PettingZoo environments (README "Environments").

``import mirosot_sim`` registers ``MiroSot/GoToBall-v0``, ``MiroSot/Shoot-v0``,
``MiroSot/Match3v3-v0`` and ``MiroSot/Match5v5-v0``; :func:`parallel_env` builds the
PettingZoo env (the ``pettingzoo`` extra).
"""

from __future__ import annotations

from typing import Any

from mirosot_sim.envs.config import EnvConfig, RewardWeights
from mirosot_sim.envs.core import MiroSotEnv
from mirosot_sim.envs.drills import GoToBallEnv, ShootEnv
from mirosot_sim.envs.match_env import Match3v3Env, Match5v5Env, MatchEnv
from mirosot_sim.envs.registration import ENVS, register_envs


def parallel_env(**kwargs: Any):
    """The PettingZoo ``ParallelEnv``: every robot of both teams an agent, or those in
    ``agents`` (the built-in teams play the rest); see :class:`MiroSotParallelEnv`."""
    try:
        from mirosot_sim.envs.parallel import MiroSotParallelEnv
    except ImportError as exc:  # pettingzoo is an optional extra
        raise ImportError(
            f"the PettingZoo env needs pettingzoo: pip install 'mirosot-sim[pettingzoo]' ({exc})"
        ) from exc
    return MiroSotParallelEnv(**kwargs)


__all__ = [
    "ENVS",
    "EnvConfig",
    "GoToBallEnv",
    "Match3v3Env",
    "Match5v5Env",
    "MatchEnv",
    "MiroSotEnv",
    "RewardWeights",
    "ShootEnv",
    "parallel_env",
    "register_envs",
]
