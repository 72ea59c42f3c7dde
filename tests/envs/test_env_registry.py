"""Every registered MiroSot id passes Gymnasium's env checker, as registered and in the
action / observation variants (MiniGrid-style: the test sweeps the registry)."""

from __future__ import annotations

import warnings

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import mirosot_sim
from mirosot_sim.envs import ENVS

IDS = sorted(i for i in gym.registry if i.startswith("MiroSot/"))


def test_import_registers_every_id_with_its_episode_length():
    assert sorted(ENVS) == IDS
    assert IDS == [
        "MiroSot/GoToBall-v0",
        "MiroSot/Match3v3-v0",
        "MiroSot/Match5v5-v0",
        "MiroSot/Shoot-v0",
    ]
    for env_id in IDS:
        spec = gym.spec(env_id)
        cls = type(gym.make(env_id).unwrapped)
        assert spec.max_episode_steps == cls.episode_steps(), env_id
    mirosot_sim.envs.register_envs()  # a second registration changes nothing
    assert sorted(i for i in gym.registry if i.startswith("MiroSot/")) == IDS


@pytest.mark.parametrize("env_id", IDS)
def test_registered_env_passes_check_env(env_id):
    env = gym.make(env_id)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a checker warning is a failure here
        check_env(env.unwrapped, skip_render_check=True)


VARIANTS = [
    ("MiroSot/GoToBall-v0", {"action_type": "target", "observation_type": "dict"}),
    ("MiroSot/GoToBall-v0", {"wander": True, "ego": False}),
    ("MiroSot/Shoot-v0", {"team": "yellow", "observation_type": "dict"}),
    ("MiroSot/Match3v3-v0", {"action_type": "target", "ego": True}),
    ("MiroSot/Match3v3-v0", {"team": "yellow", "controlled": (1, 2), "observation_type": "dict"}),
    ("MiroSot/Match5v5-v0", {"opponent": "straight", "frame_skip": 1, "vision_noise_mm": 0.0}),
    ("MiroSot/Shoot-v0", {"preset": "real"}),
    ("MiroSot/GoToBall-v0", {"preset": "real", "domain_randomisation": True}),
]


@pytest.mark.parametrize("env_id, kwargs", VARIANTS, ids=[str(v[1]) for v in VARIANTS])
def test_variants_pass_check_env(env_id, kwargs):
    env = gym.make(env_id, **kwargs)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_env(env.unwrapped, skip_render_check=True)


@pytest.mark.parametrize("env_id", IDS)
def test_observations_stay_in_their_space_over_random_play(env_id):
    env = gym.make(env_id, frame_skip=6)
    env.action_space.seed(1)
    obs, _ = env.reset(seed=1)
    for _ in range(100):
        obs, reward, term, trunc, info = env.step(env.action_space.sample())
        assert env.observation_space.contains(obs)
        assert np.isclose(reward, sum(info["reward_terms"].values()))
        if term or trunc:
            obs, _ = env.reset()


def test_defaults_merge_with_overrides_and_bad_keys_are_refused():
    env = gym.make("MiroSot/Match3v3-v0", reward={"energy": 0.5}, frame_skip=3).unwrapped
    cfg = env.config
    assert cfg.league == "small" and cfg.frame_skip == 3
    assert cfg.reward.energy == 0.5 and cfg.reward.goal_for == 1.0  # the rest kept
    assert env.metadata["render_fps"] == 20
    with pytest.raises(ValueError, match="unknown env config key.*'frameskip'.*frame_skip"):
        gym.make("MiroSot/Match3v3-v0", frameskip=3)
    with pytest.raises(ValueError, match="unknown reward term.*'goals'"):
        gym.make("MiroSot/Match3v3-v0", reward={"goals": 1.0})
    with pytest.raises(ValueError, match="'action_type' must be one of"):
        gym.make("MiroSot/Match3v3-v0", action_type="torque")
    with pytest.raises(ValueError, match="'controlled' names robots \\[5\\]"):
        gym.make("MiroSot/Match3v3-v0", controlled=(5,))
