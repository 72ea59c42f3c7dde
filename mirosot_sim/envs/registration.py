"""The Gymnasium ids, registered when ``mirosot_sim`` is imported (Gymnasium 1.x has no
plugin entry points). Entry points are strings, so registering imports no env code."""

from __future__ import annotations

import gymnasium as gym

# id: (entry point, max_episode_steps of the defaults; tests hold these to the classes)
ENVS = {
    "MiroSot/GoToBall-v0": ("mirosot_sim.envs.drills:GoToBallEnv", 120),
    "MiroSot/Shoot-v0": ("mirosot_sim.envs.drills:ShootEnv", 150),
    "MiroSot/Match3v3-v0": ("mirosot_sim.envs.match_env:Match3v3Env", 18000),
    "MiroSot/Match5v5-v0": ("mirosot_sim.envs.match_env:Match5v5Env", 18000),
}


def register_envs() -> None:
    """Register every id once (a second call changes nothing)."""
    for env_id, (entry, steps) in ENVS.items():
        if env_id not in gym.registry:
            gym.register(id=env_id, entry_point=entry, max_episode_steps=steps)
